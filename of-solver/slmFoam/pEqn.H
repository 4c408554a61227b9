// Pressure corrector
{
    const volScalarField rAU("rAU", 1.0/UEqn.A());
    const surfaceScalarField rAUf("rAUf", fvc::interpolate(rAU));

    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p_rgh));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA)
      + fvc::interpolate(rho*rAU)*fvc::ddtCorr(U, phi)
    );
    adjustPhi(phiHbyA, U, p_rgh);

    // The momentum sources' face forces as fluxes
    const surfaceScalarField phig(phiForces*rAUf*mesh.magSf());

    phiHbyA += phig;

    // Pressure boundary conditions consistent with the flux
    constrainPressure(p_rgh, U, phiHbyA, rAUf);

    bool lastCorrector = false;

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix p_rghEqn
        (
            fvm::laplacian(rAUf, p_rgh) == fvc::div(phiHbyA)
        );

        p_rghEqn.setReference(pRefCell, getRefCellValue(p_rgh, pRefCell));

        flowPIters +=
            p_rghEqn.solve
            (
                mesh.solver(p_rgh.select(pimple.finalInnerIter()))
            ).nIterations();

        if (pimple.finalNonOrthogonalIter())
        {
            lastCorrector = pimple.finalInnerIter();

            phi = phiHbyA - p_rghEqn.flux();

            p_rgh.relax();

            U = HbyA + rAU*fvc::reconstruct((phig - p_rghEqn.flux())/rAUf);
            U.correctBoundaryConditions();
            fvOptions.correct(U);
        }
    }

    #include "continuityErrs.H"

    if (flowTerms.buoyancy())
    {
        p == p_rgh + rho*gh;
    }
    else
    {
        p == p_rgh;
    }

    if (p_rgh.needReference())
    {
        p += dimensionedScalar
        (
            "p",
            p.dimensions(),
            pRefValue - getRefCellValue(p, pRefCell)
        );
        if (flowTerms.buoyancy())
        {
            p_rgh = p - rho*gh;
        }
        else
        {
            p_rgh = p;
        }
    }

    if (lastCorrector && pimple.finalIter())
    {
        #include "flowDiagnostics.H"
    }
}
