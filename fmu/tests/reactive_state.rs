//! The reactive controller's FMU state: constant size (the
//! planner's snapshot, not a log of its steps), bit-identical rollback and
//! cross-instance restore through a random-walk escape, and field-level
//! validation of a state whose checksum is intact.
//!
//! Independent truth: `eapf_core::planner::Planner` driven directly on the
//! same scene. With ideal feedback (the measured state of the next
//! communication point is the reference `q_d`, `qd_d` just read) the FMU's
//! planner is never resynchronised after the first step, so its `q_d` must
//! equal the native planner's state bit for bit; the native run also tells
//! where the escapes happen, so the state is taken in the middle of a walk and
//! the continuation runs through the next escape (which draws from the
//! generator: a restore that lost the generator state, the walk counter or
//! the stall counter would diverge there).

use eapf_core::collision::gen3_capsules;
use eapf_core::field::FieldParams;
use eapf_core::gen3::gen3;
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::planner::{Goal, Planner, PlannerConfig, PlannerSnapshot};
use eapf_core::scene::paper_start;
use eapf_fmu::fmi::Instance;
use eapf_fmu::models::controller::kind;
use nalgebra::{SVector, Vector3};

mod common;
use common::{instance, ByName};

/// A local minimum of the classic APF with the goal factor (the scene of
/// core/tests/planner_paper_scene.rs): cylinder (centre, radius, height) and
/// two spheres (centre, radius), m; and the joint goal, rad.
const CYLINDER: ([f64; 3], f64, f64) = ([-0.074, 0.666, 0.930], 0.075, 0.15);
const SPHERES: [([f64; 3], f64); 2] = [([0.054, 0.215, 1.029], 0.1), ([-0.387, 0.191, 1.036], 0.1)];
const GOAL: [f64; 7] = [1.056, -0.723, 0.903, -1.389, 0.360, 0.703, -0.805];

/// The planner the FMU builds for `gamma = 0` with the goal factor and the
/// escape on (`PlannerConfig::apf` with the parameters set below).
fn native_config() -> PlannerConfig<f64, 7> {
    let mut cfg = PlannerConfig::apf(&gen3::<f64>());
    cfg.goal_factor.enabled = true;
    cfg.escape.enabled = true;
    cfg
}

fn native_obstacles() -> Vec<Obstacle<f64>> {
    let v = |a: [f64; 3]| Vector3::new(a[0], a[1], a[2]);
    let (c, r, h) = CYLINDER;
    let mut o = vec![Obstacle::fixed(Shape::cylinder_z(v(c), r, h).unwrap())];
    for (c, r) in SPHERES {
        o.push(Obstacle::fixed(Shape::sphere(v(c), r).unwrap()));
    }
    o
}

/// Planner states after 1, 2, … steps of the native planner.
fn native_run(n: usize) -> Vec<PlannerSnapshot<f64, 7>> {
    let model = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = native_obstacles();
    let mut p = Planner::new(
        &model,
        native_config(),
        Goal::Joint(SVector::from(GOAL)),
        paper_start(),
    )
    .unwrap();
    (0..n)
        .map(|_| {
            p.step(&model, &arm, &obstacles).unwrap();
            p.snapshot()
        })
        .collect()
}

/// Sets the reactive APF-with-escape configuration and the scene on `i`.
fn configure(i: &mut Instance) {
    let f = FieldParams::<f64>::apf();
    let cfg = native_config();
    i.set_int("mode", 1);
    for (name, x) in [
        ("gamma", f.gamma),
        ("k_a", f.k_a),
        ("k_r", f.k_r),
        ("rho_o", f.rho_o),
        ("planner_dt", cfg.dt),
    ] {
        i.set_reals(name, &[x]);
    }
    i.set_flag("goal_factor", true);
    i.set_flag("escape", true);
    i.set_reals("q_goal", &GOAL);
    let (c, r, h) = CYLINDER;
    let mut slots = vec![(kind::CYLINDER, r, 0.5 * h, c)];
    for (c, r) in SPHERES {
        slots.push((kind::SPHERE, r, 0.05, c));
    }
    for (k, (kd, radius, half_length, centre)) in slots.into_iter().enumerate() {
        let n = k + 1;
        i.set_int(&format!("obstacle{n}_kind"), kd);
        i.set_reals(&format!("obstacle{n}_radius"), &[radius]);
        i.set_reals(&format!("obstacle{n}_half_length"), &[half_length]);
        i.set_reals(&format!("obstacle{n}_position0"), &centre);
    }
    i.set_int("obstacle4_kind", kind::NONE);
    // The native run here is the paper's table-less scene: slot 5 (the table) off.
    i.set_int("obstacle5_kind", kind::NONE);
}

/// The measured state fed to the controller.
#[derive(Clone, Copy)]
struct Measured([f64; 7], [f64; 7]);

fn controller() -> (Instance, Measured) {
    let mut i = instance("Gen3Controller");
    configure(&mut i);
    let m = Measured(paper_start::<f64>().into(), [0.0; 7]);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    set_measured(&mut i, &m);
    i.exit_initialization_mode().unwrap();
    (i, m)
}

fn set_measured(i: &mut Instance, m: &Measured) {
    i.set_reals("q", &m.0);
    i.set_reals("qd", &m.1);
}

/// Output rows (bit patterns of tau, q_d, qd_d, qdd_d) of `n` communication
/// steps with ideal feedback, and the measured state after them.
fn run(i: &mut Instance, mut m: Measured, n: usize) -> (Vec<Vec<u64>>, Measured) {
    let h = native_config().dt;
    let vrs: Vec<u32> = ["tau", "q_d", "qd_d", "qdd_d"]
        .iter()
        .flat_map(|name| ByName::vrs(i, name))
        .collect();
    let mut rows = Vec::with_capacity(n);
    for _ in 0..n {
        set_measured(i, &m);
        let mut out = vec![0.0; vrs.len()];
        i.get_float64(&vrs, &mut out).unwrap();
        i.do_step(i.time(), h).unwrap();
        m.0.copy_from_slice(&out[7..14]);
        m.1.copy_from_slice(&out[14..21]);
        rows.push(out.iter().map(|x| x.to_bits()).collect());
    }
    (rows, m)
}

fn q_d_bits(row: &[u64]) -> &[u64] {
    &row[7..14]
}

fn bits(v: &SVector<f64, 7>) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// Steps at which the native planner starts a walk (`escapes` increments).
fn escape_starts(native: &[PlannerSnapshot<f64, 7>]) -> Vec<usize> {
    let mut prev = 0;
    let mut out = Vec::new();
    for (k, s) in native.iter().enumerate() {
        if s.escapes > prev {
            out.push(k);
            prev = s.escapes;
        }
    }
    out
}

#[test]
fn reactive_state_is_constant_size_and_restores_bit_identically_through_an_escape() {
    let walk = native_config().escape.walk_steps as usize;
    let native = native_run(6000);
    let escapes = escape_starts(&native);
    assert!(
        escapes.len() >= 2,
        "the scene must need two escapes: {escapes:?}"
    );
    println!("native escapes start at steps {escapes:?} (walks of {walk} steps)");
    // States are taken in the middle of the first walk (walk counter and
    // sub-goal in use) and while the stall test counts before the second
    // escape (stall counter and best goal distance in use); both
    // continuations run through the second escape (the generator draws).
    let points = [escapes[0] + walk / 2, escapes[1] - 20];
    let to = escapes[1] + walk;
    assert!(points[0] > 100 && points[1] > points[0] && escapes[0] + walk < points[1]);
    let mid_walk = &native[points[0]];
    let mid_stall = &native[points[1]];
    assert!(mid_walk.walk_left > 0, "{mid_walk:?}");
    assert!(
        mid_stall.walk_left == 0
            && mid_stall.stall_count > 0
            && mid_stall.best_goal_distance.is_finite(),
        "{mid_stall:?}"
    );

    let (mut a, m) = controller();
    let size0 = a.snapshot().unwrap().len();
    let (mut rows, mut m) = run(&mut a, m, 100);
    let size100 = a.snapshot().unwrap().len();
    // (state after step `at`, measured state then, index of the next row)
    let mut saved = Vec::new();
    for at in points {
        let (r, m2) = run(&mut a, m, at + 1 - rows.len());
        rows.extend(r);
        m = m2;
        saved.push((a.snapshot().unwrap(), m, rows.len()));
    }
    let (r, m2) = run(&mut a, m, to + 1 - rows.len());
    rows.extend(r);
    let (r, _) = run(&mut a, m2, 2000usize.saturating_sub(rows.len()));
    rows.extend(r);
    let size2000 = a.snapshot().unwrap().len();
    println!(
        "state sizes: {size0} B before the first step, {size100} B after 100 steps, \
         {size2000} B after {} steps",
        rows.len()
    );
    assert!(rows.len() >= 2000);
    assert_eq!(size100, size2000, "the state grows with the steps taken");
    assert_eq!(size0, size100);

    // The FMU's reference is the native planner's state, bit for bit.
    for (k, row) in rows.iter().take(to + 1).enumerate() {
        assert_eq!(
            q_d_bits(row),
            bits(&native[k].q),
            "q_d differs from the native planner at step {k}"
        );
    }

    for (blob, m_at, next) in &saved {
        let expected = &rows[*next..=to];
        // Rollback in the same instance.
        a.restore(blob).unwrap();
        let (again, _) = run(&mut a, *m_at, expected.len());
        assert_eq!(expected, &again[..], "rollback to step {next} diverged");
        // Into a fresh, only-instantiated instance with default parameters.
        let mut b = instance("Gen3Controller");
        b.restore(blob).unwrap();
        let (other, _) = run(&mut b, *m_at, expected.len());
        assert_eq!(
            expected,
            &other[..],
            "restore of step {next} in another instance diverged"
        );
        assert_eq!(a.snapshot().unwrap(), b.snapshot().unwrap());
    }
}

#[test]
fn closed_loop_reactive_state_is_constant_size() {
    let mut i = instance("Gen3ClosedLoop");
    i.set_int("mode", 1);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    let mut sizes = Vec::new();
    for k in 0..2000 {
        i.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        if k + 1 == 100 || k + 1 == 2000 {
            sizes.push(i.snapshot().unwrap().len());
        }
    }
    assert_eq!(sizes[0], sizes[1], "{sizes:?}");
}

/// FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3: the
/// published parameters), written here independently of the crate's.
fn fnv1a64(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ *b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Recomputes the trailing checksum so only the field checks can refuse.
fn reseal(blob: &mut [u8]) {
    let n = blob.len() - 8;
    let sum = fnv1a64(&blob[..n]);
    blob[n..].copy_from_slice(&sum.to_le_bytes());
}

#[test]
fn reactive_state_fields_are_validated() {
    let native = native_run(400);
    let (mut a, m) = controller();
    let (_, m) = run(&mut a, m, 400);
    let blob = a.snapshot().unwrap();
    let mut same = blob.clone();
    reseal(&mut same);
    assert_eq!(
        same, blob,
        "independent FNV-1a agrees with the state's checksum"
    );

    // Locate the snapshot by the native planner's q (the documented layout:
    // … last_status i32, reached_at f64, started u8, q, qd, time, steps,
    // stall_count, best_goal_distance, escapes, walk_left, sub_goal,
    // rng_state, reached, then the message count).
    let s = native[399];
    let q_le: Vec<u8> = s.q.iter().flat_map(|x| x.to_le_bytes()).collect();
    let at: Vec<usize> = (0..blob.len() - q_le.len())
        .filter(|&k| blob[k..k + 56] == q_le[..])
        .collect();
    // Once among the values (the output q_d last read is the planner's next
    // state) and once in the model state, which comes after the values.
    assert_eq!(at.len(), 2, "the planner's q occurs twice in the state");
    let q = at[1];
    let (qd, time, steps, stall, best, escapes, walk, sub, rng, reached) = (
        q + 56,
        q + 112,
        q + 120,
        q + 124,
        q + 128,
        q + 136,
        q + 140,
        q + 144,
        q + 200,
        q + 208,
    );
    let started = q - 1;
    let last_status = q - 13;
    let f64_at = |k: usize| f64::from_le_bytes(blob[k..k + 8].try_into().unwrap());
    let u32_at = |k: usize| u32::from_le_bytes(blob[k..k + 4].try_into().unwrap());
    assert_eq!(
        bits(&SVector::from_fn(|j, _| f64_at(qd + 8 * j))),
        bits(&s.qd)
    );
    assert_eq!(f64_at(time).to_bits(), s.time.to_bits());
    assert_eq!(
        (u32_at(steps), u32_at(stall), u32_at(escapes), u32_at(walk)),
        (s.steps, s.stall_count, s.escapes, s.walk_left)
    );
    assert_eq!(f64_at(best).to_bits(), s.best_goal_distance.to_bits());
    assert_eq!(
        bits(&SVector::from_fn(|j, _| f64_at(sub + 8 * j))),
        bits(&s.sub_goal)
    );
    assert_eq!(
        u64::from_le_bytes(blob[rng..rng + 8].try_into().unwrap()),
        s.rng_state
    );
    assert_eq!((blob[reached], blob[started]), (s.reached as u8, 1));

    let cfg = native_config().escape;
    let put = |b: &mut Vec<u8>, k: usize, x: &[u8]| b[k..k + x.len()].copy_from_slice(x);
    let nan = f64::NAN.to_le_bytes();
    let cases: Vec<(&str, usize, Vec<u8>, &str)> = vec![
        ("q NaN", q + 8, nan.to_vec(), "q is not finite"),
        (
            "qd inf",
            qd + 24,
            f64::INFINITY.to_le_bytes().to_vec(),
            "qd is not finite",
        ),
        ("time NaN", time, nan.to_vec(), "time"),
        ("time < 0", time, (-1.0f64).to_le_bytes().to_vec(), "time"),
        (
            "best goal distance NaN",
            best,
            nan.to_vec(),
            "best goal distance",
        ),
        (
            "best goal distance < 0",
            best,
            (-0.5f64).to_le_bytes().to_vec(),
            "best goal distance",
        ),
        ("sub-goal NaN", sub + 48, nan.to_vec(), "sub-goal"),
        (
            "generator 0",
            rng,
            0u64.to_le_bytes().to_vec(),
            "generator state is 0",
        ),
        (
            "escapes > max",
            escapes,
            (cfg.max_escapes + 1).to_le_bytes().to_vec(),
            "max_escapes",
        ),
        (
            "walk > length",
            walk,
            (cfg.walk_steps + 1).to_le_bytes().to_vec(),
            "walk",
        ),
        ("reached flag 2", reached, vec![2], "reached flag"),
        ("started flag 2", started, vec![2], "start flag"),
        (
            "never started, yet stepped",
            started,
            vec![0],
            "steps taken before",
        ),
        (
            "status 9",
            last_status,
            9i32.to_le_bytes().to_vec(),
            "status",
        ),
    ];
    let before = a.snapshot().unwrap();
    for (what, k, x, text) in cases {
        let mut bad = blob.clone();
        put(&mut bad, k, &x);
        reseal(&mut bad);
        let err = a.restore(&bad).expect_err(what);
        assert!(
            err.contains(text),
            "{what}: message {err:?} does not say {text:?}"
        );
        assert_eq!(
            a.snapshot().unwrap(),
            before,
            "{what}: a refused state changed the instance"
        );
    }
    // +inf is a legal best goal distance (right after a sync or an escape),
    // and the restored planner keeps it: the next sync resets it to +inf
    // anyway, so the run continues without error.
    let mut inf = blob.clone();
    put(&mut inf, best, &f64::INFINITY.to_le_bytes());
    reseal(&mut inf);
    let mut b = instance("Gen3Controller");
    b.restore(&inf).unwrap();
    run(&mut b, m, 10);
    // A version-1 state (the step log) is refused by its version.
    let mut old = blob.clone();
    put(&mut old, 8, &1u32.to_le_bytes());
    reseal(&mut old);
    let err = a.restore(&old).unwrap_err();
    assert!(err.contains("version 1"), "{err}");
}
