// Momentum predictor (Eq. 3): the switched-on terms of forces/

flowTerms.correct();

// Face force densities: surface tension, recoil, Marangoni (each with
// 2 rho/(rho1 + rho2)) and buoyancy -ghf snGrad(rho); the pressure equation
// uses the same field (balanced force)
const surfaceScalarField phiForces(flowTerms.faceForces(ghf));
couplingFaceForces = phiForces;   // for the particles' load (ibCorrect.H)

tmp<fvVectorMatrix> tViscous;
if (flowTerms.variableViscosity())
{
    // Eq. 9 viscosity; named like the laminar model's so that the case's
    // scheme entries apply unchanged
    const volScalarField muEff("(rho*nuEff)", flowTerms.mu());
    tViscous =
        -fvm::laplacian(muEff, U)
        -fvc::div(muEff*dev2(Foam::T(fvc::grad(U))));
}
else
{
    tViscous = turbulence->divDevRhoReff(rho, U);
}

fvVectorMatrix UEqn
(
    fvm::ddt(rho, U) + fvm::div(rhoPhi, U)
  + tViscous
 ==
    fvOptions(rho, U)
);

if (flowTerms.darcy())
{
    // Darcy damping of the mushy zone, implicit
    UEqn += fvm::Sp(flowTerms.darcyCoeff(), U);
}

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    flowUIters += cmptMax
    (
        solve
        (
            UEqn
         ==
            fvc::reconstruct
            (
                (phiForces - fvc::snGrad(p_rgh))*mesh.magSf()
            )
        ).nIterations()
    );

    fvOptions.correct(U);
}
