// Integrate the load on every particle and report the step to the driver
{
    const double t0 = couplingInterface::clock();

    const std::vector<slm_particle_force> loads
    (
        painter.forces(coupling.particles(), p)
    );
    const label nPainted = painter.nPaintedCells();

    coupling.addCouplingTime(couplingInterface::clock() - t0);

    coupling.sendResults(loads, nPainted);
}
