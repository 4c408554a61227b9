//! The DEM side of one exchange: gather of every particle on slm-dem's rank 0 (ADVANCE of 0
//! steps -> PARTICLES) plus the scatter of a force to every particle (FORCES), for 1e3, 1e4
//! and 1e5 particles on 1 and 2 DEM ranks, driven by the stand-in driver of the DEM
//! validations (`slm-couple dem-probe bench`), on the tutorials/bench/dem lattice.

use crate::error::Failure;
use crate::verify::benches::Bench;
use crate::verify::harness::Scratch;

pub const BENCHES: &[Bench] =
    &[Bench { name: "dem-exchange", about: "slm-dem gather + force scatter per round, 1e3/1e4/1e5 particles on 1 and 2 DEM ranks", run: dem_exchange }];

fn dem_exchange() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    for n in [1_000i64, 10_000, 100_000] {
        for np in [1, 2] {
            let s = Scratch::of("bench/dem")?;
            let v = crate::verify::harness::slm_dem::probe_n("bench", &s.case, np, Some(n))?;
            let got = v["n"].as_u64().unwrap_or(0);
            let per = v["seconds_per_round"].as_f64().unwrap_or(f64::NAN);
            out.push((format!("particles={got} ranks={np} gather_plus_scatter_per_round"), per, "s".into()));
            out.push((format!("particles={got} ranks={np} per_particle"), per / got.max(1) as f64, "s".into()));
        }
    }
    Ok(out)
}
