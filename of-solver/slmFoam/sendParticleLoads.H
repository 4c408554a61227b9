// Report the load on every particle and the melt events to the driver: cells,
// solid volume and mean temperature from the painter, force and torque from
// the immersed boundary (mean over the coupling step)
{
    const double t0 = couplingInterface::clock();

    const volScalarField* TPtr =
        (physics.on("energy") && mesh.foundObject<volScalarField>("T"))
      ? &mesh.lookupObject<volScalarField>("T")
      : nullptr;

    std::vector<slm_particle_force> loads
    (
        painter.loads(coupling.particles(), TPtr)
    );
    ib.averageLoad(loads);
    const label nPainted = painter.nPaintedCells();

    coupling.addCouplingTime(couplingInterface::clock() - t0);

    {
        const word metalVolumeStage("endOfStep");
        #include "metalVolumeLog.H"
    }

    coupling.sendResults(loads, nPainted, meltEvents);
}
