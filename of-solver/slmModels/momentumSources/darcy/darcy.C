/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: Darcy damping of the mushy zone
\*---------------------------------------------------------------------------*/

#include "darcy.H"
#include "momentumSourceList.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "makeMomentumSource.H"

makeMomentumSource(darcy)

Foam::momentumSources::darcy::darcy
(
    const dictionary& dict,
    const momentumSourceList& sources
)
:
    momentumSource(dict, sources),
    alpha1_(sources.alpha1()),
    T_(needT()),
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
Foam::momentumSources::darcy::liquidFraction() const
{
    const dimensionedScalar Tm("Tm", dimTemperature, 0.5*(Ts_ + Tl_));
    const dimensionedScalar dT("dT", dimTemperature, Tl_ - Ts_);
    return 0.5*(1.0 + erf(4.0*(T_ - Tm)/dT));
}


Foam::tmp<Foam::volScalarField>
Foam::momentumSources::darcy::coeff() const
{
    const volScalarField alpham(alpha1_*liquidFraction());
    const dimensionedScalar Kc("Kc", dimDensity/dimTime, Kc_);
    return Kc*sqr(alpha1_ - alpham)/(pow3(alpham) + Ck_);
}


void Foam::momentumSources::darcy::addSup(fvVectorMatrix& UEqn) const
{
    // Implicit, so that it also enters 1/A of the pressure equation
    UEqn += fvm::Sp(coeff(), UEqn.psi());
}


void Foam::momentumSources::darcy::report(Ostream& os) const
{
    os  << "    Darcy damping: Kc " << Kc_ << " kg/(m^3 s), Ck " << Ck_
        << ", liquid fraction erf between " << Ts_ << " and " << Tl_ << " K"
        << " (solid metal damped by " << Kc_/Ck_ << " kg/(m^3 s))" << endl;
}
