//! The controller's part of the FMU state: time, phase, and the
//! trajectory's control points (plan-then-track) or the reactive planner's
//! constant-size snapshot, then the integral of the computed-torque error
//! (7 f64), little-endian; every field checked on restore.

use super::runtime::{arr, Controller, Phase, Reactive, Tracker};
use super::variables::status;
use crate::fmi::{ModelError, Reader, Writer};
use eapf_core::gen3::DOF;
use eapf_core::planner::{Goal, Planner, PlannerSnapshot};
use eapf_trajopt::MAX_CONTROL_POINTS;
use nalgebra::SVector;

impl Controller {
    /// Appends the state (time, phase, trajectory or reactive planner snapshot).
    pub fn save(&self, w: &mut Writer) {
        w.f64(self.time);
        w.opt_f64(self.t0);
        w.u8(self.initialised as u8);
        match &self.phase {
            Phase::Unplanned => w.u8(0),
            Phase::Tracking { tracker, from } => {
                w.u8(1);
                from.iter().for_each(|x| w.f64(*x));
                let tr = tracker.trajectory();
                w.f64(tr.duration());
                w.u32(tr.len() as u32);
                for p in tr.control_points() {
                    p.iter().for_each(|x| w.f64(*x));
                }
            }
            Phase::Holding { q, status, from } => {
                w.u8(2);
                q.iter().for_each(|x| w.f64(*x));
                w.i32(*status);
                from.iter().for_each(|x| w.f64(*x));
            }
            Phase::Reactive(r) => {
                w.u8(3);
                w.i32(r.last_status);
                w.f64(r.reached_at);
                w.u8(r.started as u8);
                write_snapshot(w, &r.planner.snapshot());
            }
        }
        self.ctc.integral().iter().for_each(|x| w.f64(*x));
        w.u32(self.messages.len() as u32);
        for m in &self.messages {
            w.bytes(m.as_bytes());
        }
    }

    /// Rebuilds the state written by [`Controller::save`] on a fresh controller.
    pub fn restore(&mut self, r: &mut Reader) -> Result<(), ModelError> {
        self.clear_pending();
        let e = ModelError::new;
        let vec = |r: &mut Reader| -> Result<SVector<f64, DOF>, ModelError> {
            let mut a = [0.0; DOF];
            for x in a.iter_mut() {
                *x = r.f64().map_err(e)?;
            }
            Ok(SVector::from(a))
        };
        self.time = r.f64().map_err(e)?;
        self.t0 = r.opt_f64().map_err(e)?;
        self.initialised = match r.u8().map_err(e)? {
            0 => false,
            1 => true,
            _ => return Err(e("controller state: bad flag".into())),
        };
        if !self.time.is_finite() || self.t0.is_some_and(|t| !t.is_finite()) {
            return Err(e("controller state: non-finite time".into()));
        }
        match r.u8().map_err(e)? {
            0 => self.phase = Phase::Unplanned,
            1 => {
                let from = vec(r)?;
                let duration = r.f64().map_err(e)?;
                let n = r.u32().map_err(e)? as usize;
                if n > MAX_CONTROL_POINTS {
                    return Err(e("controller state: too many control points".into()));
                }
                let mut cps = Vec::with_capacity(n);
                for _ in 0..n {
                    cps.push(arr(&vec(r)?));
                }
                let traj = eapf_trajopt::OptimisedTrajectory::<DOF>::new(duration, &cps)?;
                self.phase = Phase::Tracking {
                    tracker: Box::new(Tracker::new(traj, self.cfg.controller)),
                    from,
                };
            }
            2 => {
                let q = vec(r)?;
                let status = r.i32().map_err(e)?;
                let from = vec(r)?;
                if !(status::STALLED..=status::ERROR).contains(&status) {
                    return Err(e("controller state: bad status".into()));
                }
                self.phase = Phase::Holding { q, status, from };
            }
            3 => {
                let last_status = r.i32().map_err(e)?;
                let reached_at = r.f64().map_err(e)?;
                let started = match r.u8().map_err(e)? {
                    0 => false,
                    1 => true,
                    _ => return Err(e("controller state: bad reactive start flag".into())),
                };
                let snapshot = read_snapshot(r)?;
                if !(status::TRACKING..=status::ERROR).contains(&last_status) {
                    return Err(e("controller state: bad reactive status".into()));
                }
                if !(reached_at.is_finite() && reached_at >= 0.0) {
                    return Err(e("controller state: bad reactive reach time".into()));
                }
                self.check_snapshot(&snapshot, started)?;
                let planner = Planner::new(
                    &self.model,
                    self.cfg.planner,
                    Goal::Joint(self.cfg.goal),
                    snapshot.q,
                )
                .and_then(|mut p| p.restore(&snapshot).map(|()| p))
                .map_err(|err| e(format!("controller state: planner snapshot: {err}")))?;
                self.phase = Phase::Reactive(Box::new(Reactive {
                    planner,
                    started,
                    last_status,
                    reached_at,
                }));
            }
            _ => return Err(e("controller state: bad phase".into())),
        }
        // The integral action's state (zero while it is off), finite.
        let z = vec(r)?;
        self.ctc
            .set_integral(z)
            .map_err(|_| e("controller state: non-finite integral".into()))?;
        let n = r.u32().map_err(e)? as usize;
        let mut msgs = Vec::new();
        for _ in 0..n.min(1024) {
            msgs.push(String::from_utf8_lossy(r.bytes().map_err(e)?).into_owned());
        }
        if n > 1024 {
            return Err(e("controller state: too many messages".into()));
        }
        self.messages = msgs;
        Ok(())
    }
}

/// Appends a planner snapshot: q, qd (f64 × 7 each), time (f64), steps,
/// stall count (u32), best goal distance (f64, may be +inf), escapes, walk
/// steps left (u32), sub-goal (f64 × 7), generator state (u64), reached (u8).
fn write_snapshot(w: &mut Writer, s: &PlannerSnapshot<f64, DOF>) {
    s.q.iter().chain(s.qd.iter()).for_each(|x| w.f64(*x));
    w.f64(s.time);
    w.u32(s.steps);
    w.u32(s.stall_count);
    w.f64(s.best_goal_distance);
    w.u32(s.escapes);
    w.u32(s.walk_left);
    s.sub_goal.iter().for_each(|x| w.f64(*x));
    w.u64(s.rng_state);
    w.u8(s.reached as u8);
}

/// Reads what [`write_snapshot`] wrote (field checks: [`Controller::check_snapshot`]).
fn read_snapshot(r: &mut Reader) -> Result<PlannerSnapshot<f64, DOF>, ModelError> {
    let e = ModelError::new;
    let vec = |r: &mut Reader| -> Result<SVector<f64, DOF>, ModelError> {
        let mut a = [0.0; DOF];
        for x in a.iter_mut() {
            *x = r.f64().map_err(e)?;
        }
        Ok(SVector::from(a))
    };
    let q = vec(r)?;
    let qd = vec(r)?;
    let time = r.f64().map_err(e)?;
    let steps = r.u32().map_err(e)?;
    let stall_count = r.u32().map_err(e)?;
    let best_goal_distance = r.f64().map_err(e)?;
    let escapes = r.u32().map_err(e)?;
    let walk_left = r.u32().map_err(e)?;
    let sub_goal = vec(r)?;
    let rng_state = r.u64().map_err(e)?;
    let reached = match r.u8().map_err(e)? {
        0 => false,
        1 => true,
        _ => return Err(e("controller state: bad planner reached flag".into())),
    };
    Ok(PlannerSnapshot {
        q,
        qd,
        time,
        steps,
        stall_count,
        best_goal_distance,
        escapes,
        walk_left,
        sub_goal,
        rng_state,
        reached,
    })
}

impl Controller {
    /// Checks a planner snapshot read from an FMU state against what a
    /// planner with this configuration can reach: finite q, qd, sub-goal and
    /// time ≥ 0; best goal distance ≥ 0 or +inf (never NaN); a non-zero
    /// generator state; escapes and walk steps within the escape settings; a
    /// planner that never stepped (`started` false) at step 0.
    /// `Planner::restore` repeats the finiteness and generator checks.
    fn check_snapshot(
        &self,
        s: &PlannerSnapshot<f64, DOF>,
        started: bool,
    ) -> Result<(), ModelError> {
        let bad = |what: &str| Err(ModelError::new(format!("controller state: planner {what}")));
        let finite = |v: &SVector<f64, DOF>| v.iter().all(|x| x.is_finite());
        if !finite(&s.q) {
            return bad("q is not finite");
        }
        if !finite(&s.qd) {
            return bad("qd is not finite");
        }
        if !finite(&s.sub_goal) {
            return bad("sub-goal is not finite");
        }
        if !(s.time.is_finite() && s.time >= 0.0) {
            return bad("time is not finite and >= 0");
        }
        // +inf right after a sync or an escape; NaN fails the comparison.
        if s.best_goal_distance.is_nan() || s.best_goal_distance < 0.0 {
            return bad("best goal distance is NaN or negative");
        }
        if s.rng_state == 0 {
            return bad("generator state is 0 (a xorshift generator never reaches 0)");
        }
        let esc = &self.cfg.planner.escape;
        if s.escapes > esc.max_escapes {
            return bad("escape count exceeds max_escapes");
        }
        if s.walk_left > esc.walk_steps {
            return bad("walk steps left exceed the walk length");
        }
        if !started && s.steps != 0 {
            return bad("steps taken before the first communication step");
        }
        Ok(())
    }
}
