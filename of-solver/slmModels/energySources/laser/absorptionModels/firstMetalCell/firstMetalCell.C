/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- firstMetalCell
\*---------------------------------------------------------------------------*/

#include "firstMetalCell.H"
#include "addToRunTimeSelectionTable.H"
#include "Ostream.H"

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(firstMetalCell, 0);
    addToRunTimeSelectionTable(absorptionModel, firstMetalCell, dictionary);
}
}


void Foam::absorptionModels::firstMetalCell::describe(Ostream& os) const
{
    os  << "surface absorption (first metal cell)";
}


// ************************************************************************* //
