/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySourceList

Description
    The energy sources of a scene, in the order they enter the matrix:

      - advection  (temperatureAdvection: physics.flow on and
                    energySolution.transport temperature)
      - laser      (physics.laser; dictionary `laser`)
      - viscousDissipation (physics.viscousDissipation)
      - convection, radiation, evaporation (physics.<term>; dictionary
                    `surfaceLosses`)
      - every entry of the optional dictionary `energySources` of
        constant/slmProperties, in its order:

            energySources
            {
                heater { type constantHeatSource; power 0.5; }
            }

        any registered type (a library of your own: libs ("libX.so"); in
        controlDict). A term whose switch is off is not constructed.

    Also owns the metal-surface density |grad alpha'| 2 rho_T C/(rho1 C1 +
    rho2 C2) of Eq. 4 for the sources that ask for it (computed once per
    step at T^n).

SourceFiles
    energySourceList.C

\*---------------------------------------------------------------------------*/

#ifndef energySourceList_H
#define energySourceList_H

#include "energySource.H"
#include "PtrList.H"
#include "lossArea.H"

namespace Foam
{

namespace energySources { class laserSource; }

class energySourceList
:
    public PtrList<energySource>
{
    energyContext ctx_;
    const energySources::laserSource* laser_;
    bool needSurface_;
    //- Where the surface losses take their heat from (surfaceLosses/lossArea)
    lossArea lossArea_;
    autoPtr<volScalarField> surfaceDensity_;

    void add(const word& type, const word& name, const dictionary& dict);

public:

    //- The sources of the switches and of `energySources`; advection: the
    //  temperature form of the flow's transport is wanted
    energySourceList
    (
        const fvMesh& mesh,
        slmThermo& thermo,
        const physicsSwitches& physics,
        const dictionary& slmProperties,
        bool advection
    );

    //- The laser, if any
    const energySources::laserSource* laser() const { return laser_; }

    //- Once per step at T^n (after thermo->correct at T^n)
    void correct(const energyState& s);

    //- Build the source of a switch a trigger turned on during the run
    //  (physics.auto: evaporation; physicsTriggers.H), from the current
    //  fields
    void activate(const word& term);

    //- Every source's matrix added to TEqn, in order
    void addTo(fvScalarMatrix& TEqn, const energyIterate& it) const;

    //- Every source's power at the converged T booked into the ledger
    void book(const volScalarField& T, energyLedger& ledger);

    //- The sources' own log lines of the step
    void report(Ostream& os) const;
};

} // End namespace Foam

#endif
