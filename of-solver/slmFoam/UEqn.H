// Momentum predictor (Eq. 3) with the switched-on momentum sources

flowTerms.correct();

// Face force densities of the sources (surface forces with 2 rho/(rho1 +
// rho2), buoyancy); the pressure equation uses the same field (balanced force)
const surfaceScalarField phiForces(flowTerms.faceForces());
couplingFaceForces = phiForces;   // for the particles' load (ibCorrect.H)

// Eq. 9 viscosity, named like the laminar model's so that the case's scheme
// entries apply unchanged; else the turbulence model's
tmp<fvVectorMatrix> tViscous;
if (flowTerms.variableViscosity())
{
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

// Implicit parts (Darcy damping of the mushy zone)
flowTerms.addSup(UEqn);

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
