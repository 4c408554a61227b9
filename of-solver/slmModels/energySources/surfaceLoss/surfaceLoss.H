/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::surfaceLoss

Description
    The common part of the losses at the metal surface (Eq. 4): a flux q(T)
    (W/m^2) times the metal-surface density of energyState (1/m) leaves
    the domain. Reads `referenceTemperature` (K) of its dictionary (for the
    switched terms: surfaceLosses of constant/slmProperties). Booked as
    losses; the power is sum q(T) V surfaceDensity at the converged T.

SourceFiles
    surfaceLoss.C

\*---------------------------------------------------------------------------*/

#ifndef surfaceLoss_H
#define surfaceLoss_H

#include "energySource.H"

namespace Foam
{
namespace energySources
{

class surfaceLoss
:
    public energySource
{
protected:

    scalar TRef_;
    const volScalarField* surf_;

    //- An entry >= 0 (or in [lo, hi]) of dict, else FatalIOError
    static scalar boundedEntry
    (
        const dictionary& dict,
        const word& key,
        scalar lo,
        scalar hi
    );

    //- The power (W) leaving a metal surface of area w (m^2) at T
    virtual scalar loss(scalar w, scalar T) const = 0;

    const volScalarField& surf() const { return *surf_; }

public:

    surfaceLoss
    (
        const word& name,
        const dictionary& dict,
        const energyContext& ctx
    );

    energyLedger::account ledgerAccount() const override
    {
        return energyLedger::losses;
    }

    bool needsSurfaceDensity() const override { return true; }

    void correct(const energyState& s) override
    {
        surf_ = s.surfaceDensity;
    }

    void book(const volScalarField& T) override;
};

} // End namespace energySources
} // End namespace Foam

#endif
