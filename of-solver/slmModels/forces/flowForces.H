/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces

Class
    Foam::slmForces::flowForces

Description
    The momentum terms of Eq. 3 that a scene switches on (physics
    sub-dictionary of constant/slmProperties: buoyancy, surfaceTension,
    marangoni, recoil, darcy; the metal viscosity of Eq. 9 when the flow
    sub-dictionary has muSolidus). Only the switched-on terms are
    constructed; a term that is off is neither built nor assembled.

    Per outer corrector (after the VoF advection) correct() updates the
    curvature; faceForces() is then the sum of the face-normal force
    densities (surface tension, recoil, Marangoni, buoyancy -ghf snGrad(rho)),
    used alike by the momentum predictor and the pressure equation (balanced
    force); darcyCoeff() is the implicit Sp coefficient; viscous() the
    viscous term.

    The time step: capillaryDeltaT() = sqrt((rho1 + rho2) dx^3/(2 pi sigma))
    with dx the smallest distance between cell centres, and a floor minDeltaT
    (flow sub-dictionary, default 1e-12 s) that is counted in the log when it
    holds the time step up.

\*---------------------------------------------------------------------------*/

#ifndef slmFlowForces_H
#define slmFlowForces_H

#include "surfaceTensionForce.H"
#include "marangoniForce.H"
#include "recoilPressure.H"
#include "darcyDamping.H"
#include "metalViscosity.H"
#include "physicsSwitches.H"
#include "fvMatrices.H"
#include "autoPtr.H"

namespace Foam
{
namespace slmForces
{

class flowForces
{
    // Private data

        const fvMesh& mesh_;
        const volScalarField& alpha1_;
        const volScalarField& rho_;
        const dimensionedScalar rho1_;
        const dimensionedScalar rho2_;

        bool buoyancy_;

        autoPtr<surfaceTensionForce> surfaceTension_;
        autoPtr<marangoniForce> marangoni_;
        autoPtr<recoilPressure> recoil_;
        autoPtr<darcyDamping> darcy_;
        autoPtr<metalViscosity> viscosity_;

        //- Smallest distance between cell centres
        scalar dxMin_;

        scalar maxCapillaryCo_;
        scalar minDeltaT_;

        //- Steps whose time step was held up by the floor
        label nDeltaTFloored_;


public:

    flowForces
    (
        const physicsSwitches& physics,
        const dictionary& flowDict,
        const volScalarField& alpha1,
        const volScalarField& rho,
        const dimensionedScalar& rho1,
        const dimensionedScalar& rho2,
        const volScalarField* T,
        scalar sigmaTransport,
        scalar muLiquid,
        scalar muGas
    );


    // Member functions

        bool buoyancy() const { return buoyancy_; }
        bool anySurfaceForce() const
        {
            return surfaceTension_.valid() || recoil_.valid()
                || marangoni_.valid();
        }
        bool darcy() const { return darcy_.valid(); }
        bool variableViscosity() const { return viscosity_.valid(); }

        //- After the VoF advection: curvature and normal
        void correct();

        //- Sum of the face force densities (N/m^3, along the face normal)
        //  of the surface forces and buoyancy
        tmp<surfaceScalarField> faceForces(const surfaceScalarField& ghf) const;

        //- The implicit Darcy coefficient
        tmp<volScalarField> darcyCoeff() const;

        //- Mixture viscosity of Eq. 9
        tmp<volScalarField> mu() const;

        //- Largest stable time step of the capillary waves (GREAT: none)
        scalar capillaryDeltaT() const;

        scalar maxCapillaryCo() const { return maxCapillaryCo_; }

        //- The time step floor; limit(): the floored step, counted
        scalar minDeltaT() const { return minDeltaT_; }
        scalar limitDeltaT(scalar dt);
        label nDeltaTFloored() const { return nDeltaTFloored_; }

        const surfaceTensionForce* surfaceTension() const
        {
            return surfaceTension_.get();
        }
        const metalViscosity* viscosity() const { return viscosity_.get(); }

        //- Cells where sigma was floored (last evaluation, total)
        label nSigmaFloored() const;
        label nSigmaFlooredTotal() const;

        //- Interface cells that kept the smoothed curvature because their
        //  columns were not heights (curvature heightFunction), run total
        label nHeightFallbackTotal() const;

        //- Interface cells where the Marangoni stress was clipped with the
        //  floored sigma (cell evaluations summed over the run)
        label nMarangoniClippedTotal() const;

        void report(Ostream& os) const;
};

} // End namespace slmForces
} // End namespace Foam

#endif
