// Energy equation (Eq. 4) in enthalpy form, over the whole domain
//
//   dH/dt + cEff u.grad T = div(k grad T) + S_l + mu_T (grad u + grad u^T) : grad u
//                        - [q_conv + q_rad + q_evap] |grad alpha'| 2 rho_T C/(rho1 C1 + rho2 C2)
//
// H(T, alpha') = sensible + latent enthalpy per volume (slmThermo), so the
// paper's C rho_T T and L_f rho_T alpha_m terms are one conserved quantity.
// Enthalpy-consistent linearisation (Voller & Prakash 1987, Swaminathan &
// Voller 1993): at iterate k, H(T) ~ H(T^k) + cEff^k (T - T^k), cEff = dH/dT;
// the solve predicts H* = H^k + cEff (T - T^k), and T^{k+1} = T(H*) inverts
// H (Swaminathan & Voller 1993: robust in the mushy zone, where plain Newton
// oscillates); repeat until the inversion moves T by less than
// energySolution.tolerance (K). The converged step conserves H exactly
// (backward Euler), which the ledger below shows every step.

{
    // alpha' and the properties at T^n (alpha has not moved since the last
    // step's TEqn: step order T, alpha, U, p)
    alphaMetal = metalFraction(alpha1, voidfraction);
    thermo->correct(T, alphaMetal, alpha1);

    const scalarField& V = mesh.V();
    const volScalarField H0(thermo->H(T, alphaMetal));
    const scalar H0sum = gSum(V*H0.primitiveField());
    ledgerVoF += H0sum - ledgerHPrev;    // enthalpy moved by VoF/particles

    const scalar dt = runTime.deltaTValue();
    const dimensionedScalar rDeltaT("rDeltaT", dimless/dimTime, 1/dt);

    // Laser source at T^n (explicit: its integral is the reported power)
    if (laser.valid())
    {
        laser->update(T, alphaMetal);
    }

    // Metal-surface density of the losses (Eq. 4), at T^n
    autoPtr<volScalarField> surf;
    if (hConv > 0 || physics.on("radiation") || physics.on("evaporation"))
    {
        surf.reset
        (
            new volScalarField
            (
                "surfaceDensity",
                mag(fvc::grad(alphaMetal))*2*thermo->rhoCp()/thermo->rhoCsum()
            )
        );
    }
    const scalar sigmaSB = constant::physicoChemical::sigma.value();
    const scalar Rgas = constant::physicoChemical::R.value();
    const dimensionedScalar sigmaSBD(constant::physicoChemical::sigma);
    const dimensionedScalar hConvD("hc", dimPower/dimArea/dimTemperature, hConv);
    const dimensionedScalar TRefD("TRef", dimTemperature, TRef);
    const slmMaterial& metal = thermo->metal();
    // Evaporation: q = 0.82 Lv M p0/sqrt(2 pi M R T) exp(Lv M (T - T_LV)/(R T T_LV))
    auto qEvap = [&](scalar t)
    {
        const scalar LM = metal.Lv()*metal.M();
        return 0.82*LM*pAmbient/std::sqrt(2*constant::mathematical::pi*metal.M()*Rgas*t)
            *std::exp(LM*(t - metal.Tlv())/(Rgas*t*metal.Tlv()));
    };
    auto dqEvap = [&](scalar t)
    {
        const scalar LM = metal.Lv()*metal.M();
        return qEvap(t)*(-0.5/t + LM/(Rgas*t*t));
    };

    // Viscous dissipation (flow scenes only), at u^n
    autoPtr<volScalarField> dissipation;
    if (physics.on("viscousDissipation"))
    {
        const volTensorField gradU(fvc::grad(U));
        dissipation.reset
        (
            new volScalarField
            (
                "dissipation",
                // the momentum equation's viscosity (Eq. 9 where given)
                (
                    flowTerms.variableViscosity()
                  ? flowTerms.mu() : mixture.mu()
                )*(twoSymm(gradU) && gradU)
            )
        );
    }

    const surfaceScalarField kappaf("kappaf", fvc::interpolate(thermo->kappa()));

    label iter = 0;
    scalar residual = 0;
    // (over the cells and the boundary values: a cold wall may pull below them)
    const scalar TfloorEqn = min(min(T).value(), TRef);
    label nTfloorEqn = 0;
    for (iter = 1; iter <= energyMaxIter; ++iter)
    {
        const volScalarField Tk("Tk", T);
        const volScalarField Hk(thermo->H(T, alphaMetal));
        const volScalarField cEff(thermo->cEff(T, alphaMetal));

        fvScalarMatrix TEqn
        (
            fvm::Sp(rDeltaT*cEff, T) - rDeltaT*cEff*Tk + rDeltaT*(Hk - H0)
          - fvm::laplacian(kappaf, T)
        );

        if (physics.on("flow") && !enthalpyTransport)
        {
            // (energySolution.transport enthalpy: enthalpyTransport.H moves
            // H with the VoF's fluxes instead, conservative)
            // Advection of T in non-conservative form, cEff u.grad T =
            // div(phiC T) - T div(phiC), phiC = phi times the upwind cEff:
            // implicit upwind, so bounded (a cell takes the temperature of
            // what flows in, weighted by the heat capacity that comes with
            // it). The conservative div(phi H) at fixed alpha' carried the
            // metal's enthalpy into gas cells of 3000 times less heat
            // capacity next to the surface (T of 1e5 K and more). The metal
            // that the VoF moves carries its enthalpy through H(T, alpha')
            // (ledger: VoF); what this form does not conserve goes there too.
            const surfaceScalarField phiC
            (
                "phiC",
                upwind<scalar>(mesh, phi).interpolate(cEff)*phi
            );
            TEqn += fvm::div(phiC, T, "div(phiC,T)") - fvm::Sp(fvc::div(phiC), T);
        }
        if (laser.valid())
        {
            TEqn -= laser->S();
        }
        if (dissipation.valid())
        {
            TEqn -= dissipation();
        }
        if (physics.on("convection"))
        {
            TEqn += fvm::Sp(hConvD*surf(), T) - hConvD*TRefD*surf();
        }
        if (physics.on("radiation"))
        {
            const volScalarField Tk3(pow3(Tk));
            TEqn += fvm::Sp(4*emissivity*sigmaSBD*surf()*Tk3, T)
              - emissivity*sigmaSBD*surf()*(3*Tk3*Tk + pow4(TRefD));
        }
        if (physics.on("evaporation"))
        {
            volScalarField q
            (
                IOobject("qEvap", runTime.timeName(), mesh),
                mesh,
                dimensionedScalar("q", dimPower/dimArea, 0)
            );
            volScalarField dq
            (
                IOobject("dqEvap", runTime.timeName(), mesh),
                mesh,
                dimensionedScalar("dq", dimPower/dimArea/dimTemperature, 0)
            );
            forAll(q, i)
            {
                q[i] = qEvap(Tk[i]);
                dq[i] = max(dqEvap(Tk[i]), 0);
            }
            TEqn += fvm::Sp(surf()*dq, T) + surf()*(q - dq*Tk);
        }

        TEqn.solve();

        // Enthalpy update (Swaminathan & Voller 1993): the solve predicts
        // H* = H^k + cEff (T - T^k); T^{k+1} = T(H*) by inverting H(T).
        // The residual is the temperature change of that inversion (K).
        residual = 0;
        {
            scalarField& Ti = T.primitiveFieldRef();
            const scalarField& am = alphaMetal.primitiveField();
            forAll(Ti, i)
            {
                const scalar Hs = Hk[i] + cEff[i]*(Ti[i] - Tk[i]);
                scalar Tn = thermo->TofH(Hs, am[i], Ti[i]);
                // A cell of little metal in the mushy range has the latent
                // peak in cEff: a large step down extrapolates H* below any
                // physical enthalpy (T(H*) < 0 K). No step goes below the
                // coldest T of the start of the step (or T_ref): held there,
                // counted; the next iterate linearises at that T
                if (Tn < TfloorEqn)
                {
                    // counted beyond the inversion's round-off
                    if (Tn < TfloorEqn*(1 - 1e-9))
                    {
                        ++nTfloorEqn;
                    }
                    Tn = TfloorEqn;
                }
                residual = max(residual, mag(Tn - Ti[i]));
                Ti[i] = Tn;
            }
            T.correctBoundaryConditions();
        }
        reduce(residual, maxOp<scalar>());
        if (residual < energyTolerance)
        {
            break;
        }
    }
    iter = min(iter, energyMaxIter);
    reduce(nTfloorEqn, sumOp<label>());
    if (nTfloorEqn)
    {
        energyTfloorTotal += nTfloorEqn;
        Info<< "slmFoam limit: energy iterate held at " << TfloorEqn
            << " K in " << nTfloorEqn << " cell iterations ("
            << energyTfloorTotal << " so far)" << endl;
    }

    if (physics.on("flow") && !enthalpyTransport)
    {
        // The integral of the advection term (zero for a conservative form):
        // enthalpy moved by the flow, reported with the VoF's
        const volScalarField cEffn(thermo->cEff(T, alphaMetal));
        const surfaceScalarField phiC
        (
            "phiC",
            upwind<scalar>(mesh, phi).interpolate(cEffn)*phi
        );
        ledgerVoF -= dt*gSum
        (
            V*(fvc::div(phiC, T, "div(phiC,T)") - fvc::div(phiC)*T)().primitiveField()
        );
    }

    thermo->correct(T, alphaMetal, alpha1);

    // Energy ledger (J): absorbed + boundary inflow + dissipation
    //   = change of H + losses (+ enthalpy moved by VoF, reported apart)
    const volScalarField Hn(thermo->H(T, alphaMetal));
    const scalar Hsum = gSum(V*Hn.primitiveField());
    scalar latentSum = 0;
    forAll(T, i)
    {
        latentSum += V[i]*thermo->latent(T[i], alphaMetal[i]);
    }
    reduce(latentSum, sumOp<scalar>());

    scalar pConv = 0, pRad = 0, pEvap = 0;
    if (surf.valid())
    {
        const scalarField& sd = surf().primitiveField();
        forAll(T, i)
        {
            const scalar w = V[i]*sd[i];
            pConv += w*hConv*(T[i] - TRef);
            if (physics.on("radiation"))
            {
                pRad += w*emissivity*sigmaSB*(pow4(T[i]) - pow4(TRef));
            }
            if (physics.on("evaporation"))
            {
                pEvap += w*qEvap(T[i]);
            }
        }
    }
    reduce(pConv, sumOp<scalar>());
    reduce(pRad, sumOp<scalar>());
    reduce(pEvap, sumOp<scalar>());

    scalar pBoundary = 0;
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        if (!Tp.coupled())
        {
            pBoundary += gSum
            (
                kappaf.boundaryField()[patchi]*Tp.snGrad()
               *mesh.magSf().boundaryField()[patchi]
            );
        }
    }
    const scalar pDiss =
        dissipation.valid() ? gSum(V*dissipation().primitiveField()) : 0;
    const scalar pAbs = laser.valid() ? laser->absorbed() : 0;
    const scalar pTrans = laser.valid() ? laser->transmitted() : 0;
    const scalar pLoss = pConv + pRad + pEvap;

    ledgerAbsorbed += pAbs*dt;
    ledgerTransmitted += pTrans*dt;
    ledgerLosses += pLoss*dt;
    ledgerBoundary += pBoundary*dt;
    ledgerDissipation += pDiss*dt;
    ledgerHPrev = Hsum;

    const scalar dH = Hsum - ledgerH0 - ledgerVoF;
    const scalar ledgerIn = ledgerAbsorbed + ledgerBoundary + ledgerDissipation;
    const scalar ledgerScale =
        max(max(ledgerAbsorbed, mag(dH)) + ledgerLosses + mag(ledgerBoundary), VSMALL);
    ledgerError = (ledgerIn - ledgerLosses - dH)/ledgerScale;

    Info<< "TEqn: iterations " << iter << ", residual " << residual
        << " K, T min/max " << gMin(T.primitiveField()) << " "
        << gMax(T.primitiveField()) << " K" << nl;
    if (laser.valid())
    {
        Info<< "Laser: " << (laser->on() ? "on" : "off") << " at ("
            << laser->position().x() << " " << laser->position().y()
            << ") nominal " << laser->nominal() << " W incident "
            << laser->incident() << " W absorbed " << pAbs
            << " W transmitted " << pTrans << " W" << nl;
    }
    Info<< "Energy ledger: step power absorbed " << pAbs
        << " W boundaries " << pBoundary << " W dissipation " << pDiss
        << " W losses " << pLoss << " W (convection " << pConv
        << " radiation " << pRad << " evaporation " << pEvap << ")" << nl
        << "Energy ledger: cumulative absorbed " << ledgerAbsorbed
        << " J transmitted " << ledgerTransmitted << " J boundaries "
        << ledgerBoundary << " J dissipation " << ledgerDissipation
        << " J losses " << ledgerLosses << " J dH " << dH
        << " J (sensible " << dH - (latentSum - ledgerLatent0) << " latent "
        << latentSum - ledgerLatent0
        << ") VoF " << ledgerVoF << " J error " << ledgerError << nl << endl;

    coupling.setReportValues(pAbs, pTrans, ledgerError, pLoss);
}
