/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- immersedBoundary
\*---------------------------------------------------------------------------*/

#include "immersedBoundary.H"
#include "fvc.H"
#include "fvm.H"
#include "fvScalarMatrix.H"
#include "zeroGradientFvPatchFields.H"
#include "fixedValueFvPatchFields.H"
#include "emptyFvPatchFields.H"
#include "Pstream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::immersedBoundary::pIBTypes(const volScalarField& p_rgh)
{
    wordList types
    (
        p_rgh.boundaryField().size(),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(p_rgh.boundaryField(), patchi)
    {
        const fvPatchScalarField& pp = p_rgh.boundaryField()[patchi];
        if (pp.coupled())
        {
            types[patchi] = pp.type();
        }
        else if (pp.fixesValue())
        {
            types[patchi] = fixedValueFvPatchScalarField::typeName;
        }
        else if (isA<emptyFvPatchScalarField>(pp))
        {
            types[patchi] = pp.type();
        }
    }
    return types;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedBoundary::immersedBoundary
(
    const fvMesh& mesh,
    const dictionary& couplingDict,
    const volScalarField& p_rgh
)
:
    mesh_(mesh),
    active_(couplingDict.lookupOrDefault<Switch>("immersedBoundary", false)),
    pIB_
    (
        IOobject
        (
            "pIB",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(p_rgh.dimensions(), Zero),
        pIBTypes(p_rgh)
    ),
    load_(),
    loadTime_(0),
    lastContinuity_(0)
{
    mesh.setFluxRequired(pIB_.name());

    Info<< "Immersed boundary (rigid-body velocity in particles, projection):"
        << (active_ ? " on" : " off") << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedBoundary::correct
(
    const std::vector<slm_particle>& particles,
    const particlePainter& painter,
    volVectorField& U,
    surfaceScalarField& phi,
    volScalarField& p_rgh,
    const volScalarField& rho,
    const label pRefCell
)
{
    if (!active_)
    {
        return;
    }

    const label n = label(particles.size());
    if (returnReduce(n, sumOp<label>()) == 0)
    {
        return;
    }

    // 1. rigid-body velocity inside the particles
    const volVectorField U0("U0", U);
    const volVectorField& C = mesh_.C();
    vectorField& Ui = U.primitiveFieldRef();

    for (label pi = 0; pi < n; ++pi)
    {
        const slm_particle& prt = particles[pi];
        const point xp(prt.x[0], prt.x[1], prt.x[2]);
        const vector up(prt.v[0], prt.v[1], prt.v[2]);
        const vector om(prt.omega[0], prt.omega[1], prt.omega[2]);

        const DynamicList<label>& cells = painter.cells(pi);
        const DynamicList<scalar>& solid = painter.solid(pi);
        forAll(cells, i)
        {
            const label celli = cells[i];
            const scalar f = min(solid[i], scalar(1));
            const vector uRigid = up + (om ^ (C[celli] - xp));
            Ui[celli] = (1 - f)*Ui[celli] + f*uRigid;
        }
    }
    U.correctBoundaryConditions();

    // 2. projection: divergence-free flux and velocity
    const dimensionedScalar dt = mesh_.time().deltaT();
    const surfaceScalarField rAUf("rAUIB", dt/fvc::interpolate(rho));

    surfaceScalarField phiStar("phiStar", phi + fvc::flux(U - U0));

    fvScalarMatrix pIBEqn
    (
        fvm::laplacian(rAUf, pIB_) == fvc::div(phiStar)
    );
    if (pIB_.needReference())
    {
        pIBEqn.setReference(pRefCell, 0);
    }
    // Solver settings: solvers.pIB of fvSolution, else those of p_rghFinal
    pIBEqn.solve
    (
        mesh_.solverDict
        (
            static_cast<const solution&>(mesh_).solutionDict().subDict("solvers").found(pIB_.name()) ? pIB_.name() : "p_rghFinal"
        )
    );

    const surfaceScalarField dPhi(pIBEqn.flux());
    phi = phiStar - dPhi;
    U -= fvc::reconstruct(dPhi);
    U.correctBoundaryConditions();

    p_rgh += pIB_;
    p_rgh.correctBoundaryConditions();

    lastContinuity_ = gMax(mag(fvc::div(phi))().primitiveField())*dt.value();
}


void Foam::immersedBoundary::resetLoad(const label nParticles)
{
    load_.setSize(6*nParticles);
    load_ = Zero;
    loadTime_ = 0;
}


void Foam::immersedBoundary::accumulateLoad
(
    const std::vector<slm_particle>& particles,
    const particlePainter& painter,
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField& mu,
    const volVectorField* fSurface
)
{
    const label n = label(particles.size());
    if (load_.size() != 6*n)
    {
        resetLoad(n);
    }

    const scalar dt = mesh_.time().deltaTValue();
    loadTime_ += dt;

    if (returnReduce(n, sumOp<label>()) == 0)
    {
        return;
    }

    // Force density: -grad p + div(mu (grad U + grad U^T))
    const volTensorField gradU(fvc::grad(U));
    volVectorField fDensity
    (
        "fDensity",
        -fvc::grad(p)
      + fvc::laplacian(mu, U)
      + fvc::surfaceIntegrate
        (
            mesh_.Sf() & fvc::interpolate(mu*dev2(T(gradU)))
        )
    );
    if (fSurface)
    {
        // The surface forces that balance the pressure jump at an interface
        // on the particle's surface (issue 6)
        fDensity += *fSurface;
    }

    const scalarField& V = mesh_.V();
    const volVectorField& C = mesh_.C();

    for (label pi = 0; pi < n; ++pi)
    {
        const slm_particle& prt = particles[pi];
        const point xp(prt.x[0], prt.x[1], prt.x[2]);

        vector F(Zero);
        vector Tq(Zero);
        const DynamicList<label>& cells = painter.cells(pi);
        const DynamicList<scalar>& solid = painter.solid(pi);
        forAll(cells, i)
        {
            const label celli = cells[i];
            const vector dF = solid[i]*V[celli]*fDensity[celli];
            F += dF;
            Tq += (C[celli] - xp) ^ dF;
        }

        scalar* v = &load_[6*pi];
        for (direction d = 0; d < 3; ++d)
        {
            v[d] += dt*F[d];
            v[3 + d] += dt*Tq[d];
        }
    }
}


void Foam::immersedBoundary::averageLoad
(
    std::vector<slm_particle_force>& loads
) const
{
    const label n = label(loads.size());

    scalarList sum(6*n, Zero);
    if (load_.size() == 6*n)
    {
        sum = load_;
    }
    Pstream::listCombineGather(sum, plusEqOp<scalar>());
    Pstream::listCombineScatter(sum);

    const scalar T = loadTime_ > 0 ? loadTime_ : 1;
    for (label pi = 0; pi < n; ++pi)
    {
        for (int d = 0; d < 3; ++d)
        {
            loads[pi].force[d] = sum[6*pi + d]/T;
            loads[pi].torque[d] = sum[6*pi + 3 + d]/T;
        }
    }
}


// ************************************************************************* //
