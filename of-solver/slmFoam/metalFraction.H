// alpha', the metal fraction seen by the energy equation (paper 2.2):
// alpha' = alpha1 + (1 - eps), clipped to [0, 1].
//
// THE single place where the particles enter the thermal problem. For now
// alpha' = alpha1; the coupling issue adds the painted solid fraction
// (1 - voidfraction) here.

namespace Foam
{

inline tmp<volScalarField> metalFraction
(
    const volScalarField& alpha1,
    const volScalarField& voidfraction
)
{
    (void)voidfraction;   // coupling issue: + (1 - voidfraction)
    tmp<volScalarField> ta
    (
        new volScalarField("alphaMetal", min(max(alpha1, scalar(0)), scalar(1)))
    );
    return ta;
}

} // End namespace Foam
