// Scene settings: laser, materials and which physics the scene uses
// (constant/slmProperties, slmFoam's own file; optional: without it the scene
// is the isothermal flow)
IOobject slmPropertiesIO
(
    "slmProperties",
    runTime.constant(),
    mesh,
    IOobject::READ_IF_PRESENT,
    IOobject::NO_WRITE
);
if
(
    isFile(slmPropertiesIO.objectPath())
 && !slmPropertiesIO.typeHeaderOk<IOdictionary>(true)
)
{
    FatalErrorInFunction
        << slmPropertiesIO.objectPath() << " exists but is not an OpenFOAM"
        << " dictionary (no FoamFile header?)" << exit(FatalError);
}
IOdictionary slmProperties(slmPropertiesIO);

const physicsSwitches physics(slmProperties);
// a continued run: the triggers that fired before its checkpoint stay fired
restart.carryTriggers(runTime, physics);
physics.report(Info);

Info<< "Reading field p_rgh\n" << endl;
volScalarField p_rgh
(
    IOobject
    (
        "p_rgh",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject
    (
        "U",
        runTime.timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::AUTO_WRITE
    ),
    mesh
);

#include "createPhi.H"


Info<< "Reading transportProperties\n" << endl;
immiscibleIncompressibleTwoPhaseMixture mixture(U, phi);

volScalarField& alpha1(mixture.alpha1());
volScalarField& alpha2(mixture.alpha2());

const dimensionedScalar& rho1 = mixture.rho1();
const dimensionedScalar& rho2 = mixture.rho2();

// Density, stored for ddt(rho, U)
volScalarField rho
(
    IOobject
    (
        "rho",
        runTime.timeName(),
        mesh,
        IOobject::READ_IF_PRESENT
    ),
    alpha1*rho1 + alpha2*rho2
);
rho.oldTime();

// Mass flux, from the geometric advection of alpha1
surfaceScalarField rhoPhi
(
    IOobject
    (
        "rhoPhi",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    ),
    fvc::interpolate(rho)*phi
);


// Incompressible turbulence model (laminar for the SLM scenes)
autoPtr<incompressible::turbulenceModel> turbulence
(
    incompressible::turbulenceModel::New(U, phi, mixture)
);


#include "readGravitationalAcceleration.H"
#include "readhRef.H"
#include "gh.H"


volScalarField p
(
    IOobject
    (
        "p",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    p_rgh + rho*gh
);

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell
(
    p,
    p_rgh,
    pimple.dict(),
    pRefCell,
    pRefValue
);

if (p_rgh.needReference())
{
    p += dimensionedScalar
    (
        "p",
        p.dimensions(),
        pRefValue - getRefCellValue(p, pRefCell)
    );
    p_rgh = p - rho*gh;
}

mesh.setFluxRequired(p_rgh.name());
mesh.setFluxRequired(alpha1.name());

#include "createFvOptions.H"

// Geometric VoF advection of alpha1
isoAdvection advector(alpha1, phi, U);


// The models: particles (painting, immersed boundary, load, melt check),
// energy, momentum sources (keep last: they need T and the mixture)
#include "createCouplingFields.H"
#include "createHeatFields.H"
#include "peakTemperature.H"
#include "createMomentumSources.H"

// The flow waiting for the solidus (physics.auto): its fields are built above
// as for a flow that is on; solveStep.H skips the flow until the trigger. The
// opt-in temperature transport is an energy source built only at the start
// (energySourceList), so it cannot wait.
if (physics.waitsFor("flow") && !enthalpyTransport)
{
    FatalIOErrorInFunction(slmProperties)
        << "the flow waits for the solidus (constant/physicsPlan, physics.auto"
        << " in " << slmProperties.name() << ") but energySolution.transport"
        << " is temperature, which cannot be switched on mid-run: use"
        << " transport enthalpy (the default) or set physics.flow on"
        << exit(FatalIOError);
}
