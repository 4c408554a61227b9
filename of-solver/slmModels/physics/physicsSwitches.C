/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- physicsSwitches
\*---------------------------------------------------------------------------*/

#include "physicsSwitches.H"
#include "IOstreams.H"
#include "error.H"

// * * * * * * * * * * * * * * * Local data  * * * * * * * * * * * * * * * * //

namespace
{
    struct termInfo
    {
        const char* name;
        bool dflt;
        const char* about;
    };

    // The known terms, their defaults and what they do (the log's table)
    const termInfo terms[] =
    {
        {"energy",             false, "energy equation (TEqn.H)"},
        {"laser",              false, "laser source S_l, Eqs. 5-8"},
        {"attenuation",        false, "Beer-Lambert column absorption (off: first metal cell)"},
        {"latentHeat",         false, "latent heat of fusion through alpha_m"},
        {"convection",         false, "convection loss h_c (T - T_ref) at the metal surface"},
        {"radiation",          false, "radiation loss at the metal surface"},
        {"evaporation",        false, "evaporation cooling at the metal surface"},
        {"viscousDissipation", false, "viscous dissipation in the energy equation"},
        {"flow",               true,  "momentum, pressure and VoF (off: conduction only)"},
        {"buoyancy",           true , "buoyancy (gravity on the density field)"},
        {"surfaceTension",     true , "surface tension sigma(T)"},
        {"marangoni",          false, "Marangoni stress dsigma/dT"},
        {"recoil",             false, "recoil pressure"},
        {"darcy",              false, "Darcy damping in the mushy zone"}
    };
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::physicsSwitches::physicsSwitches()
:
    source_("constant/slmProperties"),
    on_(),
    order_()
{
    for (const termInfo& t : terms)
    {
        on_.insert(t.name, t.dflt);
        order_.append(t.name);
    }
}


Foam::physicsSwitches::physicsSwitches(const dictionary& slmDict)
:
    physicsSwitches()
{
    source_ = slmDict.name();

    const dictionary* dictPtr = slmDict.findDict("physics");
    if (!dictPtr)
    {
        return;
    }
    const dictionary& dict = *dictPtr;
    source_ = dict.name();

    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        if (!on_.found(key))
        {
            FatalIOErrorInFunction(dict)
                << "unknown entry '" << key << "' in sub-dictionary physics of "
                << slmDict.name() << nl
                << "known switches: " << order_ << nl
                << exit(FatalIOError);
        }
        if (e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "entry physics." << key << " of " << slmDict.name()
                << " must be a switch (on/off), not a dictionary"
                << exit(FatalIOError);
        }
        on_.set(key, Switch(dict.get<Switch>(key)));
    }

    // Consistency: the thermal terms need the energy equation
    for (const word& t : wordList({"laser", "latentHeat", "convection",
        "radiation", "evaporation", "viscousDissipation"}))
    {
        if (on_[t] && !on_["energy"])
        {
            FatalIOErrorInFunction(dict)
                << "physics." << t << " is on in " << slmDict.name()
                << " but physics.energy is off: the term lives in the energy"
                << " equation" << exit(FatalIOError);
        }
    }
    if (on_["attenuation"] && !on_["laser"])
    {
        FatalIOErrorInFunction(dict)
            << "physics.attenuation is on in " << slmDict.name()
            << " but physics.laser is off" << exit(FatalIOError);
    }
    for (const word& t : wordList({"buoyancy", "surfaceTension", "marangoni",
        "recoil", "darcy", "viscousDissipation"}))
    {
        if (on_[t] && !on_["flow"])
        {
            FatalIOErrorInFunction(dict)
                << "physics." << t << " is on in " << slmDict.name()
                << " but physics.flow is off" << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::physicsSwitches::on(const word& term) const
{
    const auto iter = on_.cfind(term);
    if (!iter.found())
    {
        FatalErrorInFunction
            << "no physics switch named '" << term << "'; known: " << order_
            << exit(FatalError);
    }
    return *iter;
}


const Foam::wordList& Foam::physicsSwitches::known()
{
    static wordList names;
    if (names.empty())
    {
        for (const termInfo& t : terms)
        {
            names.append(t.name);
        }
    }
    return names;
}


void Foam::physicsSwitches::report(Ostream& os) const
{
    os  << "Physics (" << source_ << "):" << nl;
    wordList active, inactive;
    for (const termInfo& t : terms)
    {
        std::string n(t.name);
        n.resize(20, ' ');
        os  << "    " << n.c_str() << (on_[t.name] ? "on " : "off") << "   "
            << t.about << nl;
        (on_[t.name] ? active : inactive).append(t.name);
    }
    os  << "Active terms: " << active << nl << endl;
}


// ************************************************************************* //
