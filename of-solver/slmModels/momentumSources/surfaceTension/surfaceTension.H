/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::momentumSources::surfaceTension

Description
    CSF surface tension of Eq. 3, sigma K grad(alpha1) 2 rho/(rho1 + rho2),
    as a face force (balanced with the pressure gradient: the same snGrad of
    the sharp alpha1 that the pressure equation sees).

    The curvature K = -div(n) comes from a smoothed copy of alpha1
    (`curvatureSmoothing` passes of the cell -> face -> cell average). The
    isoAdvector alpha1 is sharp: its gradient direction is noisy wherever
    alpha1 departs from 0 or 1 by round-off, and the curvature of the sharp
    field drives spurious currents that grow (0 passes reproduces
    interfaceProperties' CSF of interIsoFoam, for comparison).

    sigma(T) = sigma + dSigmadT (T - Tliquidus) when a temperature field is
    given and dSigmadT is not zero; sigma is floored at sigmaMin (> 0) and
    the floored cells are counted in the log.

    Entries (sub-dictionary flow of constant/slmProperties):
        sigma               N/m (default: sigma of transportProperties)
        dSigmadT            N/(m K) (default 0)
        Tliquidus           K (needed with dSigmadT)
        sigmaMin            N/m (default 0.01 sigma)
        curvature           the curvature model (curvatureModels/):
                            smoothedAlpha (default) or heightFunction
                            (in the interface cells, where the heights are
                            valid; the smoothed curvature elsewhere, counted)
        curvatureSmoothing  passes (default 2)
        curvatureWeighting  smoothedAlpha's (default on)
        contactAngle        degrees: wetting on the particles
                            (contactAngle/particleContactAngle.H; default
                            the metal's in materialProperties, else none)

    With the particles in the free surface (momentumSourceList) the
    curvature and normal are those of alpha' = alpha1 + (1 - eps), and the
    normal is turned to the contact angle where melt, particle and gas meet;
    on the faces of those cells the curvature is the plain face
    interpolation of -div(n) (the columns of heightFunction are no heights
    there).

\*---------------------------------------------------------------------------*/

#ifndef momentumSources_surfaceTension_H
#define momentumSources_surfaceTension_H

#include "momentumSource.H"
#include "curvatureModel.H"
#include "particleContactAngle.H"

namespace Foam
{
namespace momentumSources
{

class surfaceTension
:
    public momentumSource
{
    // Private data

        //- The metal's free surface field: alpha' = alpha1 + (1 - eps) with
        //  the particles in it, else alpha1 (momentumSourceList)
        const volScalarField& alpha1_;

        //- The melt alone, alpha1, and the void fraction (or nullptr): the
        //  contact angle's
        const volScalarField& melt_;
        const volScalarField* eps_;

        //- The particles' wetting is in alpha1_ (ghost-extended melt)
        bool ghostSurface_;

        //- Wetting on the particles (contactAngle), or null
        autoPtr<particleContactAngle> contact_;

        //- Temperature, or nullptr for a constant sigma
        const volScalarField* T_;

        scalar sigma0_;
        scalar dSigmadT_;
        scalar Tl_;
        scalar sigmaMin_;
        label nSmooth_;

        //- Stabilisation of the unit normal, 1e-8/(average cell size)
        dimensionedScalar deltaN_;

        //- Curvature (1/m), from the smoothed alpha1
        volScalarField K_;

        //- Curvature on the faces, where the force acts
        surfaceScalarField Kf_;

        //- Unit normal from the smoothed alpha1 (towards the metal)
        volVectorField nHat_;

        //- The curvature model (curvature smoothedAlpha | heightFunction)
        autoPtr<curvatureModel> curvature_;

        //- Cells where sigma was floored in the last correct()
        label nFloored_;
        label nFlooredTotal_;


public:

    TypeName("surfaceTension");

    // Constructors

        surfaceTension
        (
            const dictionary& flowDict,
            const momentumSourceList& sources
        );


    // Member functions

        virtual bool surfaceForce() const
        {
            return true;
        }

        //- Curvature and normal from the current alpha1 (once per outer
        //  corrector, after the VoF advection)
        virtual void correct();

        //- Face force density (N/m^3 along the face normal), without the
        //  sharp-surface factor
        virtual tmp<surfaceScalarField> faceForce() const;

        //- Surface tension coefficient on the cells
        tmp<volScalarField> sigma() const;

        //- Largest sigma in the domain (for the capillary time step)
        scalar sigmaMax() const;

        //- The temperature at which sigma(T) reaches sigmaMin (beyond it
        //  sigma is floored and does not vary with T); false for a constant
        //  sigma
        bool floorTemperature(scalar& Tf) const;

        const volScalarField& K() const { return K_; }
        const volVectorField& nHat() const { return nHat_; }

        const curvatureModel& curvature() const { return curvature_(); }

        //- The default capillary time step limit, the curvature model's
        scalar maxCapillaryCoDefault() const
        {
            return curvature_->maxCapillaryCoDefault();
        }

        const particleContactAngle* contactAngle() const
        {
            return contact_.get();
        }

        label nFloored() const { return nFloored_; }
        label nFlooredTotal() const { return nFlooredTotal_; }

        //- A run continued from a checkpoint counts on from its total
        void restoreFlooredTotal(label n) { nFlooredTotal_ = n; }

        virtual void report(Ostream& os) const;
};

} // End namespace momentumSources
} // End namespace Foam

#endif
