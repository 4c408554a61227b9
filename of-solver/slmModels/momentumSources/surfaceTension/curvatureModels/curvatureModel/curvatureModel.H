/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: surface tension

Class
    Foam::curvatureModel

Description
    How surfaceTension turns the smoothed curvature into the face curvature
    it applies, selected by the `curvature` entry of the flow sub-dictionary
    of constant/slmProperties:
        smoothedAlpha   (default) K = -div(n) of the smoothed alpha1
        heightFunction  height functions in the interface cells

    correct() gets the curvature -div(n) of the smoothed alpha1 on the
    cells, K, and the gradient of the smoothed alpha1; it may overwrite K
    and sets the face curvature Kf.

SourceFiles
    curvatureModel.C

\*---------------------------------------------------------------------------*/

#ifndef curvatureModel_H
#define curvatureModel_H

#include "volFields.H"
#include "surfaceFields.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class curvatureModel
{
protected:

        const fvMesh& mesh_;

        //- Stabilisation of |grad a| (1/m), as the surface tension's normal
        const dimensionedScalar deltaN_;


public:

    //- Runtime type information
    TypeName("curvatureModel");


    declareRunTimeSelectionTable
    (
        autoPtr,
        curvatureModel,
        dictionary,
        (
            const dictionary& flowDict,
            const fvMesh& mesh,
            const dimensionedScalar& deltaN
        ),
        (flowDict, mesh, deltaN)
    );


    // Constructors

        curvatureModel(const fvMesh& mesh, const dimensionedScalar& deltaN);

        //- The model named by the `curvature` entry (default smoothedAlpha)
        static autoPtr<curvatureModel> New
        (
            const dictionary& flowDict,
            const fvMesh& mesh,
            const dimensionedScalar& deltaN
        );


    virtual ~curvatureModel() = default;


    // Member Functions

        //- K: in -div(n) of the smoothed alpha1, out the cell curvature;
        //  Kf: the face curvature
        virtual void correct
        (
            const volScalarField& alpha1,
            const volVectorField& gradAlpha,
            volScalarField& K,
            surfaceScalarField& Kf
        ) = 0;

        //- The default capillary time step limit (x Brackbill's)
        virtual scalar maxCapillaryCoDefault() const
        {
            return 1;
        }

        //- Interface cells that kept the smoothed curvature, run total
        virtual label nFallbackTotal() const
        {
            return 0;
        }

        //- The start-up log's words for the curvature; nSmooth: the passes
        //  of the smoothing
        virtual void report(Ostream& os, label nSmooth) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
