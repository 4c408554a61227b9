//! The surface losses (Eq. 4) take their heat from the whole surface of a metal drop,
//! however few cells it has (`surfaceLosses/lossArea`, the default `metalCells`).
//!
//! tests/lossArea/case: a drop of Ti-6Al-4V in air, everything at 2000 K, radiation the only
//! term, one step of 1 ns. The step's radiated power over emissivity sigma (T^4 - T_ref^4)
//! is the area the losses act on; it is compared with the sphere of the drop's metal volume,
//! the shape surface tension gives a free drop. Eq. 4's own weighting (`lossArea paper`)
//! gives a resolved sphere of 4 cells' radius 13 % too little, a drop of 2^3 cells 28 %, and
//! a drop of one cell nothing: a drop of one or two cells in the beam then has no loss to
//! cap its temperature (docs/paper-track.md). These bounds fail with it.

use slm_tests::*;
use std::path::{Path, PathBuf};

const T: f64 = 2000.0; // K, 0/T and initialTemperature
const T_REF: f64 = 300.0; // K, surfaceLosses/referenceTemperature
const EMISSIVITY: f64 = 0.4; // surfaceLosses/emissivity
const STEFAN_BOLTZMANN: f64 = 5.670374419e-8; // W/(m^2 K^4), CODATA 2018
const DX: f64 = 8e-6; // m, system/blockMeshDict: 16^3 cells of 8 um
const DOMAIN: f64 = 16.0 * DX;

enum Drop {
    /// setAlphaFieldDict's sphere, radius 4 cells, cut-cell volume fractions
    Sphere,
    /// A block of n^3 whole cells at the centre
    Cells(u32),
}

/// A scratch copy of the case with the drop set and the library's materials; the log of
/// the program that set the drop.
fn case(drop: &Drop) -> (tempfile::TempDir, PathBuf, String) {
    let dir = tempfile::Builder::new().prefix("slm-test-").tempdir().unwrap();
    let c = dir.path().join("lossArea");
    copy_tree(&repo().join("tests/lossArea/case"), &c);
    std::fs::copy(repo().join("of-solver/materials/materialProperties"), c.join("constant/materialProperties")).unwrap();
    let o = foam_in(&c, Path::new("blockMesh"), &[]);
    assert!(o.status.success(), "blockMesh:\n{}", text(&o));
    let o = match drop {
        Drop::Sphere => foam_in(&c, Path::new("setAlphaField"), &[]),
        Drop::Cells(n) => {
            // bounds on cell faces, so that every centre is half a cell inside or out
            let lo = (8 - *n as i32 / 2) as f64 * DX;
            let hi = lo + *n as f64 * DX;
            let dict = c.join("system/setFieldsDict");
            let s = std::fs::read_to_string(&dict).unwrap();
            let s = s.replace("box (56e-6 56e-6 56e-6) (72e-6 72e-6 72e-6);", &format!("box ({lo:e} {lo:e} {lo:e}) ({hi:e} {hi:e} {hi:e});"));
            std::fs::write(&dict, s).unwrap();
            foam_in(&c, Path::new("setFields"), &[])
        }
    };
    assert!(o.status.success(), "setting the drop:\n{}", text(&o));
    (dir, c, text(&o))
}

/// The metal volume of the drop, m^3 (setAlphaField prints its volume fraction).
fn metal_volume(drop: &Drop, set_log: &str) -> f64 {
    match drop {
        Drop::Sphere => {
            let f: f64 = set_log
                .lines()
                .find_map(|l| l.strip_prefix("Phase-1 volume fraction = "))
                .and_then(|s| s.split_whitespace().next())
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no volume fraction in setAlphaField's log:\n{set_log}"));
            f * DOMAIN.powi(3)
        }
        Drop::Cells(n) => (*n as f64 * DX).powi(3),
    }
}

/// The step's radiated power (W) in a slmFoam log.
fn radiated_power(log: &str) -> f64 {
    let line = log.lines().find(|l| l.starts_with("Energy ledger: step power ")).unwrap_or_else(|| panic!("no ledger line:\n{log}"));
    line.split("radiation ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no radiation power in {line}"))
}

/// slmFoam on 2 ranks, the mesh cut at x = 64 um (through the drop's middle).
fn run_on_two_ranks(c: &Path) -> String {
    std::fs::write(
        c.join("system/decomposeParDict"),
        "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n\
         numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n",
    )
    .unwrap();
    let o = foam_in(c, Path::new("decomposePar"), &[]);
    assert!(o.status.success(), "decomposePar:\n{}", text(&o));
    let mut cmd = std::process::Command::new("mpirun");
    foam_env(&mut cmd).current_dir(c).env("PWD", c).args(["-np", "2", "--oversubscribe", "-x", "WM_PROJECT_DIR"]).arg(slm_foam()).arg("-parallel");
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "slmFoam -parallel failed:\n{}", text(&o));
    text(&o)
}

/// The area (m^2) the step's radiation acts on, and the area of the sphere of the drop's
/// volume.
fn radiating_area(drop: Drop) -> (f64, f64) {
    let (_d, c, set_log) = case(&drop);
    let o = foam_in(&c, &slm_foam(), &[]);
    let log = text(&o);
    assert!(o.status.success(), "slmFoam failed:\n{log}");
    assert!(log.contains("Surface losses take their area from: metalCells"), "the default lossArea is not metalCells:\n{log}");
    let p = radiated_power(&log);
    let q = EMISSIVITY * STEFAN_BOLTZMANN * (T.powi(4) - T_REF.powi(4));
    let v = metal_volume(&drop, &set_log);
    let sphere = 4.0 * std::f64::consts::PI * (3.0 * v / (4.0 * std::f64::consts::PI)).powf(2.0 / 3.0);
    (p / q, sphere)
}

#[test]
fn a_resolved_sphere_loses_through_its_area() {
    // |grad alpha'| summed over a sphere of 4 cells' radius is its area to about 1 %
    // (0.7 % for exact cut-cell fractions): 2 %.
    let (a, sphere) = radiating_area(Drop::Sphere);
    let err = a / sphere - 1.0;
    eprintln!("sphere R = 4 cells: radiating area {a:e} m^2, sphere of its volume {sphere:e} m^2 ({:+.2} %)", 100.0 * err);
    assert!(err.abs() <= 0.02, "radiating area {a:e} m^2 against {sphere:e} m^2 of the sphere: {:+.1} %, bound 2 %", 100.0 * err);
}

#[test]
fn a_drop_of_eight_cells_loses_through_its_area() {
    // 2^3 cells: the sphere of its volume has 19.3 dx^2, the block's faces 24 dx^2; the
    // discrete gradient's area is 18.9 dx^2 (-2.1 %): 5 %.
    let (a, sphere) = radiating_area(Drop::Cells(2));
    let err = a / sphere - 1.0;
    eprintln!("drop of 2^3 cells: radiating area {:.2} dx^2, sphere of its volume {:.2} dx^2 ({:+.2} %)", a / DX / DX, sphere / DX / DX, 100.0 * err);
    assert!(err.abs() <= 0.05, "radiating area {:.2} dx^2 against {:.2} dx^2 of the sphere: {:+.1} %, bound 5 %", a / DX / DX, sphere / DX / DX, 100.0 * err);
}

#[test]
fn a_drop_of_one_cell_loses_through_at_least_half_its_area() {
    // One cell has no gradient of its own; its six gas neighbours hold 3 dx^2, handed to
    // it: 0.62 of the sphere of its volume (4.84 dx^2). Eq. 4's weighting gives ~0.
    let (a, sphere) = radiating_area(Drop::Cells(1));
    eprintln!("drop of one cell: radiating area {:.3} dx^2, sphere of its volume {:.3} dx^2", a / DX / DX, sphere / DX / DX);
    assert!(a >= 0.5 * sphere, "radiating area {:.3} dx^2, less than half the {:.3} dx^2 of the sphere of its volume", a / DX / DX, sphere / DX / DX);
}

#[test]
fn the_loss_area_on_two_ranks_is_the_serial_one() {
    // The drop of 2^3 cells is cut in two: every metal cell takes a gas neighbour's share
    // across the processor faces. Same sums in another order: round-off.
    let (_d, c, _) = case(&Drop::Cells(2));
    let o = foam_in(&c, &slm_foam(), &[]);
    assert!(o.status.success(), "slmFoam failed:\n{}", text(&o));
    let serial = radiated_power(&text(&o));
    let parallel = radiated_power(&run_on_two_ranks(&c));
    eprintln!("radiated power: serial {serial:e} W, 2 ranks {parallel:e} W");
    assert!((parallel - serial).abs() <= 1e-12 * serial, "2 ranks {parallel:e} W against serial {serial:e} W");
}

#[test]
fn an_unknown_loss_area_is_refused_naming_the_entry() {
    let (_d, c, _) = case(&Drop::Cells(1));
    let props = c.join("constant/slmProperties");
    let s = std::fs::read_to_string(&props).unwrap().replace("lossArea                metalCells;", "lossArea                metalcell;");
    std::fs::write(&props, s).unwrap();
    let o = foam_in(&c, &slm_foam(), &["-checkCase"]);
    let t = text(&o);
    assert!(!o.status.success(), "slmFoam -checkCase accepted lossArea metalcell:\n{t}");
    for want in ["constant/slmProperties", "'lossArea'", "metalCells", "paper", "'metalcell'"] {
        assert!(t.contains(want), "the error does not name {want}:\n{t}");
    }
}

/// The evaporation flux (W/m^2) of of-solver's `evaporation` at T for the material's
/// latent heat lv (J/kg), molar mass m (kg/mol), boiling point tlv (K), ambient p0 (Pa).
fn evaporation_flux(t: f64, lv: f64, m: f64, tlv: f64, p0: f64) -> f64 {
    const R: f64 = 8.314462618; // J/(mol K)
    let lm = lv * m;
    0.82 * lm * p0 / (2.0 * std::f64::consts::PI * m * R * t).sqrt() * (lm * (t - tlv) / (R * t * tlv)).exp()
}

#[test]
fn a_drop_of_one_cell_in_the_beam_is_held_by_its_evaporation() {
    // The paper track's hottest metal was a drop of one to three cells in the beam
    // (docs/paper-track.md). One cell at the centre of a 150 W beam (140 um), conduction,
    // radiation and evaporation, 30 us from 2000 K. Reference: a sphere of the same
    // metal in the same absorbed flux F catches F pi r^2 and loses over 4 pi r^2, so it
    // settles where evaporation + radiation = F/4. The cell catches F dx^2 and loses over
    // 3 dx^2 (F/3): about 6 % hotter in T; bound 10 %. With Eq. 4's weighting it loses
    // nothing and passes 12,000 K.
    let (_d, c, _) = case(&Drop::Cells(1));
    let props = c.join("constant/slmProperties");
    let s = std::fs::read_to_string(&props).unwrap();
    let s = s
        .replace("    radiation       on;", "    radiation       on;\n    evaporation     on;\n    laser           on;")
        .replace("    lossArea                metalCells;", "    lossArea                metalCells;\n    ambientPressure         101325;");
    let s = s + "laser\n{\n    power 150;\n    radius 70e-6;\n    wavelength 1.07e-6;\n    focus 0;\n    absorption surface;\n\
                 path { type line; start (64e-6 64e-6); end (64e-6 65e-6); speed 0.01; }\n}\n";
    std::fs::write(&props, s).unwrap();
    let cd = c.join("system/controlDict");
    for (k, v) in [("endTime", "3e-5"), ("deltaT", "2e-8"), ("maxDeltaT", "2e-8"), ("writeInterval", "3e-5")] {
        set_entry(&cd, k, v);
    }
    let o = foam_in(&c, &slm_foam(), &[]);
    let log = text(&o);
    assert!(o.status.success(), "slmFoam failed:\n{log}");
    let last = |prefix: &str| log.lines().filter(|l| l.starts_with(prefix)).last().unwrap_or_else(|| panic!("no '{prefix}' line:\n{log}")).to_string();
    let t_max: f64 = last("TEqn:").split_whitespace().rev().nth(1).and_then(|v| v.parse().ok()).unwrap();
    let absorbed: f64 = last("Laser:").split(" absorbed ").nth(1).and_then(|s| s.split_whitespace().next()).and_then(|v| v.parse().ok()).unwrap();

    let mat = c.join("constant/materialProperties");
    let num = |e: &str| -> f64 { entry(&mat, &format!("Ti6Al4V/{e}")).parse().unwrap() };
    let (lv, m, tlv) = (num("latentHeatEvaporation"), num("molarMass"), num("boiling"));
    let flux = absorbed / (DX * DX);
    let loss = |t: f64| evaporation_flux(t, lv, m, tlv, 101325.0) + EMISSIVITY * STEFAN_BOLTZMANN * (t.powi(4) - T_REF.powi(4));
    let (mut lo, mut hi) = (T_REF, 2e4);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if loss(mid) < 0.25 * flux {
            lo = mid
        } else {
            hi = mid
        }
    }
    let t_eq = 0.5 * (lo + hi);
    let err = t_max / t_eq - 1.0;
    eprintln!(
        "drop of one cell in the 150 W beam: absorbed {absorbed:e} W ({flux:e} W/m^2), T {t_max:.0} K after 30 us; sphere in that flux {t_eq:.0} K ({:+.1} %)",
        100.0 * err
    );
    assert!(err.abs() <= 0.10, "the drop is at {t_max:.0} K, the sphere of its metal settles at {t_eq:.0} K: {:+.1} %, bound 10 %", 100.0 * err);
}
