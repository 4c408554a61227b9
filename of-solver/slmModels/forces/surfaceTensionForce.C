/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces: CSF surface tension with smoothed curvature
\*---------------------------------------------------------------------------*/

#include "surfaceTensionForce.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slmForces::surfaceTensionForce::surfaceTensionForce
(
    const volScalarField& alpha1,
    const volScalarField* T,
    const dictionary& dict,
    scalar sigmaTransport
)
:
    alpha1_(alpha1),
    T_(nullptr),
    sigma0_(dict.lookupOrDefault<scalar>("sigma", sigmaTransport)),
    dSigmadT_(dict.lookupOrDefault<scalar>("dSigmadT", 0)),
    Tl_(0),
    sigmaMin_(0),
    nSmooth_(dict.lookupOrDefault<label>("curvatureSmoothing", 2)),
    deltaN_
    (
        "deltaN",
        1e-8/pow(average(alpha1.mesh().V()), 1.0/3.0)
    ),
    K_
    (
        IOobject
        (
            "interfaceCurvature",
            alpha1.time().timeName(),
            alpha1.mesh(),
            IOobject::NO_READ,
            dict.lookupOrDefault("writeCurvature", false)
          ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        alpha1.mesh(),
        dimensionedScalar(dimless/dimLength, Zero)
    ),
    weighted_(dict.lookupOrDefault<Switch>("curvatureWeighting", true)),
    Kf_
    (
        IOobject("interfaceCurvatureFaces", alpha1.time().timeName(), alpha1.mesh()),
        alpha1.mesh(),
        dimensionedScalar(dimless/dimLength, Zero)
    ),
    nHat_
    (
        IOobject
        (
            "interfaceNormal",
            alpha1.time().timeName(),
            alpha1.mesh()
        ),
        alpha1.mesh(),
        dimensionedVector(dimless, Zero)
    ),
    nFloored_(0),
    nFlooredTotal_(0)
{
    sigmaMin_ = dict.lookupOrDefault<scalar>("sigmaMin", 0.01*sigma0_);

    const word curvature
    (
        dict.lookupOrDefault<word>("curvature", "smoothedAlpha")
    );
    if (curvature == "heightFunction")
    {
        // The columns stop at processor boundaries: near one the cells fall
        // back to the smoothed curvature, and that mix drove the spurious
        // currents of the 3D static drop from 2.5e-3 m/s (serial) to 10-24
        // m/s on 2-3 ranks (docs/flow.md)
        if (Pstream::parRun())
        {
            FatalIOErrorInFunction(dict)
                << "curvature heightFunction needs a serial run: its columns"
                << " do not cross processor boundaries yet. Use curvature"
                << " smoothedAlpha in parallel" << exit(FatalIOError);
        }
        heights_.reset(new heightFunctionCurvature(alpha1.mesh()));
    }
    else if (curvature != "smoothedAlpha")
    {
        FatalIOErrorInFunction(dict)
            << "curvature " << curvature << ": expected smoothedAlpha or "
            << "heightFunction" << exit(FatalIOError);
    }

    if (sigma0_ < 0 || nSmooth_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "sigma " << sigma0_ << " and curvatureSmoothing " << nSmooth_
            << " must not be negative" << exit(FatalIOError);
    }

    if (T && dSigmadT_ != 0)
    {
        T_ = T;
        Tl_ = dict.get<scalar>("Tliquidus");
    }

    correct();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slmForces::surfaceTensionForce::correct()
{
    const fvMesh& mesh = alpha1_.mesh();

    // Smoothed alpha1: cell -> face -> cell averages. The smoothed field
    // keeps alpha1's boundary conditions (re-evaluated after every pass: a
    // boundary value left from the pass before tilts the normal at walls)
    volScalarField alphaS("alphaSmooth", alpha1_);
    for (label i = 0; i < nSmooth_; ++i)
    {
        alphaS.primitiveFieldRef() =
            fvc::average(fvc::interpolate(alphaS))().primitiveField();
        alphaS.correctBoundaryConditions();
    }

    const volVectorField gradAlpha(fvc::grad(alphaS, "nHat"));
    const surfaceVectorField gradAlphaf(fvc::interpolate(gradAlpha));
    const surfaceVectorField nHatfv(gradAlphaf/(mag(gradAlphaf) + deltaN_));

    K_ = -fvc::div(nHatfv & mesh.Sf());
    nHat_ = gradAlpha/(mag(gradAlpha) + deltaN_);

    if (heights_.valid())
    {
        // Interface cells: mixed, or a face away from the other phase (an
        // isoAdvector surface can sit on a face between 0 and 1)
        const scalarField& a = alpha1_.primitiveField();
        scalarField mask(a.size(), 0);
        forAll(a, i)
        {
            if (a[i] > 1e-8 && a[i] < 1 - 1e-8) mask[i] = 1;
        }
        const labelList& own = mesh.faceOwner();
        const labelList& nei = mesh.faceNeighbour();
        forAll(nei, f)
        {
            if ((a[own[f]] > 0.5) != (a[nei[f]] > 0.5))
            {
                mask[own[f]] = 1;
                mask[nei[f]] = 1;
            }
        }
        heights_->correct(alpha1_, gradAlpha, mask, K_);

        // Only the interface cells carry the face curvature: the
        // smoothed curvature of the cells off it would dilute the heights'
        volScalarField w(mag(gradAlpha));
        w.primitiveFieldRef() *= mask;
        w.correctBoundaryConditions();
        Kf_ = fvc::interpolate(w*K_)/(fvc::interpolate(w) + deltaN_);
    }
    else if (weighted_)
    {
        // |grad a| in 1/m: the stabilisation deltaN_ has the same unit
        const volScalarField w(mag(gradAlpha));
        Kf_ = fvc::interpolate(w*K_)/(fvc::interpolate(w) + deltaN_);
    }
    else
    {
        Kf_ = fvc::interpolate(K_);
    }
}


Foam::tmp<Foam::volScalarField>
Foam::slmForces::surfaceTensionForce::sigma() const
{
    const fvMesh& mesh = alpha1_.mesh();

    tmp<volScalarField> ts
    (
        new volScalarField
        (
            IOobject("sigma", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("sigma", dimMass/sqr(dimTime), sigma0_)
        )
    );

    if (T_)
    {
        volScalarField& s = ts.ref();
        const dimensionedScalar dsdT("dsdT", s.dimensions()/dimTemperature, dSigmadT_);
        s = s + dsdT*(*T_ - dimensionedScalar("Tl", dimTemperature, Tl_));

        label n = 0;
        forAll(s, i)
        {
            if (s[i] < sigmaMin_)
            {
                s[i] = sigmaMin_;
                ++n;
            }
        }
        s.correctBoundaryConditions();
        forAll(s.boundaryField(), pi)
        {
            fvPatchScalarField& sp = s.boundaryFieldRef()[pi];
            forAll(sp, fi)
            {
                sp[fi] = max(sp[fi], sigmaMin_);
            }
        }
        const_cast<surfaceTensionForce&>(*this).nFloored_ =
            returnReduce(n, sumOp<label>());
        const_cast<surfaceTensionForce&>(*this).nFlooredTotal_ += nFloored_;
    }

    return ts;
}


Foam::scalar Foam::slmForces::surfaceTensionForce::sigmaMax() const
{
    if (!T_)
    {
        return sigma0_;
    }
    // sigma decreases with T for dSigmadT < 0: the largest is at the
    // coldest cell (and the other way round)
    const scalar Tx = dSigmadT_ < 0 ? gMin(*T_) : gMax(*T_);
    return max(sigma0_ + dSigmadT_*(Tx - Tl_), sigmaMin_);
}


bool Foam::slmForces::surfaceTensionForce::floorTemperature(scalar& Tf) const
{
    if (!T_)
    {
        return false;
    }
    // sigma0 + dSigmadT (Tf - Tl) = sigmaMin
    Tf = Tl_ + (sigmaMin_ - sigma0_)/dSigmadT_;
    return true;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::slmForces::surfaceTensionForce::faceForce() const
{
    if (T_)
    {
        return fvc::interpolate(sigma())*Kf_*fvc::snGrad(alpha1_);
    }
    return dimensionedScalar("sigma", dimMass/sqr(dimTime), sigma0_)
       *Kf_*fvc::snGrad(alpha1_);
}


void Foam::slmForces::surfaceTensionForce::report(Ostream& os) const
{
    os  << "    surface tension: CSF, curvature "
        << (heights_.valid() ? "from height functions (the smoothed one where a column is not a height, counted), " : "")
        << "from alpha1 smoothed "
        << nSmooth_ << " times"
        << (weighted_ || heights_.valid() ? ", face curvature weighted by |grad alpha|" : "")
        << "; sigma " << sigma0_ << " N/m";
    if (T_)
    {
        os  << " + " << dSigmadT_ << " (T - " << Tl_ << " K), floored at "
            << sigmaMin_ << " N/m (counted)";
    }
    os  << endl;
}


// ************************************************************************* //
