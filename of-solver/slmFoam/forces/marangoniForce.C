/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- forces: Marangoni stress
\*---------------------------------------------------------------------------*/

#include "marangoniForce.H"
#include "fvc.H"

Foam::slmForces::marangoniForce::marangoniForce
(
    const volScalarField& alpha1,
    const volScalarField& T,
    const dictionary& dict
)
:
    alpha1_(alpha1),
    T_(T),
    dSigmadT_(dict.get<scalar>("dSigmadT"))
{}


Foam::tmp<Foam::volVectorField>
Foam::slmForces::marangoniForce::force(const volVectorField* nHat) const
{
    const volVectorField gradT(fvc::grad(T_));
    const volVectorField gradAlpha(fvc::grad(alpha1_));
    const volScalarField magGradAlpha(mag(gradAlpha));

    tmp<volVectorField> tn;
    if (nHat)
    {
        tn = tmp<volVectorField>(*nHat);
    }
    else
    {
        const dimensionedScalar small("small", magGradAlpha.dimensions(), SMALL);
        tn = gradAlpha/(magGradAlpha + small);
    }
    const volVectorField& n = tn();

    const dimensionedScalar dsdT
    (
        "dSigmadT",
        dimMass/sqr(dimTime)/dimTemperature,
        dSigmadT_
    );

    return dsdT*(gradT - n*(n & gradT))*magGradAlpha;
}


void Foam::slmForces::marangoniForce::report(Ostream& os) const
{
    os  << "    Marangoni: dSigmadT " << dSigmadT_
        << " N/(m K), tangential gradient of T times |grad alpha1|" << endl;
}
