/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySource

Description
    One term of the energy equation (TEqn.H) besides storage and conduction:
    the base of the run-time selectable energy sources (laser, convection,
    radiation, evaporation, viscousDissipation, temperatureAdvection, and any
    type a user library registers).

    A source
      - reads and checks its own dictionary at construction;
      - correct(): once per step at T^n (explicit parts, e.g. the laser's S_l);
      - matrix(): its contribution to the energy matrix at iterate T^k, as it
        stands on the left-hand side (a gain is a negative source term; the
        linearisation in T is the model's own: fvm::Sp for the implicit part);
      - book(): its power (W) at the converged T of the step, from the same
        coefficients as its matrix, in the sense of its ledger account
        (absorbed, dissipation, transport and sources: into the domain;
        losses: out of it).

    A new term: derive from energySource, TypeName("myTerm"), and
    addToRunTimeSelectionTable(energySource, myTerm, dictionary); select it in
    constant/slmProperties

        energySources { heater { type myTerm; ... } }

    from a library of your own loaded with libs ("libmyTerm.so"); in
    controlDict (example: tests/userEnergySource/).

SourceFiles
    energySource.C

\*---------------------------------------------------------------------------*/

#ifndef energySource_H
#define energySource_H

#include "fvMatrices.H"
#include "volFields.H"
#include "runTimeSelectionTables.H"
#include "energyLedger.H"
#include <functional>

namespace Foam
{

class slmThermo;
class physicsSwitches;

//- What every energy source may use: the mesh, the mixture's thermo, the
//  switches and the whole of slmProperties (built once, in createHeatFields.H)
struct energyContext
{
    const fvMesh& mesh;
    slmThermo& thermo;
    const physicsSwitches& physics;
    const dictionary& slmProperties;
};

//- The state of one step at its start (T^n), for energySource::correct
struct energyState
{
    const volScalarField& T;
    const volScalarField& alphaMetal;
    //- The momentum equation's viscosity (evaluated only by who needs it)
    std::function<tmp<volScalarField>()> mu;
    //- Metal-surface density (1/m) of Eq. 4 at T^n (lossArea: the paper's
    //  |grad alpha'| 2 rho_T C/(rho1 C1 + rho2 C2), or that area handed to
    //  the metal cells); set by energySourceList for the sources that ask
    const volScalarField* surfaceDensity;
};

//- One iterate of the linearised enthalpy iteration (TEqn.H)
struct energyIterate
{
    volScalarField& T;                 // the unknown
    const volScalarField& Tk;          // T^k
    const volScalarField& cEff;        // dH/dT at T^k
};


class energySource
{
protected:

    word name_;
    const energyContext& ctx_;
    const fvMesh& mesh_;
    scalar power_;

    //- An empty matrix of the energy equation's dimensions (W) for T
    static tmp<fvScalarMatrix> emptyMatrix(const volScalarField& T);

public:

    TypeName("energySource");

    declareRunTimeSelectionTable
    (
        autoPtr,
        energySource,
        dictionary,
        (
            const word& name,
            const dictionary& dict,
            const energyContext& ctx
        ),
        (name, dict, ctx)
    );

    energySource
    (
        const word& name,
        const dictionary& dict,
        const energyContext& ctx
    );

    //- The source of type modelType (unknown: FatalIOError naming dict)
    static autoPtr<energySource> New
    (
        const word& modelType,
        const word& name,
        const dictionary& dict,
        const energyContext& ctx
    );

    virtual ~energySource() = default;

    const word& name() const { return name_; }

    //- The ledger account of the power
    virtual energyLedger::account ledgerAccount() const
    {
        return energyLedger::sources;
    }

    //- Does correct() need energyState::surfaceDensity?
    virtual bool needsSurfaceDensity() const { return false; }

    //- Once per step, at T^n
    virtual void correct(const energyState&) {}

    //- Contribution to the energy matrix at iterate T^k (left-hand side)
    virtual tmp<fvScalarMatrix> matrix(const energyIterate&) const = 0;

    //- Compute the power of the step at the converged T (global)
    virtual void book(const volScalarField& T) = 0;

    //- The power of the last book(), W, in the sense of ledgerAccount()
    scalar power() const { return power_; }

    //- Lines of its own in the step's log (after the TEqn line)
    virtual void report(Ostream&) const {}
};

} // End namespace Foam

#endif
