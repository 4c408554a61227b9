/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: base class and selection
\*---------------------------------------------------------------------------*/

#include "momentumSource.H"
#include "momentumSourceList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(momentumSource, 0);
    defineRunTimeSelectionTable(momentumSource, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::momentumSource::momentumSource
(
    const dictionary& flowDict,
    const momentumSourceList& sources
)
:
    dict_(flowDict),
    sources_(sources)
{}


// * * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::momentumSource> Foam::momentumSource::New
(
    const word& type,
    const dictionary& flowDict,
    const momentumSourceList& sources
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(flowDict)
            << "Unknown momentum source " << type << nl << nl
            << "Valid momentum sources :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<momentumSource>(cstrIter()(flowDict, sources));
}


bool Foam::momentumSource::registered(const word& type)
{
    return
        dictionaryConstructorTablePtr_
     && dictionaryConstructorTablePtr_->found(type);
}


// * * * * * * * * * * * * * Protected Member Functions * * * * * * * * * * * //

const Foam::volScalarField& Foam::momentumSource::needT() const
{
    return sources_.T(type());
}


// ************************************************************************* //
