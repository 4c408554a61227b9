/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- surfaceLoss
\*---------------------------------------------------------------------------*/

#include "surfaceLoss.H"
#include "fvMesh.H"
#include "PstreamReduceOps.H"


Foam::energySources::surfaceLoss::surfaceLoss
(
    const word& name,
    const dictionary& dict,
    const energyContext& ctx
)
:
    energySource(name, dict, ctx),
    TRef_(dict.get<scalar>("referenceTemperature")),
    surf_(nullptr)
{}


Foam::scalar Foam::energySources::surfaceLoss::boundedEntry
(
    const dictionary& dict,
    const word& key,
    scalar lo,
    scalar hi
)
{
    const scalar v = dict.get<scalar>(key);
    if (!(v >= lo && v <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "entry '" << key << "' of " << dict.name() << " must be ";
        if (hi < GREAT)
        {
            FatalIOError << "in [" << lo << ", " << hi << "]";
        }
        else
        {
            FatalIOError << ">= " << lo;
        }
        FatalIOError << ", not " << v << exit(FatalIOError);
    }
    return v;
}


void Foam::energySources::surfaceLoss::book(const volScalarField& T)
{
    const scalarField& V = mesh_.V();
    const scalarField& sd = surf().primitiveField();
    scalar p = 0;
    forAll(T, i)
    {
        const scalar w = V[i]*sd[i];
        p += loss(w, T[i]);
    }
    reduce(p, sumOp<scalar>());
    power_ = p;
}


// ************************************************************************* //
