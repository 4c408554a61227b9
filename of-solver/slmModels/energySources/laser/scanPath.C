/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam -- scanPath
\*---------------------------------------------------------------------------*/

#include "scanPath.H"
#include "error.H"
#include "Switch.H"

void Foam::scanPath::checkInside
(
    const dictionary& dict,
    const word& entryName,
    const vector2D& p,
    const boundBox& bb
) const
{
    const scalar tol = 1e-9*mag(bb.span());
    if
    (
        p.x() < bb.min().x() - tol || p.x() > bb.max().x() + tol
     || p.y() < bb.min().y() - tol || p.y() > bb.max().y() + tol
    )
    {
        FatalIOErrorInFunction(dict)
            << "scan path point " << p << " (entry '" << entryName << "' of "
            << dict.name() << ") is outside the domain: x in ["
            << bb.min().x() << ", " << bb.max().x() << "], y in ["
            << bb.min().y() << ", " << bb.max().y() << "]"
            << exit(FatalIOError);
    }
}


Foam::scanPath::scanPath(const dictionary& dict, const boundBox& bb)
{
    const word type(dict.get<word>("type"));
    DynamicList<segment> segs;

    if (type == "line" || type == "tracks")
    {
        const vector2D a(dict.get<vector2D>("start"));
        const vector2D b(dict.get<vector2D>("end"));
        const scalar v = dict.get<scalar>("speed");
        const scalar t0 = dict.lookupOrDefault<scalar>("startTime", 0);
        if (!(v > 0))
        {
            FatalIOErrorInFunction(dict)
                << "entry 'speed' of " << dict.name() << " must be > 0, not "
                << v << exit(FatalIOError);
        }
        const scalar len = mag(b - a);
        if (!(len > 0))
        {
            FatalIOErrorInFunction(dict)
                << "entries 'start' and 'end' of " << dict.name()
                << " are the same point" << exit(FatalIOError);
        }
        const vector2D dir((b - a)/len);

        label n = 1;
        scalar h = 0, jump = 0;
        bool bidir = true;
        vector2D hd(-dir.y(), dir.x());
        if (type == "tracks")
        {
            n = dict.get<label>("nTracks");
            h = dict.get<scalar>("hatch");
            jump = dict.lookupOrDefault<scalar>("jumpTime", 0);
            bidir = dict.lookupOrDefault<Switch>("bidirectional", true);
            if (dict.found("hatchDirection"))
            {
                hd = dict.get<vector2D>("hatchDirection");
                hd /= mag(hd) + VSMALL;
            }
            if (n < 1)
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'nTracks' of " << dict.name()
                    << " must be >= 1" << exit(FatalIOError);
            }
            if (!(h > 0))
            {
                FatalIOErrorInFunction(dict)
                    << "entry 'hatch' of " << dict.name() << " must be > 0"
                    << exit(FatalIOError);
            }
        }
        scalar t = t0;
        for (label i = 0; i < n; ++i)
        {
            vector2D p0(a + i*h*hd), p1(b + i*h*hd);
            if (bidir && (i % 2 == 1))
            {
                std::swap(p0, p1);
            }
            checkInside(dict, i == 0 ? "start" : "hatch", p0, bb);
            checkInside(dict, i == 0 ? "end" : "hatch", p1, bb);
            segs.append(segment{t, t + len/v, p0, p1});
            t += len/v + jump;
        }
    }
    else if (type == "table")
    {
        const List<Vector<scalar>> pts(dict.get<List<Vector<scalar>>>("points"));
        if (pts.size() < 2)
        {
            FatalIOErrorInFunction(dict)
                << "entry 'points' of " << dict.name()
                << " needs at least two (t x y) rows" << exit(FatalIOError);
        }
        forAll(pts, i)
        {
            checkInside(dict, "points", vector2D(pts[i].y(), pts[i].z()), bb);
            if (i > 0)
            {
                if (!(pts[i].x() > pts[i-1].x()))
                {
                    FatalIOErrorInFunction(dict)
                        << "entry 'points' of " << dict.name()
                        << ": times must increase (row " << i << ")"
                        << exit(FatalIOError);
                }
                segs.append
                (
                    segment
                    {
                        pts[i-1].x(), pts[i].x(),
                        vector2D(pts[i-1].y(), pts[i-1].z()),
                        vector2D(pts[i].y(), pts[i].z())
                    }
                );
            }
        }
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "entry 'type' of " << dict.name() << ": unknown scan path type '"
            << type << "' (line, tracks, table)" << exit(FatalIOError);
    }
    segments_.transfer(segs);
}


bool Foam::scanPath::position(scalar t, vector2D& p) const
{
    for (const segment& s : segments_)
    {
        if (t >= s.t0 && t <= s.t1)
        {
            const scalar w = (s.t1 > s.t0) ? (t - s.t0)/(s.t1 - s.t0) : 0;
            p = s.a + w*(s.b - s.a);
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
