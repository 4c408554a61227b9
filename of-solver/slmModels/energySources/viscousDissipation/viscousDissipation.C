/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- viscousDissipation
\*---------------------------------------------------------------------------*/

#include "viscousDissipation.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(viscousDissipation, 0);
    addToRunTimeSelectionTable(energySource, viscousDissipation, dictionary);
}
}


Foam::energySources::viscousDissipation::viscousDissipation
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    energySource(name, dict, ctx)
{}


void Foam::energySources::viscousDissipation::correct(const energyState& s)
{
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const volTensorField gradU(fvc::grad(U));
    dissipation_.reset
    (
        new volScalarField("dissipation", s.mu()*(twoSymm(gradU) && gradU))
    );
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::energySources::viscousDissipation::matrix(const energyIterate& it) const
{
    tmp<fvScalarMatrix> tm(emptyMatrix(it.T));
    tm.ref() -= dissipation_();
    return tm;
}


void Foam::energySources::viscousDissipation::book(const volScalarField&)
{
    const scalarField& V = mesh_.V();
    power_ = gSum(V*dissipation_().primitiveField());
}


// ************************************************************************* //
