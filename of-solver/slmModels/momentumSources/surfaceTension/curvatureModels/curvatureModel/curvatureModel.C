/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: curvature models, selection
\*---------------------------------------------------------------------------*/

#include "curvatureModel.H"

namespace Foam
{
    defineTypeNameAndDebug(curvatureModel, 0);
    defineRunTimeSelectionTable(curvatureModel, dictionary);
}


Foam::curvatureModel::curvatureModel
(
    const fvMesh& mesh,
    const dimensionedScalar& deltaN
)
:
    mesh_(mesh),
    deltaN_(deltaN)
{}


Foam::autoPtr<Foam::curvatureModel> Foam::curvatureModel::New
(
    const dictionary& flowDict,
    const fvMesh& mesh,
    const dimensionedScalar& deltaN
)
{
    const word type
    (
        flowDict.lookupOrDefault<word>("curvature", "smoothedAlpha")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(type);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(flowDict)
            << "curvature " << type << ": expected one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<curvatureModel>(cstrIter()(flowDict, mesh, deltaN));
}


// ************************************************************************* //
