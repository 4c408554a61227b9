/*---------------------------------------------------------------------------*\
  slm-couple: slmFoam

Class
    Foam::energySources::laserSource

Description
    The laser heat source S_l of the paper's Eqs. 5-8: the energy source
    `laser` (physics.laser on), explicit at T^n; booked as absorbed, and its
    transmitted power besides.

        laser
        {
            power         200;        // P, W (>= 0)
            radius        50e-6;      // R0, 1/e^2 radius, m (> 0)
            wavelength    1.07e-6;    // lambda, m (default: fibre laser)
            focus         0;          // z_f, m (default: top of the mesh)
            absorptivity  1;          // factor on P, [0, 1] (default: the
                                      // material's for `surface`, else 1)
            absorption    surface;    // absorptionModels/ (default:
                                      // physics.attenuation on: paperBeerLambert,
                                      // off: firstMetalCell); its entries
                                      // (paperBeerLambert: gamma1, gamma2)
            path { type line; ... }   // scanPath
        }

    Q(x, y) = 2 a P/(pi R'^2) exp(-2 r^2/R'^2), R'^2 = R0^2 + (lambda (z_s -
    z_f)/(pi R0))^2 (Eq. 7) with z_s the column's metal surface (top of its
    highest cell with alpha' > 0.5; the focus law varies over millimetres,
    the absorption depth over micrometres).

    Along each column of cells under the beam (the beam runs along -z) the
    absorption model's optical depth accumulates cell by cell from the top;
    a cell absorbs the fraction f the model gives between the depths of its
    top and bottom, S_l = f Q/dz (Eq. 5). What leaves the bottom of a
    column, Q A times the model's remaining fraction, is the transmitted
    power (into the substrate below the mesh; counted in the energy ledger
    as leaving). Beer-Lambert (Eqs. 6, 8): absorptionModels/paperBeerLambert;
    surface absorption: absorptionModels/surface (firstMetalCell: the same
    with absorptivity 1 by default). Q above carries the absorptivity; the
    rest, (1 - a) times the beam that falls on the mesh's columns, is
    reflected: it never enters, the ledger books it as reflected (not in the
    balance). The log line also gives the deposit's depth: the absorbed-
    power-weighted depth of the cell centres below each column's metal
    surface.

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

#include "energySource.H"
#include "scanPath.H"
#include "slmMaterial.H"
#include "absorptionModel.H"

namespace Foam
{
namespace energySources
{

class laserSource
:
    public energySource
{
    const slmMaterial& metal_;
    autoPtr<absorptionModel> absorption_;

    scalar P_, R0_, lambda_, zf_, absorptivity_;
    scanPath path_;

    // Static column structure
        labelList order_;          // local cells sorted by column, top first
        labelList segStart_;       // segment s: order_[segStart_[s] ...
        labelList segKeyX_, segKeyY_;
        //- Local indices of the segments whose column has other segments
        //  (on other ranks): only these need the others' sums each step
        labelList sharedSeg_;
        //- Whether any rank has a shared segment (else no exchange at all)
        bool anyShared_;
        scalarField dz_;           // cell height
        scalarField zTop_;         // cell top

    volScalarField S_;

    scalar incident_, absorbed_, transmitted_, reflected_;

    //- Absorbed-power-weighted depth of the deposit below each column's
    //  metal surface (m; cell centres)
    scalar depth_;
    bool on_;
    vector2D pos_;

    //- The absorption model: laser.absorption, or by physics.attenuation
    static word absorptionType(const dictionary& dict, const energyContext& ctx);

    //- laser.absorptivity if given, else the material's for a model that
    //  takes it (surface), else 1; in [0, 1]
    static scalar absorptivityEntry
    (
        const dictionary& dict,
        const absorptionModel& model,
        const slmMaterial& metal
    );

public:

    TypeName("laser");

    laserSource
    (
        const word& name,
        const dictionary& laserDict,
        const energyContext& ctx
    );

    //- Compute S_l for the step ending at t (position at t - deltaT/2)
    //  from T and the metal fraction a
    void update(const volScalarField& T, const volScalarField& a);

    const volScalarField& S() const { return S_; }

    // energySource

        energyLedger::account ledgerAccount() const override
        {
            return energyLedger::absorbed;
        }

        void correct(const energyState& s) override
        {
            update(s.T, s.alphaMetal);
        }

        tmp<fvScalarMatrix> matrix(const energyIterate& it) const override;

        void book(const volScalarField&) override
        {
            power_ = absorbed_;
        }

        //- The laser's line of the step
        void report(Ostream& os) const override;

    //- Powers of the last update, W (global)
    scalar incident() const { return incident_; }
    scalar absorbed() const { return absorbed_; }
    scalar transmitted() const { return transmitted_; }
    scalar reflected() const { return reflected_; }
    scalar depth() const { return depth_; }
    scalar nominal() const { return on_ ? absorptivity_*P_ : 0; }
    bool on() const { return on_; }
    const vector2D& position() const { return pos_; }
};

} // End namespace energySources
} // End namespace Foam

#endif
