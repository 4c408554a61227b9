//! The slm-couple wire protocol.
//!
//! `wire` holds the structs that bindgen makes from `ffi/include/slm_couple.h` (the one
//! definition of the layout, shared with slmFoam and the LIGGGHTS shim); `messages` the
//! `Kind` and `Message` enums that build.rs writes from that header's table SLM_MESSAGES;
//! `channel` sends and receives Messages over MPI without spinning a core while waiting;
//! `spawn` starts MPI programs (the one MPI_Comm_spawn).

pub mod wire {
    #![allow(non_camel_case_types, non_upper_case_globals, dead_code, clippy::all)]
    include!(concat!(env!("OUT_DIR"), "/slm_couple.rs"));
}

pub mod messages {
    #![allow(clippy::all)]
    use crate::wire;

    /// How many records a kind carries (the last column of SLM_MESSAGES).
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub enum Arity {
        None,
        One,
        Many,
    }

    include!(concat!(env!("OUT_DIR"), "/messages.rs"));
}

pub mod channel;
pub mod spawn;
pub mod transport;

pub use channel::{bcast, to_wire, Channel, Received, Stamp};
pub use messages::{Arity, Kind, Message};
pub use spawn::{spawn, SpawnError, SpawnRequest};
pub use transport::TransportError;

/// Directory of the C/C++ headers, for build scripts of the other crates.
pub const INCLUDE_DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/include");

#[cfg(test)]
mod tests {
    use super::wire::*;
    use super::*;
    use std::mem::size_of;

    // The same sizes are static_asserts in the header, so C++ and Rust agree.
    #[test]
    fn record_sizes_match_the_header() {
        assert_eq!(size_of::<slm_msg_header>(), 48);
        assert_eq!(size_of::<slm_hello>(), 32);
        assert_eq!(size_of::<slm_rank_info>(), 64);
        assert_eq!(size_of::<slm_particle>(), 104);
        assert_eq!(size_of::<slm_particle_force>(), 144);
        assert_eq!(size_of::<slm_melt_event>(), 48);
        assert_eq!(size_of::<slm_step_report>(), 216);
    }

    #[test]
    fn the_table_as_rust_sees_it() {
        let rows: Vec<(i32, &str, usize, Arity)> = Kind::ALL.iter().map(|&k| (k as i32, k.name(), k.record_size(), k.arity())).collect();
        assert_eq!(
            rows,
            vec![
                (1, "HELLO", 32, Arity::One),
                (2, "ADVANCE", 0, Arity::None),
                (3, "PARTICLES", 104, Arity::Many),
                (4, "FORCES", 144, Arity::Many),
                (5, "MELT", 48, Arity::Many),
                (6, "DONE", 216, Arity::One),
                (7, "STOP", 0, Arity::None),
                (8, "ERROR", 1, Arity::Many),
                (9, "RANKS", 64, Arity::Many),
                (10, "CHECKPOINT", 1, Arity::Many),
            ]
        );
        for &k in Kind::ALL {
            assert_eq!(Kind::from_wire(k as i32), Some(k));
        }
        assert_eq!(Kind::from_wire(0), None);
        assert_eq!(messages::SLM_MSG_DONE, 6);
        assert_eq!(SLM_PROTOCOL_VERSION, 5);
    }
}
