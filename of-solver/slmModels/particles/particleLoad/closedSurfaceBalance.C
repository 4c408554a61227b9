#include "closedSurfaceBalance.H"
#include "fvc.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::closedSurfaceBalance::closedSurfaceBalance(const dictionary& flowDict)
:
    active_(flowDict.lookupOrDefault<Switch>("particleSurfaceBalance", true)),
    wispTol_
    (
        flowDict.lookupOrDefault<scalar>("particleSurfaceBalanceWisp", 1e-3)
    ),
    removed_(Zero),
    nSurfaces_(0)
{
    if (!(wispTol_ >= 0 && wispTol_ < 1))
    {
        FatalIOErrorInFunction(flowDict)
            << "flow/particleSurfaceBalanceWisp " << wispTol_
            << ": expected a melt fraction in [0, 1) (default 1e-3)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::closedSurfaceBalance::correct
(
    const volScalarField& alpha1,
    const surfaceScalarField& fluidFaces,
    const surfaceScalarField& restFaces,
    const particlePainter& painter,
    const label nParticles,
    volVectorField& rest
)
{
    removed_ = Zero;
    nSurfaces_ = 0;
    if (!active_ || nParticles == 0)
    {
        return;
    }

    const fvMesh& mesh = rest.mesh();
    const label nCells = mesh.nCells();
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const scalarField& V = mesh.V();

    // Connected closed surfaces: union-find over the cells
    labelList parent(identity(nCells));
    auto find = [&](label c)
    {
        while (parent[c] != c)
        {
            parent[c] = parent[parent[c]];
            c = parent[c];
        }
        return c;
    };
    auto join = [&](const label a, const label b)
    {
        const label ra = find(a), rb = find(b);
        if (ra != rb) parent[max(ra, rb)] = min(ra, rb);
    };
    boolList band(nCells, false);
    forAll(own, f)
    {
        if (fluidFaces[f] != 0 || restFaces[f] != 0)
        {
            join(own[f], nei[f]);
            band[own[f]] = band[nei[f]] = true;
        }
    }
    forAll(mesh.boundary(), patchi)
    {
        const labelUList& fc = mesh.boundary()[patchi].faceCells();
        const fvsPatchScalarField& ff = fluidFaces.boundaryField()[patchi];
        const fvsPatchScalarField& rf = restFaces.boundaryField()[patchi];
        if (ff.empty()) continue;
        forAll(fc, i)
        {
            if (ff[i] != 0 || rf[i] != 0) band[fc[i]] = true;
        }
    }
    for (label pi = 0; pi < nParticles; ++pi)
    {
        const DynamicList<label>& cells = painter.cells(pi);
        forAll(cells, i)
        {
            band[cells[i]] = true;
            join(cells[0], cells[i]);
        }
    }

    // A surface that reaches the domain's boundary is closed there by the
    // walls (their contact and pressure), not by the particles alone: its
    // net force is not zero and is not the particles' (particle-on-melt:
    // the pool meets the walls). It reaches a wall where a cell at the wall
    // holds melt, not a wisp: isoAdvector leaves melt fractions of 1e-6-1e-4
    // in the gas, and one such wisp at a wall, joined to melt-wets-particle's
    // drop by its tiny face forces, opened the drop's surface and switched
    // its balance off for tens of steps (docs/contact.md). A wisp's force
    // stays in the net of the surface it touches. (A face-force threshold
    // would not do: a flat pool's surface carries almost none at the walls)
    const scalarField& melt = alpha1.primitiveField();
    labelHashSet open;
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& fp = mesh.boundary()[patchi];
        if (fp.coupled()) continue;
        for (const label c : fp.faceCells())
        {
            if (band[c] && melt[c] > wispTol_) open.insert(find(c));
        }
    }

    // The net force of each surface, in the measure of the momentum
    // equation: the fluid's part reconstructed as UEqn.H does, the
    // particles' rest as the load books it (V x solid fraction x rest)
    const volVectorField fFluid(fvc::reconstruct(fluidFaces*mesh.magSf()));
    const scalarField& eps = painter.eps().primitiveField();
    Map<vector> net;
    forAll(band, c)
    {
        if (!band[c]) continue;
        const vector F(V[c]*(fFluid[c] + (1 - eps[c])*rest[c]));
        const label r = find(c);
        auto it = net.find(r);
        if (it.found()) { *it += F; } else { net.insert(r, F); }
    }

    // Each particle's share: the size of its own rest
    scalarList weight(nParticles, Zero);
    scalarList solidVolume(nParticles, Zero);
    labelList root(nParticles, -1);
    Map<scalar> total;
    for (label pi = 0; pi < nParticles; ++pi)
    {
        const DynamicList<label>& cells = painter.cells(pi);
        const DynamicList<scalar>& solid = painter.solid(pi);
        if (cells.empty()) continue;
        vector Fp(Zero);
        forAll(cells, i)
        {
            Fp += V[cells[i]]*solid[i]*rest[cells[i]];
            solidVolume[pi] += V[cells[i]]*solid[i];
        }
        root[pi] = find(cells[0]);
        if (open.found(root[pi]))
        {
            root[pi] = -1;
            continue;
        }
        weight[pi] = mag(Fp);
        auto it = total.find(root[pi]);
        if (it.found()) { *it += weight[pi]; } else { total.insert(root[pi], weight[pi]); }
    }

    // Taken off each particle as a uniform density over its solid volume
    for (label pi = 0; pi < nParticles; ++pi)
    {
        if (root[pi] < 0 || solidVolume[pi] <= VSMALL) continue;
        const scalar W = total[root[pi]];
        if (W <= VSMALL) continue;
        const vector Rp(net[root[pi]]*weight[pi]/W);
        const vector d(Rp/solidVolume[pi]);
        for (const label c : painter.cells(pi))
        {
            rest[c] -= d;
        }
        removed_ += Rp;
    }
    forAllConstIters(total, it)
    {
        if (*it > VSMALL) ++nSurfaces_;
    }
}


// ************************************************************************* //
