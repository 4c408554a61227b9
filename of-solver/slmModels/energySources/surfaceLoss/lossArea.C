/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- lossArea
\*---------------------------------------------------------------------------*/

#include "lossArea.H"
#include "slmThermo.H"
#include "fvc.H"


const Foam::Enum<Foam::lossArea::form> Foam::lossArea::formNames
({
    { form::paper, "paper" },
    { form::metalCells, "metalCells" },
});


Foam::lossArea::lossArea(const dictionary* dict)
:
    form_(form::metalCells)
{
    word w;
    if (dict && dict->readIfPresent("lossArea", w))
    {
        if (!formNames.found(w))
        {
            FatalIOErrorInFunction(*dict)
                << "entry 'lossArea' of " << dict->name() << " must be one of "
                << formNames.sortedToc() << ", not '" << w << "'"
                << exit(FatalIOError);
        }
        form_ = formNames[w];
    }
}


Foam::word Foam::lossArea::name() const
{
    return formNames[form_];
}


Foam::tmp<Foam::volScalarField> Foam::lossArea::density
(
    const volScalarField& alphaMetal,
    slmThermo& thermo
) const
{
    const volScalarField magGrad(mag(fvc::grad(alphaMetal)));
    if (form_ == form::paper)
    {
        return tmp<volScalarField>::New
        (
            "surfaceDensity",
            magGrad*2*thermo.rhoCp()/thermo.rhoCsum()
        );
    }

    const fvMesh& mesh = alphaMetal.mesh();
    const scalarField& V = mesh.V();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const label nCells = mesh.nCells();

    // A field of cell values only, for its coupled patches' neighbour values
    auto cellField = [&](const word& name)
    {
        return volScalarField
        (
            IOobject(name, mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("zero", dimless, 0)
        );
    };
    // Adds, for every face, the neighbour's value of f times the cell's
    // own factor g (1 when none) to sum
    auto addNeighbours = [&]
    (
        volScalarField& f,
        const scalarField* g,
        scalarField& sum
    )
    {
        f.correctBoundaryConditions();
        forAll(nei, facei)
        {
            const label o = own[facei], n = nei[facei];
            sum[o] += (g ? (*g)[o] : 1)*f[n];
            sum[n] += (g ? (*g)[n] : 1)*f[o];
        }
        forAll(f.boundaryField(), patchi)
        {
            const fvPatchScalarField& fp = f.boundaryField()[patchi];
            if (fp.coupled())
            {
                const scalarField fn(fp.patchNeighbourField());
                const labelUList& fc = fp.patch().faceCells();
                forAll(fc, k)
                {
                    sum[fc[k]] += (g ? (*g)[fc[k]] : 1)*fn[k];
                }
            }
        }
    };

    // Metal heat capacity of each cell (J/K)
    const scalarField& rho1 = thermo.rhoMetal().primitiveField();
    const scalarField& C1 = thermo.CMetal().primitiveField();
    scalarField frac(nCells);
    volScalarField wField(cellField("lossAreaWeight"));
    scalarField& w = wField.primitiveFieldRef();
    forAll(frac, i)
    {
        frac[i] = min(max(alphaMetal[i], scalar(0)), scalar(1));
        w[i] = frac[i]*rho1[i]*C1[i]*V[i];
    }

    // The metal heat capacity beside each cell
    scalarField beside(nCells, 0);
    addNeighbours(wField, nullptr, beside);

    // Each cell keeps alpha' of its area; the rest, per unit of the metal
    // heat capacity beside it, goes to its neighbours
    scalarField area(nCells, 0);
    volScalarField share(cellField("lossAreaShare"));
    forAll(area, i)
    {
        const scalar a = magGrad[i]*V[i];
        if (beside[i] > VSMALL)
        {
            area[i] = frac[i]*a;
            share[i] = (1 - frac[i])*a/beside[i];
        }
        else
        {
            area[i] = a;
        }
    }
    addNeighbours(share, &w, area);

    tmp<volScalarField> tdensity
    (
        new volScalarField
        (
            IOobject("surfaceDensity", mesh.time().timeName(), mesh),
            mesh,
            dimensionedScalar("zero", dimless/dimLength, 0)
        )
    );
    tdensity.ref().primitiveFieldRef() = area/V;
    tdensity.ref().correctBoundaryConditions();
    return tdensity;
}


// ************************************************************************* //
