// Paint the particles of this coupling step as the fluid void fraction, then
// the melt check (paper 2.4, step 2): particles above the criterion become
// metal fluid here and are reported to the driver with this step's loads
{
    // The domain's enthalpy H(T, alpha') at the current T: the painting and
    // the melt deletions change alpha' (eps, alpha1) under a fixed T; what
    // they move is booked in the energy ledger by name
    const auto domainEnthalpy = [&]() -> scalar
    {
        if (!thermo.valid()) return 0;
        const volScalarField a(metalFraction(alpha1, voidfraction));
        return gSum(mesh.V()*thermo->H(T, a)().primitiveField());
    };
    const scalar HBeforePainting = domainEnthalpy();

    // Each particle carries its enthalpy (energySolution.particlesCarryEnthalpy,
    // default yes): the painting alone leaves a moved particle's enthalpy in
    // the cells it left and gives the cells it entered solid at their own T.
    // Per particle (by id, summed over ranks) its excess over the particle-
    // free H(T, alpha1), by its share of each cell's solid, before and after
    // the painting at the same T; the difference is spread over its new solid
    // volume (a static particle: none, its internal gradient kept)
    const bool carry = thermo.valid() && particlesCarryEnthalpy && !firstPainting;
    const auto particleExcess = [&](const label k) -> scalar
    {
        const scalarField& V = mesh.V();
        const DynamicList<label>& cells = painter.cells(k);
        const DynamicList<scalar>& solid = painter.solid(k);
        scalar e = 0;
        forAll(cells, i)
        {
            const label ci = cells[i];
            const scalar s = 1 - voidfraction[ci];
            if (s > SMALL)
            {
                const scalar a1 = min(max(alpha1[ci], scalar(0)), scalar(1));
                const scalar a = min(a1 + s, scalar(1));
                e += V[ci]*solid[i]/s*(thermo->H(T[ci], a) - thermo->H(T[ci], a1));
            }
        }
        return e;
    };
    Map<label> oldIndex;
    scalarList oldExcess(label(paintedIds.size()), Zero);
    if (carry)
    {
        forAll(oldExcess, k)
        {
            oldIndex.set(label(paintedIds[k]), k);
            oldExcess[k] = particleExcess(k);
        }
        {
            const stageTimers::scope timedSums(stageTimers::particleReductions);
            Pstream::listCombineGather(oldExcess, plusEqOp<scalar>());
            Pstream::listCombineScatter(oldExcess);
        }
    }

    const double t0 = couplingInterface::clock();

    painter.paint(coupling.particles());
    ib.resetLoad(label(coupling.particles().size()));

    if (carry)
    {
        const std::vector<slm_particle>& ps = coupling.particles();
        const label np = label(ps.size());
        const scalarField& V = mesh.V();
        scalarList newExcess(np, Zero), newVolume(np, Zero);
        for (label j = 0; j < np; ++j)
        {
            newExcess[j] = particleExcess(j);
            const DynamicList<label>& cells = painter.cells(j);
            const DynamicList<scalar>& solid = painter.solid(j);
            forAll(cells, i)
            {
                newVolume[j] += V[cells[i]]*solid[i];
            }
        }
        {
            const stageTimers::scope timedSums(stageTimers::particleReductions);
            Pstream::listCombineGather(newExcess, plusEqOp<scalar>());
            Pstream::listCombineScatter(newExcess);
            Pstream::listCombineGather(newVolume, plusEqOp<scalar>());
            Pstream::listCombineScatter(newVolume);
        }

        // J per m^3 of the particle's solid; a particle new to the painting
        // brings its solid at the cells' T
        scalarField dH(mesh.nCells(), Zero);
        boolList touched(mesh.nCells(), false);
        for (label j = 0; j < np; ++j)
        {
            const auto old = oldIndex.cfind(label(ps[j].id));
            if (!old.found() || newVolume[j] <= VSMALL) continue;
            const scalar corr = (oldExcess[*old] - newExcess[j])/newVolume[j];
            const DynamicList<label>& cells = painter.cells(j);
            const DynamicList<scalar>& solid = painter.solid(j);
            forAll(cells, i)
            {
                dH[cells[i]] += solid[i]*corr;
                touched[cells[i]] = true;
            }
        }
        const volScalarField aNew(metalFraction(alpha1, voidfraction));
        scalarField& Ti = T.primitiveFieldRef();
        forAll(Ti, ci)
        {
            if (touched[ci])
            {
                Ti[ci] = thermo->TofH(thermo->H(Ti[ci], aNew[ci]) + dH[ci], aNew[ci], Ti[ci]);
            }
        }
        T.correctBoundaryConditions();
    }
    paintedIds.resize(coupling.particles().size());
    for (size_t j = 0; j < paintedIds.size(); ++j)
    {
        paintedIds[j] = coupling.particles()[j].id;
    }

    coupling.addCouplingTime(couplingInterface::clock() - t0);

    Info<< "Painted " << coupling.particles().size() << " particles on "
        << painter.nPaintedCells() << " cells" << nl << endl;

    // Initial fields: the particles displace the melt (alpha1 <= eps), unless
    // couplingProperties says displaceMelt no (one fluid inside and outside
    // the particles, as in single-phase IB: the settling-sphere validations)
    if (firstPainting && displaceMelt)
    {
        const scalar displaced = meltCheck::displace(alpha1, voidfraction);
        alpha2 = 1.0 - alpha1;
        mixture.correct();
        rho == alpha1*rho1 + alpha2*rho2;
        Info<< "Particles displaced " << displaced << " m^3 of melt" << endl;
    }
    firstPainting = false;
    const scalar HBeforeMelt = domainEnthalpy();
    if (thermo.valid())
    {
        ledger.bookMoved(energyLedger::painting, HBeforeMelt - HBeforePainting);
    }

    meltEvents.clear();
    if (physics.on("energy") && mesh.foundObject<volScalarField>("T"))
    {
        const word metalVolumeStage("beforeMelt");
        #include "metalVolumeLog.H"

        melting.logTemperatures
        (
            coupling.particles(),
            painter,
            mesh.lookupObject<volScalarField>("T"),
            10
        );

        meltEvents = melting.apply
        (
            coupling.particles(),
            painter,
            mesh.lookupObject<volScalarField>("T"),
            alpha1
        );

        if (!meltEvents.empty())
        {
            alpha2 = 1.0 - alpha1;
            mixture.correct();
            rho == alpha1*rho1 + alpha2*rho2;
            const word metalVolumeStage("afterMelt");
            #include "metalVolumeLog.H"
        }
    }
    if (thermo.valid())
    {
        ledger.bookMoved(energyLedger::melt, domainEnthalpy() - HBeforeMelt);
    }
}
