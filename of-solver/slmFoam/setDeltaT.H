// Adjustable time step: flow Courant, interface Courant and (with surface
// tension) the capillary limit dt < maxCapillaryCo sqrt((rho1 + rho2) dx^3
// /(2 pi sigma)); a floor minDeltaT that is counted in the log

if (adjustTimeStep)
{
    const scalar maxDeltaTFact =
        min(maxCo/(CoNum + SMALL), maxAlphaCo/(alphaCoNum + SMALL));

    // Grow by at most 20 %, damped; shrink at once
    const scalar deltaTFact =
        min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);

    scalar dt = min(deltaTFact*runTime.deltaTValue(), maxDeltaT);

    const scalar dtCap =
        flowTerms.maxCapillaryCo()*flowTerms.capillaryDeltaT();

    if (dt > dtCap)
    {
        dt = dtCap;
        Info<< "deltaT at the capillary limit " << dtCap << endl;
    }

    runTime.setDeltaT(flowTerms.limitDeltaT(dt));

    Info<< "deltaT = " << runTime.deltaTValue() << endl;
}
