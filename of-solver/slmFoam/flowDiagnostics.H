// One parseable line per time step, after the last pressure corrector (capDt:
// the capillary limit the step is held to, maxCapillaryCo x Brackbill's):
// slmFlow: time= dt= alphaMin= alphaMax= metalVolume= metalVolumeChange=
//          maxU= maxT= capDt= pIters= UIters= alphaBounded= dtFloored=
//          sigmaFloored= marangoniClipped= heightFallback=
{
    const scalarField& a = alpha1.primitiveField();
    const scalar metalVol = gSum(a*mesh.V().field());
    const scalar maxT =
        mesh.foundObject<volScalarField>("T")
      ? gMax(mesh.lookupObject<volScalarField>("T").primitiveField())
      : 0;

    Info<< "slmFlow: time=" << runTime.value()
        << " dt=" << runTime.deltaTValue()
        << " alphaMin=" << gMin(a)
        << " alphaMax=" << gMax(a)
        << " metalVolume=" << metalVol
        << " metalVolumeChange="
        << (metalVol - flowMetalVolume0)/max(flowMetalVolume0, VSMALL)
        << " maxU=" << gMax(mag(U.primitiveField())())
        << " maxT=" << maxT
        << " capDt=" << flowTerms.maxCapillaryCo()*flowTerms.capillaryDeltaT()
        << " pIters=" << flowPIters
        << " UIters=" << flowUIters
        << " alphaBounded=" << flowAlphaBoundedTotal
        << " dtFloored=" << flowTerms.nDeltaTFloored()
        << " sigmaFloored=" << flowTerms.nSigmaFlooredTotal()
        << " marangoniClipped=" << flowTerms.nMarangoniClippedTotal()
        << " heightFallback=" << flowTerms.nHeightFallbackTotal()
        << endl;

    flowPIters = 0;
    flowUIters = 0;
}
