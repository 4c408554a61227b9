/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::lossArea

Description
    Where the surface losses of Eq. 4 (convection, radiation, evaporation)
    take their heat from: the metal-surface density (1/m) that multiplies
    their flux q(T). Entry `lossArea` of surfaceLosses in
    constant/slmProperties (optional):

        surfaceLosses
        {
            lossArea   metalCells;   // default; or paper
            ...
        }

    paper       Eq. 4 as written: |grad alpha'| 2 rho_T C/(rho1 C1 + rho2 C2),
                each cell's own gradient weighted by its heat capacity.
                On a metal feature of one or two cells the Gauss gradient of
                alpha' is near zero in the metal cell and the area sits in
                gas cells, whose weight is ~0: the feature loses nothing
                (a drop of one cell in the beam reached 4,937-6,136 K on the
                paper track, docs/paper-track.md).

    metalCells  The same area, |grad alpha'| V summed over the cells (the
                interface area of a resolved surface), handed to the metal
                that holds it: each cell keeps the share alpha' of its own
                area; the rest goes to its face neighbours in proportion to
                their metal heat capacity alpha' rho1 C1 V (a cell with no
                metal beside it keeps all). The total is conserved exactly;
                on a sharp flat surface (alpha' 1 | 0) the whole column's
                area is in the metal cell, as with `paper`; a one-cell drop
                gets the area of its six gas neighbours (3 dx^2).
                Coupled (processor, cyclic) faces take the neighbour's
                values, so a decomposed run hands the same shares.

SourceFiles
    lossArea.C

\*---------------------------------------------------------------------------*/

#ifndef lossArea_H
#define lossArea_H

#include "volFields.H"
#include "Enum.H"

namespace Foam
{

class slmThermo;

class lossArea
{
public:

    enum class form { paper, metalCells };

    static const Enum<form> formNames;

private:

    form form_;

public:

    //- From the `lossArea` entry of dict (surfaceLosses), if any; an
    //  unknown word is a FatalIOError naming the file and the entry
    explicit lossArea(const dictionary* dict);

    form which() const { return form_; }

    word name() const;

    //- The metal-surface density (1/m) of alpha' at the thermo's state
    tmp<volScalarField> density
    (
        const volScalarField& alphaMetal,
        slmThermo& thermo
    ) const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
