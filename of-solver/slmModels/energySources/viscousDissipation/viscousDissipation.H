/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::viscousDissipation

Description
    Viscous dissipation mu (grad u + grad u^T) : grad u (Eq. 4,
    physics.viscousDissipation), explicit at u^n with the momentum
    equation's viscosity (energyState::mu). Booked as dissipation. No
    entries.

SourceFiles
    viscousDissipation.C

\*---------------------------------------------------------------------------*/

#ifndef viscousDissipation_H
#define viscousDissipation_H

#include "energySource.H"

namespace Foam
{
namespace energySources
{

class viscousDissipation
:
    public energySource
{
    autoPtr<volScalarField> dissipation_;

public:

    TypeName("viscousDissipation");

    viscousDissipation
    (
        const word& name,
        const dictionary& dict,
        const energyContext& ctx
    );

    energyLedger::account ledgerAccount() const override
    {
        return energyLedger::dissipation;
    }

    void correct(const energyState& s) override;

    tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;

    void book(const volScalarField&) override;
};

} // End namespace energySources
} // End namespace Foam

#endif
