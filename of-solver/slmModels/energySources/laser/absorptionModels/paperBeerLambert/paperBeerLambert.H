/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::absorptionModels::paperBeerLambert

Description
    Beer-Lambert attenuation of the paper's Eqs. 5-8 (physics.attenuation
    on): along the column the optical depth accumulates gamma(T) alpha' dz
    from the top; a cell absorbs exp(-tau1) - exp(-tau2) (Eq. 6), what is
    left below the column is exp(-tau). gamma(T) by Eq. 8 between T_l and
    T_LV. Entries of the laser dictionary:

        gamma1        1.44e4;     // attenuation below T_l, 1/m (Table 1's
                                  // 0.0144 read per micrometre; default)
        gamma2        auto;       // attenuation above T_LV, 1/m;
                                  // auto: (1 - exp(-4 gamma2 dL)) = 0.99
                                  // with dL the cell height (default)

SourceFiles
    paperBeerLambert.C

\*---------------------------------------------------------------------------*/

#ifndef paperBeerLambert_H
#define paperBeerLambert_H

#include "absorptionModel.H"
#include "slmMaterial.H"
#include <cmath>

namespace Foam
{
namespace absorptionModels
{

class paperBeerLambert
:
    public absorptionModel
{
    const slmMaterial& metal_;
    scalar gamma1_, gamma2_;
    bool gamma2Auto_;

public:

    TypeName("paperBeerLambert");

    paperBeerLambert(const dictionary& laserDict, const slmMaterial& metal);

    //- Eq. 8
    scalar gamma(scalar T, scalar dz) const;

    scalar depth(scalar T, scalar am, scalar dz) const override
    {
        return gamma(T, dz)*am*dz;
    }

    scalar absorbed(scalar a, scalar b) const override
    {
        return std::exp(-a) - std::exp(-b);
    }

    scalar remaining(scalar a) const override
    {
        return std::exp(-a);
    }

    void describe(Ostream& os) const override;
};

} // End namespace absorptionModels
} // End namespace Foam

#endif
