/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: surface tension

Class
    Foam::curvatureModels::heightFunction

Description
    Height-function curvature (heightFunctionCurvature.H) in the interface
    cells, where the heights are valid; the smoothed curvature elsewhere,
    counted (curvature heightFunction). The face curvature is carried by the
    interface cells only, weighted by |grad a|.

    Serial runs only: the columns do not cross processor boundaries yet.

SourceFiles
    heightFunction.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureModels_heightFunction_H
#define curvatureModels_heightFunction_H

#include "curvatureModel.H"
#include "heightFunctionCurvature.H"

namespace Foam
{
namespace curvatureModels
{

class heightFunction
:
    public curvatureModel
{
    heightFunctionCurvature heights_;

public:

    TypeName("heightFunction");

    heightFunction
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

    //- The height-function curvature answers a grid-scale wrinkle at its
    //  full strength (the smoothed one filters it): at 1 x the Brackbill
    //  limit the 3D static drop's wrinkles grew (spurious |u| 1-5 m/s), at
    //  0.7 or less they decay (docs/flow.md)
    virtual scalar maxCapillaryCoDefault() const
    {
        return 0.5;
    }

    virtual label nFallbackTotal() const
    {
        return heights_.nFallbackTotal();
    }

    virtual void report(Ostream& os, label nSmooth) const;
};

} // End namespace curvatureModels
} // End namespace Foam

#endif

// ************************************************************************* //
