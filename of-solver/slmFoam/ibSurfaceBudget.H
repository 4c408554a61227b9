// ibMomentumLog yes: where the momentum of fluid + particles goes, per time
// step (docs/contact.md, "What pushes the particle"). The fluid's momentum
// split by phase: melt (alpha1 rho1 V U) and gas ((1 - alpha1) rho2 V U) in
// the cells mostly fluid, the ghost fluid in the cells mostly solid; the
// surface forces: what the fluid gets (the masked faces at the fluid's
// sharp factor, reconstructed as the momentum equation does), the rest of
// the closed melt-ghost surface that the particles get (complement), and
// their sum, which is zero for a closed surface analytically
{
    const scalarField& Vc = mesh.V();
    const scalarField& epsc = painter.eps().primitiveField();
    const scalarField& a1c = alpha1.primitiveField();
    const scalarField& rhoc = rho.primitiveField();
    const vectorField& Uc = U.primitiveField();
    vector Pmelt(Zero), Pgas(Zero), Pghost(Zero), Mmelt(Zero);
    scalar mMelt = 0;
    forAll(Vc, c)
    {
        const vector VU(Vc[c]*Uc[c]);
        if (epsc[c] <= 0.5)
        {
            Pghost += rhoc[c]*VU;
        }
        else
        {
            Pmelt += a1c[c]*rho1.value()*VU;
            Pgas += (1 - a1c[c])*rho2.value()*VU;
        }
        mMelt += a1c[c]*rho1.value()*Vc[c];
        Mmelt += a1c[c]*rho1.value()*Vc[c]*mesh.C()[c];
    }
    // The melt's momentum as its volume fluxes carry it: the rate of its
    // centre, rho1 sum_f alphaPhi_f (C_nei - C_own) (a conservative advection
    // moves the alpha1-weighted centre exactly so). Against P melt + ghost
    // (from the cell velocities) it shows how far the melt moves with fluxes
    // that differ from its cells' velocity (internal faces: the walls carry
    // no flux; on a decomposed mesh the processor faces are left out, so the
    // figure is a serial run's)
    vector PmeltFlux(Zero);
    {
        const surfaceScalarField alphaPhiMelt
        (
            (rhoPhi - rho2*phi)/(rho1 - rho2)
        );
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        const vectorField& Cc = mesh.C();
        forAll(nei, f)
        {
            PmeltFlux += rho1.value()*alphaPhiMelt[f]*(Cc[nei[f]] - Cc[own[f]]);
        }
        reduce(PmeltFlux, sumOp<vector>());
    }
    const volVectorField fFluid
    (
        fvc::reconstruct(couplingFaceForces*mesh.magSf())
    );
    vector Ffluid(Zero), FfluidGhost(Zero);
    forAll(Vc, c)
    {
        (epsc[c] <= 0.5 ? FfluidGhost : Ffluid) += Vc[c]*fFluid[c];
    }
    // every rank's cells: the budget is the whole domain's on N ranks too
    reduce(Pmelt, sumOp<vector>());
    reduce(Pgas, sumOp<vector>());
    reduce(Pghost, sumOp<vector>());
    reduce(Mmelt, sumOp<vector>());
    reduce(mMelt, sumOp<scalar>());
    reduce(Ffluid, sumOp<vector>());
    reduce(FfluidGhost, sumOp<vector>());
    vector Frest(Zero);
    if (tfSurface.valid())
    {
        // booked as the load does: weighted by the solid fraction
        Frest = gSum((1 - epsc)*Vc*tfSurface().primitiveField());
    }
    vector Pp(Zero);
    for (const slm_particle& prt : coupling.particles())
    {
        Pp += prt.density*4.0/3.0*constant::mathematical::pi
           *pow3(prt.radius)*vector(prt.v[0], prt.v[1], prt.v[2]);
    }
    Info<< "IB surface budget: t= " << runTime.value()
        << " P melt= " << Pmelt << " gas= " << Pgas << " ghost= " << Pghost
        << " particles(DEM)= " << Pp
        << " | melt centre= " << (mMelt > 0 ? Mmelt/mMelt : vector(Zero))
        << " | F fluid surface (fluid cells)= " << Ffluid
        << " (solid cells)= " << FfluidGhost
        << " rest on particles= " << Frest
        << " closed total= " << (Ffluid + FfluidGhost + Frest)
        << " | closed faces impulse= " << ib.stepClosedImpulse()
        << " | balance removed= " << surfaceBalance.removed()
        << " on " << surfaceBalance.nSurfaces() << " surfaces"
        << " | P melt flux= " << PmeltFlux
        << endl;
}
