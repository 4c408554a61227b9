/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::radiation

Description
    Radiation loss at the metal surface (Eq. 4, physics.radiation):
    q = emissivity sigma (T^4 - T_ref^4), linearised at T^k:
    4 e sigma T^k^3 T implicit, e sigma (3 T^k^4 + T_ref^4) explicit.
    Entries of surfaceLosses:

        referenceTemperature    300;    // T_ref, K
        emissivity              0.4;    // in [0, 1]

SourceFiles
    radiation.C

\*---------------------------------------------------------------------------*/

#ifndef radiation_H
#define radiation_H

#include "surfaceLoss.H"

namespace Foam
{
namespace energySources
{

class radiation
:
    public surfaceLoss
{
    scalar emissivity_;

    scalar loss(scalar w, scalar T) const override;

public:

    TypeName("radiation");

    radiation(const word& name, const dictionary& dict, const energyContext& ctx);

    tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;
};

} // End namespace energySources
} // End namespace Foam

#endif
