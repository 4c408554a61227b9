/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: curvature of the smoothed alpha1
\*---------------------------------------------------------------------------*/

#include "smoothedAlpha.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace curvatureModels
{
    defineTypeNameAndDebug(smoothedAlpha, 0);
    addToRunTimeSelectionTable(curvatureModel, smoothedAlpha, dictionary);
}
}


Foam::curvatureModels::smoothedAlpha::smoothedAlpha
(
    const dictionary& dict,
    const fvMesh& mesh,
    const dimensionedScalar& deltaN
)
:
    curvatureModel(mesh, deltaN),
    weighted_(dict.lookupOrDefault<Switch>("curvatureWeighting", true))
{}


void Foam::curvatureModels::smoothedAlpha::correct
(
    const volScalarField&,
    const volVectorField& gradAlpha,
    volScalarField& K,
    surfaceScalarField& Kf
)
{
    if (weighted_)
    {
        // |grad a| in 1/m: the stabilisation deltaN_ has the same unit
        const volScalarField w(mag(gradAlpha));
        Kf = fvc::interpolate(w*K)/(fvc::interpolate(w) + deltaN_);
    }
    else
    {
        Kf = fvc::interpolate(K);
    }
}


void Foam::curvatureModels::smoothedAlpha::report
(
    Ostream& os,
    label nSmooth
) const
{
    os  << "from alpha1 smoothed " << nSmooth << " times"
        << (weighted_ ? ", face curvature weighted by |grad alpha|" : "");
}


// ************************************************************************* //
