/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: height-function curvature
\*---------------------------------------------------------------------------*/

#include "heightFunction.H"
#include "fvc.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace curvatureModels
{
    defineTypeNameAndDebug(heightFunction, 0);
    addToRunTimeSelectionTable(curvatureModel, heightFunction, dictionary);
}
}


namespace
{
    // The columns stop at processor boundaries: near one the cells fall
    // back to the smoothed curvature, and that mix drove the spurious
    // currents of the 3D static drop from 2.5e-3 m/s (serial) to 10-24 m/s
    // on 2-3 ranks (docs/flow.md)
    const Foam::fvMesh& serialOnly
    (
        const Foam::dictionary& dict,
        const Foam::fvMesh& mesh
    )
    {
        if (Foam::Pstream::parRun())
        {
            FatalIOErrorInFunction(dict)
                << "curvature heightFunction needs a serial run: its columns"
                << " do not cross processor boundaries yet. Use curvature"
                << " smoothedAlpha in parallel" << Foam::exit(Foam::FatalIOError);
        }
        return mesh;
    }
}


Foam::curvatureModels::heightFunction::heightFunction
(
    const dictionary& dict,
    const fvMesh& mesh,
    const dimensionedScalar& deltaN
)
:
    curvatureModel(mesh, deltaN),
    heights_(serialOnly(dict, mesh))
{}


void Foam::curvatureModels::heightFunction::correct
(
    const volScalarField& alpha1,
    const volVectorField& gradAlpha,
    volScalarField& K,
    surfaceScalarField& Kf
)
{
    // Interface cells: mixed, or a face away from the other phase (an
    // isoAdvector surface can sit on a face between 0 and 1)
    const scalarField& a = alpha1.primitiveField();
    scalarField mask(a.size(), 0);
    forAll(a, i)
    {
        if (a[i] > 1e-8 && a[i] < 1 - 1e-8) mask[i] = 1;
    }
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    forAll(nei, f)
    {
        if ((a[own[f]] > 0.5) != (a[nei[f]] > 0.5))
        {
            mask[own[f]] = 1;
            mask[nei[f]] = 1;
        }
    }
    heights_.correct(alpha1, gradAlpha, mask, K);

    // Only the interface cells carry the face curvature: the smoothed
    // curvature of the cells off it would dilute the heights'
    volScalarField w(mag(gradAlpha));
    w.primitiveFieldRef() *= mask;
    w.correctBoundaryConditions();
    Kf = fvc::interpolate(w*K)/(fvc::interpolate(w) + deltaN_);
}


void Foam::curvatureModels::heightFunction::report
(
    Ostream& os,
    label nSmooth
) const
{
    os  << "from height functions (the smoothed one where a column is not a"
        << " height, counted), from alpha1 smoothed " << nSmooth << " times"
        << ", face curvature weighted by |grad alpha|";
}


// ************************************************************************* //
