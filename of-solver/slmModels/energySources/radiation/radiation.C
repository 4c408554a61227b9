/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- radiation
\*---------------------------------------------------------------------------*/

#include "radiation.H"
#include "fvm.H"
#include "physicoChemicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(radiation, 0);
    addToRunTimeSelectionTable(energySource, radiation, dictionary);
}
}


Foam::energySources::radiation::radiation
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    surfaceLoss(name, dict, ctx),
    emissivity_(boundedEntry(dict, "emissivity", 0, 1))
{}


Foam::scalar Foam::energySources::radiation::loss(scalar w, scalar T) const
{
    const scalar sigmaSB = constant::physicoChemical::sigma.value();
    return w*emissivity_*sigmaSB*(pow4(T) - pow4(TRef_));
}


Foam::tmp<Foam::fvScalarMatrix> Foam::energySources::radiation::matrix
(
    const energyIterate& it
) const
{
    const dimensionedScalar sigmaSBD(constant::physicoChemical::sigma);
    const dimensionedScalar TRefD("TRef", dimTemperature, TRef_);
    const volScalarField Tk3(pow3(it.Tk));
    return
        fvm::Sp(4*emissivity_*sigmaSBD*surf()*Tk3, it.T)
      - emissivity_*sigmaSBD*surf()*(3*Tk3*it.Tk + pow4(TRefD));
}


// ************************************************************************* //
