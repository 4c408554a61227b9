//! The cost of one coupling exchange round (particles DEM -> driver -> CFD, forces
//! CFD -> driver -> DEM) against the particle count, and the CPU the waiting programs use.

use crate::error::Failure;
use crate::verify::benches::Bench;
use crate::verify::harness::{self, Scratch};

pub const BENCHES: &[Bench] = &[Bench {
    name: "exchange",
    about: "one exchange round for 1,000 and 10,648 particles (fallingParticles mesh, bench/exchange DEM lattice)",
    run: exchange,
}];

fn exchange() -> Result<Vec<(String, f64, String)>, Failure> {
    let mut out = Vec::new();
    for nside in [10, 22] {
        let s = Scratch::of("fallingParticles")?;
        let script = harness::tutorials()?.join("bench/exchange/DEM/in.liggghts_run");
        let text = std::fs::read_to_string(script)?.replace("variable        nside index 10", &format!("variable        nside index {nside}"));
        std::fs::write(s.case.join("DEM/in.liggghts_run"), text)?;
        // 10 DEM steps and one CFD step per coupling step, 8 coupling steps.
        let ci = 1e-6;
        crate::verify::harness::foam::set_entry(&s.case.join("CFD/constant/couplingProperties"), "couplingInterval", &format!("{ci:e}"))?;
        let control = s.case.join("CFD/system/controlDict");
        crate::verify::harness::foam::set_entry(&control, "deltaT", &format!("{ci:e}"))?;
        crate::verify::harness::foam::set_entry(&control, "endTime", &format!("{:e}", 8.0 * ci))?;
        crate::verify::harness::foam::set_entry(&control, "writeInterval", &format!("{:e}", 8.0 * ci))?;
        let (summary, _) = harness::run_case(&s.case, &[])?;
        let steps = summary["steps"].as_array().cloned().unwrap_or_default();
        let n = summary["last_exchange"]["particles"].as_array().map_or(0, |p| p.len());
        // Step 0 includes start-up work in both solvers; leave it out.
        let later: Vec<&serde_json::Value> = steps.iter().skip(1).collect();
        let mean = |f: &dyn Fn(&serde_json::Value) -> f64| later.iter().map(|s| f(s)).sum::<f64>() / later.len().max(1) as f64;
        let g = |s: &serde_json::Value, k: &str| s[k].as_f64().unwrap_or(0.0);
        let transfer = mean(&|s| g(s, "wall") - g(s, "cfd_wall") - g(s, "dem_wall"));
        let cfd_coupling = mean(&|s| g(s, "cfd_coupling"));
        let wall = mean(&|s| g(s, "wall"));
        out.push((format!("particles={n} transfer_through_driver_per_round"), transfer, "s".into()));
        out.push((format!("particles={n} dem_phase_minus_dem_work"), mean(&|s| g(s, "dem_phase") - g(s, "dem_wall")), "s".into()));
        out.push((format!("particles={n} forces_to_dem"), mean(&|s| g(s, "dem_send")), "s".into()));
        out.push((format!("particles={n} cfd_phase_minus_cfd_work"), mean(&|s| g(s, "cfd_phase") - g(s, "cfd_wall")), "s".into()));
        out.push((format!("particles={n} cfd_painting_and_exchange_per_round"), cfd_coupling, "s".into()));
        out.push((format!("particles={n} exchange_round_total"), transfer + cfd_coupling, "s".into()));
        out.push((format!("particles={n} coupling_step_wall"), wall, "s".into()));
        let cpu = |p: &str| -> f64 { summary["programs"][p]["user_cpu_seconds"].as_array().map_or(0.0, |a| a.iter().filter_map(|v| v.as_f64()).sum()) };
        let run_wall = summary["wall_seconds"].as_f64().unwrap_or(1.0);
        for p in ["driver", "slmFoam", "slm-dem"] {
            out.push((format!("particles={n} user_cpu_{p}"), cpu(p), format!("s (run wall {run_wall:.2} s)")));
        }
    }
    Ok(out)
}
