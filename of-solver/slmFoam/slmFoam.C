/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Application
    slmFoam

Description
    CFD side of the slm-couple resolved CFD-DEM simulator for selective laser
    melting.

    Two incompressible, immiscible fluids (metal and gas) with the
    isoAdvector geometric VoF scheme and the PIMPLE algorithm (the algorithm
    of interIsoFoam on a static mesh), the energy equation and the momentum
    sources of slmModels, each switched in constant/slmProperties.

    Spawned by the slm-couple driver it runs coupling steps: receive the DEM
    particles, paint them as the void fraction field "voidfraction", advance
    the flow to the end of the coupling step and return the load on every
    particle. Started any other way it is an ordinary OpenFOAM solver.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "subCycle.H"
#include "isoAdvection.H"
#include "immiscibleIncompressibleTwoPhaseMixture.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "upwind.H"

#include "couplingInterface.H"
#include "runWatch.H"
#include "physicsSwitches.H"
#include "particlePainter.H"
#include "immersedBoundary.H"
#include "particleLoadTerms.H"
#include "closedSurfaceBalance.H"
#include "meltCheck.H"
#include "slmThermo.H"
#include "energySourceList.H"
#include "physicoChemicalConstants.H"
#include "metalFraction.H"
#include "momentumSourceList.H"
#include "checkCase.H"
#include "restartFromCheckpoint.H"
#include "stageTimers.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Two incompressible immiscible fluids with isoAdvector interface"
        " capturing, resolved coupling to DEM particles through the"
        " slm-couple driver (stand-alone when not spawned by it)"
    );

    argList::addOption
    (
        "dumpProperties",
        "(T1 T2 ...)",
        "print rho, C, k and E of the metal and gas of constant/slmProperties"
        " at the temperatures (K) and exit"
    );

    slmCheckCase::addOption();
    restartFromCheckpoint::addOption();
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    // -restartFrom: the clock of the checkpoint, before the fields are read
    restartFromCheckpoint restart(args, runTime);

    #include "dumpProperties.H"

    couplingInterface coupling(runTime);

    if (coupling.active() || slmCheckCase::requested(args))
    {
        // Fatal errors become exceptions, so that the driver hears of them
        FatalError.throwExceptions();
        FatalIOError.throwExceptions();
    }

    try
    {
        #include "createMesh.H"
        #include "createPimpleControl.H"
        #include "createTimeControls.H"
        #include "initContinuityErrs.H"
        #include "createFields.H"

        turbulence->validate();

        // Run-control figures and the blow-up watchdog (coupled runs)
        runWatch watch
        (
            mesh, couplingProperties,
            thermo.valid() ? thermo->metal().Tlv() : 0, coupling.active()
        );
        restart.restore
        (
            runTime, thermo.valid(), ledger, flowTerms, watch, painter,
            paintedIds, firstPainting
        );
        if (restart.active())
        {
            // alpha' as the run being continued held it at the checkpoint's
            // step end (TEqn.H, enthalpyTransport.H), from the painting just
            // restored: createHeatFields made it on the unpainted void
            // fraction, and the first step's triggers (physicsTriggers.H: the
            // hottest metal cell, a latent switch's enthalpy) read it before
            // TEqn.H makes it again. Without this a trigger due at the first
            // step after a --restart missed the particles' cells (evaporation
            // one CFD step late; docs/physics-auto.md)
            alphaMetal = metalFraction(alpha1, voidfraction);
            if (thermo.valid())
            {
                thermo->correct(T, alphaMetal, alpha1);
            }
        }

        if (slmCheckCase::requested(args))
        {
            slmCheckCase::passed();
            return 0;
        }

        #include "CourantNo.H"
        #include "setInitialDeltaT.H"

        Info<< "\nStarting time loop\n" << endl;
        stageTimers::start();

        if (coupling.active())
        {
            // A checkpoint holds the run's cumulative figures and its last
            // painting beside the fields, so that a run continued from it
            // goes on as the run would have (restartFromCheckpoint.H)
            coupling.onCheckpoint([&]()
            {
                restartFromCheckpoint::write
                (
                    runTime, thermo.valid(), ledger, flowTerms, watch,
                    coupling.particles(), physics
                );
            });

            // The coupled loop does not go through runTime.run(), which is
            // where OpenFOAM executes the controlDict's functions: start,
            // execute after each time step and end them here as run() would
            runTime.functionObjects().start();

            // One coupling step: paint the particles (and melt them), run
            // the CFD time steps to its end, send their load back
            while (coupling.receiveStep())
            {
                watch.beginStep();

                {
                    const stageTimers::scope timedPainting(stageTimers::painting);
                    #include "paintParticles.H"
                }

                // the watchdog ends the step at the sub-step it trips
                while (coupling.stepRunning() && !watch.tripped())
                {
                    #include "solveStep.H"

                    if (!watch.tripped())
                    {
                        runTime.functionObjects().execute();
                    }
                }

                {
                    const stageTimers::scope timedExchange(stageTimers::exchange);
                    #include "sendParticleLoads.H"
                }
            }

            runTime.functionObjects().end();
            stageTimers::write(runTime, mesh);
            runTime.writeNow();
        }
        else
        {
            while (runTime.run())
            {
                #include "solveStep.H"
            }
            stageTimers::write(runTime, mesh);
        }
    }
    catch (const Foam::error& err)
    {
        const std::string errText(slmCheckCase::errorText(err));
        #include "reportFatalError.H"
    }
    catch (const std::exception& err)
    {
        const std::string errText(err.what());
        #include "reportFatalError.H"
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
