/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::convection

Description
    Convection loss at the metal surface (Eq. 4, physics.convection):
    q = h_c (T - T_ref), implicit (linear in T). Entries of surfaceLosses:

        referenceTemperature    300;    // T_ref, K
        convectionCoefficient   19;     // h_c, W/m^2/K (>= 0)

SourceFiles
    convection.C

\*---------------------------------------------------------------------------*/

#ifndef convection_H
#define convection_H

#include "surfaceLoss.H"

namespace Foam
{
namespace energySources
{

class convection
:
    public surfaceLoss
{
    scalar hConv_;

    scalar loss(scalar w, scalar T) const override
    {
        return w*hConv_*(T - TRef_);
    }

public:

    TypeName("convection");

    convection(const word& name, const dictionary& dict, const energyContext& ctx);

    tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;
};

} // End namespace energySources
} // End namespace Foam

#endif
