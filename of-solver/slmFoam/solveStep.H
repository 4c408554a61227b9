// One CFD time step, in the order of the paper's solution procedure (2.4):
// energy (laser, conduction, latent heat, losses), then VoF, momentum and
// pressure (interIsoFoam's PIMPLE loop), then the immersed boundary and the
// particles' load. A term whose switch is off is not assembled; with flow off
// the energy equation runs alone.

#include "timeStep.H"
#include "physicsTriggers.H"

if (physics.on("energy"))
{
    #include "TEqn.H"
}

if (physics.on("flow"))
{
    // --- Pressure-velocity PIMPLE corrector loop
    while (pimple.loop())
    {
        #include "alphaControls.H"
        #include "alphaEqnSubCycle.H"
        #include "enthalpyTransport.H"

        mixture.correct();

        if (pimple.frozenFlow())
        {
            continue;
        }

        #include "UEqn.H"

        // --- Pressure corrector loop
        while (pimple.correct())
        {
            #include "pEqn.H"
        }

        if (pimple.turbCorr())
        {
            turbulence->correct();
        }
    }

    // Immersed-boundary correction and the particles' load
    #include "ibCorrect.H"
}

if (coupling.active())
{
    watch.sample(alpha1, voidfraction, U, T, p_rgh);
}

// a step the watchdog stopped is not written: the last time written stays good
if (!watch.tripped())
{
    runTime.write();
}

runTime.printExecutionTime(Info);
