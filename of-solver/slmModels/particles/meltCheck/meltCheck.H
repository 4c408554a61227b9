/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::meltCheck

Description
    The melt check of the paper's solution procedure (2.4, step 2): a
    particle is deleted from DEM when a cell in it is above the melt
    criterion, and its cells become metal fluid in CFD.

    Criterion (constant/couplingProperties):
        meltCriterion   liquidus;   // or solidus (paper-reading.md)
    The temperatures T_l / T_s are the `liquidus` / `solidus` entries of the
    metal in constant/materialProperties (the one named by the `metal` entry
    of constant/slmProperties, else the first sub-dictionary that has both),
    or, without that file, the optional couplingProperties entries
    `liquidusTemperature` / `solidusTemperature` (K).

    "A cell in it" is a cell of which at least half belongs to the particle
    (solid fraction >= 0.5): the cells that the particle only grazes hold
    mostly the surrounding fluid, whose temperature is not the particle's.

    On melting, the particle's cells turn into metal fluid at their own
    temperature (T is not touched): alpha1 += f (clipped to 1), where f is
    the particle's solid fraction in the cell, and the particle is unpainted
    (eps += f), so that the metal volume sum(alpha1 V) + sum((1 - eps) V)
    is unchanged up to the clipping of cells that were already metal.

    The check runs only when the energy equation is on (a field T).

SourceFiles
    meltCheck.C

\*---------------------------------------------------------------------------*/

#ifndef meltCheck_H
#define meltCheck_H

#include <vector>

#include "slm_couple.h"
#include "fvMesh.H"
#include "volFields.H"
#include "particlePainter.H"

namespace Foam
{

class meltCheck
{
    // Private data

        const fvMesh& mesh_;

        //- liquidus or solidus
        word criterion_;

        //- Criterion temperature, K (< 0: unknown, check off)
        scalar Tcrit_;


public:

    // Constructors

        //- metal: name of the metal in constant/materialProperties (or empty)
        meltCheck
        (
            const fvMesh& mesh,
            const dictionary& couplingDict,
            const word& metal
        );


    // Member Functions

        scalar criterionTemperature() const
        {
            return Tcrit_;
        }

        //- Check every particle; melt those above the criterion (convert
        //  their cells, unpaint them) and return their events (all ranks,
        //  same list, in particle order)
        std::vector<slm_melt_event> apply
        (
            const std::vector<slm_particle>& particles,
            particlePainter& painter,
            const volScalarField& T,
            volScalarField& alpha1
        ) const;

        //- Initial fields: the particles displace the melt,
        //  alpha1 = min(alpha1, eps), so that alpha' = alpha1 + 1 - eps
        //  never counts metal twice; returns the displaced volume (ranks)
        static scalar displace(volScalarField& alpha1, const volScalarField& eps);

        //- Log one line per particle (at most maxLines):
        //  particleTemperature time= id= centre= surface= mean= max=
        //  centre: the cell holding the centre; surface: the mean over the
        //  partly covered cells (0 < f < 1)
        void logTemperatures
        (
            const std::vector<slm_particle>& particles,
            const particlePainter& painter,
            const volScalarField& T,
            const label maxLines
        ) const;

        //- Metal volume sum(alpha1 V) and sum((1 - eps) V), over ranks
        static Pair<scalar> metalVolume
        (
            const volScalarField& alpha1,
            const volScalarField& eps
        );
};

} // End namespace Foam

#endif
