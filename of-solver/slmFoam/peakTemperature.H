// Tpeak: the highest temperature each cell has had while it held metal
// (alpha' >= 0.5, the melt-pool measure's metal: docs/track-metrics.md), K;
// 0 where a cell never held metal. The track metrics read it from the last
// written time for the remelt depth: the deepest melt over the whole run,
// whatever the writeInterval (the written times alone miss a pool that has
// solidified by the next write). Always on; one max per cell and time step.
//
// Restart-safe: read back from the start time when it is there (a
// checkpoint or any written time holds it); a start without it takes the
// metal's T of that time. Parallel-safe: a per-cell field, decomposed and
// reconstructed like T.

IOobject TpeakHeader
(
    "Tpeak",
    runTime.timeName(),
    mesh,
    IOobject::READ_IF_PRESENT,
    IOobject::AUTO_WRITE
);
const bool TpeakFound = TpeakHeader.typeHeaderOk<volScalarField>(true);

volScalarField Tpeak
(
    TpeakHeader,
    mesh,
    dimensionedScalar("zero", dimTemperature, 0),
    zeroGradientFvPatchScalarField::typeName
);

// The running maximum, after each time step's energy and VoF solve
auto updatePeakTemperature = [&]()
{
    const volScalarField a(metalFraction(alpha1, voidfraction));
    scalarField& peak = Tpeak.primitiveFieldRef();
    forAll(peak, celli)
    {
        if (a[celli] >= 0.5 && T[celli] > peak[celli])
        {
            peak[celli] = T[celli];
        }
    }
    Tpeak.correctBoundaryConditions();
};

if (!TpeakFound)
{
    updatePeakTemperature();
}
