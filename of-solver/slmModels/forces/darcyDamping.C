/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces: Darcy damping of the mushy zone
\*---------------------------------------------------------------------------*/

#include "darcyDamping.H"

Foam::slmForces::darcyDamping::darcyDamping
(
    const volScalarField& alpha1,
    const volScalarField& T,
    const dictionary& dict
)
:
    alpha1_(alpha1),
    T_(T),
    Kc_(dict.get<scalar>("Kc")),
    Ck_(dict.lookupOrDefault<scalar>("Ck", 1e-3)),
    Ts_(dict.get<scalar>("Tsolidus")),
    Tl_(dict.get<scalar>("Tliquidus"))
{
    if (Kc_ < 0 || Ck_ <= 0 || Tl_ <= Ts_)
    {
        FatalIOErrorInFunction(dict)
            << "Darcy damping needs Kc >= 0, Ck > 0 and Tliquidus > Tsolidus"
            << " (Kc " << Kc_ << ", Ck " << Ck_ << ", Tsolidus " << Ts_
            << ", Tliquidus " << Tl_ << ")" << exit(FatalIOError);
    }
}


Foam::tmp<Foam::volScalarField>
Foam::slmForces::darcyDamping::liquidFraction() const
{
    const dimensionedScalar Tm("Tm", dimTemperature, 0.5*(Ts_ + Tl_));
    const dimensionedScalar dT("dT", dimTemperature, Tl_ - Ts_);
    return 0.5*(1.0 + erf(4.0*(T_ - Tm)/dT));
}


Foam::tmp<Foam::volScalarField>
Foam::slmForces::darcyDamping::coeff() const
{
    const volScalarField alpham(alpha1_*liquidFraction());
    const dimensionedScalar Kc("Kc", dimDensity/dimTime, Kc_);
    return Kc*sqr(alpha1_ - alpham)/(pow3(alpham) + Ck_);
}


void Foam::slmForces::darcyDamping::report(Ostream& os) const
{
    os  << "    Darcy damping: Kc " << Kc_ << " kg/(m^3 s), Ck " << Ck_
        << ", liquid fraction erf between " << Ts_ << " and " << Tl_ << " K"
        << " (solid metal damped by " << Kc_/Ck_ << " kg/(m^3 s))" << endl;
}
