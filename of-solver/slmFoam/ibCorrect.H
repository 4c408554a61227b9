// Immersed boundary, after the PIMPLE loop of a time step: rigid-body
// velocity inside the particles and the projection (immersedBoundary), then
// this time step's load on every particle (dt-weighted, for the coupling
// step's mean)
if (coupling.active())
{
    if (ib.active())
    {
        ib.correct(coupling.particles(), painter, U, phi, p_rgh, rho, pRefCell);
        p == p_rgh + rho*gh;

        Info<< "IB correction: max |div phi| dt = " << ib.lastContinuity()
            << endl;
    }

    const double tLoad0 = couplingInterface::clock();
    ib.accumulateLoad(coupling.particles(), painter, U, p, mixture.mu());
    coupling.addCouplingTime(couplingInterface::clock() - tLoad0);
}
