/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: metal viscosity of Eq. 9
\*---------------------------------------------------------------------------*/

#include "metalViscosity.H"
#include <cmath>

Foam::metalViscosity::metalViscosity
(
    const volScalarField& alpha1,
    const volScalarField& T,
    const dictionary& dict,
    scalar muLiquidDefault,
    scalar muGas
)
:
    alpha1_(alpha1),
    T_(T),
    muS_(dict.get<scalar>("muSolidus")),
    muL_(dict.lookupOrDefault<scalar>("muLiquidus", muLiquidDefault)),
    mu2_(muGas),
    Ts_(dict.get<scalar>("Tsolidus")),
    Tl_(dict.get<scalar>("Tliquidus"))
{
    if (muS_ <= 0 || muL_ <= 0 || Tl_ <= Ts_ || Ts_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "metal viscosity needs muSolidus, muLiquidus > 0 and"
            << " 0 < Tsolidus < Tliquidus" << exit(FatalIOError);
    }
}


Foam::scalar Foam::metalViscosity::mu1(scalar T) const
{
    T = max(T, 1.0);
    const scalar x =
        2.0*(2.0*std::log(T) - std::log(Tl_*Ts_))
       /(std::log(Tl_) - std::log(Ts_));
    return std::exp
    (
        std::erfc(x)*0.5*(std::log(muS_) - std::log(muL_)) + std::log(muL_)
    );
}


Foam::tmp<Foam::volScalarField> Foam::metalViscosity::mu() const
{
    const fvMesh& mesh = T_.mesh();
    tmp<volScalarField> tmu
    (
        new volScalarField
        (
            IOobject("muMixture", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimDynamicViscosity, Zero)
        )
    );
    volScalarField& mu = tmu.ref();

    forAll(mu, i)
    {
        const scalar a = min(max(alpha1_[i], 0.0), 1.0);
        mu[i] = a*mu1(T_[i]) + (1 - a)*mu2_;
    }
    forAll(mu.boundaryField(), pi)
    {
        fvPatchScalarField& mp = mu.boundaryFieldRef()[pi];
        const fvPatchScalarField& Tp = T_.boundaryField()[pi];
        const fvPatchScalarField& ap = alpha1_.boundaryField()[pi];
        forAll(mp, fi)
        {
            const scalar a = min(max(ap[fi], 0.0), 1.0);
            mp[fi] = a*mu1(Tp[fi]) + (1 - a)*mu2_;
        }
    }
    return tmu;
}


void Foam::metalViscosity::report(Ostream& os) const
{
    os  << "    metal viscosity (Eq. 9): mu_s " << muS_ << " Pa s at " << Ts_
        << " K, mu_l " << muL_ << " Pa s at " << Tl_ << " K (ratio "
        << muS_/muL_ << "), gas " << mu2_ << " Pa s" << endl;
}
