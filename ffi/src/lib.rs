//! The slm-couple wire protocol.
//!
//! `wire` holds the types that bindgen makes from `ffi/include/slm_couple.h` (the one
//! definition of the layout, shared with slmFoam and the LIGGGHTS shim); `transport` sends
//! and receives those messages over MPI without spinning a core while waiting.

pub mod wire {
    #![allow(non_camel_case_types, non_upper_case_globals, dead_code, clippy::all)]
    include!(concat!(env!("OUT_DIR"), "/slm_couple.rs"));
}

pub mod transport;

/// Directory of the C/C++ headers, for build scripts of the other crates.
pub const INCLUDE_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/include");

#[cfg(test)]
mod tests {
    use super::wire::*;
    use std::mem::size_of;

    // The same sizes are static_asserts in the header, so C++ and Rust agree.
    #[test]
    fn record_sizes_match_the_header() {
        assert_eq!(size_of::<slm_msg_header>(), 48);
        assert_eq!(size_of::<slm_rank_info>(), 64);
        assert_eq!(size_of::<slm_particle>(), 104);
        assert_eq!(size_of::<slm_particle_force>(), 80);
        assert_eq!(size_of::<slm_melt_event>(), 48);
        assert_eq!(size_of::<slm_step_report>(), 80);
    }
}
