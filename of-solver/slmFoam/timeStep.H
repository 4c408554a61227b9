// Advance the clock: adjustable deltaT (Courant numbers of the flow, or
// maxDeltaT for conduction-only scenes), landing on the coupling step's end

#include "readTimeControls.H"

if (physics.on("flow"))
{
    #include "CourantNo.H"
    #include "alphaCourantNo.H"
    #include "setDeltaT.H"
}
else if (adjustTimeStep)
{
    runTime.setDeltaT(min(maxDeltaT, 1.2*runTime.deltaTValue()));
}

if (coupling.active())
{
    // Land the last sub-step of the coupling step exactly on its end
    coupling.adjustDeltaT();
}

++runTime;
coupling.countSubStep();

Info<< "Time = " << runTime.timeName() << nl << endl;
