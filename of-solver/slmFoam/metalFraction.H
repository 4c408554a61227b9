// alpha', the metal fraction seen by the energy equation (paper 2.2):
// alpha' = alpha1 + (1 - eps), clipped to [0, 1].
//
// THE single place where the particles enter the thermal problem: the
// painted solid fraction (1 - voidfraction) makes the particles part of the
// metal (the fictitious particle domain: metal properties inside them), so
// heat conducts into them and their internal gradient is resolved.

namespace Foam
{

inline tmp<volScalarField> metalFraction
(
    const volScalarField& alpha1,
    const volScalarField& voidfraction
)
{
    tmp<volScalarField> ta
    (
        new volScalarField
        (
            "alphaMetal",
            min(max(alpha1 + (1 - voidfraction), scalar(0)), scalar(1))
        )
    );
    return ta;
}

} // End namespace Foam
