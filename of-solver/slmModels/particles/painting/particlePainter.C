/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam
\*---------------------------------------------------------------------------*/

#include "particlePainter.H"
#include "stageTimers.H"
#include "fvc.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "Random.H"
#include "Pstream.H"

#include <cstring>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::treeBoundBoxList& Foam::particlePainter::cellBb() const
{
    if (cellBb_.size() != mesh_.nCells())
    {
        const cellList& cells = mesh_.cells();
        const faceList& faces = mesh_.faces();
        const pointField& points = mesh_.points();

        cellBb_.setSize(mesh_.nCells());
        forAll(cells, celli)
        {
            cellBb_[celli] = treeBoundBox(cells[celli].points(faces, points));
        }
    }
    return cellBb_;
}


const Foam::indexedOctree<Foam::treeDataCell>&
Foam::particlePainter::tree() const
{
    if (!tree_.valid())
    {
        // As polyMesh::cellTree(), but with cached cell bounding boxes
        treeBoundBox overallBb(mesh_.points());
        Random rndGen(261782);
        overallBb = overallBb.extend(rndGen, 1e-4);
        overallBb.min() -= point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);
        overallBb.max() += point(ROOTVSMALL, ROOTVSMALL, ROOTVSMALL);

        tree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(true, mesh_, polyMesh::CELL_TETS),
                overallBb,
                8,      // maxLevel
                10,     // leafsize
                5.0     // duplicity
            )
        );
    }
    return tree_();
}


Foam::scalar Foam::particlePainter::solidFraction
(
    const treeBoundBox& bb,
    const point& centre,
    const scalar radius
) const
{
    const scalar r2 = sqr(radius);

    // Nearest and farthest points of the box from the centre
    scalar near2 = 0;
    scalar far2 = 0;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        const scalar lo = bb.min()[d] - centre[d];
        const scalar hi = bb.max()[d] - centre[d];
        if (lo > 0)
        {
            near2 += sqr(lo);
        }
        else if (hi < 0)
        {
            near2 += sqr(hi);
        }
        far2 += max(sqr(lo), sqr(hi));
    }

    if (near2 >= r2)
    {
        return 0;
    }
    if (far2 <= r2)
    {
        return 1;
    }

    // Partly covered: sample the box on nSample^3 cell-centred points
    const vector span = bb.span()/scalar(nSample_);
    label nInside = 0;
    for (label i = 0; i < nSample_; ++i)
    {
        const scalar dx = bb.min().x() + (i + 0.5)*span.x() - centre.x();
        for (label j = 0; j < nSample_; ++j)
        {
            const scalar dy = bb.min().y() + (j + 0.5)*span.y() - centre.y();
            const scalar dxy2 = sqr(dx) + sqr(dy);
            if (dxy2 >= r2)
            {
                continue;
            }
            for (label k = 0; k < nSample_; ++k)
            {
                const scalar dz =
                    bb.min().z() + (k + 0.5)*span.z() - centre.z();
                if (dxy2 + sqr(dz) < r2)
                {
                    ++nInside;
                }
            }
        }
    }

    return scalar(nInside)/scalar(nSample_*nSample_*nSample_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::particlePainter::particlePainter
(
    const fvMesh& mesh,
    volScalarField& eps,
    const label nSample
)
:
    mesh_(mesh),
    eps_(eps),
    nSample_(max(label(1), nSample)),
    cellBb_(),
    tree_(),
    isPainted_(mesh.nCells(), false),
    cells_(),
    solid_(),
    nCentre_(),
    painted_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::particlePainter::paint(const std::vector<slm_particle>& particles)
{
    scalarField& eps = eps_.primitiveFieldRef();

    // Undo the previous painting: O(previously painted cells)
    for (const label celli : painted_)
    {
        eps[celli] = 1;
        isPainted_[celli] = false;
    }
    painted_.clear();

    const label n = label(particles.size());
    cells_.setSize(n);
    solid_.setSize(n);
    nCentre_.setSize(n);

    const indexedOctree<treeDataCell>& tree = this->tree();
    const treeBoundBoxList& bbs = cellBb();
    const volVectorField& C = mesh_.C();

    for (label pi = 0; pi < n; ++pi)
    {
        const slm_particle& prt = particles[pi];
        const point centre(prt.x[0], prt.x[1], prt.x[2]);
        const scalar r = prt.radius;
        const scalar r2 = sqr(r);

        cells_[pi].clear();
        solid_[pi].clear();
        nCentre_[pi] = 0;

        const treeBoundBox searchBb(centre - vector(r, r, r), centre + vector(r, r, r));
        const labelList candidates(tree.findBox(searchBb));

        for (const label celli : candidates)
        {
            const scalar f = solidFraction(bbs[celli], centre, r);

            if (magSqr(C[celli] - centre) < r2)
            {
                ++nCentre_[pi];
            }

            if (f > 0)
            {
                cells_[pi].append(celli);
                solid_[pi].append(f);
                eps[celli] -= f;
                if (!isPainted_[celli])
                {
                    isPainted_[celli] = true;
                    painted_.append(celli);
                }
            }
        }
    }

    // Overlapping particles: the solid cannot exceed the cell
    for (const label celli : painted_)
    {
        eps[celli] = max(eps[celli], scalar(0));
    }

    eps_.correctBoundaryConditions();
}


void Foam::particlePainter::unpaint(const label pi)
{
    scalarField& eps = eps_.primitiveFieldRef();
    forAll(cells_[pi], i)
    {
        const label celli = cells_[pi][i];
        eps[celli] = min(eps[celli] + solid_[pi][i], scalar(1));
    }
    cells_[pi].clear();
    solid_[pi].clear();
    nCentre_[pi] = 0;
    eps_.correctBoundaryConditions();
}


Foam::label Foam::particlePainter::nPaintedCells() const
{
    return returnReduce(painted_.size(), sumOp<label>());
}


std::vector<slm_particle_force> Foam::particlePainter::loads
(
    const std::vector<slm_particle>& particles,
    const volScalarField* T
) const
{
    const label n = label(particles.size());

    // Per particle: nCells, solid volume, integral of T over the solid
    const label nVal = 3;
    scalarList values(nVal*n, Zero);

    if (n > 0)
    {
        const scalarField& V = mesh_.V();

        for (label pi = 0; pi < n; ++pi)
        {
            scalar Vs = 0;
            scalar TVs = 0;
            forAll(cells_[pi], i)
            {
                const label celli = cells_[pi][i];
                const scalar dVs = solid_[pi][i]*V[celli];
                Vs += dVs;
                if (T)
                {
                    TVs += dVs*(*T)[celli];
                }
            }

            scalar* v = &values[nVal*pi];
            v[0] = nCentre_[pi];
            v[1] = Vs;
            v[2] = TVs;
        }
    }

    {
        const stageTimers::scope timedSums(stageTimers::particleReductions);
        Pstream::listCombineGather(values, plusEqOp<scalar>());
        Pstream::listCombineScatter(values);
    }

    std::vector<slm_particle_force> result(n);
    for (label pi = 0; pi < n; ++pi)
    {
        const scalar* v = &values[nVal*pi];
        slm_particle_force& pf = result[pi];
        std::memset(&pf, 0, sizeof(pf));
        pf.id = particles[pi].id;
        pf.n_cells = int64_t(std::llround(v[0]));
        pf.solid_volume = v[1];
        pf.mean_temperature = (T && v[1] > 0) ? v[2]/v[1] : 0;
    }

    return result;
}


// ************************************************************************* //
