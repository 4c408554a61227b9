// Heat carried by the flow, conservative (energySolution.transport enthalpy):
// right after the VoF advection, the enthalpy per volume H(T, alpha') is moved
// with the same face fluxes that moved the metal,
//
//   H_new = H(T, alpha'_old) - dt div(F),
//   F = alphaPhi h1(T_up) + (phi - alphaPhi) h2(T_up),
//
// h1 = H(T, 1), h2 = H(T, 0) the metal's and the gas's enthalpy per volume,
// T_up the upwind (donor) temperature, alphaPhi = dVf/dt the metal flux of
// isoAdvector (from rhoPhi = (rho1 - rho2) alphaPhi + rho2 phi); then
// T = T(H_new, alpha'_new). Sum of div(F) is the boundary flux only, so the
// energy ledger's VoF term is that flux (zero for closed walls). In exact
// arithmetic a cell's new T is a weighted mean of its own and its donors'
// (each donor gives no more metal or gas than it has); where the VoF's flux
// and the metal it moved part, T is held within its neighbours' (counted,
// below). It replaces TEqn.H's non-conservative cEff u.grad T, which loses
// the enthalpy of the metal the VoF moves from a hot cell to a colder one
// (docs/flow.md, bare plate).
// Explicit: one VoF advection per step (nOuterCorrectors 1, nAlphaSubCycles 1).
if (enthalpyTransport && thermo.valid())
{
    if (pimple.nCorrPIMPLE() > 1 || nAlphaSubCycles > 1)
    {
        FatalErrorInFunction
            << "energySolution.transport enthalpy needs nOuterCorrectors 1"
            << " and nAlphaSubCycles 1 (one VoF advection per step)"
            << exit(FatalError);
    }

    const volScalarField aOld("alphaMetalOld", alphaMetal);
    const volScalarField aNew("alphaMetalNew", metalFraction(alpha1, voidfraction));
    const volScalarField one("one", 0*aOld + 1);
    const volScalarField zero("zero", 0*aOld);

    const surfaceScalarField alphaPhi
    (
        "alphaPhiMetal",
        (rhoPhi - rho2*phi)/(rho1 - rho2)
    );
    const upwind<scalar> up(mesh, phi);
    const surfaceScalarField F
    (
        "enthalpyFlux",
        up.interpolate(thermo->H(T, one))*alphaPhi
      + up.interpolate(thermo->H(T, zero))*(phi - alphaPhi)
    );

    const volScalarField Hnew
    (
        "Hnew",
        thermo->H(T, aOld) - runTime.deltaT()*fvc::surfaceIntegrate(F)
    );

    // Bounds of the new T: the extremes of the old T over the cell and its face
    // neighbours. Exact arithmetic keeps T inside them (a weighted mean of the
    // cell and its donors); where the VoF's metal flux and the metal it moved
    // part by round-off or by isoAdvector's bounding, a cell of nearly only gas
    // (3000 times less heat capacity) can be thrown far out: held at the
    // bound, counted
    const scalarField& To = T.primitiveField();
    scalarField Tlo(To), Thi(To);
    {
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(own, f)
        {
            const label o = own[f], n = nei[f];
            Tlo[o] = min(Tlo[o], To[n]); Thi[o] = max(Thi[o], To[n]);
            Tlo[n] = min(Tlo[n], To[o]); Thi[n] = max(Thi[n], To[o]);
        }
        forAll(T.boundaryField(), pi)
        {
            const fvPatchScalarField& tp = T.boundaryField()[pi];
            const labelUList& fc = tp.patch().faceCells();
            forAll(tp, fi)
            {
                Tlo[fc[fi]] = min(Tlo[fc[fi]], tp[fi]);
                Thi[fc[fi]] = max(Thi[fc[fi]], tp[fi]);
            }
        }
    }

    scalarField& Ti = T.primitiveFieldRef();
    label nBounded = 0;
    forAll(Ti, i)
    {
        const scalar Tn = thermo->TofH(Hnew[i], aNew[i], Ti[i]);
        Ti[i] = min(max(Tn, Tlo[i]), Thi[i]);
        // counted beyond round-off of the inversion
        if (mag(Ti[i] - Tn) > 1e-9*Thi[i])
        {
            ++nBounded;
        }
    }
    reduce(nBounded, sumOp<label>());
    enthalpyTransportBounded += nBounded;
    if (nBounded)
    {
        Info<< "slmFoam limit: enthalpy transport held T at its neighbours' bounds in "
            << nBounded << " cells (" << enthalpyTransportBounded << " so far)" << endl;
    }
    T.correctBoundaryConditions();

    // the flow's terms of this step see the moved metal's T
    alphaMetal = aNew;
    thermo->correct(T, alphaMetal, alpha1);
}
