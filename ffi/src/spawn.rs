//! The one MPI_Comm_spawn of slm-couple: the driver's solvers, the DEM probes and the tests
//! start their MPI programs through here.

use mpi::ffi;
use std::ffi::CString;
use std::os::raw::{c_char, c_int};
use std::path::PathBuf;

/// What to start and where (the MPI_Info keys Open MPI reads for a spawn).
#[derive(Clone, Debug, Default)]
pub struct SpawnRequest {
    pub program: PathBuf,
    pub args: Vec<String>,
    pub nprocs: i32,
    /// Open MPI's mapping of the new ranks (info key map_by), e.g. "slot:OVERSUBSCRIBE".
    pub map_by: Option<String>,
    /// Hosts for the new ranks (info key hostfile, or add-hostfile for a singleton: see
    /// `hostfile_key`).
    pub hostfile: Option<PathBuf>,
    /// Open MPI's binding of the new ranks (info key bind_to), e.g. "none" or "core".
    pub bind_to: Option<String>,
    /// Working directory of the new ranks (info key wdir).
    pub wdir: Option<PathBuf>,
}

#[derive(Debug)]
pub struct SpawnError {
    /// MPI_Comm_spawn's return code (0 when only some ranks failed).
    pub rc: i32,
    /// Ranks whose error code was not MPI_SUCCESS.
    pub failed: usize,
    pub nprocs: i32,
    /// A text the request could not be made into (NUL in an argument).
    pub bad_text: Option<String>,
}

impl std::fmt::Display for SpawnError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match &self.bad_text {
            Some(t) => write!(f, "cannot pass '{t}' to MPI_Comm_spawn (it holds a NUL)"),
            None => write!(f, "MPI_Comm_spawn returned {} ({} of {} ranks failed)", self.rc, self.failed, self.nprocs),
        }
    }
}

impl std::error::Error for SpawnError {}

/// Open MPI 4.1's spawn keys: `hostfile` picks the new ranks' hosts among those the job
/// already has (mpirun's, or a resource manager's allocation); a singleton has only its
/// own host, so there the file's hosts must be added to the job first (`add-hostfile`).
pub fn hostfile_key() -> &'static str {
    if under_mpirun() {
        "hostfile"
    } else {
        "add-hostfile"
    }
}

/// Whether this process was started by mpirun (Open MPI sets OMPI_COMM_WORLD_SIZE), not as a
/// singleton.
pub fn under_mpirun() -> bool {
    std::env::var_os("OMPI_COMM_WORLD_SIZE").is_some()
}

fn c_text(s: &str, nprocs: i32) -> Result<CString, SpawnError> {
    CString::new(s).map_err(|_| SpawnError { rc: 0, failed: 0, nprocs, bad_text: Some(s.to_string()) })
}

/// Start `req.nprocs` ranks of `req.program` from this process (MPI_COMM_SELF) and return
/// the intercommunicator to them. Errors are returned, not fatal: MPI_COMM_SELF gets
/// MPI_ERRORS_RETURN.
pub fn spawn(req: &SpawnRequest) -> Result<ffi::MPI_Comm, SpawnError> {
    let n = req.nprocs;
    let cmd = c_text(&req.program.to_string_lossy(), n)?;
    let args = req.args.iter().map(|a| c_text(a, n)).collect::<Result<Vec<_>, _>>()?;
    let mut argv: Vec<*mut c_char> = args.iter().map(|a| a.as_ptr() as *mut c_char).collect();
    argv.push(std::ptr::null_mut());
    let mut keys: Vec<(CString, CString)> = Vec::new();
    if let Some(m) = &req.map_by {
        keys.push((c_text("map_by", n)?, c_text(m, n)?));
    }
    if let Some(b) = &req.bind_to {
        keys.push((c_text("bind_to", n)?, c_text(b, n)?));
    }
    if let Some(h) = &req.hostfile {
        keys.push((c_text(hostfile_key(), n)?, c_text(&h.to_string_lossy(), n)?));
    }
    if let Some(w) = &req.wdir {
        keys.push((c_text("wdir", n)?, c_text(&w.to_string_lossy(), n)?));
    }
    let mut inter: ffi::MPI_Comm = unsafe { ffi::RSMPI_COMM_NULL };
    let mut errcodes: Vec<c_int> = vec![0; n.max(0) as usize];
    let rc = unsafe {
        let mut info: ffi::MPI_Info = ffi::RSMPI_INFO_NULL;
        ffi::MPI_Info_create(&mut info);
        for (k, v) in &keys {
            ffi::MPI_Info_set(info, k.as_ptr(), v.as_ptr());
        }
        ffi::MPI_Comm_set_errhandler(ffi::RSMPI_COMM_SELF, ffi::RSMPI_ERRORS_RETURN);
        let rc = ffi::MPI_Comm_spawn(cmd.as_ptr(), argv.as_mut_ptr(), n, info, 0, ffi::RSMPI_COMM_SELF, &mut inter, errcodes.as_mut_ptr());
        ffi::MPI_Info_free(&mut info);
        rc
    };
    let failed = errcodes.iter().filter(|&&c| c != 0).count();
    if rc != 0 || failed > 0 {
        return Err(SpawnError { rc, failed, nprocs: n, bad_text: None });
    }
    Ok(inter)
}
