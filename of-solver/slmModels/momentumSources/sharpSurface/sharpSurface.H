/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Description
    The sharp-surface factor of Eq. 3, 2 rho/(rho1 + rho2), which every
    surface force carries: it moves the force towards the dense phase and
    integrates to one across the interface, so the jump a force makes is
    unchanged.

\*---------------------------------------------------------------------------*/

#ifndef sharpSurface_H
#define sharpSurface_H

#include "volFields.H"
#include "surfaceFields.H"
#include "surfaceInterpolate.H"

namespace Foam
{

//- 2 rho/(rho1 + rho2) on the cells
inline tmp<volScalarField> sharpFactor
(
    const volScalarField& rho,
    const dimensionedScalar& rho1,
    const dimensionedScalar& rho2
)
{
    return 2.0*rho/(rho1 + rho2);
}

//- 2 rho_f/(rho1 + rho2) on the faces
inline tmp<surfaceScalarField> sharpFactorf
(
    const volScalarField& rho,
    const dimensionedScalar& rho1,
    const dimensionedScalar& rho2
)
{
    return 2.0*fvc::interpolate(rho)/(rho1 + rho2);
}

} // End namespace Foam

#endif
