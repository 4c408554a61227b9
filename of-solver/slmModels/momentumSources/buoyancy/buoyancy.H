/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources

Class
    Foam::momentumSources::buoyancy

Description
    Gravity on the density field in the p_rgh form of interIsoFoam: the face
    force -ghf snGrad(rho), and p = p_rgh + rho g.h (pEqn.H). Not a surface
    force, and not part of the particles' surface load (it is in their
    -grad p).

    No entries.

SourceFiles
    buoyancy.C

\*---------------------------------------------------------------------------*/

#ifndef momentumSources_buoyancy_H
#define momentumSources_buoyancy_H

#include "momentumSource.H"

namespace Foam
{
namespace momentumSources
{

class buoyancy
:
    public momentumSource
{
public:

    TypeName("buoyancy");

    buoyancy(const dictionary& flowDict, const momentumSourceList& sources);

    virtual bool surfaceForce() const
    {
        return false;
    }

    //- -ghf snGrad(rho)
    virtual tmp<surfaceScalarField> faceForce() const;

    virtual void report(Ostream& os) const;
};

} // End namespace momentumSources
} // End namespace Foam

#endif

// ************************************************************************* //
