/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::evaporation

Description
    Evaporation cooling at the metal surface (Eq. 4, physics.evaporation):

        q = 0.82 Lv M p0/sqrt(2 pi M R T) exp(Lv M (T - T_LV)/(R T T_LV))

    linearised at T^k with the slope dq/dT clipped at 0 (implicit part
    only where it stabilises). Lv, M, T_LV of the metal. Entries of
    surfaceLosses:

        referenceTemperature    300;     // (read by every surface loss)
        ambientPressure         101000;  // p0, Pa (>= 0)

SourceFiles
    evaporation.C

\*---------------------------------------------------------------------------*/

#ifndef evaporation_H
#define evaporation_H

#include "surfaceLoss.H"

namespace Foam
{

class slmMaterial;

namespace energySources
{

class evaporation
:
    public surfaceLoss
{
    const slmMaterial& metal_;
    scalar pAmbient_;

    //- q(T), W/m^2, and its slope
    scalar q(scalar T) const;
    scalar dq(scalar T) const;

    scalar loss(scalar w, scalar T) const override
    {
        return w*q(T);
    }

public:

    TypeName("evaporation");

    evaporation(const word& name, const dictionary& dict, const energyContext& ctx);

    tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;
};

} // End namespace energySources
} // End namespace Foam

#endif
