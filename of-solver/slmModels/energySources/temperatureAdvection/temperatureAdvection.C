/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- temperatureAdvection
\*---------------------------------------------------------------------------*/

#include "temperatureAdvection.H"
#include "fvm.H"
#include "fvc.H"
#include "upwind.H"
#include "slmThermo.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(temperatureAdvection, 0);
    addToRunTimeSelectionTable(energySource, temperatureAdvection, dictionary);
}
}


Foam::energySources::temperatureAdvection::temperatureAdvection
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    energySource(name, dict, ctx),
    alphaMetal_(nullptr)
{}


Foam::tmp<Foam::surfaceScalarField>
Foam::energySources::temperatureAdvection::phiC(const volScalarField& cEff) const
{
    const surfaceScalarField& phi = mesh_.lookupObject<surfaceScalarField>("phi");
    return tmp<surfaceScalarField>
    (
        new surfaceScalarField
        (
            "phiC",
            upwind<scalar>(mesh_, phi).interpolate(cEff)*phi
        )
    );
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::energySources::temperatureAdvection::matrix(const energyIterate& it) const
{
    const surfaceScalarField pc(phiC(it.cEff));
    return fvm::div(pc, it.T, "div(phiC,T)") - fvm::Sp(fvc::div(pc), it.T);
}


void Foam::energySources::temperatureAdvection::book(const volScalarField& T)
{
    // at the converged T (the term's integral, with cEff at T)
    const volScalarField cEffn(ctx_.thermo.cEff(T, *alphaMetal_));
    const surfaceScalarField pc(phiC(cEffn));
    const scalarField& V = mesh_.V();
    power_ = -gSum
    (
        V*(fvc::div(pc, T, "div(phiC,T)") - fvc::div(pc)*T)().primitiveField()
    );
}


// ************************************************************************* //
