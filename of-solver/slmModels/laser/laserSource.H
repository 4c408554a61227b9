/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::laserSource

Description
    The laser heat source S_l of the paper's Eqs. 5-8.

        laser
        {
            power         200;        // P, W (>= 0)
            radius        50e-6;      // R0, 1/e^2 radius, m (> 0)
            wavelength    1.07e-6;    // lambda, m (default: fibre laser)
            focus         0;          // z_f, m (default: top of the mesh)
            absorptivity  1;          // factor on P, (0, 1] (default 1 = paper)
            gamma1        1.44e4;     // attenuation below T_l, 1/m (Table 1's
                                      // 0.0144 read per micrometre)
            gamma2        auto;       // attenuation above T_LV, 1/m;
                                      // auto: (1 - exp(-4 gamma2 dL)) = 0.99
                                      // with dL the cell height
            path { type line; ... }   // scanPath
        }

    Q(x, y) = 2 a P/(pi R'^2) exp(-2 r^2/R'^2), R'^2 = R0^2 + (lambda (z_s -
    z_f)/(pi R0))^2 (Eq. 7) with z_s the column's metal surface (top of its
    highest cell with alpha' > 0.5; the focus law varies over millimetres,
    the absorption depth over micrometres).

    Beer-Lambert (physics.attenuation on): along each column of cells under
    the beam (the beam runs along -z) the optical depth tau accumulates
    gamma(T) alpha' dz cell by cell from the top; a cell absorbs
    f = exp(-tau1) - exp(-tau2) (Eq. 6: z1, z2 are the metal-equivalent
    depths of its top and bottom, so that the paper's alpha' factor is the
    cell's own share) and S_l = f Q/dz (Eq. 5). gamma(T) by Eq. 8 between
    T_l and T_LV. What leaves the bottom of a column, Q A exp(-tau_total),
    is the transmitted power (into the substrate below the mesh; counted in
    the energy ledger as leaving).

    Surface absorption (attenuation off): the first metal along the column
    takes everything: f = min(c2, 1) - min(c1, 1) with c the accumulated
    alpha' (number of metal cells) from the top.

    Decomposed meshes: the column sums cross processor boundaries. Every
    processor cuts its cells of each column into runs of z-adjacent cells
    (segments), and all segments' sums are gathered on all processors each
    step (cost O(columns x segments per column), not O(cells)).
    Assumption: the mesh is made of columns of cells aligned with z (as
    blockMesh makes), cells of a column share their x-y centre; cell heights
    may vary.

\*---------------------------------------------------------------------------*/

#ifndef laserSource_H
#define laserSource_H

#include "volFields.H"
#include "scanPath.H"
#include "slmMaterial.H"

namespace Foam
{

class laserSource
{
    const fvMesh& mesh_;
    const slmMaterial& metal_;
    bool beerLambert_;

    scalar P_, R0_, lambda_, zf_, absorptivity_, gamma1_, gamma2_;
    bool gamma2Auto_;
    scanPath path_;

    // Static column structure
        labelList order_;          // local cells sorted by column, top first
        labelList segStart_;       // segment s: order_[segStart_[s] ...
        labelList segKeyX_, segKeyY_;
        scalarField dz_;           // cell height
        scalarField zTop_;         // cell top

    volScalarField S_;

    scalar incident_, absorbed_, transmitted_;
    bool on_;
    vector2D pos_;

public:

    laserSource
    (
        const fvMesh& mesh,
        const dictionary& laserDict,
        const slmMaterial& metal,
        bool beerLambert
    );

    //- Compute S_l for the step ending at t (position at t - deltaT/2)
    //  from T and the metal fraction a
    void update(const volScalarField& T, const volScalarField& a);

    //- Eq. 8
    scalar gamma(scalar T, scalar dz) const;

    const volScalarField& S() const { return S_; }

    //- Powers of the last update, W (global)
    scalar incident() const { return incident_; }
    scalar absorbed() const { return absorbed_; }
    scalar transmitted() const { return transmitted_; }
    scalar nominal() const { return on_ ? absorptivity_*P_ : 0; }
    bool on() const { return on_; }
    const vector2D& position() const { return pos_; }
};

} // End namespace Foam

#endif
