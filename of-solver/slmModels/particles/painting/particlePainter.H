/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::particlePainter

Description
    Paints DEM particles (spheres) onto the mesh as the fluid void fraction
    eps (CFDEM convention: 1 in fluid, 0 inside a particle) and integrates
    the hydrodynamic load on each particle over its painted volume.

    Candidate cells of a particle come from a bounding-box query on a
    cell octree (as polyMesh::cellTree(), with the cells' bounding boxes
    cached), so painting costs O(cells near particles), not
    O(particles x cells).

    The solid fraction of a cell is exact 0 or 1 when its bounding box lies
    wholly outside or inside the sphere; otherwise it is sampled on
    nSample^3 points of the cell's bounding box (exact in the limit for
    axis-aligned hexahedra such as blockMesh boxes).

    Per particle it reports the cells whose centre is inside, the painted
    solid volume sum (1 - eps_p) V and the solid-volume-weighted mean
    temperature; the hydrodynamic force and torque are integrated by
    immersedBoundary over the same cells and solid fractions.

SourceFiles
    particlePainter.C

\*---------------------------------------------------------------------------*/

#ifndef particlePainter_H
#define particlePainter_H

#include <vector>

#include "slm_couple.h"

#include "fvMesh.H"
#include "volFields.H"
#include "treeBoundBoxList.H"
#include "DynamicList.H"
#include "autoPtr.H"
#include "indexedOctree.H"
#include "treeDataCell.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class particlePainter Declaration
\*---------------------------------------------------------------------------*/

class particlePainter
{
    // Private data

        //- The mesh
        const fvMesh& mesh_;

        //- The fluid void fraction field
        volScalarField& eps_;

        //- Sub-cell samples per direction in partly covered cells
        label nSample_;

        //- Cell bounding boxes (built on first use)
        mutable treeBoundBoxList cellBb_;

        //- Cell octree with the cells' bounding boxes cached (built on
        //  first use). polyMesh::cellTree() caches none: every box test of
        //  its findBox recomputed the cell's bounding box from its points,
        //  which was most of the painting's time on resolved beds
        mutable autoPtr<indexedOctree<treeDataCell>> tree_;

        //- Per cell: painted this step (marker for painted_, no hashing)
        boolList isPainted_;

        //- Per particle: its local cells and their solid fraction
        List<DynamicList<label>> cells_;
        List<DynamicList<scalar>> solid_;

        //- Per particle: local number of cells whose centre is inside
        labelList nCentre_;

        //- Local cells with eps < 1
        DynamicList<label> painted_;


    // Private Member Functions

        //- Cell bounding boxes
        const treeBoundBoxList& cellBb() const;

        //- Cell octree (bounding boxes cached)
        const indexedOctree<treeDataCell>& tree() const;

        //- Solid fraction of a box covered by a sphere
        scalar solidFraction
        (
            const treeBoundBox& bb,
            const point& centre,
            const scalar radius
        ) const;


public:

    // Constructors

        //- Construct for mesh and void fraction field
        particlePainter
        (
            const fvMesh& mesh,
            volScalarField& eps,
            const label nSample
        );


    // Member Functions

        //- Paint the particles (resets the previous painting)
        void paint(const std::vector<slm_particle>& particles);

        //- Remove particle pi from the painting (eps += its solid
        //  fraction, clipped to 1); it keeps no cells
        void unpaint(const label pi);

        //- Number of cells with eps < 1, summed over ranks
        label nPaintedCells() const;

        //- The painted void fraction (all particles), boundary values current
        const volScalarField& eps() const
        {
            return eps_;
        }

        //- Local cells of particle pi (painting order) and their solid
        //  fraction of that particle
        const DynamicList<label>& cells(const label pi) const
        {
            return cells_[pi];
        }
        const DynamicList<scalar>& solid(const label pi) const
        {
            return solid_[pi];
        }

        //- Per particle (same order), summed over ranks: cells whose centre
        //  is inside, solid volume, mean temperature (0 without T); force
        //  and torque are zero (immersedBoundary::averageLoad sets them)
        std::vector<slm_particle_force> loads
        (
            const std::vector<slm_particle>& particles,
            const volScalarField* T
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
