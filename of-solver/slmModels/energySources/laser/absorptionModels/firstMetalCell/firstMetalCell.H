/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::absorptionModels::firstMetalCell

Description
    Surface absorption (physics.attenuation off): the first metal along the
    column takes everything. The depth of a cell is its metal fraction
    alpha'; a cell absorbs min(c2, 1) - min(c1, 1) with c the accumulated
    alpha' (number of metal cells) from the top; 1 - min(c, 1) is left
    below. No entries.

SourceFiles
    firstMetalCell.C

\*---------------------------------------------------------------------------*/

#ifndef firstMetalCell_H
#define firstMetalCell_H

#include "absorptionModel.H"
#include "scalar.H"

namespace Foam
{
namespace absorptionModels
{

class firstMetalCell
:
    public absorptionModel
{
public:

    TypeName("firstMetalCell");

    firstMetalCell(const dictionary&, const slmMaterial&) {}

    scalar depth(scalar, scalar am, scalar) const override
    {
        return am;
    }

    scalar absorbed(scalar a, scalar b) const override
    {
        return min(b, scalar(1)) - min(a, scalar(1));
    }

    scalar remaining(scalar a) const override
    {
        return 1 - min(a, scalar(1));
    }

    void describe(Ostream& os) const override;
};

} // End namespace absorptionModels
} // End namespace Foam

#endif
