// One time step of the flow: adjustable deltaT, then PIMPLE with isoAdvector

#include "readTimeControls.H"
#include "CourantNo.H"
#include "alphaCourantNo.H"
#include "setDeltaT.H"

if (coupling.active())
{
    // Land the last sub-step of the coupling step exactly on its end
    coupling.adjustDeltaT();
}

++runTime;
coupling.countSubStep();

Info<< "Time = " << runTime.timeName() << nl << endl;

// --- Pressure-velocity PIMPLE corrector loop
while (pimple.loop())
{
    #include "alphaControls.H"
    #include "alphaEqnSubCycle.H"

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

runTime.write();

runTime.printExecutionTime(Info);
