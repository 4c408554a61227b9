/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- slmThermo
\*---------------------------------------------------------------------------*/

#include "slmThermo.H"
#include "fvMesh.H"
#include "calculatedFvPatchFields.H"

namespace
{
    Foam::volScalarField makeField
    (
        const Foam::fvMesh& mesh,
        const Foam::word& name,
        const Foam::dimensionSet& dims
    )
    {
        using namespace Foam;
        return volScalarField
        (
            IOobject
            (
                name,
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar(name, dims, 0),
            calculatedFvPatchScalarField::typeName
        );
    }
}


Foam::word Foam::slmThermo::materialName
(
    const dictionary& slmDict,
    const word& key
)
{
    if (!slmDict.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(slmDict)
            << "missing entry '" << key << "' (name of the " << key
            << " in constant/materialProperties) in " << slmDict.name()
            << exit(FatalIOError);
    }
    return slmDict.get<word>(key);
}


template<class Op>
void Foam::slmThermo::apply
(
    volScalarField& res,
    const volScalarField& T,
    const volScalarField& a,
    const Op& op
)
{
    scalarField& r = res.primitiveFieldRef();
    const scalarField& t = T.primitiveField();
    const scalarField& aa = a.primitiveField();
    forAll(r, i)
    {
        r[i] = op(t[i], aa[i]);
    }
    auto& bf = res.boundaryFieldRef();
    forAll(bf, p)
    {
        scalarField& rb = bf[p];
        const scalarField& tb = T.boundaryField()[p];
        const scalarField& ab = a.boundaryField()[p];
        forAll(rb, i)
        {
            rb[i] = op(tb[i], ab[i]);
        }
    }
}


Foam::slmThermo::slmThermo
(
    const fvMesh& mesh,
    const dictionary& slmDict,
    bool latentHeat
)
:
    materialDict_
    (
        IOobject
        (
            "materialProperties",
            mesh.time().constant(),
            mesh.time(),
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    metal_(materialDict_, materialName(slmDict, "metal"), true),
    gas_(materialDict_, materialName(slmDict, "gas"), false),
    latent_(latentHeat),
    rhoL_(metal_.rho(metal_.Ts())),
    rhoMetal_(makeField(mesh, "rhoMetal", dimDensity)),
    CMetal_(makeField(mesh, "CMetal", dimSpecificHeatCapacity)),
    kMetal_(makeField(mesh, "kMetal", dimPower/dimLength/dimTemperature)),
    rhoT_(makeField(mesh, "rhoT", dimDensity)),
    rhoCp_(makeField(mesh, "rhoCp", dimDensity*dimSpecificHeatCapacity)),
    kappa_(makeField(mesh, "kappa", dimPower/dimLength/dimTemperature)),
    liquidFraction_(makeField(mesh, "liquidFraction", dimless)),
    alpha_m_(makeField(mesh, "alpha_m", dimless)),
    rhoCsum_(makeField(mesh, "rhoCsum", dimDensity*dimSpecificHeatCapacity))
{
    liquidFraction_.writeOpt() = IOobject::AUTO_WRITE;
    alpha_m_.writeOpt() = IOobject::AUTO_WRITE;
}


void Foam::slmThermo::correct
(
    const volScalarField& T,
    const volScalarField& a,
    const volScalarField& alpha1
)
{
    const slmMaterial& m = metal_;
    const slmMaterial& g = gas_;
    // Each property once per cell or face (they were evaluated per field:
    // rho four times, C three, k and the liquid fraction twice), the same
    // products in the same order, so the same values to the bit
    struct fields
    {
        scalarField& rM; scalarField& cM; scalarField& kM; scalarField& rT;
        scalarField& rC; scalarField& ka; scalarField& lF; scalarField& rS;
        scalarField& aM;
    };
    const auto fill = [&]
    (
        const fields& f,
        const scalarField& t,
        const scalarField& x,
        const scalarField& x1
    )
    {
        forAll(t, i)
        {
            const scalar rm = m.rho(t[i]), cm = m.C(t[i]), km = m.k(t[i]);
            const scalar rg = g.rho(t[i]), cg = g.C(t[i]), kg = g.k(t[i]);
            const scalar lf = m.liquidFraction(t[i]);
            const scalar rcm = rm*cm, rcg = rg*cg;
            f.rM[i] = rm;
            f.cM[i] = cm;
            f.kM[i] = km;
            f.rT[i] = x[i]*rm + (1 - x[i])*rg;
            f.rC[i] = x[i]*rcm + (1 - x[i])*rcg;
            f.ka[i] = x[i]*km + (1 - x[i])*kg;
            f.lF[i] = lf;
            f.rS[i] = rcm + rcg;
            f.aM[i] = x1[i]*lf;
        }
    };
    fill
    (
        fields
        {
            rhoMetal_.primitiveFieldRef(), CMetal_.primitiveFieldRef(),
            kMetal_.primitiveFieldRef(), rhoT_.primitiveFieldRef(),
            rhoCp_.primitiveFieldRef(), kappa_.primitiveFieldRef(),
            liquidFraction_.primitiveFieldRef(), rhoCsum_.primitiveFieldRef(),
            alpha_m_.primitiveFieldRef()
        },
        T.primitiveField(), a.primitiveField(), alpha1.primitiveField()
    );
    forAll(T.boundaryField(), p)
    {
        fill
        (
            fields
            {
                rhoMetal_.boundaryFieldRef()[p], CMetal_.boundaryFieldRef()[p],
                kMetal_.boundaryFieldRef()[p], rhoT_.boundaryFieldRef()[p],
                rhoCp_.boundaryFieldRef()[p], kappa_.boundaryFieldRef()[p],
                liquidFraction_.boundaryFieldRef()[p],
                rhoCsum_.boundaryFieldRef()[p], alpha_m_.boundaryFieldRef()[p]
            },
            T.boundaryField()[p], a.boundaryField()[p],
            alpha1.boundaryField()[p]
        );
    }
}


Foam::scalar Foam::slmThermo::switchLatentOn
(
    volScalarField& T,
    const volScalarField& a,
    label& nChanged
)
{
    nChanged = 0;
    if (latent_)
    {
        return 0;
    }
    scalarField& Ti = T.primitiveFieldRef();
    const scalarField& ai = a.primitiveField();
    const scalarField Hold(H(T, a)().primitiveField());
    latent_ = true;
    scalar dTmax = 0;
    forAll(Ti, i)
    {
        const scalar Tn = TofH(Hold[i], ai[i], Ti[i]);
        if (Tn != Ti[i])
        {
            ++nChanged;
            dTmax = max(dTmax, mag(Tn - Ti[i]));
        }
        Ti[i] = Tn;
    }
    T.correctBoundaryConditions();
    reduce(nChanged, sumOp<label>());
    reduce(dTmax, maxOp<scalar>());
    return dTmax;
}


Foam::scalar Foam::slmThermo::TofH
(
    scalar Ht,
    scalar a,
    scalar Tguess
) const
{
    scalar T = Tguess;
    scalar f = H(T, a) - Ht;
    const scalar tolH = 1e-13*(mag(Ht) + cEff(T, a)*max(T, 1));
    if (mag(f) <= tolH)
    {
        return T;
    }
    // Bracket [lo, hi] with f(lo) < 0 < f(hi)
    scalar lo = T, hi = T, step = max(mag(f)/max(cEff(T, a), SMALL), 1e-3);
    if (f > 0)
    {
        do { hi = lo; lo -= step; step *= 2; } while (H(lo, a) - Ht > 0);
    }
    else
    {
        do { lo = hi; hi += step; step *= 2; } while (H(hi, a) - Ht < 0);
    }
    T = min(max(T, lo), hi);
    for (label it = 0; it < 200; ++it)
    {
        f = H(T, a) - Ht;
        if (mag(f) <= tolH || hi - lo < 1e-12*T)
        {
            break;
        }
        (f > 0 ? hi : lo) = T;
        const scalar c = cEff(T, a);
        scalar Tn = T - f/max(c, SMALL);
        if (!(Tn > lo && Tn < hi))
        {
            Tn = 0.5*(lo + hi);
        }
        T = Tn;
    }
    return T;
}


Foam::tmp<Foam::volScalarField> Foam::slmThermo::H
(
    const volScalarField& T,
    const volScalarField& a
) const
{
    tmp<volScalarField> tH
    (
        new volScalarField(makeField(T.mesh(), "H", dimEnergy/dimVolume))
    );
    apply(tH.ref(), T, a, [&](scalar t, scalar x) { return H(t, x); });
    return tH;
}


Foam::tmp<Foam::volScalarField> Foam::slmThermo::cEff
(
    const volScalarField& T,
    const volScalarField& a
) const
{
    tmp<volScalarField> tc
    (
        new volScalarField
        (
            makeField(T.mesh(), "cEff", dimEnergy/dimVolume/dimTemperature)
        )
    );
    apply(tc.ref(), T, a, [&](scalar t, scalar x) { return cEff(t, x); });
    return tc;
}


// ************************************************************************* //
