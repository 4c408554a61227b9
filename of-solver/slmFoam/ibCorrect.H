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
        // (not with ibMomentumExchange reaction: the fluid got these, so
        // they are in the reaction of the rigid velocity already)
        if (!ib.reactionLoad())
        {
            particleLoadTerms::reconstructInParticles
            (
                flowTerms.particleLoadFaceForces(couplingFaceForces)(),
                painter,
                label(coupling.particles().size()),
                tfSurface.ref()
            );
        }
        // The ghost surface: the rest of the closed melt-ghost surface's
        // forces (particleSurfaceLoad complement), or the melt surface's
        // pull along the contact lines (contactLine); docs/contact.md
        const tmp<surfaceScalarField> tRest(flowTerms.ghostComplementFaceForces());
        if (tRest.valid())
        {
            particleLoadTerms::addFullWeight
            (
                tRest(), painter, label(coupling.particles().size()),
                tfSurface.ref()
            );
            // With the reaction load tfSurface is the rest alone: take the
            // closed surface's discrete net force off the particles on it,
            // so that fluid + particles get none (closedSurfaceBalance.H)
            if (ib.reactionLoad() && surfaceBalance.active())
            {
                // the fluid's surface face forces: faceForces less the
                // sources that are not surface forces (buoyancy)
                surfaceScalarField fluidSurface(couplingFaceForces);
                forAll(flowTerms, i)
                {
                    if (flowTerms[i].surfaceForce()) continue;
                    const tmp<surfaceScalarField> fi(flowTerms[i].faceForce());
                    if (fi.valid()) fluidSurface -= fi();
                }
                surfaceBalance.correct
                (
                    alpha1, fluidSurface, tRest(), painter,
                    label(coupling.particles().size()), tfSurface.ref()
                );
            }
        }
        const tmp<volVectorField> tPull(flowTerms.contactLinePullDensity());
        if (tPull.valid())
        {
            particleLoadTerms::addContactLinePull
            (
                tPull(), painter, coupling.particles(), tfSurface.ref()
            );
        }
    }
    const volVectorField* fSurfacePtr =
        tfSurface.valid() ? tfSurface.get() : nullptr;

    // The load's viscous stress takes the momentum equation's mu (Eq. 9 where
    // the flow has it: mu_s = 1.41 Pa s next to cold metal), unless
    // `ibLoadViscosity mixture`. Its drag is stiff (c dt/m ~ 20 over one
    // coupling interval), which the DEM carries only because it integrates
    // the drag implicitly (`particleDrag implicit`, immersedBoundary.H);
    // with the explicit exchange the main job's CFD steps grew from 1.5 s to
    // 25-96 s (docs/coupling.md)
    const tmp<volScalarField> tmuLoad
    (
        (ib.momentumViscosity() && flowTerms.variableViscosity())
      ? flowTerms.mu() : mixture.mu()
    );
    ib.accumulateLoad
    (
        coupling.particles(), painter, U, p, tmuLoad(),
        fSurfacePtr,
        loadTerms.surfaceForces(),
        loadTerms.terms(label(coupling.particles().size()))
    );
    if (ib.momentumLog())
    {
        #include "ibSurfaceBudget.H"
    }
    if (!coupling.stepRunning())
    {
        loadTerms.logAndReset(coupling.particles(), g.value());
    }

    coupling.addCouplingTime(couplingInterface::clock() - tLoad0);
}
