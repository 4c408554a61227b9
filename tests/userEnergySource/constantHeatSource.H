/*---------------------------------------------------------------------------*\
  slm-couple: an energy source outside slmModels (the example of a user term)

Class
    Foam::energySources::constantHeatSource

Description
    A total power P (W) spread over the metal in proportion to alpha':
    S = P alpha'/sum(V alpha'), explicit. Booked in the ledger as `sources`
    under its name. Built as its own library and selected by dictionary:

        // system/controlDict
        libs ("libconstantHeatSource.so");

        // constant/slmProperties
        energySources
        {
            heater { type constantHeatSource; power 0.5; }
        }

SourceFiles
    constantHeatSource.C

\*---------------------------------------------------------------------------*/

#ifndef constantHeatSource_H
#define constantHeatSource_H

#include "energySource.H"

namespace Foam
{
namespace energySources
{

class constantHeatSource
:
    public energySource
{
    scalar P_;
    volScalarField S_;

public:

    TypeName("constantHeatSource");

    constantHeatSource
    (
        const word& name,
        const dictionary& dict,
        const energyContext& ctx
    );

    void correct(const energyState& s) override;

    tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;

    void book(const volScalarField& T) override;
};

} // End namespace energySources
} // End namespace Foam

#endif
