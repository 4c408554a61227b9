/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces: the switched-on momentum terms of Eq. 3
\*---------------------------------------------------------------------------*/

#include "flowForces.H"
#include "sharpSurface.H"
#include "fvc.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::slmForces::flowForces::flowForces
(
    const physicsSwitches& physics,
    const dictionary& dict,
    const volScalarField& alpha1,
    const volScalarField& rho,
    const dimensionedScalar& rho1,
    const dimensionedScalar& rho2,
    const volScalarField* T,
    scalar sigmaTransport,
    scalar muLiquid,
    scalar muGas
)
:
    mesh_(alpha1.mesh()),
    alpha1_(alpha1),
    rho_(rho),
    rho1_(rho1),
    rho2_(rho2),
    buoyancy_(physics.on("buoyancy")),
    dxMin_(GREAT),
    maxCapillaryCo_(1),
    minDeltaT_(dict.lookupOrDefault<scalar>("minDeltaT", 1e-12)),
    nDeltaTFloored_(0)
{
    auto needT = [&](const char* term) -> const volScalarField&
    {
        if (!T)
        {
            FatalErrorInFunction
                << "the term '" << term << "' needs the temperature field T"
                << " (energy on, or a T field in the start time folder)"
                << exit(FatalError);
        }
        return *T;
    };

    if (physics.on("surfaceTension"))
    {
        surfaceTension_.reset
        (
            new surfaceTensionForce(alpha1, T, dict, sigmaTransport)
        );
    }
    // The height-function curvature answers a grid-scale wrinkle at its
    // full strength (the smoothed one filters it): at 1 x the Brackbill
    // limit the 3D static drop's wrinkles grew (spurious |u| 1-5 m/s), at
    // 0.7 or less they decay (docs/flow.md)
    maxCapillaryCo_ = dict.lookupOrDefault<scalar>
    (
        "maxCapillaryCo",
        surfaceTension_.valid() && surfaceTension_->heightFunction() ? 0.5 : 1
    );
    if (physics.on("marangoni"))
    {
        marangoni_.reset
        (
            new marangoniForce
            (
                alpha1, needT("marangoni"), dict, surfaceTension_.get()
            )
        );
    }
    if (physics.on("recoil"))
    {
        recoil_.reset(new recoilPressure(alpha1, needT("recoil"), dict));
    }
    if (physics.on("darcy"))
    {
        darcy_.reset(new darcyDamping(alpha1, needT("darcy"), dict));
    }
    if (dict.found("muSolidus"))
    {
        viscosity_.reset
        (
            new metalViscosity
            (
                alpha1, needT("metal viscosity (muSolidus)"), dict,
                muLiquid, muGas
            )
        );
    }

    // Smallest distance between cell centres (static mesh)
    const surfaceScalarField& dc = mesh_.deltaCoeffs();
    scalar dcMax = gMax(dc.primitiveField());
    dxMin_ = dcMax > 0 ? 1/dcMax : GREAT;

    report(Info);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::slmForces::flowForces::correct()
{
    if (surfaceTension_.valid())
    {
        surfaceTension_->correct();
    }
}


Foam::tmp<Foam::surfaceScalarField>
Foam::slmForces::flowForces::faceForces(const surfaceScalarField& ghf) const
{
    tmp<surfaceScalarField> tf
    (
        new surfaceScalarField
        (
            IOobject("faceForces", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(dimForce/dimVolume, Zero)
        )
    );
    surfaceScalarField& f = tf.ref();

    // A face force is a flux-like (oriented) field, as snGrad makes it; set it
    // here, or with no surface force and no buoyancy the zero field stays
    // unoriented and phiHbyA += phig aborts ("Operator += is undefined for
    // oriented and unoriented types")
    f.setOriented();

    if (anySurfaceForce())
    {
        tmp<surfaceScalarField> surf;
        if (surfaceTension_.valid())
        {
            surf = surfaceTension_->faceForce();
        }
        if (recoil_.valid())
        {
            surf = surf.valid()
                ? tmp<surfaceScalarField>(surf() + recoil_->faceForce())
                : recoil_->faceForce();
        }
        if (marangoni_.valid())
        {
            const volVectorField* nHat =
                surfaceTension_.valid() ? &surfaceTension_->nHat() : nullptr;
            tmp<surfaceScalarField> m
            (
                (fvc::interpolate(marangoni_->force(nHat)) & mesh_.Sf())
               /mesh_.magSf()
            );
            surf = surf.valid()
                ? tmp<surfaceScalarField>(surf() + m())
                : m;
        }
        f += sharpFactorf(rho_, rho1_, rho2_)*surf();
    }

    if (buoyancy_)
    {
        f -= ghf*fvc::snGrad(rho_);
    }

    return tf;
}


Foam::tmp<Foam::volScalarField>
Foam::slmForces::flowForces::darcyCoeff() const
{
    return darcy_->coeff();
}


Foam::tmp<Foam::volScalarField> Foam::slmForces::flowForces::mu() const
{
    return viscosity_->mu();
}


Foam::scalar Foam::slmForces::flowForces::capillaryDeltaT() const
{
    if (!surfaceTension_.valid())
    {
        return GREAT;
    }
    const scalar sigma = surfaceTension_->sigmaMax();
    if (sigma <= 0)
    {
        return GREAT;
    }
    return Foam::sqrt
    (
        (rho1_.value() + rho2_.value())*pow3(dxMin_)
       /(constant::mathematical::twoPi*sigma)
    );
}


Foam::scalar Foam::slmForces::flowForces::limitDeltaT(scalar dt)
{
    if (dt < minDeltaT_)
    {
        ++nDeltaTFloored_;
        Info<< "slmFoam limit: deltaT " << dt << " held at the floor minDeltaT "
            << minDeltaT_ << " (" << nDeltaTFloored_ << " steps so far)"
            << endl;
        return minDeltaT_;
    }
    return dt;
}


Foam::label Foam::slmForces::flowForces::nSigmaFloored() const
{
    return surfaceTension_.valid() ? surfaceTension_->nFloored() : 0;
}


Foam::label Foam::slmForces::flowForces::nSigmaFlooredTotal() const
{
    return surfaceTension_.valid() ? surfaceTension_->nFlooredTotal() : 0;
}


Foam::label Foam::slmForces::flowForces::nHeightFallbackTotal() const
{
    return surfaceTension_.valid() ? surfaceTension_->nHeightFallbackTotal() : 0;
}


Foam::label Foam::slmForces::flowForces::nMarangoniClippedTotal() const
{
    return marangoni_.valid() ? marangoni_->nClippedTotal() : 0;
}


void Foam::slmForces::flowForces::report(Ostream& os) const
{
    os  << nl << "Momentum terms (Eq. 3):" << nl
        << "    buoyancy (p_rgh): " << (buoyancy_ ? "on" : "off") << nl;
    if (surfaceTension_.valid()) surfaceTension_->report(os);
    else os << "    surface tension: off" << nl;
    if (marangoni_.valid()) marangoni_->report(os);
    else os << "    Marangoni: off" << nl;
    if (recoil_.valid()) recoil_->report(os);
    else os << "    recoil pressure: off" << nl;
    if (darcy_.valid()) darcy_->report(os);
    else os << "    Darcy damping: off" << nl;
    if (viscosity_.valid()) viscosity_->report(os);
    else os << "    viscosity: constant per phase (transportProperties)" << nl;
    os  << "    surface forces carry 2 rho/(rho1 + rho2) = 2 rho/"
        << (rho1_ + rho2_).value() << nl
        << "    time step: Courant, interface Courant";
    if (surfaceTension_.valid())
    {
        os  << ", capillary limit " << maxCapillaryCo_ << " x "
            << capillaryDeltaT() << " s (dx " << dxMin_ << " m)";
    }
    os  << "; floor minDeltaT " << minDeltaT_ << " s (counted)" << nl << endl;
}


// ************************************************************************* //
