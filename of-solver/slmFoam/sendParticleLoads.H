// Report the load on every particle and the melt events to the driver: cells,
// solid volume and mean temperature from the painter, force and torque from
// the immersed boundary (mean over the coupling step), with its drag
// linearised for the DEM's implicit integration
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
    ib.averageLoad(coupling.particles(), loads);
    const label nPainted = painter.nPaintedCells();
    const scalar maxDisplacementCells =
        ib.maxDisplacementCells(coupling.particles(), painter);

    // How stiff the drag was over this step: c dt/m above ~2 is what an
    // explicit exchange could not carry (docs/coupling.md)
    {
        scalar cDtOverM = 0, cwDtOverI = 0;
        for (size_t pi = 0; pi < loads.size(); ++pi)
        {
            const slm_particle& prt = coupling.particles()[pi];
            const scalar m =
                prt.density*4.0/3.0*constant::mathematical::pi*pow3(prt.radius);
            if (m > 0)
            {
                cDtOverM = max(cDtOverM, loads[pi].drag_coefficient*ib.loadTime()/m);
                cwDtOverI = max
                (
                    cwDtOverI,
                    loads[pi].spin_drag_coefficient*ib.loadTime()
                   /(0.4*m*sqr(prt.radius))
                );
            }
        }
        if (loads.size())
        {
            Info<< "Implicit drag: largest c dt/m = " << cDtOverM
                << ", c_w dt/I = " << cwDtOverI
                << "; largest displacement since the last exchange "
                << maxDisplacementCells << " cells" << endl;
        }
    }

    coupling.addCouplingTime(couplingInterface::clock() - t0);

    {
        const word metalVolumeStage("endOfStep");
        #include "metalVolumeLog.H"
    }

    // run-control figures (cumulative counts; the ledger's clipped cells are
    // already summed over ranks)
    slm_step_report& rep = coupling.nextReport();
    watch.fill(rep);
    rep.sigma_floored = flowTerms.nSigmaFlooredTotal();
    rep.marangoni_clipped = flowTerms.nMarangoniClippedTotal();
    rep.temperature_clipped = ledger.clippedCellSteps();
    rep.delta_t_floor_steps = flowTerms.nDeltaTFloored();
    rep.max_displacement_cells = maxDisplacementCells;
    if (watch.tripped())
    {
        Info<< "Watchdog: coupling step " << coupling.step() << " ended at t = "
            << runTime.value() << ": " << watch.verdict().c_str() << nl << endl;
    }

    coupling.sendResults(loads, nPainted, meltEvents);
}
