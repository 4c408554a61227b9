// One CFD time step, in the order of the paper's solution procedure (2.4):
// energy (laser, conduction, latent heat, losses), then VoF, momentum and
// pressure. A term whose switch is off is not assembled; with flow off the
// energy equation runs alone.

#include "timeStep.H"

if (physics.on("energy"))
{
    #include "TEqn.H"
}

if (physics.on("flow"))
{
    #include "flowStep.H"
}

runTime.write();

runTime.printExecutionTime(Info);
