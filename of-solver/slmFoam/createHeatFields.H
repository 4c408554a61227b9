// Temperature, thermal properties, laser and energy ledger (issue 3)
//
// For the flow terms (forces/): T, alphaMetal (alpha'), and with energy on
// thermo->rhoMetal(), CMetal(), kMetal(), rhoT(), liquidFraction(),
// alpha_m() (molten metal volume fraction alpha1 f_l, Darcy term).

const scalar TInit
(
    slmProperties.lookupOrDefault<scalar>("initialTemperature", 300)
);

IOobject THeader
(
    "T",
    runTime.timeName(),
    mesh,
    IOobject::MUST_READ,
    IOobject::AUTO_WRITE
);
const bool TFound = THeader.typeHeaderOk<volScalarField>(true);
if (physics.on("energy") && !TFound)
{
    FatalErrorInFunction
        << "physics.energy is on but there is no field T in "
        << runTime.timePath() << exit(FatalError);
}

volScalarField T
(
    TFound
  ? volScalarField(THeader, mesh)
  : volScalarField
    (
        IOobject("T", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh,
        dimensionedScalar("TInit", dimTemperature, TInit),
        zeroGradientFvPatchScalarField::typeName
    )
);

volScalarField alphaMetal(metalFraction(alpha1, voidfraction));

autoPtr<slmThermo> thermo;
autoPtr<laserSource> laser;

// Surface losses: h_c (T - T_ref), emissivity sigma (T^4 - T_ref^4),
// evaporation (Eq. 4), read only for the terms that are on
scalar hConv = 0, TRef = 300, emissivity = 1, pAmbient = 101000;

// Energy equation controls
label energyMaxIter = 50;
scalar energyTolerance = 1e-7;     // K: linearisation residual of H
// Heat transport by the flow (energySolution.transport): temperature (the
// implicit cEff u.grad T of TEqn.H) or enthalpy (enthalpyTransport.H: the
// VoF's own metal flux carries the metal's enthalpy, conservative)
bool enthalpyTransport = false;
label enthalpyTransportBounded = 0;     // cells held at the bounds (counted)
label energyTfloorTotal = 0;            // TEqn.H iterates held at the T floor

// Energy ledger, cumulative (J); see TEqn.H
scalar ledgerH0 = 0, ledgerHPrev = 0;
scalar ledgerAbsorbed = 0, ledgerTransmitted = 0, ledgerLosses = 0;
scalar ledgerBoundary = 0, ledgerDissipation = 0, ledgerVoF = 0;
scalar ledgerError = 0, ledgerLatent0 = 0;

if (physics.on("energy"))
{
    thermo.reset(new slmThermo(mesh, slmProperties, physics.on("latentHeat")));
    thermo->correct(T, alphaMetal, alpha1);

    if (physics.on("laser"))
    {
        if (!slmProperties.isDict("laser"))
        {
            FatalIOErrorInFunction(slmProperties)
                << "physics.laser is on but " << slmProperties.name()
                << " has no sub-dictionary 'laser'" << exit(FatalIOError);
        }
        laser.reset
        (
            new laserSource
            (
                mesh,
                slmProperties.subDict("laser"),
                thermo->metal(),
                physics.on("attenuation")
            )
        );
    }

    if
    (
        physics.on("convection") || physics.on("radiation")
     || physics.on("evaporation")
    )
    {
        const dictionary& sd = slmProperties.subDict("surfaceLosses");
        TRef = sd.get<scalar>("referenceTemperature");
        if (physics.on("convection"))
        {
            hConv = sd.get<scalar>("convectionCoefficient");
        }
        if (physics.on("radiation"))
        {
            emissivity = sd.get<scalar>("emissivity");
        }
        if (physics.on("evaporation"))
        {
            pAmbient = sd.get<scalar>("ambientPressure");
        }
        if (hConv < 0 || emissivity < 0 || emissivity > 1 || pAmbient < 0)
        {
            FatalIOErrorInFunction(sd)
                << "entries of " << sd.name() << ": convectionCoefficient and"
                << " ambientPressure must be >= 0, emissivity in [0, 1]"
                << exit(FatalIOError);
        }
    }

    if (const dictionary* ed = slmProperties.findDict("energySolution"))
    {
        energyMaxIter = ed->lookupOrDefault<label>("maxIterations", energyMaxIter);
        energyTolerance = ed->lookupOrDefault<scalar>("tolerance", energyTolerance);
        const word tr(ed->lookupOrDefault<word>("transport", "temperature"));
        if (tr != "temperature" && tr != "enthalpy")
        {
            FatalIOErrorInFunction(*ed)
                << "energySolution.transport " << tr
                << ": temperature or enthalpy" << exit(FatalIOError);
        }
        enthalpyTransport = (tr == "enthalpy");
    }

    ledgerH0 = gSum(mesh.V()*thermo->H(T, alphaMetal)().primitiveField());
    ledgerHPrev = ledgerH0;
    forAll(T, i)
    {
        ledgerLatent0 += mesh.V()[i]*thermo->latent(T[i], alphaMetal[i]);
    }
    reduce(ledgerLatent0, sumOp<scalar>());
}
