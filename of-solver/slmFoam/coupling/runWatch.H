/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::runWatch

Description
    The run-control figures of a coupled step and the blow-up watchdog
    (docs/run-control.md).

    After every CFD sub-step sample() takes, over all ranks, the largest |U|
    and T of the metal (alpha' = alpha1 + (1 - eps) > 0.5, the metal the
    energy equation sees, particles included), the cells with a non-finite
    T, U or p_rgh, and counts cells x sub-steps. The watchdog trips on a
    non-finite cell or on metal past the limits of couplingProperties

        watchdog
        {
            maxTemperature  6266;   // K; default 2 x the metal's boiling
                                    // temperature (none without energy)
            maxSpeed        100;    // m/s
        }

    and slmFoam then ends the coupling step at once (slmFoam.C), so the
    driver hears of it at this step with the field, cell and position.

SourceFiles
    runWatch.C

\*---------------------------------------------------------------------------*/

#ifndef runWatch_H
#define runWatch_H

#include "fvMesh.H"
#include "volFields.H"
#include "PstreamReduceOps.H"
#include "slm_couple.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class runWatch
{
    // Private data

        const fvMesh& mesh_;

        //- Limits on metal temperature (K) and speed (m/s)
        scalar maxTemperature_;
        scalar maxSpeed_;

        //- Maxima of the current coupling step (all ranks)
        scalar stepMaxSpeed_;
        scalar stepPeakT_;

        //- Non-finite cells of the last sample
        label nanCells_;

        //- Cumulative cells x sub-steps
        label cellSteps_;

        //- The watched cell (SLM_WATCH_*; NONE: the step's hottest metal)
        int kind_;
        label watchRank_;
        label watchCell_;
        vector watchX_;
        scalar watchValue_;


    // Private Member Functions

        //- Over all ranks: the rank holding the largest local value (the
        //  lowest such rank), and that rank's cell and centre
        void locate
        (
            scalar localValue,
            label localCell,
            scalar& value,
            label& rank,
            label& cell,
            vector& x
        ) const;


public:

    // Constructors

        //- Read watchdog{} from couplingProperties; boilingT: the metal's
        //  boiling temperature (0: none, no default temperature limit);
        //  active: a coupled run (the limits are printed)
        runWatch
        (
            const fvMesh& mesh,
            const dictionary& couplingProperties,
            scalar boilingT,
            bool active
        );


    // Member Functions

        //- Start a coupling step: forget the step's maxima and verdict
        void beginStep();

        //- After a sub-step: the figures and the watchdog's verdict
        void sample
        (
            const volScalarField& alpha1,
            const volScalarField& voidfraction,
            const volVectorField& U,
            const volScalarField& T,
            const volScalarField& p_rgh
        );

        //- The watchdog ended the step?
        bool tripped() const
        {
            return kind_ != SLM_WATCH_NONE;
        }

        //- What tripped it, with cell and position
        std::string verdict() const;

        //- Fill the run-control figures of a DONE report (the clipped
        //  counts come from the terms that clip, slmFoam.C)
        void fill(slm_step_report& rep) const;

        scalar maxTemperature() const { return maxTemperature_; }
        scalar maxSpeed() const { return maxSpeed_; }

        //- Cumulative cell-steps; restored by a run continued from a
        //  checkpoint (restartFromCheckpoint.H)
        label cellSteps() const { return cellSteps_; }
        void restoreCellSteps(label n) { cellSteps_ = n; }
};


} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
