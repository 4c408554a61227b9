/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- laserSource
\*---------------------------------------------------------------------------*/

#include "laserSource.H"
#include "fvMesh.H"
#include "Time.H"
#include "mathematicalConstants.H"
#include "calculatedFvPatchFields.H"
#include "PstreamReduceOps.H"
#include <map>
#include <vector>
#include <algorithm>

using Foam::constant::mathematical::pi;

namespace
{
    Foam::scalar positiveEntry
    (
        const Foam::dictionary& d,
        const Foam::word& key,
        bool allowZero = false
    )
    {
        using namespace Foam;
        const scalar v = d.get<scalar>(key);
        if (!(v > 0) && !(allowZero && v == 0))
        {
            FatalIOErrorInFunction(d)
                << "entry '" << key << "' of " << d.name() << " must be "
                << (allowZero ? ">= 0" : "> 0") << ", not " << v
                << exit(FatalIOError);
        }
        return v;
    }
}


Foam::laserSource::laserSource
(
    const fvMesh& mesh,
    const dictionary& dict,
    const slmMaterial& metal,
    bool beerLambert
)
:
    mesh_(mesh),
    metal_(metal),
    beerLambert_(beerLambert),
    P_(positiveEntry(dict, "power", true)),
    R0_(positiveEntry(dict, "radius")),
    lambda_(dict.found("wavelength") ? positiveEntry(dict, "wavelength") : 1.07e-6),
    zf_(dict.lookupOrDefault<scalar>("focus", mesh.bounds().max().z())),
    absorptivity_(dict.found("absorptivity") ? positiveEntry(dict, "absorptivity") : 1.0),
    gamma1_(dict.found("gamma1") ? positiveEntry(dict, "gamma1") : 1.44e4),
    gamma2_(0),
    gamma2Auto_(true),
    path_(dict.subDict("path"), mesh.bounds()),
    S_
    (
        IOobject
        (
            "laserSource",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", dimPower/dimVolume, 0),
        calculatedFvPatchScalarField::typeName
    ),
    incident_(0),
    absorbed_(0),
    transmitted_(0),
    on_(false),
    pos_(Zero)
{
    if (absorptivity_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "entry 'absorptivity' of " << dict.name()
            << " must be in (0, 1], not " << absorptivity_
            << exit(FatalIOError);
    }
    if (dict.found("gamma2"))
    {
        ITstream& is = dict.lookup("gamma2");
        const token t(is);
        if (t.isNumber())
        {
            gamma2Auto_ = false;
            gamma2_ = positiveEntry(dict, "gamma2");
        }
        else if (!(t.isWord() && t.wordToken() == "auto"))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'gamma2' of " << dict.name()
                << " must be a number (1/m) or auto" << exit(FatalIOError);
        }
    }

    // Cell heights and tops
    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    const label n = mesh.nCells();
    dz_.setSize(n);
    zTop_.setSize(n);
    scalar hmin = GREAT;
    forAll(cellPts, i)
    {
        scalar lo = GREAT, hi = -GREAT;
        for (const label p : cellPts[i])
        {
            lo = min(lo, pts[p].z());
            hi = max(hi, pts[p].z());
        }
        dz_[i] = hi - lo;
        zTop_[i] = hi;
        hmin = min(hmin, Foam::sqrt(mesh.V()[i]/dz_[i]));
    }
    reduce(hmin, minOp<scalar>());

    // Column keys: x-y centre quantised to 1e-3 of the smallest cell width
    const scalar q = 1e-3*hmin;
    const vectorField& C = mesh.C();
    std::vector<std::pair<std::pair<long long, long long>, label>> keyed(n);
    std::vector<long long> kx(n), ky(n);
    for (label i = 0; i < n; ++i)
    {
        kx[i] = std::llround(C[i].x()/q);
        ky[i] = std::llround(C[i].y()/q);
    }
    order_.setSize(n);
    forAll(order_, i)
    {
        order_[i] = i;
    }
    std::sort
    (
        order_.begin(), order_.end(),
        [&](label a, label b)
        {
            if (kx[a] != kx[b]) return kx[a] < kx[b];
            if (ky[a] != ky[b]) return ky[a] < ky[b];
            return zTop_[a] > zTop_[b];
        }
    );
    DynamicList<label> starts, sx, sy;
    for (label j = 0; j < n; ++j)
    {
        const label c = order_[j];
        bool startNew = (j == 0);
        if (!startNew)
        {
            const label p = order_[j - 1];
            startNew =
                kx[c] != kx[p] || ky[c] != ky[p]
             || mag((zTop_[p] - dz_[p]) - zTop_[c]) > 1e-6*dz_[c];
        }
        if (startNew)
        {
            starts.append(j);
            sx.append(label(kx[c]));
            sy.append(label(ky[c]));
        }
    }
    starts.append(n);
    segStart_.transfer(starts);
    segKeyX_.transfer(sx);
    segKeyY_.transfer(sy);

    Info<< "Laser: P " << P_ << " W, R0 " << R0_ << " m, wavelength "
        << lambda_ << " m, focus z " << zf_ << " m, absorptivity "
        << absorptivity_ << ", "
        << (beerLambert_ ? "Beer-Lambert column absorption" : "surface absorption")
        << ", gamma1 " << gamma1_ << " 1/m, gamma2 "
        << (gamma2Auto_ ? word("auto (4 cells absorb 99 %)") : name(gamma2_))
        << "; " << returnReduce(segKeyX_.size(), sumOp<label>())
        << " column segments" << nl << endl;
}


Foam::scalar Foam::laserSource::gamma(scalar T, scalar dz) const
{
    const scalar g2 = gamma2Auto_ ? std::log(100.0)/(4*dz) : gamma2_;
    const scalar Tl = metal_.Tl(), Tlv = metal_.Tlv();
    return gamma1_
      + 0.5*(g2 - gamma1_)*(1 + std::erf(4/(Tlv - Tl)*(T - 0.5*(Tlv + Tl))));
}


void Foam::laserSource::update
(
    const volScalarField& T,
    const volScalarField& a
)
{
    const Time& runTime = mesh_.time();
    scalarField& S = S_.primitiveFieldRef();
    S = 0;
    incident_ = absorbed_ = transmitted_ = 0;

    on_ = path_.position(runTime.value() - 0.5*runTime.deltaTValue(), pos_);
    if (!on_ || P_ == 0)
    {
        on_ = on_ && P_ > 0;
        return;
    }

    const scalarField& Tc = T.primitiveField();
    const scalarField& ac = a.primitiveField();
    const label nSeg = segKeyX_.size();

    // Per segment: zTop, optical depth, metal count, metal surface height
    scalarList local(6*nSeg);
    for (label s = 0; s < nSeg; ++s)
    {
        scalar tau = 0, cnt = 0, zs = -GREAT;
        for (label j = segStart_[s]; j < segStart_[s + 1]; ++j)
        {
            const label c = order_[j];
            const scalar am = min(max(ac[c], 0), 1);
            tau += (beerLambert_ ? gamma(Tc[c], dz_[c]) : 0)*am*dz_[c];
            cnt += am;
            if (am > 0.5 && zs == -GREAT)
            {
                zs = zTop_[order_[j]];
            }
        }
        local[6*s + 0] = segKeyX_[s];
        local[6*s + 1] = segKeyY_[s];
        local[6*s + 2] = zTop_[order_[segStart_[s]]];
        local[6*s + 3] = tau;
        local[6*s + 4] = cnt;
        local[6*s + 5] = zs;
    }

    // All processors' segments, by column
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = local;
    if (Pstream::parRun())
    {
        Pstream::gatherList(all);
        Pstream::scatterList(all);
    }
    typedef std::pair<long long, long long> key;
    struct segInfo { scalar zTop, tau, cnt, zs; };
    std::map<key, std::vector<segInfo>> columns;
    for (const scalarList& L : all)
    {
        for (label s = 0; s < L.size()/6; ++s)
        {
            columns[key(llround(L[6*s]), llround(L[6*s + 1]))].push_back
            (
                segInfo{L[6*s + 2], L[6*s + 3], L[6*s + 4], L[6*s + 5]}
            );
        }
    }

    const scalar Pa = absorptivity_*P_;
    const vectorField& C = mesh_.C();
    const scalarField& V = mesh_.V();

    for (label s = 0; s < nSeg; ++s)
    {
        const scalar myTop = local[6*s + 2];
        scalar tau = 0, cnt = 0, zs = -GREAT;
        bool lowest = true;
        for (const segInfo& g : columns[key(segKeyX_[s], segKeyY_[s])])
        {
            if (g.zTop > myTop)
            {
                tau += g.tau;
                cnt += g.cnt;
            }
            else if (g.zTop < myTop)
            {
                lowest = false;
            }
            zs = max(zs, g.zs);
        }
        const scalar dzf = (zs == -GREAT) ? 0 : zs - zf_;
        const scalar R2 = sqr(R0_) + sqr(lambda_*dzf/(pi*R0_));

        const label c0 = order_[segStart_[s]];
        const scalar r2 = sqr(C[c0].x() - pos_.x()) + sqr(C[c0].y() - pos_.y());
        const scalar Q = 2*Pa/(pi*R2)*std::exp(-2*r2/R2);

        for (label j = segStart_[s]; j < segStart_[s + 1]; ++j)
        {
            const label c = order_[j];
            const scalar am = min(max(ac[c], 0), 1);
            scalar f;
            if (beerLambert_)
            {
                const scalar tau2 = tau + gamma(Tc[c], dz_[c])*am*dz_[c];
                f = std::exp(-tau) - std::exp(-tau2);
                tau = tau2;
            }
            else
            {
                const scalar cnt2 = cnt + am;
                f = min(cnt2, 1) - min(cnt, 1);
                cnt = cnt2;
            }
            S[c] = f*Q/dz_[c];
            absorbed_ += S[c]*V[c];
        }
        if (lowest)
        {
            const label cb = order_[segStart_[s + 1] - 1];
            const scalar A = V[cb]/dz_[cb];
            transmitted_ +=
                Q*A*(beerLambert_ ? std::exp(-tau) : 1 - min(cnt, 1));
        }
    }
    reduce(absorbed_, sumOp<scalar>());
    reduce(transmitted_, sumOp<scalar>());
    incident_ = absorbed_ + transmitted_;
}


// ************************************************************************* //
