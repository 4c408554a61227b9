/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- energySourceList
\*---------------------------------------------------------------------------*/

#include "energySourceList.H"
#include "laserSource.H"
#include "slmThermo.H"
#include "physicsSwitches.H"


void Foam::energySourceList::add
(
    const word& type,
    const word& name,
    const dictionary& dict
)
{
    forAll(*this, i)
    {
        if (operator[](i).name() == name)
        {
            FatalIOErrorInFunction(dict)
                << "energy source '" << name << "' of " << dict.name()
                << " is defined twice (the switched terms are named after"
                << " their switch)" << exit(FatalIOError);
        }
    }
    append(energySource::New(type, name, dict, ctx_));
    needSurface_ = needSurface_ || last().needsSurfaceDensity();
}


Foam::energySourceList::energySourceList
(
    const fvMesh& mesh,
    slmThermo& thermo,
    const physicsSwitches& physics,
    const dictionary& slmProperties,
    bool advection
)
:
    PtrList<energySource>(),
    ctx_{mesh, thermo, physics, slmProperties},
    laser_(nullptr),
    needSurface_(false),
    lossArea_(slmProperties.findDict("surfaceLosses"))
{
    if (physics.on("flow") && advection)
    {
        add("temperatureAdvection", "advection", dictionary::null);
    }
    if (physics.on("laser"))
    {
        if (!slmProperties.isDict("laser"))
        {
            FatalIOErrorInFunction(slmProperties)
                << "physics.laser is on but " << slmProperties.name()
                << " has no sub-dictionary 'laser'" << exit(FatalIOError);
        }
        add("laser", "laser", slmProperties.subDict("laser"));
        laser_ = &refCast<const energySources::laserSource>(last());
    }
    if (physics.on("viscousDissipation"))
    {
        add("viscousDissipation", "viscousDissipation", dictionary::null);
    }
    for (const word& t : wordList({"convection", "radiation", "evaporation"}))
    {
        if (physics.on(t))
        {
            add(t, t, slmProperties.subDict("surfaceLosses"));
        }
    }
    if (const dictionary* sd = slmProperties.findDict("energySources"))
    {
        for (const entry& e : *sd)
        {
            if (!e.isDict())
            {
                FatalIOErrorInFunction(*sd)
                    << "entry '" << e.keyword() << "' of " << sd->name()
                    << " is not a dictionary { type TYPE; ... }"
                    << exit(FatalIOError);
            }
            add(e.dict().get<word>("type"), e.keyword(), e.dict());
        }
    }
    if (needSurface_)
    {
        Info<< "Surface losses take their area from: " << lossArea_.name()
            << " (surfaceLosses/lossArea)" << endl;
    }
}


void Foam::energySourceList::activate(const word& term)
{
    if (term != "convection" && term != "radiation" && term != "evaporation")
    {
        FatalErrorInFunction
            << "no energy source '" << term << "' to switch on during a run"
            << exit(FatalError);
    }
    add(term, term, ctx_.slmProperties.subDict("surfaceLosses"));
    Info<< "energy source " << term << " built (switched on by its trigger)"
        << endl;
}


void Foam::energySourceList::correct(const energyState& s)
{
    if (needSurface_)
    {
        slmThermo& thermo = ctx_.thermo;
        surfaceDensity_.reset
        (
            new volScalarField(lossArea_.density(s.alphaMetal, thermo))
        );
    }
    const energyState st{s.T, s.alphaMetal, s.mu, surfaceDensity_.get()};
    forAll(*this, i)
    {
        operator[](i).correct(st);
    }
}


void Foam::energySourceList::addTo
(
    fvScalarMatrix& TEqn,
    const energyIterate& it
) const
{
    forAll(*this, i)
    {
        TEqn += operator[](i).matrix(it);
    }
}


void Foam::energySourceList::book
(
    const volScalarField& T,
    energyLedger& ledger
)
{
    forAll(*this, i)
    {
        energySource& s = operator[](i);
        s.book(T);
        ledger.book(s.name(), s.ledgerAccount(), s.power());
    }
    if (laser_)
    {
        ledger.bookTransmitted(laser_->transmitted());
        ledger.bookReflected(laser_->reflected());
    }
}


void Foam::energySourceList::report(Ostream& os) const
{
    forAll(*this, i)
    {
        operator[](i).report(os);
    }
}


// ************************************************************************* //
