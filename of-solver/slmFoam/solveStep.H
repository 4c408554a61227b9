// One CFD time step, in the order of the paper's solution procedure (2.4):
// energy (laser, conduction, latent heat, losses), then VoF, momentum and
// pressure (interIsoFoam's PIMPLE loop), then the immersed boundary and the
// particles' load. A term whose switch is off is not assembled; with flow off
// the energy equation runs alone.

// (the triggers first: a flow switched on takes this step's deltaT from its
// limits)
#include "physicsTriggers.H"
#include "timeStep.H"

if (physics.on("energy"))
{
    const stageTimers::scope timedEnergy(stageTimers::energy);
    #include "TEqn.H"
}

if (physics.on("flow"))
{
    // --- Pressure-velocity PIMPLE corrector loop
    while (pimple.loop())
    {
        #include "alphaControls.H"
        // (push/pop, not a scope: these files declare what later ones use)
        stageTimers::push(stageTimers::alpha);
        #include "alphaEqnSubCycle.H"
        stageTimers::pop();
        stageTimers::push(stageTimers::energy);
        #include "enthalpyTransport.H"
        stageTimers::pop();

        mixture.correct();

        if (pimple.frozenFlow())
        {
            continue;
        }

        stageTimers::push(stageTimers::momentum);
        #include "UEqn.H"
        stageTimers::pop();

        // --- Pressure corrector loop
        while (pimple.correct())
        {
            const stageTimers::scope timedPressure(stageTimers::pressure);
            #include "pEqn.H"
        }

        if (pimple.turbCorr())
        {
            turbulence->correct();
        }
    }

    // Immersed-boundary correction and the particles' load
    const stageTimers::scope timedExchange(stageTimers::exchange);
    #include "ibCorrect.H"
}

if (coupling.active())
{
    watch.sample(alpha1, voidfraction, U, T, p_rgh);
}

updatePeakTemperature();

// a step the watchdog stopped is not written: the last time written stays good
if (!watch.tripped())
{
    runTime.write();
}

runTime.printExecutionTime(Info);
