// The flow of one time step: PIMPLE with isoAdvector (steps 5-6 of the
// paper's procedure: VoF, then momentum and pressure)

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

// Immersed boundary correction and the particles' load (issue 6)
#include "ibCorrect.H"
