/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- energySource
\*---------------------------------------------------------------------------*/

#include "energySource.H"

namespace Foam
{
    defineTypeNameAndDebug(energySource, 0);
    defineRunTimeSelectionTable(energySource, dictionary);
}


Foam::energySource::energySource
(
    const word& name,
    const dictionary&,
    const energyContext& ctx
)
:
    name_(name),
    ctx_(ctx),
    mesh_(ctx.mesh),
    power_(0)
{}


Foam::tmp<Foam::fvScalarMatrix> Foam::energySource::emptyMatrix
(
    const volScalarField& T
)
{
    return tmp<fvScalarMatrix>(new fvScalarMatrix(T, dimPower));
}


Foam::autoPtr<Foam::energySource> Foam::energySource::New
(
    const word& modelType,
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "unknown energy source type " << modelType << " for '" << name
            << "' in " << dict.name() << "; known types: "
            << dictionaryConstructorTablePtr_->sortedToc()
            << " (a type of your own: libs (\"libNAME.so\"); in controlDict)"
            << exit(FatalIOError);
    }
    Info<< "Energy source " << name << ": " << modelType << endl;
    return cstrIter()(name, dict, ctx);
}


// ************************************************************************* //
