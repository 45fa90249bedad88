//! Many LEO missions at once: [`run_missions`] runs each [`LeoMission`] on rayon's global pool,
//! one mission to a task, and returns the runs in the order of the missions.
//!
//! A run does not depend on the thread it runs on or on the other runs: each is
//! [`LeoMission::run`] of its own mission, so a mission's run is bit-identical to the same
//! mission run alone. (The solver workspaces of [`crate::steering::ConstrainedAttitude`] are
//! per thread and its solves do not depend on the problems solved before; its warm start is
//! per law, so missions sharing one law object share it: give each mission its own law.)

use super::leo_mission::LeoMission;
use super::leo_results::LeoRun;
use crate::error::Result;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// Runs every mission of `missions` in parallel on rayon's global pool (its size follows
/// `RAYON_NUM_THREADS`), one mission to a task, and returns the runs in the order of
/// `missions`. `done(k)` is called (on the worker thread) when mission `k` has finished.
///
/// Setting `stop` ends the runs under way at their next progress step (marked
/// [`super::LeoEnd::Interrupted`], as a progress callback returning `false` does) and
/// skips the missions not started: their entry is `None`. Without `stop` set every entry
/// is `Some`.
///
/// # Errors
/// Each entry holds the error of its own run, as [`LeoMission::run`] (the others still run).
pub fn run_missions(
    missions: &[LeoMission],
    stop: &AtomicBool,
    done: &(dyn Fn(usize) + Sync),
) -> Vec<Option<Result<LeoRun>>> {
    missions
        .par_iter()
        .with_max_len(1)
        .enumerate()
        .map(|(k, m)| {
            if stop.load(Ordering::Relaxed) {
                return None;
            }
            let mut keep_going = |_t: f64| !stop.load(Ordering::Relaxed);
            let run = m.run(Some(&mut keep_going));
            done(k);
            Some(run)
        })
        .collect()
}
