//! Only the effects a scene calls for (issue 14): with `physics { auto yes; }` in
//! slmProperties the scene's own numbers decide each term before the run (estimate.rs,
//! thresholds in docs/physics-auto.md); an explicit `TERM on|off` overrides and is reported
//! as the user's choice. A term left off for boiling is `on-when(boiling)`: slmFoam switches
//! it on at the step the metal's surface temperature reaches boilingTrigger x T_boil; recoil
//! left off is `on-when(recoil-pressure)`: on at the surface temperature where its pressure
//! reaches recoilTrigger x sigma / L; the flow of a scene estimated below the solidus that
//! could flow is `on-when(solidus)` (physicsSwitches, of-solver/slmFoam/physicsTriggers.H),
//! and so is latent heat of any scene estimated below melting; the exchange of a particle
//! scene is `on-when(particles)`: the driver skips it until a particle's sphere overlaps the
//! CFD domain (run.rs; `physics { coupling on|off; }` is the user's). A continued run carries
//! the triggers fired before its checkpoint over (run.rs, restartFromCheckpoint.H).
//!
//! `slm-couple plan CASE` prints the plan; `slm-couple run` prints it at start, writes
//! CFD/constant/physicsPlan for slmFoam (auto only) and puts it into summary.json.

pub mod estimate;
pub mod scene;

use crate::env::Environment;
use crate::error::{CaseError, Failure};
use estimate::Estimate;
use scene::{default_on, Scene, TERMS};
use serde::Serialize;
use std::path::{Path, PathBuf};

// Thresholds (docs/physics-auto.md gives the estimate each rests on).
/// Melting terms (latent heat, flow, Darcy) are on from an estimated peak of this fraction
/// of the solidus: the constant-property Eagar-Tsai peak is an estimate (docs: within
/// 5-10 % of slmFoam's on the bare plate); below it a scene that could flow waits for the solidus.
pub const MELT_MARGIN: f64 = 0.9;
/// Marangoni on from a surface Peclet number u_M L / a of 1 (its flow carries heat as fast
/// as conduction does).
pub const MARANGONI_PECLET: f64 = 1.0;
/// Buoyancy off when both the Bond number and Ra / Ma are below this.
pub const BUOYANCY_RATIO: f64 = 0.01;
/// Convection, radiation off below this share of the absorbed power (issue 14: 0.1 %).
pub const LOSS_SHARE: f64 = 1e-3;
/// Viscous dissipation off below this Brinkman number.
pub const BRINKMAN: f64 = 1e-3;
/// Cost per cell and step, us: conduction with every thermal term (docs/heat.md, bench
/// heat), the flow's factor over it (docs/heat.md) and the surface-force terms' factor
/// (docs/flow.md, bench flow: all terms on over terms off).
pub const US_PER_CELL_STEP: f64 = 2.09;
pub const FLOW_FACTOR: f64 = 1.85;
pub const FORCE_FACTOR: f64 = 1.07;

const FLOW_TERMS: &[&str] = &["buoyancy", "surfaceTension", "marangoni", "recoil", "darcy", "viscousDissipation"];
const ENERGY_TERMS: &[&str] = &["laser", "latentHeat", "convection", "radiation", "evaporation", "viscousDissipation"];

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    On,
    Off,
    /// Off at the start, switched on by slmFoam when the metal's surface reaches
    /// boilingTrigger x T_boil.
    OnWhenBoiling,
    /// Recoil off at the start, switched on by slmFoam when the metal's surface reaches
    /// the plan's recoil temperature (its pressure recoilTrigger x sigma / L).
    OnWhenRecoilPressure,
    /// The flow (and its surface forces, Darcy) off at the start of a scene the estimate
    /// keeps below the solidus but that could flow: slmFoam builds the flow's fields,
    /// skips the flow part of the step and solves it from the step its hottest metal cell
    /// reaches the solidus.
    OnWhenSolidus,
    /// The coupling's exchange (a particle scene under auto): skipped while no particle's
    /// sphere overlaps the CFD domain, on from the first DEM state in which one does
    /// (the driver's check, run.rs).
    OnWhenParticles,
}

impl State {
    pub fn text(&self) -> &'static str {
        match self {
            State::On => "on",
            State::Off => "off",
            State::OnWhenBoiling => "on-when(boiling)",
            State::OnWhenRecoilPressure => "on-when(recoil-pressure)",
            State::OnWhenSolidus => "on-when(solidus)",
            State::OnWhenParticles => "on-when(particles)",
        }
    }
    fn on(&self) -> bool {
        *self == State::On
    }
}

impl Serialize for State {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.text())
    }
}

#[derive(Debug, Clone, Serialize)]
pub struct TermPlan {
    pub term: String,
    pub state: State,
    /// auto, user (an explicit switch in physics) or default (slmFoam's, without auto).
    pub by: &'static str,
    pub reason: String,
}

/// A term slmFoam switched on during the run (its log's `Physics trigger:` line), or the
/// coupling the driver switched on when particles entered the CFD domain.
#[derive(Debug, Clone, Serialize, serde::Deserialize, PartialEq)]
pub struct Triggered {
    pub term: String,
    pub time: f64,
    /// The triggering value: the metal's largest surface temperature, K, and the threshold;
    /// for the coupling the deepest overlap of a particle's sphere with the domain, m, and 0.
    pub value: f64,
    pub threshold: f64,
}

#[derive(Debug, Clone, Serialize)]
pub struct Plan {
    pub auto: bool,
    pub boiling_trigger: f64,
    pub recoil_trigger: f64,
    /// The metal surface temperature, K, at which slmFoam switches a waiting recoil on
    /// (None: recoil does not wait).
    pub recoil_trigger_temperature: Option<f64>,
    pub estimate: Estimate,
    pub terms: Vec<TermPlan>,
    /// The DEM program (couplingProperties dem; not a physics switch).
    pub dem: TermPlan,
    /// The exchange between slm-dem and slmFoam (the driver's, not a physics switch):
    /// under auto with particles on-when(particles), else on with the DEM.
    pub coupling: TermPlan,
    pub cells: Option<i64>,
    pub steps: Option<i64>,
    pub time_step: Option<f64>,
    /// Estimated CPU seconds of slmFoam, of this plan and with every term on.
    pub cost_cpu_s: Option<f64>,
    pub all_on_cost_cpu_s: Option<f64>,
    pub warnings: Vec<String>,
    pub triggered: Vec<Triggered>,
}

fn g(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else if x.abs() >= 1e4 || x.abs() < 1e-2 {
        format!("{x:.2e}")
    } else {
        format!("{x:.3}")
    }
}

impl Plan {
    #[cfg(test)]
    pub fn state(&self, term: &str) -> State {
        self.terms.iter().find(|t| t.term == term).map_or(State::Off, |t| t.state)
    }

    /// The plan of a scene: auto's decisions, or (without auto) the switches as given.
    pub fn of(s: &Scene) -> Result<Plan, CaseError> {
        let e = Estimate::of(s);
        let mut warnings = Vec::new();
        let mut auto_terms: Vec<(State, String)> = TERMS.iter().map(|t| decide(t, s, &e, &mut warnings)).collect();
        let mut terms: Vec<TermPlan> = TERMS
            .iter()
            .zip(auto_terms.drain(..))
            .map(|(t, (st, why))| match s.user.get(*t) {
                Some(&on) => TermPlan {
                    term: t.to_string(),
                    state: if on { State::On } else { State::Off },
                    by: "user",
                    reason: if s.auto {
                        format!("physics.{t} in slmProperties (auto: {} - {why})", st.text())
                    } else {
                        format!("physics.{t} in slmProperties")
                    },
                },
                None if s.auto => TermPlan { term: t.to_string(), state: st, by: "auto", reason: why },
                None => TermPlan {
                    term: t.to_string(),
                    state: if default_on(t) { State::On } else { State::Off },
                    by: "default",
                    reason: "slmFoam's default (no physics.auto)".into(),
                },
            })
            .collect();
        if !s.auto {
            warnings.clear();
        }

        // What a term needs: the flow, the energy equation, the laser (as physicsSwitches)
        let find = |terms: &Vec<TermPlan>, n: &str| terms.iter().position(|t| t.term == n).unwrap();
        for (needs, dependants) in [("flow", FLOW_TERMS), ("energy", ENERGY_TERMS), ("laser", &["attenuation"][..])] {
            // a flow that waits for the solidus: the terms that live in it wait with it
            // (recoil keeps its own trigger: its temperature is at least the solidus)
            if terms[find(&terms, needs)].state == State::OnWhenSolidus {
                for d in dependants {
                    let i = find(&terms, d);
                    if terms[i].state != State::On {
                        continue;
                    }
                    if terms[i].by == "user" {
                        return Err(CaseError::entry(
                            &s.slm_properties,
                            &format!("physics/{d}"),
                            format!("on, but auto's physics.{needs} waits for the solidus (on-when(solidus)): leave {d} to auto or set {needs} on"),
                        ));
                    }
                    if *d == "viscousDissipation" {
                        // an energy source slmFoam builds at the start only
                        terms[i].state = State::Off;
                        terms[i].reason = format!("{needs} waits for the solidus (viscous dissipation is built at the start only)");
                    } else {
                        terms[i].state = State::OnWhenSolidus;
                        terms[i].reason = format!("waits with the flow: {}", terms[i].reason);
                    }
                }
                continue;
            }
            if terms[find(&terms, needs)].state != State::Off {
                continue;
            }
            for d in dependants {
                let i = find(&terms, d);
                if terms[i].state == State::Off {
                    continue;
                }
                if terms[i].by == "user" {
                    return Err(CaseError::entry(&s.slm_properties, &format!("physics/{d}"), format!("on, but physics.{needs} is off: the term needs it")));
                }
                terms[i].state = State::Off;
                terms[i].reason = format!("{needs} is off");
            }
        }

        let dem = TermPlan {
            term: "dem".into(),
            state: if s.particles { State::On } else { State::Off },
            by: "user",
            reason: if s.particles {
                "couplingProperties dem yes: particles in DEM/ (slm-dem runs)".into()
            } else if s.cfd.ends_with("CFD") {
                "couplingProperties dem no: no particles, no DEM program, no coupling".into()
            } else {
                "a stand-alone slmFoam case (no CFD/, no couplingProperties): no particles".into()
            },
        };

        let coupling = if let Some(&on) = s.user.get("coupling") {
            // the user's, with or without auto
            if on && !s.particles {
                return Err(CaseError::entry(
                    &s.slm_properties,
                    "physics/coupling",
                    "on, but couplingProperties has dem no: there are no particles to exchange (leave coupling out, or set dem yes)",
                ));
            }
            let auto = if s.auto && s.particles { " (auto: on-when(particles))" } else { "" };
            TermPlan {
                term: "coupling".into(),
                state: if on { State::On } else { State::Off },
                by: "user",
                reason: if on {
                    format!("physics.coupling in slmProperties{auto}: every coupling step exchanges from the first")
                } else {
                    format!("physics.coupling in slmProperties{auto}: no exchange (the DEM runs without the fluid's loads, slmFoam without the particles)")
                },
            }
        } else if !s.particles {
            TermPlan { term: "coupling".into(), state: State::Off, by: if s.auto { "auto" } else { "default" }, reason: "no particles".into() }
        } else if s.auto {
            TermPlan {
                term: "coupling".into(),
                state: State::OnWhenParticles,
                by: "auto",
                reason:
                    "the exchange starts at the first DEM state with a particle's sphere overlapping the CFD domain (on from the first exchange if one does)"
                        .into(),
            }
        } else {
            TermPlan { term: "coupling".into(), state: State::On, by: "default", reason: "every coupling step exchanges (no physics.auto)".into() }
        };

        // Steps and cost (slmFoam's CPU; the DEM's is not estimated here)
        let span = s.end_time - s.start_time;
        let flow_dt = |s: &Scene| -> f64 {
            if s.adjust_time_step && e.capillary_dt > 0.0 {
                s.max_delta_t.min(e.capillary_dt)
            } else {
                s.delta_t
            }
        };
        let cost = |flow: bool, forces: bool| -> Option<(i64, f64, f64)> {
            let cells = s.cells? as f64;
            // conduction: slmFoam grows the step to maxDeltaT (timeStep.H)
            let dt = if flow {
                flow_dt(s)
            } else if s.adjust_time_step && s.max_delta_t.is_finite() {
                s.max_delta_t
            } else {
                s.delta_t
            };
            let steps = (span / dt).ceil().max(1.0);
            let mut us = US_PER_CELL_STEP;
            if flow {
                us *= FLOW_FACTOR;
            }
            if forces {
                us *= FORCE_FACTOR;
            }
            Some((steps as i64, dt, cells * steps * us * 1e-6))
        };
        let flow_on = terms[find(&terms, "flow")].state.on();
        let forces = ["surfaceTension", "marangoni", "recoil", "darcy", "buoyancy"].iter().any(|t| terms[find(&terms, t)].state != State::Off);
        let this = cost(flow_on, flow_on && forces);
        let all_on = cost(true, true);
        let recoil_waits = terms[find(&terms, "recoil")].state == State::OnWhenRecoilPressure;
        Ok(Plan {
            auto: s.auto,
            boiling_trigger: s.boiling_trigger,
            recoil_trigger: s.recoil_trigger,
            recoil_trigger_temperature: recoil_waits.then(|| recoil_trigger_temperature(s, &e)),
            estimate: e,
            terms,
            dem,
            coupling,
            cells: s.cells,
            steps: this.map(|c| c.0),
            time_step: this.map(|c| c.1),
            cost_cpu_s: this.map(|c| c.2),
            all_on_cost_cpu_s: all_on.map(|c| c.2),
            warnings,
            triggered: Vec::new(),
        })
    }

    /// The plan as `slm-couple plan` prints it: the estimate, one line per term, the cost.
    pub fn render(&self, case: &Path) -> String {
        let e = &self.estimate;
        let mut out = format!(
            "plan of {} ({})\n",
            case.display(),
            if self.auto {
                format!("physics.auto yes, boilingTrigger {}, recoilTrigger {}", self.boiling_trigger, self.recoil_trigger)
            } else {
                "no physics.auto: the switches as given".into()
            }
        );
        if e.absorbed_w > 0.0 {
            out += &format!(
                "estimate ({}): Eagar-Tsai peak {:.0} K (solidus {:.0} K, boiling {:.0} K) at eta P {} W; pool w x d x l {:.0} x {:.0} x {:.0} um; Ma {}, Pe_M {}, Ra {}, Bo {}; recoil {} Pa against sigma/L {} Pa; losses/absorbed: convection {}, radiation {}\n",
                e.metal,
                e.peak_temperature,
                e.solidus,
                e.boiling,
                g(e.absorbed_w),
                e.pool[0] * 1e6,
                e.pool[1] * 1e6,
                e.pool[2] * 1e6,
                g(e.marangoni_number),
                g(e.marangoni_peclet),
                g(e.rayleigh_number),
                g(e.bond_number),
                g(e.recoil_pressure),
                g(e.capillary_pressure),
                g(e.convection_share),
                g(e.radiation_share)
            );
        } else {
            out += "estimate: no laser absorbed (no laser or no metal): no Eagar-Tsai estimate\n";
        }
        for t in self.terms.iter().chain([&self.dem, &self.coupling]) {
            out += &format!("{:<19}{:<25}{}: {}\n", t.term, t.state.text(), t.by, t.reason);
        }
        let opt = |v: Option<f64>| v.map_or("unknown".to_string(), g);
        out += &format!(
            "cells {}, steps {} (time step {} s), cost {} CPU-s (every term on: {} CPU-s; {} us per cell-step, docs/heat.md)\n",
            self.cells.map_or("unknown".into(), |c| c.to_string()),
            self.steps.map_or("unknown".into(), |c| c.to_string()),
            opt(self.time_step),
            opt(self.cost_cpu_s),
            opt(self.all_on_cost_cpu_s),
            US_PER_CELL_STEP
        );
        for w in &self.warnings {
            out += &format!("warning: {w}\n");
        }
        out
    }

    /// CFD/constant/physicsPlan: what slmFoam reads with physics.auto yes (the switches at
    /// the start and the triggered terms).
    pub fn physics_plan_dict(&self) -> String {
        let mut s = String::from(
            "FoamFile { version 2.0; format ascii; class dictionary; location \"constant\"; object physicsPlan; }\n\
             // Written by slm-couple (plan --write, run) from constant/slmProperties with\n\
             // physics.auto yes; slmFoam reads it; rewritten at every run.\n\nswitches\n{\n",
        );
        for t in &self.terms {
            s += &format!("    {:<20}{};\n", t.term, if t.state.on() { "on" } else { "off" });
        }
        s += "}\n\ntriggers\n{\n";
        for t in &self.terms {
            match (t.state, self.recoil_trigger_temperature) {
                (State::OnWhenBoiling, _) => s += &format!("    {:<20}boiling;\n", t.term),
                (State::OnWhenSolidus, _) => s += &format!("    {:<20}solidus;\n", t.term),
                // the temperature at which the recoil pressure reaches recoilTrigger x sigma/L
                (State::OnWhenRecoilPressure, Some(tr)) => s += &format!("    {:<20}recoilPressure {tr:.1};\n", t.term),
                _ => {}
            }
        }
        s += &format!("}}\n\nboilingTrigger {};\nrecoilTrigger {};\n", self.boiling_trigger, self.recoil_trigger);
        s
    }
}

/// auto's decision for one term, with its reason (and the estimate it rests on).
fn decide(term: &str, s: &Scene, e: &Estimate, warnings: &mut Vec<String>) -> (State, String) {
    use State::*;
    let laser = s.laser.filter(|l| l.power > 0.0);
    let heated = laser.is_some() && s.metal.is_some() && e.absorbed_w > 0.0;
    let melts = heated && e.peak_temperature >= MELT_MARGIN * e.solidus;
    let boils = heated && e.peak_temperature >= s.boiling_trigger * e.boiling;
    let peak = format!("Eagar-Tsai peak {:.0} K", e.peak_temperature);
    let flow_drive = s.free_surface || s.particles;
    let flow = if heated { melts && flow_drive } else { flow_drive };
    // the estimate stays below the solidus, but the scene could flow once it melts (the
    // estimate is wrong in known directions: a thin layer, a hatch, a powder bed run
    // hotter): the flow waits for the solidus instead of staying off
    let flow_waits = heated && !melts && flow_drive;
    // no laser, but the initial fields hold metal above the solidus (a melt beside cold
    // particles: tutorials/validation/ibMelt, smallParticleMelts): its heat is the scene
    let hot_start = !heated && s.metal.as_ref().zip(s.initial_t_max).map_or(false, |(m, t)| t >= m.solidus);
    let hot_why =
        || format!("no laser, but the initial fields hold {:.0} K >= the solidus: the melt's heat conducts (and melts)", s.initial_t_max.unwrap_or(0.0));
    let no_losses_warning = |what: &str, share: f64| -> Option<String> {
        (heated && s.losses.is_none() && share >= LOSS_SHARE)
            .then(|| format!("{what} would be on ({} of the absorbed power) but slmProperties has no surfaceLosses dictionary", g(share)))
    };
    if let Some(w) = match term {
        "convection" => no_losses_warning(term, e.convection_share),
        "radiation" => no_losses_warning(term, e.radiation_share),
        _ => None,
    } {
        warnings.push(w);
    }
    let losses = |_what: &str, share: f64| -> (State, String) {
        if !heated {
            return (Off, "no laser absorbed".into());
        }
        if s.losses.is_none() {
            return (Off, "no surfaceLosses dictionary in slmProperties".into());
        }
        if share >= LOSS_SHARE {
            (On, format!("{} of the absorbed power >= {LOSS_SHARE}", g(share)))
        } else {
            (Off, format!("{} of the absorbed power < {LOSS_SHARE}", g(share)))
        }
    };
    let boiling_term = |needs: bool, why_not: &str| -> (State, String) {
        if !needs {
            return (Off, why_not.into());
        }
        let limit = s.boiling_trigger * e.boiling;
        if boils {
            (On, format!("{peak} >= {} x T_boil = {limit:.0} K", s.boiling_trigger))
        } else {
            (OnWhenBoiling, format!("{peak} < {} x T_boil = {limit:.0} K", s.boiling_trigger))
        }
    };
    match term {
        "energy" => {
            if heated {
                (On, format!("the laser absorbs eta P = {} W", g(e.absorbed_w)))
            } else if hot_start {
                (On, hot_why())
            } else {
                (Off, "no laser absorbed (no laser dictionary, power 0 or no metal)".into())
            }
        }
        "laser" => {
            if heated {
                (On, format!("power {} W", g(laser.unwrap().power)))
            } else {
                (Off, "no laser absorbed".into())
            }
        }
        // a model choice (Beer-Lambert or surface absorption), not an effect: the laser's
        // `absorption` entry says which, and slmFoam wants the switch to agree with it
        "attenuation" => match laser {
            Some(l) if l.beer_lambert => (On, "a model choice, not an effect: laser.absorption paperBeerLambert".into()),
            _ => (Off, "a model choice, not an effect: surface absorption (laser.absorption, or slmFoam's default)".into()),
        },
        "latentHeat" => {
            if melts {
                (On, format!("{peak} >= {MELT_MARGIN} x T_solidus = {:.0} K", MELT_MARGIN * e.solidus))
            } else if hot_start {
                (On, hot_why())
            } else if heated {
                // an estimate that was low (a thin layer, a hatch, a powder bed) must not
                // melt without its latent heat: it waits for the first metal cell at the
                // solidus; slmFoam keeps every cell's enthalpy at the switch (no jump)
                (
                    OnWhenSolidus,
                    format!(
                        "{peak} < {MELT_MARGIN} x T_solidus = {:.0} K: no melt estimated; on when a metal cell reaches the solidus {:.0} K{}",
                        MELT_MARGIN * e.solidus,
                        e.solidus,
                        if flow_waits { " (with the flow)" } else { "" }
                    ),
                )
            } else {
                (Off, "no laser absorbed".into())
            }
        }
        "convection" => losses("convection", e.convection_share),
        "radiation" => losses("radiation", e.radiation_share),
        "evaporation" => {
            if s.losses.is_none() {
                if heated && e.peak_temperature >= 0.5 * e.boiling {
                    warnings.push("evaporation cannot be on or triggered: slmProperties has no surfaceLosses dictionary".into());
                }
                return (Off, "no surfaceLosses dictionary in slmProperties".into());
            }
            boiling_term(heated, "no laser absorbed")
        }
        "viscousDissipation" => {
            if flow && e.brinkman_number >= BRINKMAN {
                (On, format!("Brinkman number {} >= {BRINKMAN}", g(e.brinkman_number)))
            } else {
                (Off, format!("Brinkman number {} < {BRINKMAN}", g(e.brinkman_number)))
            }
        }
        "flow" => {
            if !heated {
                if flow_drive {
                    (On, "no laser: the isothermal flow of the free surface (or the particles)".into())
                } else {
                    (Off, "no laser, no free surface, no particles: nothing moves".into())
                }
            } else if !melts && !flow_drive {
                (
                    Off,
                    format!(
                        "{peak} < {MELT_MARGIN} x T_solidus = {:.0} K: no melt, and no free surface or particles: conduction only",
                        MELT_MARGIN * e.solidus
                    ),
                )
            } else if !melts {
                (
                    OnWhenSolidus,
                    format!(
                        "{peak} < {MELT_MARGIN} x T_solidus = {:.0} K: no melt estimated; {} could flow: on when a metal cell reaches the solidus {:.0} K",
                        MELT_MARGIN * e.solidus,
                        if s.particles { "the particles" } else { "the free surface" },
                        e.solidus
                    ),
                )
            } else if !flow_drive {
                (Off, format!("{peak} melts, but the metal fills the domain (no free surface) and there are no particles: nothing drives a flow (no thermal buoyancy in the metal's momentum), conduction only"))
            } else {
                (On, format!("{peak} >= {MELT_MARGIN} x T_solidus with a free surface{}", if s.particles { " and particles" } else { "" }))
            }
        }
        "buoyancy" => {
            let small = e.bond_number < BUOYANCY_RATIO && e.rayleigh_number < BUOYANCY_RATIO * e.marangoni_number.max(1.0);
            if !heated {
                (On, "no laser: slmFoam's default for the isothermal flow".into())
            } else if s.particles {
                // the fluids' hydrostatic pressure is the particles' Archimedes force
                // against the DEM's gravity (a powder particle in the melt nearly floats)
                (
                    On,
                    format!(
                        "particles: the fluids' hydrostatic pressure carries them against the DEM's gravity (Bond {} alone would say off)",
                        g(e.bond_number)
                    ),
                )
            } else if small {
                (Off, format!("Bond {} and Ra {} / Ma {} below {BUOYANCY_RATIO}", g(e.bond_number), g(e.rayleigh_number), g(e.marangoni_number)))
            } else {
                (On, format!("Bond {} or Ra {} / Ma {} >= {BUOYANCY_RATIO}", g(e.bond_number), g(e.rayleigh_number), g(e.marangoni_number)))
            }
        }
        "surfaceTension" => {
            if s.free_surface {
                (On, "a free metal surface (gas in the initial fields)".into())
            } else {
                (Off, "no free surface: the metal fills the domain".into())
            }
        }
        "marangoni" => {
            if !s.free_surface {
                (Off, "no free surface".into())
            } else if flow_waits {
                // no estimated melt to judge Pe_M by: it waits with the flow
                (On, "a free surface, no melt estimated to judge Pe_M by".into())
            } else if e.marangoni_peclet >= MARANGONI_PECLET {
                (On, format!("Pe_M {} >= {MARANGONI_PECLET} (Ma {}, u_M {} m/s)", g(e.marangoni_peclet), g(e.marangoni_number), g(e.marangoni_speed)))
            } else {
                (Off, format!("Pe_M {} < {MARANGONI_PECLET} (Ma {})", g(e.marangoni_peclet), g(e.marangoni_number)))
            }
        }
        "recoil" => {
            if !s.free_surface {
                return (Off, "no free surface".into());
            }
            if s.recoil_law.is_none() {
                if heated && e.peak_temperature >= 0.5 * e.boiling {
                    warnings.push("recoil cannot be on or triggered: the flow dictionary of slmProperties lacks Lv, molarMass or Tboil".into());
                }
                return (Off, "flow in slmProperties lacks Lv, molarMass or Tboil (what recoil reads)".into());
            }
            if !flow && !flow_waits {
                return (Off, "no flow".into());
            }
            // recoil against the capillary pressure that holds the surface flat at the
            // pool scale (docs/physics-auto.md); boiling as the rule besides
            let limit = s.boiling_trigger * e.boiling;
            let against = if e.capillary_pressure > 0.0 {
                format!(
                    "recoil pressure {} Pa at {:.0} K = {} x sigma/L ({} Pa, L {:.1} um)",
                    g(e.recoil_pressure),
                    e.peak_temperature.min(e.boiling),
                    g(e.recoil_pressure / e.capillary_pressure),
                    g(e.capillary_pressure),
                    e.length_scale * 1e6
                )
            } else {
                "no surface tension to compare the recoil pressure with".into()
            };
            if boils {
                (On, format!("{peak} >= {} x T_boil = {limit:.0} K", s.boiling_trigger))
            } else if e.capillary_pressure > 0.0 && e.recoil_pressure >= s.recoil_trigger * e.capillary_pressure {
                (On, format!("{against} >= {}", s.recoil_trigger))
            } else {
                let tr = recoil_trigger_temperature(s, e);
                (OnWhenRecoilPressure, format!("{against} < {}: on at a metal surface T of {tr:.0} K", s.recoil_trigger))
            }
        }
        "darcy" => {
            if melts || flow_waits {
                (On, "a melt next to solid metal: the mushy zone holds the solid still".into())
            } else {
                (Off, "no melt".into())
            }
        }
        _ => (Off, "unknown".into()),
    }
}

/// The metal surface temperature at which a waiting recoil is switched on: where its
/// pressure reaches recoilTrigger x sigma / L, at most boilingTrigger x T_boil (the issue's
/// rule), at least the solidus (below it there is no melt to push).
fn recoil_trigger_temperature(s: &Scene, e: &Estimate) -> f64 {
    let boiling = s.boiling_trigger * e.boiling;
    let pressure = if e.recoil_temperature > 0.0 { e.recoil_temperature } else { boiling };
    pressure.min(boiling).max(e.solidus)
}

/// The plan of a case (coupled: CASE/CFD; stand-alone slmFoam: CASE).
pub fn plan_of(env: &Environment, case: &Path) -> Result<Plan, CaseError> {
    Plan::of(&Scene::read(env, case)?)
}

/// The plan for `slm-couple run`: an error only under physics.auto; without auto a scene
/// the estimate cannot read runs as before (slmFoam -checkCase judges its dictionaries),
/// its plan None (the reason is printed).
pub fn plan_for_run(env: &Environment, root: &Path, say: &mut dyn FnMut(&str)) -> Result<Option<Plan>, CaseError> {
    match plan_of(env, root) {
        Ok(p) => Ok(Some(p)),
        Err(e) => {
            let cfd = if root.join("CFD").is_dir() { root.join("CFD") } else { root.to_path_buf() };
            // a scene without slmProperties (IB-only cases such as fallingParticles) has no
            // physics to plan: slmFoam runs it as it always did
            if !cfd.join("constant/slmProperties").is_file() {
                return Ok(None);
            }
            let slm = crate::foamdict::FoamDict::open(env, &cfd.join("constant/slmProperties"))?;
            let auto = slm.switch("physics/auto").unwrap_or(Some(true)).unwrap_or(false);
            // without auto slmFoam -checkCase reports a bad physics entry, as before
            if auto {
                Err(e)
            } else {
                say(&format!("plan: no estimate ({e}); the switches of slmProperties as given"));
                Ok(None)
            }
        }
    }
}

/// Write CFD/constant/physicsPlan (auto only); returns its path.
pub fn write_physics_plan(plan: &Plan, cfd: &Path) -> Result<Option<PathBuf>, CaseError> {
    if !plan.auto {
        return Ok(None);
    }
    let p = cfd.join("constant/physicsPlan");
    std::fs::write(&p, plan.physics_plan_dict()).map_err(|e| CaseError::File { file: p.clone(), message: format!("cannot write: {e}") })?;
    Ok(Some(p))
}

/// The terms slmFoam switched on, from its log's lines
/// `Physics trigger: TERM on at t = T s: max metal surface T V K >= F x T_boil = L K` (or
/// `>= T_r = L K (...)` for the recoil pressure).
pub fn triggered_in(log: &str) -> Vec<Triggered> {
    let num = |s: &str| s.trim().trim_end_matches(|c: char| c.is_alphabetic() || c == ':').trim().parse::<f64>().ok();
    log.lines()
        .filter_map(|l| {
            let r = l.trim().strip_prefix("Physics trigger: ")?;
            let term = r.split_whitespace().next()?.to_string();
            let time = num(r.split("t = ").nth(1)?.split(" s").next()?)?;
            let value = num(r.split("surface T ").nth(1)?.split(" K").next()?)?;
            let threshold = num(r.rsplit("= ").next()?.split(" K").next()?)?;
            Some(Triggered { term, time, value, threshold })
        })
        .collect()
}

/// The triggers of a run by term, the earliest of each: a continued run (`--restart`) has
/// those fired before its checkpoint twice (the appended log's first line and slmFoam's
/// carried-over line, or the checkpoint's coupling record), with the same time.
pub fn merge_triggered(list: &mut Vec<Triggered>) {
    list.sort_by(|a, b| a.time.total_cmp(&b.time));
    let mut seen = std::collections::BTreeSet::new();
    list.retain(|t| seen.insert(t.term.clone()));
}

/// `slm-couple plan CASE [--write]`.
pub fn plan_command(case: &Path, write: bool) -> Result<(), Failure> {
    let env = Environment::discover();
    let p = plan_of(&env, case)?;
    print!("{}", p.render(case));
    if write {
        let cfd = scene::cfd_dir(case)?;
        match write_physics_plan(&p, &cfd)? {
            Some(f) => println!("wrote {}", f.display()),
            None => println!("nothing written: the case has no physics.auto yes"),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::scene::{Laser, Losses, Metal, RecoilLaw, Table};
    use super::*;
    use std::collections::BTreeMap;

    fn ti64() -> Metal {
        Metal {
            name: "Ti64const".into(),
            rho: Table::constant(4420.0),
            c: Table::constant(800.0),
            k: Table::constant(28.8),
            solidus: 1878.0,
            liquidus: 1923.0,
            boiling: 3133.0,
        }
    }

    fn scene(power: f64, free_surface: bool) -> Scene {
        Scene {
            cfd: PathBuf::from("/x/CFD"),
            slm_properties: PathBuf::from("/x/CFD/constant/slmProperties"),
            auto: true,
            user: BTreeMap::new(),
            boiling_trigger: 0.9,
            laser: Some(Laser { power, radius: 50e-6, absorptivity: 0.35, speed: 0.6, beer_lambert: false }),
            metal: Some(ti64()),
            t0: 298.0,
            losses: Some(Losses { h: 19.0, emissivity: 0.4, t_ref: 298.0 }),
            dsigma_dt: -2.6e-4,
            sigma: 1.5,
            mu_liquid: 0.005,
            rho_gas: 1.0,
            gravity: 9.81,
            recoil_trigger: 0.01,
            recoil_law: Some(RecoilLaw { lv: 4.7e6, molar_mass: 0.0446, t_boil: 3133.0, p0: 101325.0 }),
            free_surface,
            initial_t_max: None,
            particles: false,
            cells: Some(3500),
            extent: Some([7e-4, 2e-4, 2e-4]),
            dx: Some(2e-5),
            start_time: 0.0,
            end_time: 7.5e-4,
            delta_t: 1e-6,
            max_delta_t: 2e-6,
            adjust_time_step: true,
        }
    }

    #[test]
    fn a_cold_plate_without_a_free_surface_is_conduction_only() {
        let p = Plan::of(&scene(20.0, false)).unwrap();
        assert!(p.estimate.peak_temperature < MELT_MARGIN * 1878.0, "{}", p.estimate.peak_temperature);
        for t in ["flow", "marangoni", "recoil", "surfaceTension", "darcy"] {
            assert_eq!(p.state(t), State::Off, "{t}: {}", p.render(Path::new("x")));
        }
        // latent heat waits for the solidus (off, and nothing to assemble, until then)
        assert_eq!(p.state("latentHeat"), State::OnWhenSolidus);
        assert!(p.physics_plan_dict().contains("latentHeat          solidus;"));
        assert_eq!(p.state("energy"), State::On);
        assert_eq!(p.state("evaporation"), State::OnWhenBoiling);
        assert!(p.cost_cpu_s.unwrap() < p.all_on_cost_cpu_s.unwrap());
    }

    #[test]
    fn a_cold_plate_with_a_free_surface_waits_for_the_solidus() {
        // the estimate stays below the solidus; the free surface could flow once it melts
        let p = Plan::of(&scene(20.0, true)).unwrap();
        let r = p.render(Path::new("x"));
        for t in ["flow", "marangoni", "surfaceTension", "darcy"] {
            assert_eq!(p.state(t), State::OnWhenSolidus, "{t}: {r}");
        }
        // latent heat waits with the flow (slmFoam keeps H at the switch)
        assert_eq!(p.state("latentHeat"), State::OnWhenSolidus, "{r}");
        assert_eq!(p.state("recoil"), State::OnWhenRecoilPressure, "{r}");
        assert!(p.recoil_trigger_temperature.unwrap() >= 1878.0);
        assert_eq!(p.state("viscousDissipation"), State::Off, "{r}");
        let d = p.physics_plan_dict();
        assert!(d.contains("flow                solidus;") && d.contains("darcy               solidus;"), "{d}");
        assert!(d.contains("    flow                off;"), "{d}");
        // the cost is that of conduction: the flow is not solved while it waits
        assert!(p.cost_cpu_s.unwrap() * 1.5 < p.all_on_cost_cpu_s.unwrap());
    }

    #[test]
    fn a_melt_without_a_laser_keeps_the_energy_equation() {
        // ibMelt: no laser, the melt at 2100 K around a cold particle
        let mut s = scene(0.0, true);
        s.initial_t_max = Some(2100.0);
        let p = Plan::of(&s).unwrap();
        assert_eq!(p.state("energy"), State::On, "{}", p.render(Path::new("x")));
        assert_eq!(p.state("latentHeat"), State::On);
        assert_eq!(p.state("laser"), State::Off);
        // a cold start without a laser has nothing to heat
        s.initial_t_max = Some(300.0);
        assert_eq!(Plan::of(&s).unwrap().state("energy"), State::Off);
    }

    #[test]
    fn an_explicit_flow_term_on_while_the_flow_waits_is_refused() {
        let mut s = scene(20.0, true);
        s.user.insert("surfaceTension".into(), true);
        let e = Plan::of(&s).unwrap_err().to_string();
        assert!(e.contains("physics/surfaceTension") && e.contains("waits for the solidus"), "{e}");
    }

    #[test]
    fn a_melting_plate_has_flow_marangoni_and_recoil_by_its_pressure() {
        // 34 W x 0.35: Eagar-Tsai peak between solidus and 0.9 T_boil; the recoil pressure
        // there is well above 1 % of sigma / L, so recoil is on without boiling
        let p = Plan::of(&scene(34.0, true)).unwrap();
        let (pk, e) = (p.estimate.peak_temperature, &p.estimate);
        assert!(pk > 1878.0 && pk < 0.9 * 3133.0, "{pk}");
        assert_eq!(p.state("flow"), State::On);
        assert_eq!(p.state("marangoni"), State::On);
        assert!(e.recoil_pressure > 0.01 * e.capillary_pressure, "{} {}", e.recoil_pressure, e.capillary_pressure);
        assert_eq!(p.state("recoil"), State::On, "{}", p.render(Path::new("x")));
        assert_eq!(p.state("evaporation"), State::OnWhenBoiling);
        assert_eq!(p.state("buoyancy"), State::Off, "Bo {} Ra {}", p.estimate.bond_number, p.estimate.rayleigh_number);
        assert!(p.physics_plan_dict().contains("evaporation         boiling;"));
    }

    #[test]
    fn recoil_waits_for_the_temperature_of_its_threshold_pressure() {
        // a higher threshold than the estimated pressure: recoil waits, and its trigger
        // temperature is where the law gives recoilTrigger x sigma / L
        let mut s = scene(34.0, true);
        s.recoil_trigger = 0.2;
        let p = Plan::of(&s).unwrap();
        assert_eq!(p.state("recoil"), State::OnWhenRecoilPressure, "{}", p.render(Path::new("x")));
        let tr = p.recoil_trigger_temperature.unwrap();
        let law = s.recoil_law.unwrap();
        let target = 0.2 * p.estimate.capillary_pressure;
        assert!((law.pressure(tr) / target - 1.0).abs() < 1e-9, "p_r({tr}) = {} against {target}", law.pressure(tr));
        assert!(tr > p.estimate.peak_temperature && tr < 0.9 * 3133.0, "{tr}");
        assert!(p.physics_plan_dict().contains(&format!("recoil              recoilPressure {tr:.1};")), "{}", p.physics_plan_dict());
    }

    #[test]
    fn the_recoil_law_and_its_inverse_agree() {
        let law = RecoilLaw { lv: 4.7e6, molar_mass: 0.0446, t_boil: 3133.0, p0: 101325.0 };
        // 0.54 p0 at T_boil, and the main job's ~2.2 kPa at 2237 K (docs/physics-auto.md)
        assert!((law.pressure(3133.0) - 0.54 * 101325.0).abs() < 1e-6);
        assert!((law.pressure(2237.0) - 2178.0).abs() < 10.0, "{}", law.pressure(2237.0));
        for t in [1500.0, 1962.0, 2800.0] {
            assert!((law.temperature_at(law.pressure(t)) - t).abs() < 1e-6);
        }
        assert!(law.temperature_at(1e9).is_infinite());
    }

    #[test]
    fn a_boiling_pool_has_recoil_on() {
        let p = Plan::of(&scene(400.0, true)).unwrap();
        assert!(p.estimate.peak_temperature > 0.9 * 3133.0);
        assert_eq!(p.state("recoil"), State::On);
        assert_eq!(p.state("evaporation"), State::On);
    }

    #[test]
    fn particles_keep_the_buoyancy() {
        let mut s = scene(34.0, true);
        s.particles = true;
        let p = Plan::of(&s).unwrap();
        assert_eq!(p.state("buoyancy"), State::On, "{}", p.render(Path::new("x")));
    }

    #[test]
    fn under_auto_the_coupling_waits_for_particles() {
        let mut s = scene(34.0, true);
        assert_eq!(Plan::of(&s).unwrap().coupling.state, State::Off);
        s.particles = true;
        let p = Plan::of(&s).unwrap();
        assert_eq!(p.coupling.state, State::OnWhenParticles, "{}", p.render(Path::new("x")));
        assert!(p.render(Path::new("x")).lines().any(|l| l.starts_with("coupling") && l.contains("on-when(particles)")));
        // not a physics switch: nothing of it in slmFoam's plan
        assert!(!p.physics_plan_dict().contains("coupling"));
        s.auto = false;
        assert_eq!(Plan::of(&s).unwrap().coupling.state, State::On);
    }

    #[test]
    fn an_explicit_coupling_switch_is_the_users() {
        let mut s = scene(20.0, true);
        s.particles = true;
        s.auto = true;
        for (on, st) in [(true, State::On), (false, State::Off)] {
            s.user.insert("coupling".into(), on);
            let p = Plan::of(&s).unwrap();
            assert_eq!((p.coupling.state, p.coupling.by), (st, "user"));
            let r = p.render(Path::new("x"));
            let line = r.lines().find(|l| l.starts_with("coupling")).unwrap();
            assert!(line.contains("user: physics.coupling in slmProperties (auto: on-when(particles))"), "{line}");
            // not one of slmFoam's switches
            assert!(!p.physics_plan_dict().contains("coupling"));
        }
        s.particles = false;
        s.user.insert("coupling".into(), true);
        let e = Plan::of(&s).unwrap_err().to_string();
        assert!(e.contains("physics/coupling") && e.contains("dem no"), "{e}");
    }

    #[test]
    fn without_a_free_surface_a_melting_pool_is_conduction() {
        let p = Plan::of(&scene(200.0, false)).unwrap();
        assert_eq!(p.state("flow"), State::Off);
        assert_eq!(p.state("latentHeat"), State::On);
        for t in ["surfaceTension", "marangoni", "recoil"] {
            assert_eq!(p.state(t), State::Off);
        }
    }

    #[test]
    fn the_user_overrides_and_a_flow_term_without_flow_is_refused() {
        // no free surface: the flow is off (with one it would wait for the solidus)
        let mut s = scene(10.0, false);
        s.user.insert("convection".into(), true);
        let p = Plan::of(&s).unwrap();
        let c = p.terms.iter().find(|t| t.term == "convection").unwrap();
        assert_eq!((c.state, c.by), (State::On, "user"));
        s.user.insert("marangoni".into(), true);
        let e = Plan::of(&s).unwrap_err().to_string();
        assert!(e.contains("physics/marangoni") && e.contains("flow is off"), "{e}");
    }

    #[test]
    fn a_trigger_carried_over_a_restart_is_listed_once_with_its_first_time() {
        let log = "Physics trigger: flow on at t = 0.0004 s: max metal surface T 1880.1 K >= T_solidus = 1878 K\n\
                   Physics trigger: flow on at t = 0.0004 s: max metal surface T 1880.1 K >= T_solidus = 1878 K (carried over from the checkpoint)\n";
        let mut t = triggered_in(log);
        assert_eq!(t.len(), 2);
        assert_eq!(t[1].threshold, 1878.0);
        t.push(Triggered { term: "coupling".into(), time: 8.3e-5, value: 1e-6, threshold: 0.0 });
        merge_triggered(&mut t);
        assert_eq!(t.iter().map(|x| (x.term.as_str(), x.time)).collect::<Vec<_>>(), vec![("coupling", 8.3e-5), ("flow", 0.0004)]);
    }

    #[test]
    fn trigger_lines_are_read_from_the_log() {
        let log = "x\nPhysics trigger: recoil on at t = 0.000123 s: max metal surface T 2830.5 K >= 0.9 x T_boil = 2819.7 K\n\
                   Physics trigger: flow on at t = 0.0004 s: max metal surface T 1880.1 K >= T_solidus = 1878 K\n";
        let t = triggered_in(log);
        assert_eq!(
            t,
            vec![
                Triggered { term: "recoil".into(), time: 0.000123, value: 2830.5, threshold: 2819.7 },
                Triggered { term: "flow".into(), time: 0.0004, value: 1880.1, threshold: 1878.0 }
            ]
        );
    }
}
