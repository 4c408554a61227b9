/*---------------------------------------------------------------------------*\
  slm-couple: slmModels -- momentum sources: surface tension: height-function curvature
\*---------------------------------------------------------------------------*/

#include "heightFunctionCurvature.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "emptyPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::curvatureModels::heightFunctionCurvature::heightFunctionCurvature
(
    const fvMesh& mesh
)
:
    mesh_(mesh),
    nbr_(mesh.nCells()),
    extent_(mesh.nCells(), Zero),
    nLast_(0),
    nFallbackLast_(0),
    nFallbackTotal_(0)
{
    const labelList& own = mesh.faceOwner();
    const labelList& nei = mesh.faceNeighbour();
    const vectorField& Sf = mesh.faceAreas();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    forAll(nbr_, celli)
    {
        nbr_[celli] = NONE;
    }

    forAll(own, facei)
    {
        const vector n = Sf[facei]/mag(Sf[facei]);
        label axis = 0;
        for (label i = 1; i < 3; ++i)
        {
            if (mag(n[i]) > mag(n[axis])) axis = i;
        }
        // A face not aligned with an axis leaves that direction NONE: the
        // columns through it are not used
        if (mag(n[axis]) < 0.99)
        {
            continue;
        }
        // Owner side: the face normal points out of the owner
        const label dirOwn = 2*axis + (n[axis] > 0 ? 0 : 1);
        const label dirNei = 2*axis + (n[axis] > 0 ? 1 : 0);

        if (facei < mesh.nInternalFaces())
        {
            nbr_[own[facei]][dirOwn] = nei[facei];
            nbr_[nei[facei]][dirNei] = own[facei];
        }
        else
        {
            const polyPatch& pp = patches[patches.whichPatch(facei)];
            if
            (
                isA<symmetryPolyPatch>(pp)
             || isA<symmetryPlanePolyPatch>(pp)
             || isA<emptyPolyPatch>(pp)
            )
            {
                nbr_[own[facei]][dirOwn] = MIRROR;
            }
        }
    }

    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    forAll(cellPts, celli)
    {
        vector lo(VGREAT, VGREAT, VGREAT);
        vector hi(-VGREAT, -VGREAT, -VGREAT);
        for (const label pi : cellPts[celli])
        {
            lo = min(lo, pts[pi]);
            hi = max(hi, pts[pi]);
        }
        extent_[celli] = hi - lo;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::curvatureModels::heightFunctionCurvature::step
(
    label celli,
    label axis,
    label& sign
) const
{
    const label next = nbr_[celli][2*axis + (sign > 0 ? 0 : 1)];
    if (next == MIRROR)
    {
        // The mirror image of this cell is itself; walking on from the image
        // is walking back from the cell: the caller's next step turns round
        sign = -sign;
        return celli;
    }
    return next == NONE ? -1 : next;
}


Foam::label Foam::curvatureModels::heightFunctionCurvature::offset
(
    label celli,
    label axis,
    label k
) const
{
    if (k == 0 || celli < 0)
    {
        return celli;
    }
    label sign = k;
    return step(celli, axis, sign);
}


bool Foam::curvatureModels::heightFunctionCurvature::height
(
    const scalarField& a,
    label celli,
    label d,
    bool metalBelow,
    scalar& H
) const
{
    // Each way along d until the first cell of the phase that belongs on
    // that side (full below the surface if the metal is below, empty above),
    // at most maxReach_ cells; the cells beyond it are taken as that phase,
    // so that every column of the stencil measures from the same origin
    // (maxReach_ cells below its centre) however far its surface sits
    H = a[celli]*extent_[celli][d];
    for (label side = 0; side < 2; ++side)
    {
        label s = side == 0 ? -1 : 1;
        const scalar want = (side == 0) == metalBelow ? 1 : 0;
        label c = celli;
        label k = 0;
        bool reached = false;
        while (!reached && k < maxReach_)
        {
            c = step(c, d, s);
            if (c < 0)
            {
                return false;
            }
            ++k;
            H += a[c]*extent_[c][d];
            reached = mag(a[c] - want) <= phaseTol_;
        }
        if (!reached)
        {
            return false;
        }
        H += want*(maxReach_ - k)*extent_[celli][d];
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::curvatureModels::heightFunctionCurvature::curvatureAlong
(
    const scalarField& a,
    label celli,
    label d,
    bool metalBelow,
    scalar& K
) const
{
    const label t1 = (d + 1) % 3;
    const label t2 = (d + 2) % 3;

    // H[i][j]: the column i - 1 steps along t1 and j - 1 along t2
    scalar H[3][3];
    for (label i = 0; i < 3; ++i)
    {
        const label ci = offset(celli, t1, i - 1);
        for (label j = 0; j < 3; ++j)
        {
            const label cij = offset(ci, t2, j - 1);
            if (cij < 0 || !height(a, cij, d, metalBelow, H[i][j]))
            {
                return false;
            }
        }
    }

    const scalar dx = extent_[celli][t1];
    const scalar dy = extent_[celli][t2];
    const scalar Hx = (H[2][1] - H[0][1])/(2*dx);
    const scalar Hy = (H[1][2] - H[1][0])/(2*dy);
    const scalar Hxx = (H[2][1] - 2*H[1][1] + H[0][1])/sqr(dx);
    const scalar Hyy = (H[1][2] - 2*H[1][1] + H[1][0])/sqr(dy);
    const scalar Hxy = (H[2][2] - H[2][0] - H[0][2] + H[0][0])/(4*dx*dy);

    K =
      - (Hxx*(1 + sqr(Hy)) + Hyy*(1 + sqr(Hx)) - 2*Hxy*Hx*Hy)
       /pow(1 + sqr(Hx) + sqr(Hy), 1.5);
    return true;
}


void Foam::curvatureModels::heightFunctionCurvature::correct
(
    const volScalarField& alpha1,
    const volVectorField& gradAlpha,
    const scalarField& mask,
    volScalarField& K
)
{
    const scalarField& a = alpha1.primitiveField();
    scalarField& Kc = K.primitiveFieldRef();

    label nCells = 0;
    label nFallback = 0;

    // 1: heights along the normal's largest component, else its second
    // (near a diagonal the columns of the first may not reach the surface)
    labelList missing;
    boolList valid(a.size(), false);
    scalarField Khf(a.size(), 0);
    forAll(a, celli)
    {
        if (mask[celli] <= 0)
        {
            continue;
        }
        ++nCells;

        const vector& g = gradAlpha[celli];
        label order[3] = {0, 1, 2};
        for (label i = 0; i < 2; ++i)
        {
            for (label j = i + 1; j < 3; ++j)
            {
                if (mag(g[order[j]]) > mag(g[order[i]]))
                {
                    Swap(order[i], order[j]);
                }
            }
        }
        for (label k = 0; k < 2 && !valid[celli]; ++k)
        {
            const label d = order[k];
            valid[celli] = curvatureAlong(a, celli, d, g[d] < 0, Khf[celli]);
        }
        if (!valid[celli])
        {
            missing.append(celli);
        }
    }

    // 2: a cell without heights takes the mean of the heights curvatures
    // of the 3 x 3 x 3 cells around it (Popinet 2009); with none, it keeps
    // the caller's curvature (counted)
    for (const label celli : missing)
    {
        scalar sum = 0;
        label n = 0;
        for (label i = -1; i <= 1; ++i)
        {
            const label ci = offset(celli, 0, i);
            for (label j = -1; j <= 1 && ci >= 0; ++j)
            {
                const label cj = offset(ci, 1, j);
                for (label k = -1; k <= 1 && cj >= 0; ++k)
                {
                    const label c = offset(cj, 2, k);
                    if (c >= 0 && valid[c])
                    {
                        sum += Khf[c];
                        ++n;
                    }
                }
            }
        }
        if (n > 0)
        {
            Kc[celli] = sum/n;
        }
        else
        {
            ++nFallback;
        }
    }
    forAll(a, celli)
    {
        if (valid[celli])
        {
            Kc[celli] = Khf[celli];
        }
    }

    K.correctBoundaryConditions();

    nLast_ = returnReduce(nCells, sumOp<label>());
    nFallbackLast_ = returnReduce(nFallback, sumOp<label>());
    nFallbackTotal_ += nFallbackLast_;
}


// ************************************************************************* //
