// slmFoam -dumpProperties '(T1 T2 ...)': the material tables of the case
// through the solver's own code, one line per material and temperature:
//   property <material> <T> <rho> <C> <k> <E>
if (args.found("dumpProperties"))
{
    const scalarList Ts(args.lookup("dumpProperties")());
    IOdictionary slmDict
    (
        IOobject
        (
            "slmProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    IOdictionary matDict
    (
        IOobject
        (
            "materialProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const slmMaterial metal(matDict, slmDict.get<word>("metal"), true);
    const slmMaterial gas(matDict, slmDict.get<word>("gas"), false);
    Sout.precision(15);
    Info<< "# property material T rho C k E" << nl;
    for (const slmMaterial* m : {&metal, &gas})
    {
        for (const scalar t : Ts)
        {
            Info<< "property " << m->name() << ' ' << t << ' ' << m->rho(t)
                << ' ' << m->C(t) << ' ' << m->k(t) << ' ' << m->E(t) << nl;
        }
    }
    Info<< "metal " << metal.name() << " solidus " << metal.Ts()
        << " liquidus " << metal.Tl() << " boiling " << metal.Tlv() << nl
        << endl;
    return 0;
}
