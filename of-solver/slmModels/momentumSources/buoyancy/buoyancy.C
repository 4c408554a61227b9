/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: buoyancy
\*---------------------------------------------------------------------------*/

#include "buoyancy.H"
#include "momentumSourceList.H"
#include "fvc.H"
#include "makeMomentumSource.H"

makeMomentumSource(buoyancy)


Foam::momentumSources::buoyancy::buoyancy
(
    const dictionary& dict,
    const momentumSourceList& sources
)
:
    momentumSource(dict, sources)
{}


Foam::tmp<Foam::surfaceScalarField>
Foam::momentumSources::buoyancy::faceForce() const
{
    // The negation is exact: f + (-a b) is f - a b to the last bit
    return -sources_.ghf()*fvc::snGrad(sources_.rho());
}


void Foam::momentumSources::buoyancy::report(Ostream& os) const
{
    os  << "    buoyancy (p_rgh): on" << endl;
}


// ************************************************************************* //
