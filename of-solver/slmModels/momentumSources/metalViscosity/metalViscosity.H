/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::metalViscosity

Description
    Viscosity of the metal between solidus and liquidus, Eq. 9:
        ln mu1 = erfc[2 (2 ln T - ln(Tl Ts))/(ln Tl - ln Ts)] (ln mu_s - ln mu_l)/2
               + ln mu_l,
    and the mixture mu = alpha1 mu1(T) + (1 - alpha1) mu2 (mu2 = rho2 nu2 of
    the gas in transportProperties). The viscous term is then assembled by
    slmFoam itself with this mu (the laminar stress of the turbulence model,
    with the same scheme names), instead of the constant-property mixture.

    Entries (sub-dictionary flow of constant/slmProperties):
        muSolidus   Pa s (paper: 1.41; measured > 10^7.5)
        muLiquidus  Pa s (default rho1 nu1 of transportProperties)
        Tsolidus, Tliquidus   K

\*---------------------------------------------------------------------------*/

#ifndef slmMetalViscosity_H
#define slmMetalViscosity_H

#include "volFields.H"

namespace Foam
{

class metalViscosity
{
    const volScalarField& alpha1_;
    const volScalarField& T_;
    scalar muS_;
    scalar muL_;
    scalar mu2_;
    scalar Ts_;
    scalar Tl_;

public:

    metalViscosity
    (
        const volScalarField& alpha1,
        const volScalarField& T,
        const dictionary& flowDict,
        scalar muLiquidDefault,
        scalar muGas
    );

    //- Metal viscosity mu1(T) on a temperature value
    scalar mu1(scalar T) const;

    //- Mixture dynamic viscosity (Pa s) on the cells and boundaries
    tmp<volScalarField> mu() const;

    scalar muSolidus() const { return muS_; }
    scalar muLiquidus() const { return muL_; }

    void report(Ostream& os) const;
};

} // End namespace Foam

#endif
