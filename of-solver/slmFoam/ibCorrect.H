// Immersed boundary, after the PIMPLE loop of a time step: rigid-body
// velocity inside the particles and the projection (immersedBoundary), then
// this time step's load on every particle (dt-weighted, for the coupling
// step's mean)
if (coupling.active())
{
    if (ib.active())
    {
        {
            const stageTimers::scope timedProjection(stageTimers::ibProjection);
            ib.correct(coupling.particles(), painter, U, phi, p_rgh, rho, pRefCell);
        }
        p == p_rgh + rho*gh;

        Info<< "IB correction: max |div phi| dt = " << ib.lastContinuity()
            << endl;
    }

    const double tLoad0 = couplingInterface::clock();

    // The surface forces of the momentum equation as a cell force density
    // (no buoyancy: that one is in -grad p), for the load and its log
    // (particleLoad/particleLoadTerms.H)
    tmp<volVectorField> tfSurface;
    if
    (
        flowTerms.anySurfaceForce()
     && (loadTerms.surfaceForces() || loadTerms.logging())
    )
    {
        // Those of the last momentum predictor: alpha and rho have not
        // changed since
        tfSurface = tmp<volVectorField>
        (
            new volVectorField
            (
                IOobject("fSurface", runTime.timeName(), mesh),
                mesh,
                dimensionedVector(dimForce/dimVolume, Zero)
            )
        );
        particleLoadTerms::reconstructInParticles
        (
            flowTerms.particleLoadFaceForces(couplingFaceForces)(),
            painter,
            label(coupling.particles().size()),
            tfSurface.ref()
        );
    }
    const volVectorField* fSurfacePtr =
        tfSurface.valid() ? tfSurface.get() : nullptr;

    // The load's viscous stress takes the two-phase mixture's mu, not Eq. 9's
    // of the momentum equation: next to cold metal Eq. 9 gives mu_s = 1.41 Pa s,
    // a drag c ~ mu_s d on a particle of mass m with c dt/m ~ 20 over one
    // coupling interval, which the explicit exchange cannot carry (tried on
    // the main job: CFD steps of 25-96 s instead of 1.5 s, particles thrown;
    // docs/coupling.md)
    ib.accumulateLoad
    (
        coupling.particles(), painter, U, p, mixture.mu(),
        fSurfacePtr,
        loadTerms.surfaceForces(),
        loadTerms.terms(label(coupling.particles().size()))
    );
    if (!coupling.stepRunning())
    {
        loadTerms.logAndReset(coupling.particles(), g.value());
    }

    coupling.addCouplingTime(couplingInterface::clock() - tLoad0);
}
