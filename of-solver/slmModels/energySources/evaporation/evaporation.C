/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- evaporation
\*---------------------------------------------------------------------------*/

#include "evaporation.H"
#include "fvm.H"
#include "slmThermo.H"
#include "physicoChemicalConstants.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(evaporation, 0);
    addToRunTimeSelectionTable(energySource, evaporation, dictionary);
}
}


Foam::energySources::evaporation::evaporation
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    surfaceLoss(name, dict, ctx),
    metal_(ctx.thermo.metal()),
    pAmbient_(boundedEntry(dict, "ambientPressure", 0, GREAT))
{}


Foam::scalar Foam::energySources::evaporation::q(scalar t) const
{
    const scalar Rgas = constant::physicoChemical::R.value();
    const scalar LM = metal_.Lv()*metal_.M();
    return 0.82*LM*pAmbient_/std::sqrt(2*constant::mathematical::pi*metal_.M()*Rgas*t)
        *std::exp(LM*(t - metal_.Tlv())/(Rgas*t*metal_.Tlv()));
}


Foam::scalar Foam::energySources::evaporation::dq(scalar t) const
{
    const scalar Rgas = constant::physicoChemical::R.value();
    const scalar LM = metal_.Lv()*metal_.M();
    return q(t)*(-0.5/t + LM/(Rgas*t*t));
}


Foam::tmp<Foam::fvScalarMatrix> Foam::energySources::evaporation::matrix
(
    const energyIterate& it
) const
{
    const volScalarField& Tk = it.Tk;
    volScalarField qk
    (
        IOobject("qEvap", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("q", dimPower/dimArea, 0)
    );
    volScalarField dqk
    (
        IOobject("dqEvap", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("dq", dimPower/dimArea/dimTemperature, 0)
    );
    forAll(qk, i)
    {
        qk[i] = q(Tk[i]);
        dqk[i] = max(dq(Tk[i]), 0);
    }
    return fvm::Sp(surf()*dqk, it.T) + surf()*(qk - dqk*Tk);
}


// ************************************************************************* //
