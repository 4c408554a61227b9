// Coupling to DEM particles: the painting, the immersed boundary, the load
// and the melt check (slmModels/particles/)

// Coupling settings; the driver owns the file (couplingInterval, cfdProcs,
// demProcs, demScript ...): slmFoam reads only its own optional entries
IOdictionary couplingProperties
(
    IOobject
    (
        "couplingProperties",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);

// Fluid void fraction: 1 in fluid, 0 inside a particle
volScalarField voidfraction
(
    IOobject
    (
        "voidfraction",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);

particlePainter painter
(
    mesh,
    voidfraction,
    couplingProperties.lookupOrDefault<label>("voidFractionSamples", 4)
);

immersedBoundary ib(mesh, couplingProperties, p_rgh);

// The load's terms and its surface-force part (particleLoad/particleLoadTerms.H)
particleLoadTerms loadTerms(mesh, couplingProperties);

// The face forces of the last momentum predictor (UEqn.H): the load's surface
// part is taken from them, so that it is the force the pressure balanced
surfaceScalarField couplingFaceForces
(
    IOobject("couplingFaceForces", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar(dimForce/dimVolume, Zero)
);
couplingFaceForces.setOriented();

const meltCheck melting
(
    mesh,
    couplingProperties,
    slmProperties.lookupOrDefault<word>("metal", word::null)
);

// Melt events of the current coupling step (sent with the loads)
std::vector<slm_melt_event> meltEvents;

// The first painting displaces the melt from the particles (meltCheck::displace)
bool firstPainting = true;
const Switch displaceMelt
(
    couplingProperties.lookupOrDefault<Switch>("displaceMelt", true)
);
