/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- slmMaterial
\*---------------------------------------------------------------------------*/

#include "slmMaterial.H"
#include "mathematicalConstants.H"
#include "error.H"
#include "IOdictionary.H"
#include "Time.H"

Foam::scalar Foam::slmMaterial::positive(const dictionary& d, const word& key)
{
    if (!d.found(key, keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "material " << d.dictName() << ": missing entry '" << key
            << "' in dictionary " << d.name() << " (a metal needs solidus,"
            << " liquidus, boiling, latentHeatFusion, latentHeatEvaporation,"
            << " molarMass; docs/heat.md \"Materials\")" << exit(FatalIOError);
    }
    const scalar v = d.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(d)
            << "material " << d.dictName() << ": entry '" << key << "' of "
            << d.name() << " must be > 0, not " << v << exit(FatalIOError);
    }
    return v;
}


Foam::scalar Foam::slmMaterial::optional
(
    const dictionary& d,
    const word& key,
    bool mustBePositive
)
{
    if (!d.found(key, keyType::LITERAL))
    {
        return std::nan("");
    }
    const scalar v = d.get<scalar>(key);
    if (!std::isfinite(v) || (mustBePositive && !(v > 0)))
    {
        FatalIOErrorInFunction(d)
            << "material " << d.dictName() << ": entry '" << key << "' of "
            << d.name() << " must be " << (mustBePositive ? "> 0" : "finite")
            << ", not " << v << exit(FatalIOError);
    }
    return v;
}


Foam::dictionary Foam::slmMaterial::withMaterialDefaults
(
    const dictionary& flowDict,
    const dictionary& slmDict,
    const objectRegistry& db
)
{
    dictionary out(flowDict);
    const word metal = slmDict.lookupOrDefault<word>("metal", word::null);
    if (metal.empty())
    {
        return out;
    }
    IOobject io
    (
        "materialProperties",
        db.time().constant(),
        db,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    if (!io.typeHeaderOk<IOdictionary>(false))
    {
        return out;
    }
    const IOdictionary materials(io);
    const slmMaterial m(materials, metal, true);
    const auto add = [&out](const word& key, scalar v)
    {
        if (std::isfinite(v) && !out.found(key, keyType::LITERAL))
        {
            out.add(key, v);
        }
    };
    add("Tsolidus", m.Ts());
    add("Tliquidus", m.Tl());
    add("Tboil", m.Tlv());
    add("Lv", m.Lv());
    add("molarMass", m.M());
    add("sigma", m.surfaceTension());
    add("dSigmadT", m.dSigmadT());
    add("muLiquidus", m.viscosity());
    return out;
}


Foam::slmMaterial::slmMaterial
(
    const dictionary& materialDict,
    const word& name,
    bool metal
)
:
    name_(name),
    metal_(metal),
    Ts_(0), Tl_(0), Tlv_(0), Lf_(0), Lv_(0), M_(0),
    absorptivity_(-1),
    contactAngle_(-1),
    refractiveIndex_(-1),
    extinctionCoefficient_(-1),
    surfaceTension_(std::nan("")),
    dSigmadT_(std::nan("")),
    viscosity_(std::nan(""))
{
    const dictionary* dPtr = materialDict.findDict(name);
    if (!dPtr)
    {
        FatalIOErrorInFunction(materialDict)
            << "missing material '" << name << "' in dictionary "
            << materialDict.name() << " (materials there: "
            << materialDict.toc() << ")" << exit(FatalIOError);
    }
    const dictionary& d = *dPtr;
    dictName_ = d.name();
    rho_ = piecewisePolynomial(d, "rho");
    C_ = piecewisePolynomial(d, "C");
    k_ = piecewisePolynomial(d, "k");
    E_ = piecewisePolynomial::integralProduct(rho_, C_, 298.15);

    if (metal)
    {
        Ts_ = positive(d, "solidus");
        Tl_ = positive(d, "liquidus");
        Tlv_ = positive(d, "boiling");
        Lf_ = positive(d, "latentHeatFusion");
        Lv_ = positive(d, "latentHeatEvaporation");
        M_ = positive(d, "molarMass");
        contactAngle_ = d.lookupOrDefault<scalar>("contactAngle", -1);
        if (d.found("contactAngle") && !(contactAngle_ >= 0 && contactAngle_ <= 180))
        {
            FatalIOErrorInFunction(d)
                << "entry 'contactAngle' (" << contactAngle_ << ") of "
                << d.name() << ": expected degrees in [0, 180]"
                << exit(FatalIOError);
        }
        if (!(Tl_ > Ts_))
        {
            FatalIOErrorInFunction(d)
                << "entry 'liquidus' (" << Tl_ << ") of " << d.name()
                << " must be above 'solidus' (" << Ts_ << ")"
                << exit(FatalIOError);
        }
        if (!(Tlv_ > Tl_))
        {
            FatalIOErrorInFunction(d)
                << "entry 'boiling' (" << Tlv_ << ") of " << d.name()
                << " must be above 'liquidus' (" << Tl_ << ")"
                << exit(FatalIOError);
        }
        surfaceTension_ = optional(d, "surfaceTension", true);
        dSigmadT_ = optional(d, "dSigmadT", false);
        viscosity_ = optional(d, "viscosity", true);
        if (d.found("absorptivity", keyType::LITERAL))
        {
            absorptivity_ = d.get<scalar>("absorptivity");
            if (!(absorptivity_ >= 0 && absorptivity_ <= 1))
            {
                FatalIOErrorInFunction(d)
                    << "entry 'absorptivity' of " << d.name()
                    << " must be in [0, 1], not " << absorptivity_
                    << exit(FatalIOError);
            }
        }
        // n and k come as a pair: one alone is a typing error, not a choice
        const bool hasN = d.found("refractiveIndex", keyType::LITERAL);
        const bool hasK = d.found("extinctionCoefficient", keyType::LITERAL);
        if (hasN != hasK)
        {
            FatalIOErrorInFunction(d)
                << "entry '" << (hasN ? "extinctionCoefficient" : "refractiveIndex")
                << "' of " << d.name() << " is missing: 'refractiveIndex' (n > 0) "
                << "and 'extinctionCoefficient' (k >= 0) go together"
                << exit(FatalIOError);
        }
        if (hasN)
        {
            refractiveIndex_ = d.get<scalar>("refractiveIndex");
            extinctionCoefficient_ = d.get<scalar>("extinctionCoefficient");
            if (!(refractiveIndex_ > 0))
            {
                FatalIOErrorInFunction(d)
                    << "entry 'refractiveIndex' of " << d.name()
                    << " must be > 0, not " << refractiveIndex_
                    << exit(FatalIOError);
            }
            if (!(extinctionCoefficient_ >= 0))
            {
                FatalIOErrorInFunction(d)
                    << "entry 'extinctionCoefficient' of " << d.name()
                    << " must be >= 0, not " << extinctionCoefficient_
                    << exit(FatalIOError);
            }
        }
    }
}


Foam::scalar Foam::slmMaterial::liquidFraction(scalar T) const
{
    return 0.5*(1 + std::erf(4*(T - 0.5*(Ts_ + Tl_))/(Tl_ - Ts_)));
}


Foam::scalar Foam::slmMaterial::dLiquidFraction(scalar T) const
{
    const scalar s = 4/(Tl_ - Ts_);
    const scalar x = s*(T - 0.5*(Ts_ + Tl_));
    // exp(-x^2) is exactly 0 in double beyond x^2 = 746 (below half the least
    // subnormal), and libm reaches that 0 by its slow underflow path: 1 % of
    // slmFoam's CPU, for every cell far from the mushy range (docs/scaling.md)
    if (x*x > 746)
    {
        return 0;
    }
    return s*std::exp(-x*x)/std::sqrt(constant::mathematical::pi);
}


// ************************************************************************* //
