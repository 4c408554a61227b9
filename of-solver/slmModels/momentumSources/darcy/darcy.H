/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::momentumSources::darcy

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

#ifndef momentumSources_darcy_H
#define momentumSources_darcy_H

#include "momentumSource.H"

namespace Foam
{
namespace momentumSources
{

class darcy
:
    public momentumSource
{
    const volScalarField& alpha1_;
    const volScalarField& T_;
    scalar Kc_;
    scalar Ck_;
    scalar Ts_;
    scalar Tl_;

public:

    TypeName("darcy");

    darcy(const dictionary& flowDict, const momentumSourceList& sources);

    virtual bool surfaceForce() const
    {
        return false;
    }

    //- Liquid fraction f_l(T) on the cells
    tmp<volScalarField> liquidFraction() const;

    //- The implicit coefficient K_c (alpha1 - alpha_m)^2/(alpha_m^3 + C_k)
    tmp<volScalarField> coeff() const;

    //- UEqn += fvm::Sp(coeff(), U)
    virtual void addSup(fvVectorMatrix& UEqn) const;

    virtual void report(Ostream& os) const;
};

} // End namespace momentumSources
} // End namespace Foam

#endif
