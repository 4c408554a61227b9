/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: CSF surface tension
\*---------------------------------------------------------------------------*/

#include "surfaceTension.H"
#include "momentumSourceList.H"
#include "fvc.H"
#include "makeMomentumSource.H"

makeMomentumSource(surfaceTension)

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::momentumSources::surfaceTension::surfaceTension
(
    const dictionary& dict,
    const momentumSourceList& sources
)
:
    momentumSource(dict, sources),
    alpha1_(sources.surfaceAlpha()),
    melt_(sources.alpha1()),
    eps_(sources.voidfraction()),
    ghostSurface_(sources.ghostSurface()),
    contact_(),
    T_(nullptr),
    sigma0_(dict.lookupOrDefault<scalar>("sigma", sources.sigmaTransport())),
    dSigmadT_(dict.lookupOrDefault<scalar>("dSigmadT", 0)),
    Tl_(0),
    sigmaMin_(0),
    nSmooth_(dict.lookupOrDefault<label>("curvatureSmoothing", 2)),
    deltaN_
    (
        "deltaN",
        1e-8/pow(average(alpha1_.mesh().V()), 1.0/3.0)
    ),
    K_
    (
        IOobject
        (
            "interfaceCurvature",
            alpha1_.time().timeName(),
            alpha1_.mesh(),
            IOobject::NO_READ,
            dict.lookupOrDefault("writeCurvature", false)
          ? IOobject::AUTO_WRITE : IOobject::NO_WRITE
        ),
        alpha1_.mesh(),
        dimensionedScalar(dimless/dimLength, Zero)
    ),
    Kf_
    (
        IOobject("interfaceCurvatureFaces", alpha1_.time().timeName(), alpha1_.mesh()),
        alpha1_.mesh(),
        dimensionedScalar(dimless/dimLength, Zero)
    ),
    nHat_
    (
        IOobject
        (
            "interfaceNormal",
            alpha1_.time().timeName(),
            alpha1_.mesh()
        ),
        alpha1_.mesh(),
        dimensionedVector(dimless, Zero)
    ),
    nFloored_(0),
    nFlooredTotal_(0)
{
    sigmaMin_ = dict.lookupOrDefault<scalar>("sigmaMin", 0.01*sigma0_);

    curvature_ = curvatureModel::New(dict, alpha1_.mesh(), deltaN_);

    // The union surface turns the normal at the contact line; the ghost
    // surface has the angle in its field (ghostMetalIndicator)
    if (eps_ && !sources.ghostSurface())
    {
        contact_ = particleContactAngle::New(dict, alpha1_.mesh());
    }

    if (sigma0_ < 0 || nSmooth_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "sigma " << sigma0_ << " and curvatureSmoothing " << nSmooth_
            << " must not be negative" << exit(FatalIOError);
    }

    if (dSigmadT_ != 0)
    {
        T_ = &needT();
        Tl_ = dict.get<scalar>("Tliquidus");
    }

    correct();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::momentumSources::surfaceTension::correct()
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
    surfaceVectorField nHatfv(gradAlphaf/(mag(gradAlphaf) + deltaN_));

    nHat_ = gradAlpha/(mag(gradAlpha) + deltaN_);

    // Wetting: the normal at the particles' surface turned to the contact
    // angle (interfaceProperties::correctContactAngle does it on wall faces)
    boolList contactFaces;
    if (contact_.valid())
    {
        contactFaces = contact_->correct(melt_, *eps_, nHat_, nHatfv);
    }

    K_ = -fvc::div(nHatfv & mesh.Sf());

    curvature_->correct(alpha1_, gradAlpha, K_, Kf_);

    if (contactFaces.size())
    {
        const surfaceScalarField Ki(fvc::interpolate(K_));
        scalarField& Kf = Kf_.primitiveFieldRef();
        forAll(Kf, facei)
        {
            if (contactFaces[facei])
            {
                Kf[facei] = Ki[facei];
            }
        }
    }
}


Foam::tmp<Foam::volScalarField>
Foam::momentumSources::surfaceTension::sigma() const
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
        const_cast<surfaceTension&>(*this).nFloored_ =
            returnReduce(n, sumOp<label>());
        const_cast<surfaceTension&>(*this).nFlooredTotal_ += nFloored_;
    }

    return ts;
}


Foam::scalar Foam::momentumSources::surfaceTension::sigmaMax() const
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


bool Foam::momentumSources::surfaceTension::floorTemperature(scalar& Tf) const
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
Foam::momentumSources::surfaceTension::faceForce() const
{
    if (T_)
    {
        return fvc::interpolate(sigma())*Kf_*fvc::snGrad(alpha1_);
    }
    return dimensionedScalar("sigma", dimMass/sqr(dimTime), sigma0_)
       *Kf_*fvc::snGrad(alpha1_);
}


void Foam::momentumSources::surfaceTension::report(Ostream& os) const
{
    os  << "    surface tension: CSF, curvature ";
    curvature_->report(os, nSmooth_);
    os  << "; sigma " << sigma0_ << " N/m";
    if (T_)
    {
        os  << " + " << dSigmadT_ << " (T - " << Tl_ << " K), floored at "
            << sigmaMin_ << " N/m (counted)";
    }
    os  << endl;
    if (contact_.valid())
    {
        contact_->report(os);
    }
    else if (eps_ && !ghostSurface_)
    {
        os  << "    wetting on the particles: none (no contactAngle in flow or"
            << " in the metal's materialProperties)" << endl;
    }
}


// ************************************************************************* //
