// Enthalpy update of an iterate of TEqn.H (Swaminathan & Voller 1993): the
// solve predicts H* = H^k + cEff (T - T^k); T^{k+1} = T(H*) by inverting
// H(T). The residual is the temperature change of that inversion (K).
residual = 0;
{
    scalarField& Ti = T.primitiveFieldRef();
    const scalarField& am = alphaMetal.primitiveField();
    forAll(Ti, i)
    {
        const scalar Hs = Hk[i] + cEff[i]*(Ti[i] - Tk[i]);
        scalar Tn = thermo->TofH(Hs, am[i], Ti[i]);
        // A cell of little metal in the mushy range has the latent peak in
        // cEff: a large step down extrapolates H* below any physical enthalpy
        // (T(H*) < 0 K). Held at TfloorEqn, counted (beyond the inversion's
        // round-off); the next iterate linearises at that T
        if (Tn < TfloorEqn)
        {
            if (Tn < TfloorEqn*(1 - 1e-9))
            {
                ++nTfloorEqn;
            }
            Tn = TfloorEqn;
        }
        residual = max(residual, mag(Tn - Ti[i]));
        Ti[i] = Tn;
    }
    T.correctBoundaryConditions();
}
reduce(residual, maxOp<scalar>());
