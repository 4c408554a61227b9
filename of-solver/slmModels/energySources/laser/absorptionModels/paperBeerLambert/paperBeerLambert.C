/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- paperBeerLambert
\*---------------------------------------------------------------------------*/

#include "paperBeerLambert.H"
#include "addToRunTimeSelectionTable.H"
#include "token.H"
#include "ITstream.H"

namespace Foam
{
namespace absorptionModels
{
    defineTypeNameAndDebug(paperBeerLambert, 0);
    addToRunTimeSelectionTable(absorptionModel, paperBeerLambert, dictionary);
}
}


Foam::absorptionModels::paperBeerLambert::paperBeerLambert
(
    const dictionary& dict,
    const slmMaterial& metal
)
:
    metal_(metal),
    gamma1_(dict.lookupOrDefault<scalar>("gamma1", 1.44e4)),
    gamma2_(0),
    gamma2Auto_(true)
{
    if (!(gamma1_ > 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'gamma1' of " << dict.name() << " must be > 0, not "
            << gamma1_ << exit(FatalIOError);
    }
    if (dict.found("gamma2"))
    {
        ITstream& is = dict.lookup("gamma2");
        const token t(is);
        if (t.isNumber())
        {
            gamma2Auto_ = false;
            gamma2_ = dict.get<scalar>("gamma2");
            if (!(gamma2_ > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'gamma2' of " << dict.name()
                    << " must be > 0, not " << gamma2_ << exit(FatalIOError);
            }
        }
        else if (!(t.isWord() && t.wordToken() == "auto"))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'gamma2' of " << dict.name()
                << " must be a number (1/m) or auto" << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::absorptionModels::paperBeerLambert::gamma
(
    scalar T,
    scalar dz
) const
{
    const scalar g2 = gamma2Auto_ ? std::log(100.0)/(4*dz) : gamma2_;
    const scalar Tl = metal_.Tl(), Tlv = metal_.Tlv();
    return gamma1_
      + 0.5*(g2 - gamma1_)*(1 + std::erf(4/(Tlv - Tl)*(T - 0.5*(Tlv + Tl))));
}


void Foam::absorptionModels::paperBeerLambert::describe(Ostream& os) const
{
    os  << "Beer-Lambert column absorption, gamma1 " << gamma1_
        << " 1/m, gamma2 "
        << (gamma2Auto_ ? word("auto (4 cells absorb 99 %)") : name(gamma2_));
}


// ************************************************************************* //
