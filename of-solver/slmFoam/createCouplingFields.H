// Immersed-boundary coupling and the melt check (issue 6): after the painter
// (createFields.H); both read constant/couplingProperties

immersedBoundary ib(mesh, couplingProperties, p_rgh);

// The load's terms and its surface-force part (meltCheck/particleLoadTerms.H)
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
