/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::momentumSources::marangoni

Description
    Thermocapillary (Marangoni) force of Eq. 3,
        dSigmadT (grad T - n (n . grad T)) |grad alpha1| 2 rho/(rho1 + rho2),
    a cell force along the interface, with n the unit normal of the
    surface-tension curvature (smoothed alpha1) or, without surface tension,
    of alpha1 itself. It enters the momentum equation as a face flux
    (interpolated to the faces like gravity), so the pressure equation sees it.

    Consistent with the floored sigma(T) of surfaceTension: where
    sigma(T) = sigma0 + dSigmadT (T - Tliquidus) reaches sigmaMin (T beyond
    the floor temperature Tf), sigma no longer varies with T, so its
    tangential gradient is zero. The force is therefore the tangential
    gradient of the floored sigma itself, dSigmadT grad_s(T clipped at Tf):
    without the clip the stress would keep pulling where the surface has
    (almost) no restoring tension. Interface cells beyond Tf are counted
    (log: marangoniClipped=, cell evaluations summed over the run). Without
    surface tension (constant or absent sigma) there is no floor and no clip.

    Entries (sub-dictionary flow of constant/slmProperties):
        dSigmadT    N/(m K)

\*---------------------------------------------------------------------------*/

#ifndef momentumSources_marangoni_H
#define momentumSources_marangoni_H

#include "momentumSource.H"

namespace Foam
{
namespace momentumSources
{

class marangoni
:
    public momentumSource
{
    //- The metal's free surface field alpha' (momentumSourceList)
    const volScalarField& alpha1_;

    //- The melt alone, alpha1
    const volScalarField& melt_;

    //- The void fraction when the particles are in the surface, or nullptr
    const volScalarField* eps_;
    const volScalarField& T_;
    scalar dSigmadT_;

    //- Floor temperature of sigma(T) (clip_ false: none)
    bool clip_;
    scalar Tf_;

    //- Interface cells beyond Tf in the last evaluation, and summed
    mutable label nClipped_;
    mutable label nClippedTotal_;

public:

    TypeName("marangoni");

    //- With surfaceTension in the list (built before), the stress follows
    //  its floored sigma(T) and takes its normal
    marangoni(const dictionary& flowDict, const momentumSourceList& sources);

    virtual bool surfaceForce() const
    {
        return true;
    }

    //- Cell force density (N/m^3) without the sharp-surface factor;
    //  nHat: unit interface normal (nullptr: from alpha1)
    tmp<volVectorField> force(const volVectorField* nHat) const;

    //- force() on the faces, along their normal, with the surface
    //  tension's normal when it is on
    virtual tmp<surfaceScalarField> faceForce() const;

    label nClipped() const { return nClipped_; }
    label nClippedTotal() const { return nClippedTotal_; }

    //- A run continued from a checkpoint counts on from its total
    void restoreClippedTotal(label n) { nClippedTotal_ = n; }

    virtual void report(Ostream& os) const;
};

} // End namespace momentumSources
} // End namespace Foam

#endif
