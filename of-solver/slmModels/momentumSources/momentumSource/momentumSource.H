/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::momentumSource

Description
    One term of the momentum equation (Eq. 3), selected at run time by its
    type name, which is also its switch in the `physics` sub-dictionary of
    constant/slmProperties (surfaceTension, marangoni, recoil, darcy,
    buoyancy). A model reads and checks its own entries of the `flow`
    sub-dictionary when it is constructed; a term that is off is never
    constructed (momentumSourceList).

    What a source gives the solver:
      - faceForce(): its force density on the faces (N/m^3 along the face
        normal), which the momentum predictor and the pressure equation use
        alike (balanced force). A surface force (surfaceForce() true) is
        given without the sharp-surface factor 2 rho/(rho1 + rho2): the list
        applies it once to their sum;
      - addSup(): an implicit part of the momentum matrix (Darcy);
      - inParticleLoad(): whether its force density is part of the
        particles' surface load (particleLoad/particleLoadTerms.H): the
        surface forces are, buoyancy is not (it is in -grad p).

    A new term: one class here (TypeName = its switch name,
    addToRunTimeSelectionTable(momentumSource, ..., dictionary)) and its
    switch in physicsSwitches; recoil/ is the short example.

SourceFiles
    momentumSource.C

\*---------------------------------------------------------------------------*/

#ifndef momentumSource_H
#define momentumSource_H

#include "volFields.H"
#include "surfaceFields.H"
#include "fvMatricesFwd.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{

class momentumSourceList;

class momentumSource
{
protected:

    // Protected data

        //- The flow sub-dictionary of constant/slmProperties
        const dictionary& dict_;

        //- The list this source belongs to (fields, the other sources)
        const momentumSourceList& sources_;


    // Protected Member Functions

        //- The temperature field, or a FatalError naming the term
        const volScalarField& needT() const;


public:

    //- Runtime type information
    TypeName("momentumSource");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            momentumSource,
            dictionary,
            (
                const dictionary& flowDict,
                const momentumSourceList& sources
            ),
            (flowDict, sources)
        );


    // Constructors

        momentumSource
        (
            const dictionary& flowDict,
            const momentumSourceList& sources
        );

        //- The source of type `type` (its physics switch name)
        static autoPtr<momentumSource> New
        (
            const word& type,
            const dictionary& flowDict,
            const momentumSourceList& sources
        );

        //- Whether a source of this type is registered
        static bool registered(const word& type);


    //- Destructor
    virtual ~momentumSource() = default;


    // Member Functions

        //- A surface force: carries the sharp-surface factor
        virtual bool surfaceForce() const = 0;

        //- Part of the particles' surface load (default: the surface forces)
        virtual bool inParticleLoad() const
        {
            return surfaceForce();
        }

        //- After the VoF advection, once per outer corrector
        virtual void correct()
        {}

        //- Face force density (N/m^3 along the face normal); an invalid tmp
        //  when the source has none
        virtual tmp<surfaceScalarField> faceForce() const
        {
            return tmp<surfaceScalarField>();
        }

        //- Add the implicit part to the momentum matrix
        virtual void addSup(fvVectorMatrix& UEqn) const
        {}

        //- One line (or more) for the start-up log
        virtual void report(Ostream& os) const = 0;
};

} // End namespace Foam

#endif

// ************************************************************************* //
