/*---------------------------------------------------------------------------*\
  slm-couple: slmModels/particles/particleLoad/closedSurfaceBalance

Description
    The momentum balance of the closed melt-ghost surface (particleSurfaceLoad
    complement; docs/contact.md, "What pushes the particle").

    The fluid gets the surface forces of the open melt surface, the particles
    the rest of the closed melt-ghost surface, so that the two together get
    the closed surface's net force. That is zero analytically (the integral
    of kappa n over a closed surface), but not discretely: the curvature of
    the ghost-extended metal kinks at the contact line, and the sum over the
    faces of the CSF's sharp factor x sigma x kappa x snGrad(alpha) is then
    a few per cent of its parts (melt-wets-particle: +3e-6 to +3e-5 N against
    8e-5 N). That residual is a force on fluid + particles whose reaction is
    nowhere: a spurious push.

    This takes it off the particles that close the surface: per connected
    closed surface (cells joined by faces that carry a closed-surface force,
    and the painted cells of a particle, joined), its discrete net force is
    removed from the rest booked on the particles on it, in proportion to
    the size of their own rest, as a uniform density over each particle's
    painted solid volume (no torque about its centre). A closed surface with
    no particle on it (a free drop) is the fluid's own and is left as it is;
    so is one that reaches the domain's boundary (a pool meeting the walls:
    the walls close it, and their share of its net force is not the
    particles').
    On a decomposed mesh each rank balances the pieces it holds (the
    connection is not carried across processor faces).

    A surface reaches a wall where a cell at the wall holds more melt than
    particleSurfaceBalanceWisp: the wisps of melt (1e-6-1e-4) that
    isoAdvector leaves in the gas would otherwise open a drop's surface at
    a wall they drift to (their force stays in the net of the surface they
    touch).

    Entries (flow sub-dictionary of constant/slmProperties):
        particleSurfaceBalance     yes;   // default yes (with complement)
        particleSurfaceBalanceWisp 1e-3;  // default; a melt fraction in [0, 1)

\*---------------------------------------------------------------------------*/

#ifndef closedSurfaceBalance_H
#define closedSurfaceBalance_H

#include <vector>

#include "slm_couple.h"
#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "Switch.H"
#include "particlePainter.H"

namespace Foam
{

class closedSurfaceBalance
{
    // Private data

        Switch active_;

        //- A cell at a wall opens its surface only with more melt than this
        scalar wispTol_;

        //- The net force removed in the last correct() (all surfaces)
        vector removed_;

        //- How many closed surfaces had particles on them in the last call
        label nSurfaces_;

public:

    //- Reads particleSurfaceBalance from the flow sub-dictionary
    explicit closedSurfaceBalance(const dictionary& flowDict);

    bool active() const
    {
        return active_;
    }

    //- Remove the closed surfaces' net force from the particles' rest.
    //  alpha1: the melt fraction (a wall cell with less is a wisp);
    //  fluidFaces: the surface face forces the fluid gets (N/m^3, as
    //  faceForces); restFaces: the rest the particles get (face form);
    //  rest: its cell density in the painted cells (addFullWeight's output,
    //  booked as V x solid fraction x rest), corrected here
    void correct
    (
        const volScalarField& alpha1,
        const surfaceScalarField& fluidFaces,
        const surfaceScalarField& restFaces,
        const particlePainter& painter,
        const label nParticles,
        volVectorField& rest
    );

    const vector& removed() const
    {
        return removed_;
    }

    label nSurfaces() const
    {
        return nSurfaces_;
    }
};

} // End namespace Foam

#endif
