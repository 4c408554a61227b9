/*---------------------------------------------------------------------------*\
  slm-couple: constantHeatSource
\*---------------------------------------------------------------------------*/

#include "constantHeatSource.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace energySources
{
    defineTypeNameAndDebug(constantHeatSource, 0);
    addToRunTimeSelectionTable(energySource, constantHeatSource, dictionary);
}
}


Foam::energySources::constantHeatSource::constantHeatSource
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    energySource(name, dict, ctx),
    P_(dict.get<scalar>("power")),
    S_
    (
        IOobject(name + ":S", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimPower/dimVolume, 0)
    )
{
    if (!(P_ >= 0))
    {
        FatalIOErrorInFunction(dict)
            << "entry 'power' of " << dict.name() << " must be >= 0, not "
            << P_ << exit(FatalIOError);
    }
}


void Foam::energySources::constantHeatSource::correct(const energyState& s)
{
    const scalarField& a = s.alphaMetal.primitiveField();
    const scalar metal = gSum(mesh_.V().field()*a);
    S_.primitiveFieldRef() = metal > 0 ? P_*a/metal : 0*a;
}


Foam::tmp<Foam::fvScalarMatrix>
Foam::energySources::constantHeatSource::matrix(const energyIterate& it) const
{
    // a gain: a negative term on the left-hand side
    tmp<fvScalarMatrix> tm(emptyMatrix(it.T));
    tm.ref() -= S_;
    return tm;
}


void Foam::energySources::constantHeatSource::book(const volScalarField&)
{
    // the integral of the field the matrix got
    power_ = gSum(mesh_.V().field()*S_.primitiveField());
}


// ************************************************************************* //
