/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- convection
\*---------------------------------------------------------------------------*/

#include "convection.H"
#include "fvm.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(convection, 0);
    addToRunTimeSelectionTable(energySource, convection, dictionary);
}
}


Foam::energySources::convection::convection
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    surfaceLoss(name, dict, ctx),
    hConv_(boundedEntry(dict, "convectionCoefficient", 0, GREAT))
{}


Foam::tmp<Foam::fvScalarMatrix> Foam::energySources::convection::matrix
(
    const energyIterate& it
) const
{
    const dimensionedScalar hConvD("hc", dimPower/dimArea/dimTemperature, hConv_);
    const dimensionedScalar TRefD("TRef", dimTemperature, TRef_);
    return fvm::Sp(hConvD*surf(), it.T) - hConvD*TRefD*surf();
}


// ************************************************************************* //
