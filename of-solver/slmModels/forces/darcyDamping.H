/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces

Class
    Foam::slmForces::darcyDamping

Description
    Darcy damping of the mushy zone, Eq. 3:
        - K_c (alpha1 - alpha_m)^2/(alpha_m^3 + C_k) u,
    assembled implicitly (fvm::Sp), so it also enters 1/A of the pressure
    equation. alpha_m, the volume fraction of molten metal, is
    alpha1 f_l(T) with the liquid fraction
        f_l = (1 + erf(4 (T - (Ts + Tl)/2)/(Tl - Ts)))/2
    (the error-function form of Eq. 8, between solidus and liquidus), so gas
    (alpha1 = 0) and liquid metal (f_l = 1) are not damped and solid metal is
    damped by K_c/C_k.

    Entries (sub-dictionary flow of constant/slmProperties):
        Kc          kg/(m^3 s)   (typical 1e6 .. 1e10; not given in the paper)
        Ck          -            (default 1e-3)
        Tsolidus, Tliquidus   K

\*---------------------------------------------------------------------------*/

#ifndef slmDarcyDamping_H
#define slmDarcyDamping_H

#include "volFields.H"

namespace Foam
{
namespace slmForces
{

class darcyDamping
{
    const volScalarField& alpha1_;
    const volScalarField& T_;
    scalar Kc_;
    scalar Ck_;
    scalar Ts_;
    scalar Tl_;

public:

    darcyDamping
    (
        const volScalarField& alpha1,
        const volScalarField& T,
        const dictionary& flowDict
    );

    //- Liquid fraction f_l(T) on the cells
    tmp<volScalarField> liquidFraction() const;

    //- The implicit coefficient K_c (alpha1 - alpha_m)^2/(alpha_m^3 + C_k)
    tmp<volScalarField> coeff() const;

    void report(Ostream& os) const;
};

} // End namespace slmForces
} // End namespace Foam

#endif
