//! Running slm-dem from a stand-in driver: `slm-couple dem-probe KIND CASE NP [N]` as a
//! child process, so that each probe is a fresh MPI singleton (a process may MPI_Init only
//! once, and `validate` runs several validations in one process). The probe prints one
//! `PROBE {json}` line; the stand-in driver itself is in validations/dem.rs.

use crate::error::Failure;
use serde_json::Value;
use std::path::Path;

/// Run `slm-couple dem-probe kind case np [n]` and return its PROBE json.
pub fn probe(kind: &str, case: &Path, np: i32) -> Result<Value, Failure> {
    probe_n(kind, case, np, None)
}

pub fn probe_n(kind: &str, case: &Path, np: i32, n: Option<i64>) -> Result<Value, Failure> {
    let exe = std::env::current_exe()?;
    let mut c = std::process::Command::new(exe);
    c.arg("dem-probe").arg(kind).arg(case).arg(np.to_string());
    if let Some(n) = n {
        c.arg(n.to_string());
    }
    if unsafe { libc::geteuid() } == 0 {
        c.env("OMPI_ALLOW_RUN_AS_ROOT", "1").env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1");
    }
    let out = crate::children::output(&mut c)?;
    let so = String::from_utf8_lossy(&out.stdout);
    let line = so.lines().rev().find_map(|l| l.strip_prefix("PROBE "));
    match (out.status.success(), line) {
        (true, Some(l)) => serde_json::from_str(l).map_err(|e| Failure::check(&format!("dem-probe {kind}"), format!("its PROBE line: {e}"))),
        _ => Err(Failure::program(format!("dem-probe {kind} ({np} rank(s))"), case, out.status, format!("{so}{}", String::from_utf8_lossy(&out.stderr)))),
    }
}
