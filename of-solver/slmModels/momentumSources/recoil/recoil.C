/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: recoil pressure
\*---------------------------------------------------------------------------*/

#include "recoil.H"
#include "momentumSourceList.H"
#include "fvc.H"
#include "makeMomentumSource.H"

makeMomentumSource(recoil)

namespace
{
    const Foam::scalar Rgas = 8.314462618;   // J/(mol K)
}

Foam::momentumSources::recoil::recoil
(
    const dictionary& dict,
    const momentumSourceList& sources
)
:
    momentumSource(dict, sources),
    alpha1_(sources.surfaceAlpha()),
    T_(needT()),
    p0_(dict.lookupOrDefault<scalar>("p0", 101325)),
    Lv_(dict.get<scalar>("Lv")),
    M_(dict.get<scalar>("molarMass")),
    Tb_(dict.get<scalar>("Tboil"))
{
    if (p0_ <= 0 || Lv_ <= 0 || M_ <= 0 || Tb_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "recoil needs p0, Lv, molarMass and Tboil > 0 (p0 " << p0_
            << ", Lv " << Lv_ << ", molarMass " << M_ << ", Tboil " << Tb_
            << ")" << exit(FatalIOError);
    }
    if (M_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "molarMass " << M_ << " is in kg/mol (Ti-6Al-4V: 0.0446)"
            << exit(FatalIOError);
    }
}


Foam::tmp<Foam::volScalarField>
Foam::momentumSources::recoil::pRecoil() const
{
    const fvMesh& mesh = T_.mesh();
    tmp<volScalarField> tp
    (
        new volScalarField
        (
            IOobject("pRecoil", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar(dimPressure, Zero)
        )
    );
    volScalarField& p = tp.ref();
    const scalar c = Lv_*M_/(Rgas*Tb_);

    auto pr = [&](scalar T)
    {
        T = max(T, SMALL);
        return 0.54*p0_*Foam::exp(c*(T - Tb_)/T);
    };

    forAll(p, i)
    {
        p[i] = pr(T_[i]);
    }
    forAll(p.boundaryField(), pi)
    {
        fvPatchScalarField& pp = p.boundaryFieldRef()[pi];
        const fvPatchScalarField& Tp = T_.boundaryField()[pi];
        forAll(pp, fi)
        {
            pp[fi] = pr(Tp[fi]);
        }
    }
    return tp;
}


Foam::tmp<Foam::surfaceScalarField>
Foam::momentumSources::recoil::faceForce() const
{
    return fvc::interpolate(pRecoil())*fvc::snGrad(alpha1_);
}


Foam::scalar Foam::momentumSources::recoil::pMax() const
{
    return 0.54*p0_*Foam::exp(Lv_*M_/(Rgas*Tb_));
}


void Foam::momentumSources::recoil::report(Ostream& os) const
{
    os  << "    recoil pressure: 0.54 p0 exp(Lv M (T - Tb)/(R T Tb)), p0 " << p0_
        << " Pa, Lv " << Lv_ << " J/kg, M " << M_ << " kg/mol, Tb " << Tb_
        << " K; bounded by " << pMax() << " Pa as T -> infinity" << endl;
}
