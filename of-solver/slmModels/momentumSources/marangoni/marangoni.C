/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: Marangoni stress
\*---------------------------------------------------------------------------*/

#include "marangoni.H"
#include "surfaceTension.H"
#include "momentumSourceList.H"
#include "fvc.H"
#include "makeMomentumSource.H"

makeMomentumSource(marangoni)

Foam::momentumSources::marangoni::marangoni
(
    const dictionary& dict,
    const momentumSourceList& sources
)
:
    momentumSource(dict, sources),
    alpha1_(sources.surfaceAlpha()),
    melt_(sources.alpha1()),
    eps_(sources.voidfraction()),
    T_(needT()),
    dSigmadT_(dict.get<scalar>("dSigmadT")),
    clip_(false),
    Tf_(0),
    nClipped_(0),
    nClippedTotal_(0)
{
    const surfaceTension* st = sources.surfaceTension();
    if (st && dSigmadT_ != 0)
    {
        clip_ = st->floorTemperature(Tf_);
    }
}


Foam::tmp<Foam::volVectorField>
Foam::momentumSources::marangoni::force(const volVectorField* nHat) const
{
    const volVectorField gradAlpha(fvc::grad(alpha1_));

    // A tangential stress only where the surface is liquid: with the
    // particles in the free surface, |grad alpha'| no more than the melt's
    // |grad alpha1| (zero on a particle's bare surface, which is solid; the
    // same number where no particle is painted)
    const volScalarField magGradAlpha
    (
        eps_
      ? min(mag(gradAlpha), mag(fvc::grad(melt_)))
      : mag(gradAlpha)
    );

    // T clipped at the floor temperature: dSigmadT grad(Tc) is the gradient
    // of the floored sigma (dSigmadT < 0: floored above Tf; > 0: below)
    tmp<volScalarField> tTc(new volScalarField("Tmarangoni", T_));
    if (clip_)
    {
        volScalarField& Tc = tTc.ref();
        // an interface cell: |grad alpha1| dx above 1e-6 (alpha1 not 0 or 1
        // by round-off)
        const scalarField& V = alpha1_.mesh().V();
        label n = 0;
        forAll(Tc, i)
        {
            const bool beyond = dSigmadT_ < 0 ? Tc[i] > Tf_ : Tc[i] < Tf_;
            if (beyond)
            {
                Tc[i] = Tf_;
                if (magGradAlpha[i]*Foam::cbrt(V[i]) > 1e-6)
                {
                    ++n;
                }
            }
        }
        forAll(Tc.boundaryField(), pi)
        {
            fvPatchScalarField& tp = Tc.boundaryFieldRef()[pi];
            forAll(tp, fi)
            {
                tp[fi] = dSigmadT_ < 0 ? min(tp[fi], Tf_) : max(tp[fi], Tf_);
            }
        }
        nClipped_ = returnReduce(n, sumOp<label>());
        nClippedTotal_ += nClipped_;
    }
    const volVectorField gradT(fvc::grad(tTc()));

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


Foam::tmp<Foam::surfaceScalarField>
Foam::momentumSources::marangoni::faceForce() const
{
    const surfaceTension* st = sources_.surfaceTension();
    const volVectorField* nHat = st ? &st->nHat() : nullptr;
    const fvMesh& mesh = alpha1_.mesh();
    return (fvc::interpolate(force(nHat)) & mesh.Sf())/mesh.magSf();
}


void Foam::momentumSources::marangoni::report(Ostream& os) const
{
    os  << "    Marangoni: dSigmadT " << dSigmadT_
        << " N/(m K), tangential gradient of T times |grad alpha1|"
        << (eps_ ? " (normal of alpha1 + (1 - eps); |grad| no more than the melt's)" : "");
    if (clip_)
    {
        os  << "; T clipped at " << Tf_ << " K, where sigma(T) reaches its"
            << " floor (interface cells beyond it counted)";
    }
    os  << endl;
}
