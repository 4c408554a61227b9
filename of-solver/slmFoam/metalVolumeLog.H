// One parseable line: the metal volume, melt plus particles, at `stage`
{
    const Pair<scalar> mv(meltCheck::metalVolume(alpha1, voidfraction));
    Info<< "metalVolume stage=" << metalVolumeStage
        << " time=" << runTime.value()
        << " melt=" << mv.first() << " particles=" << mv.second()
        << " total=" << mv.first() + mv.second() << endl;
}
