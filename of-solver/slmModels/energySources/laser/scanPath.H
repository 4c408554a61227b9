/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::scanPath

Description
    Where the laser is at time t (x-y plane) and whether it is on.

        path { type line; start (x0 y0); end (x1 y1); speed v; startTime 0; }
            one track at speed v, off after it reaches end

        path { type tracks; start (x0 y0); end (x1 y1); speed v;
               hatch h; nTracks n; bidirectional yes; jumpTime 0;
               hatchDirection (0 1); startTime 0; }
            n parallel tracks, track i shifted by i h along hatchDirection
            (default: the track direction turned +90 deg); bidirectional:
            every other track runs back; the laser is off for jumpTime between
            tracks

        path { type table; points ((t0 x0 y0) (t1 x1 y1) ...); }
            piecewise linear in t, on from t0 to the last time

    Every point of the path must lie in the x-y extent of the mesh
    (FatalIOError naming the dictionary and the entry otherwise).

\*---------------------------------------------------------------------------*/

#ifndef scanPath_H
#define scanPath_H

#include "dictionary.H"
#include "vector2D.H"
#include "boundBox.H"
#include "DynamicList.H"

namespace Foam
{

class scanPath
{
    // Segments: laser moves from a to b during [t0, t1]
    struct segment
    {
        scalar t0, t1;
        vector2D a, b;
    };

    List<segment> segments_;

    void checkInside
    (
        const dictionary& dict,
        const word& entryName,
        const vector2D& p,
        const boundBox& bb
    ) const;

public:

    scanPath(const dictionary& pathDict, const boundBox& meshBounds);

    //- Position at t; false if the laser is off
    bool position(scalar t, vector2D& p) const;
};

} // End namespace Foam

#endif
