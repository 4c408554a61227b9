/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: the melt extended into the
  particles for the surface forces
\*---------------------------------------------------------------------------*/

#include "ghostMetalIndicator.H"
#include "fvc.H"
#include "unitConversion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ghostMetalIndicator::ghostMetalIndicator
(
    const fvMesh& mesh,
    const dictionary& flowDict,
    scalar thetaDeg,
    const word& source
)
:
    mesh_(mesh),
    theta_(degToRad(thetaDeg)),
    source_(source),
    nLayers_(flowDict.lookupOrDefault<label>("ghostLayers", 12)),
    q_
    (
        IOobject
        (
            "ghostMelt",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            flowDict.lookupOrDefault("writeGhostMelt", false)
          ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        "zeroGradient"
    )
{
    if (nLayers_ < 1)
    {
        FatalIOErrorInFunction(flowDict)
            << "ghostLayers " << nLayers_ << ": expected a whole number >= 1"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::ghostMetalIndicator::sweep
(
    const vectorField& nOut,
    const vectorField& gradQ,
    const scalar cotTheta,
    const bool upwindOnly,
    scalarField& set
)
{
    // Neighbour values across processor patches: q and the set marker as
    // patch fields (a coupled patch holds the neighbour's cell values)
    q_.correctBoundaryConditions();
    volScalarField setField
    (
        IOobject("ghostSet", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimless, Zero),
        "zeroGradient"
    );
    setField.primitiveFieldRef() = set;
    setField.correctBoundaryConditions();
    volVectorField gq
    (
        IOobject("ghostGradQ", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimless/dimLength, Zero),
        "zeroGradient"
    );
    gq.primitiveFieldRef() = gradQ;
    gq.correctBoundaryConditions();

    const volVectorField& C = mesh_.C();
    const labelUList& own = mesh_.owner();
    const labelUList& nei = mesh_.neighbour();
    scalarField& q = q_.primitiveFieldRef();

    scalarField wSum(q.size(), Zero);
    scalarField qSum(q.size(), Zero);

    // Contribution of a set neighbour (value qn at xn, gradient gn) to the
    // unset cell c
    auto add = [&](const label c, const point& xn, const scalar qn, const vector& gn)
    {
        if (set[c] > 0) return;
        const vector d(xn - C[c]);
        const scalar magD = mag(d);
        const vector& n = nOut[c];
        scalar w = 1;
        scalar dIn = 0;
        if (mag(n) > 0)
        {
            const scalar a = (d & n)/magD;
            if (a <= 0)
            {
                if (upwindOnly) return;
                w = SMALL;
            }
            else
            {
                w = sqr(a);
                dIn = d & n;
            }
        }
        else if (upwindOnly)
        {
            return;
        }
        // Inwards by dIn along -n: q grows by |grad_t q| cot(theta) per unit
        // length (the contact-angle condition on the normal derivative)
        const vector gt(gn - (gn & n)*n);
        wSum[c] += w;
        qSum[c] += w*(qn + dIn*mag(gt)*cotTheta);
    };

    forAll(nei, f)
    {
        const label o = own[f];
        const label u = nei[f];
        if (set[o] > 0 && set[u] <= 0) add(u, C[o], q[o], gradQ[o]);
        if (set[u] > 0 && set[o] <= 0) add(o, C[u], q[u], gradQ[u]);
    }
    forAll(mesh_.boundary(), pi)
    {
        const fvPatch& p = mesh_.boundary()[pi];
        if (!p.coupled()) continue;
        const labelUList& fc = p.faceCells();
        const scalarField sn(setField.boundaryField()[pi].patchNeighbourField());
        const scalarField qn(q_.boundaryField()[pi].patchNeighbourField());
        const vectorField gn(gq.boundaryField()[pi].patchNeighbourField());
        // the neighbour's centre: the cell's plus the patch's delta
        const vectorField dn(p.delta());
        forAll(fc, i)
        {
            if (sn[i] > 0) add(fc[i], C[fc[i]] + dn[i], qn[i], gn[i]);
        }
    }

    label n = 0;
    forAll(q, c)
    {
        if (set[c] <= 0 && wSum[c] > 0)
        {
            q[c] = min(max(qSum[c]/wSum[c], scalar(0)), scalar(1));
            set[c] = 1;
            ++n;
        }
    }
    return n;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ghostMetalIndicator::thetaDeg() const
{
    return radToDeg(theta_);
}


void Foam::ghostMetalIndicator::update
(
    const volScalarField& alpha1,
    const volScalarField& eps,
    volScalarField& alphaG
)
{
    alphaG == alpha1;

    const scalarField& e = eps.primitiveField();
    const scalarField& a1 = alpha1.primitiveField();
    const label nPainted = returnReduce
    (
        label(std::count_if(e.begin(), e.end(), [](scalar x){ return x < 1; })),
        sumOp<label>()
    );
    if (nPainted == 0)
    {
        return;
    }

    // The outward normal of the particles: -grad of the solid fraction,
    // smoothed (as the interface normal is) so that it is defined a few
    // cells into a particle, not only in its surface cells
    volScalarField s("ghostSolid", 1 - eps);
    for (label i = 0; i < 3; ++i)
    {
        s.primitiveFieldRef() =
            fvc::average(fvc::interpolate(s))().primitiveField();
        s.correctBoundaryConditions();
    }
    const volVectorField gradS(fvc::grad(s));
    vectorField nOut(e.size(), Zero);
    forAll(nOut, c)
    {
        const scalar m = mag(gradS[c]);
        if (e[c] <= 0.5 && m > SMALL)
        {
            nOut[c] = -gradS[c]/m;
        }
    }

    // The known cells: mostly fluid; q = the fluid part's melt fraction
    scalarField& q = q_.primitiveFieldRef();
    scalarField set0(e.size(), Zero);
    forAll(q, c)
    {
        if (e[c] > 0.5)
        {
            q[c] = min(max(a1[c]/e[c], scalar(0)), scalar(1));
            set0[c] = 1;
        }
        else
        {
            q[c] = 0;
        }
    }

    const scalar c = Foam::cos(theta_);
    const scalar sn = Foam::sin(theta_);
    const scalar cotTheta = mag(c) < 1e-12 ? 0 : c/max(sn, 1e-3);

    // A first extension at 90 deg, then (theta != 90) again with the angle's
    // normal derivative from the gradient of the first
    const label nPasses = cotTheta == 0 ? 1 : 2;
    vectorField gradQ(e.size(), Zero);
    for (label pass = 0; pass < nPasses; ++pass)
    {
        scalarField set(set0);
        const scalar ct = pass == nPasses - 1 ? cotTheta : 0;
        for (label layer = 0; layer < nLayers_; ++layer)
        {
            if (returnReduce(sweep(nOut, gradQ, ct, true, set), sumOp<label>()) == 0)
            {
                break;
            }
        }
        // Cells no upwind neighbour reached (no normal: the middle of a
        // particle): the mean of their set neighbours
        for (label layer = 0; layer < nLayers_; ++layer)
        {
            if (returnReduce(sweep(nOut, gradQ, 0, false, set), sumOp<label>()) == 0)
            {
                break;
            }
        }
        if (pass + 1 < nPasses)
        {
            q_.correctBoundaryConditions();
            gradQ = fvc::grad(q_)().primitiveField();
        }
    }
    q_.correctBoundaryConditions();

    scalarField& a = alphaG.primitiveFieldRef();
    forAll(a, i)
    {
        if (e[i] < 1)
        {
            a[i] = min(max(a1[i] + (1 - e[i])*q[i], scalar(0)), scalar(1));
        }
    }
    alphaG.correctBoundaryConditions();
}


void Foam::ghostMetalIndicator::report(Ostream& os) const
{
    os  << "    wetting on the particles: the melt extended into them (ghost"
        << " field, " << nLayers_ << " layers), contact angle " << thetaDeg()
        << " deg (" << source_ << ")" << endl;
}


// ************************************************************************* //
