/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: surface tension

Class
    Foam::curvatureModels::heightFunctionCurvature

Description
    Interface curvature from height functions (Cummins, Francois and Kothe
    2005, Comput. Struct. 83; Popinet 2009, J. Comput. Phys. 228) on meshes
    whose cells are aligned with the coordinate axes (blockMesh boxes,
    graded or not).

    In each interface cell the column direction d is the largest component
    of the normal; the heights H = sum of alpha1 dx_d along d (each way to
    the first cell of the phase that belongs on that side, at most 5 cells,
    the rest of the 11 cells counted as that phase) are taken in the 3 x 3
    columns around it, and
        K = -[H_xx (1 + H_y^2) + H_yy (1 + H_x^2) - 2 H_xy H_x H_y]
            /(1 + H_x^2 + H_y^2)^(3/2)
    (the sign does not depend on which side of the surface the metal is:
    K = 2/R for a metal drop, as -div(n) gives with n towards the metal).
    Unlike the curvature of a smoothed alpha it converges with the mesh
    (second order for a smooth surface).

    Serial runs only (heightFunction.H refuses it in parallel: the
    columns do not cross processor boundaries yet).

    Symmetry planes and empty patches mirror the columns (a 2D case gives
    the in-plane curvature). A column that leaves the processor, ends at a
    wall or other patch, or does not run from full to empty (the surface
    is not a height there) is not used: the cell tries the normal's second
    largest component, then takes the mean of its face neighbours' heights
    curvatures; with none it keeps the caller's curvature (the smoothed
    one) and is counted as a fallback.

\*---------------------------------------------------------------------------*/

#ifndef slmHeightFunctionCurvature_H
#define slmHeightFunctionCurvature_H

#include "volFields.H"
#include "FixedList.H"

namespace Foam
{
namespace curvatureModels
{

class heightFunctionCurvature
{
    // Private data

        const fvMesh& mesh_;

        //- Across the face of each cell in direction 2 a + (0 for +, 1 for -):
        //  the cell, MIRROR (symmetry / empty) or NONE
        List<FixedList<label, 6>> nbr_;

        //- Extent of each cell along x, y, z
        vectorField extent_;

        label nLast_;
        label nFallbackLast_;
        label nFallbackTotal_;

        //- Cells a column reaches each way from its centre
        static const label maxReach_ = 5;

        //- A cell within this of 0 or 1 ends a column: a cell grazed by
        //  the surface far from the column's crossing holds 0.995 or so,
        //  and taking it as full moves the height by under 0.01 cells
        static constexpr scalar phaseTol_ = 0.01;

        static const label MIRROR = -1;
        static const label NONE = -2;


    // Private Member Functions

        //- The cell one step from celli along axis (sign +-1); at a mirror
        //  the cell itself, with sign turned for the next step; -1 where
        //  the step leaves what this processor holds
        label step(label celli, label axis, label& sign) const;

        //- The cell k (-1, 0, 1) steps from celli along axis (-1 stays)
        label offset(label celli, label axis, label k) const;

        //- Height of the column around celli along d; false where it does
        //  not run from full to empty within reach
        bool height
        (
            const scalarField& a,
            label celli,
            label d,
            bool metalBelow,
            scalar& H
        ) const;


        //- Curvature from the 3 x 3 columns along d around celli; false
        //  where a column is not a height
        bool curvatureAlong
        (
            const scalarField& a,
            label celli,
            label d,
            bool metalBelow,
            scalar& K
        ) const;


public:

    explicit heightFunctionCurvature(const fvMesh& mesh);

    //- Overwrite K in the interface cells (mask > 0) where the heights are
    //  valid; the others keep their K and are counted
    void correct
    (
        const volScalarField& alpha1,
        const volVectorField& gradAlpha,
        const scalarField& mask,
        volScalarField& K
    );

    //- Interface cells of the last correct() (all processors)
    label nCells() const { return nLast_; }

    //- Of them, those that kept the fallback curvature
    label nFallback() const { return nFallbackLast_; }
    label nFallbackTotal() const { return nFallbackTotal_; }
};

} // End namespace curvatureModels
} // End namespace Foam

#endif
