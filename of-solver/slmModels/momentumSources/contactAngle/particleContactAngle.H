/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::particleContactAngle

Description
    Wetting where melt, particle and gas meet: the contact angle theta
    (through the melt) imposed on the interface normal at the particles'
    painted surface, the way OpenFOAM's alphaContactAngleTwoPhase patches
    impose it at walls (interfaceProperties::correctContactAngle, v1912):
    the normal is turned, in the plane of the wall normal and the uncorrected
    interface normal, to make the angle theta with the wall normal. Here the
    "wall" is the painted surface of a particle: its normal n_s (into the
    particle) is the direction of grad(1 - eps), and the interface's
    direction along the surface, t, is the tangential part of grad(alpha1)
    (towards the melt), so that
        n = cos(theta) n_s + sin(theta) t
    (the form of Sun & Sakai 2016, Phys. Rev. E 94, 063301, for a VoF
    interface on an immersed solid). theta = 0: a melt film on the particle;
    90 deg: the melt surface meets the particle at right angles.

    The corrected cells ("contact cells"): melt present (alpha1 > tol), gas
    present (alpha1 + (1 - eps) < 1 - tol), a particle surface through or
    next to the cell (|grad(1 - eps)| dx > tol). The faces of a contact cell
    carry the corrected normal, so the curvature -div(n) of surfaceTension
    sees the angle as interfaceProperties' does through its wall faces.

    Entry (sub-dictionary flow of constant/slmProperties):
        contactAngle    degrees, 0..180 (default: the metal's contactAngle
                        in constant/materialProperties; without either, no
                        correction)
        contactAngleTol the tol above (default 0.01)

SourceFiles
    particleContactAngle.C

\*---------------------------------------------------------------------------*/

#ifndef particleContactAngle_H
#define particleContactAngle_H

#include "volFields.H"
#include "surfaceFields.H"
#include "autoPtr.H"

namespace Foam
{

class particleContactAngle
{
    // Private data

        //- Contact angle, radians
        scalar theta_;

        scalar tol_;

        //- Where the angle came from (for the log)
        word source_;

        //- Contact cells in the last correct() (summed over ranks)
        label nCells_;


public:

    particleContactAngle(scalar thetaDeg, scalar tol, const word& source);

    //- The model the flow dictionary (or the metal's material) asks for,
    //  or null when neither has a contactAngle
    static autoPtr<particleContactAngle> New
    (
        const dictionary& flowDict,
        const fvMesh& mesh
    );

    scalar thetaDeg() const;

    //- Where the angle came from (the entry)
    const word& source() const { return source_; }

    //- Turn the cell normals nCell (unit) in the contact cells and set the
    //  face normals nFace of those cells' faces from them. eps: the void
    //  fraction, alpha1: the melt. Returns the faces changed (a marker per
    //  face, for the face curvature)
    boolList correct
    (
        const volScalarField& alpha1,
        const volScalarField& eps,
        volVectorField& nCell,
        surfaceVectorField& nFace
    );

    label nCells() const { return nCells_; }

    void report(Ostream& os) const;
};

} // End namespace Foam

#endif
