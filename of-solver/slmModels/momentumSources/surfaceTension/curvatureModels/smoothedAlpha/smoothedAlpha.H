/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: surface tension

Class
    Foam::curvatureModels::smoothedAlpha

Description
    The curvature K = -div(n) of the smoothed alpha1 as it is (curvature
    smoothedAlpha, the default).

    Entries (sub-dictionary flow of constant/slmProperties):
        curvatureWeighting  on: face curvature = interpolate(|grad a| K)/
                            interpolate(|grad a|), a the smoothed alpha1,
                            so cells off the interface (normals of a weak
                            gradient) do not dilute it (default on)

SourceFiles
    smoothedAlpha.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureModels_smoothedAlpha_H
#define curvatureModels_smoothedAlpha_H

#include "curvatureModel.H"
#include "Switch.H"

namespace Foam
{
namespace curvatureModels
{

class smoothedAlpha
:
    public curvatureModel
{
    //- Face curvature weighted by |grad a| (curvatureWeighting)
    Switch weighted_;

public:

    TypeName("smoothedAlpha");

    smoothedAlpha
    (
        const dictionary& flowDict,
        const fvMesh& mesh,
        const dimensionedScalar& deltaN
    );

    virtual void correct
    (
        const volScalarField& alpha1,
        const volVectorField& gradAlpha,
        volScalarField& K,
        surfaceScalarField& Kf
    );

    virtual void report(Ostream& os, label nSmooth) const;
};

} // End namespace curvatureModels
} // End namespace Foam

#endif

// ************************************************************************* //
