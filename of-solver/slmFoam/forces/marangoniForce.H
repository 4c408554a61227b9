/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces

Class
    Foam::slmForces::marangoniForce

Description
    Thermocapillary (Marangoni) force of Eq. 3,
        dSigmadT (grad T - n (n . grad T)) |grad alpha1| 2 rho/(rho1 + rho2),
    a cell force along the interface, with n the unit normal of the
    surface-tension curvature (smoothed alpha1) or, without surface tension,
    of alpha1 itself. It enters the momentum equation as a face flux
    (interpolated to the faces like gravity), so the pressure equation sees it.

    Entries (sub-dictionary flow of constant/slmProperties):
        dSigmadT    N/(m K)

\*---------------------------------------------------------------------------*/

#ifndef slmMarangoniForce_H
#define slmMarangoniForce_H

#include "volFields.H"
#include "surfaceFields.H"

namespace Foam
{
namespace slmForces
{

class marangoniForce
{
    const volScalarField& alpha1_;
    const volScalarField& T_;
    scalar dSigmadT_;

public:

    marangoniForce
    (
        const volScalarField& alpha1,
        const volScalarField& T,
        const dictionary& flowDict
    );

    //- Cell force density (N/m^3) without the sharp-surface factor;
    //  nHat: unit interface normal (nullptr: from alpha1)
    tmp<volVectorField> force(const volVectorField* nHat) const;

    void report(Ostream& os) const;
};

} // End namespace slmForces
} // End namespace Foam

#endif
