//! Writes the URDF of the Gen3 or of a random modified-DH arm (from a seed), and
//! prints our kinematics and dynamics at given states as JSON on stdout, for the
//! live comparison with Pinocchio (`tests/test_pinocchio_live.py`).
//!
//! ```text
//! cargo run --release -p eapf-core --example write_urdf -- \
//!     --model gen3|random [--seed S] [--dof N] --urdf OUT.urdf [--states STATES.json] \
//!     [--payload m,cx,cy,cz,ixx,ixy,ixz,iyy,iyz,izz]
//! ```
//!
//! With `--payload` (kg; m, end-effector frame; kg·m² about the centre, end-effector
//! axes) the URDF is still the unloaded arm's, while the printed results are the
//! loaded model's (`ArmModel::with_payload`), so the test can append the payload
//! to the URDF's model in Pinocchio as a body of its own.
//!
//! `STATES.json` is `{"states": [{"q": [..], "qd": [..], "qdd": [..], "tau": [..]}, ..]}`
//! (rad, rad/s, rad/s², N·m; N numbers each). The output has the model's
//! gravity and DOF, and for every state: end-effector and link poses (4×4,
//! row-major, base frame), the end-effector Jacobian (6×N, rows v then ω),
//! M, RNEA(q, q̇, q̈), G, C q̇ + G, C q̇, forward dynamics q̈(τ), kinetic and potential
//! energy. `--dof` (random models only) is one of 1, 2, 3, 6, 7, 9.

use eapf_core::gen3::gen3;
use eapf_core::kinematics::{ee_jacobian, forward_kinematics, Pose};
use eapf_core::urdf::write_urdf;
use eapf_core::*;
use nalgebra::{Matrix3, SMatrix, SVector, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};
use std::process::ExitCode;

fn pose_json(p: &Pose<f64>) -> Value {
    json!(p.to_homogeneous())
}

fn mat_json<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Value {
    let rows: Vec<Vec<f64>> = (0..R)
        .map(|r| (0..C).map(|c| m[(r, c)]).collect())
        .collect();
    json!(rows)
}

fn vec_json<const N: usize>(v: &SVector<f64, N>) -> Value {
    json!(v.iter().copied().collect::<Vec<f64>>())
}

fn random_rotation(rng: &mut StdRng) -> Matrix3<f64> {
    let q = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
        rng.gen_range(-1.0..1.0),
    ));
    *q.to_rotation_matrix().matrix()
}

fn random_pose(rng: &mut StdRng, reach: f64) -> Pose<f64> {
    Pose {
        rot: random_rotation(rng),
        pos: Vector3::new(
            rng.gen_range(-reach..reach),
            rng.gen_range(-reach..reach),
            rng.gen_range(-reach..reach),
        ),
    }
}

/// A random serial modified-DH arm: random DH table, masses 0.2–3 kg, centres
/// of mass within ±0.1 m, inertias of solid boxes (so physically valid) in a
/// random orientation, half the joints continuous, random base and tool poses,
/// gravity of 9.81 m/s² in a random direction.
fn random_model<const N: usize>(seed: u64) -> Result<ArmModel<f64, N>, Error> {
    let mut rng = StdRng::seed_from_u64(seed);
    let pi = core::f64::consts::PI;
    let dh = core::array::from_fn(|_| JointDh {
        alpha: rng.gen_range(-pi..pi),
        a: rng.gen_range(-0.3..0.3),
        theta_offset: rng.gen_range(-pi..pi),
        d: rng.gen_range(-0.3..0.3),
    });
    let links = core::array::from_fn(|_| {
        let mass: f64 = rng.gen_range(0.2..3.0);
        let (bx, by, bz): (f64, f64, f64) = (
            rng.gen_range(0.02..0.3),
            rng.gen_range(0.02..0.3),
            rng.gen_range(0.02..0.3),
        );
        let principal = Matrix3::from_diagonal(&Vector3::new(
            mass / 12.0 * (by * by + bz * bz),
            mass / 12.0 * (bx * bx + bz * bz),
            mass / 12.0 * (bx * bx + by * by),
        ));
        let r = random_rotation(&mut rng);
        let inertia = r * principal * r.transpose();
        LinkInertia {
            mass,
            com: Vector3::new(
                rng.gen_range(-0.1..0.1),
                rng.gen_range(-0.1..0.1),
                rng.gen_range(-0.1..0.1),
            ),
            // Exactly symmetric, as URDF stores only the upper triangle.
            inertia_com: (inertia + inertia.transpose()) * 0.5,
        }
    });
    let limits = core::array::from_fn(|_| {
        let continuous = rng.gen_bool(0.5);
        let half = rng.gen_range(0.5..3.0);
        JointLimits {
            lower: if continuous { f64::NEG_INFINITY } else { -half },
            upper: if continuous { f64::INFINITY } else { half },
            velocity: rng.gen_range(0.5..3.0),
            effort: rng.gen_range(5.0..50.0),
        }
    });
    let base = random_pose(&mut rng, 0.5);
    let tool = random_pose(&mut rng, 0.2);
    let g = random_rotation(&mut rng) * Vector3::new(0.0, 0.0, -9.81);
    ArmModel::new(dh, links, limits, base, tool, g)
}

fn read_vec<const N: usize>(v: &Value, key: &str) -> Result<SVector<f64, N>, String> {
    let a = v
        .get(key)
        .and_then(Value::as_array)
        .ok_or_else(|| format!("state has no array '{key}'"))?;
    if a.len() != N {
        return Err(format!("'{key}' has {} numbers, expected {N}", a.len()));
    }
    let mut out = SVector::<f64, N>::zeros();
    for (o, x) in out.iter_mut().zip(a) {
        *o = x
            .as_f64()
            .ok_or_else(|| format!("'{key}' is not numeric"))?;
    }
    Ok(out)
}

fn evaluate<const N: usize>(
    model: &ArmModel<f64, N>,
    data: &mut ArmData<f64, N>,
    state: &Value,
) -> Result<Value, String> {
    let q = read_vec::<N>(state, "q")?;
    let qd = read_vec::<N>(state, "qd")?;
    let qdd = read_vec::<N>(state, "qdd")?;
    let tau = read_vec::<N>(state, "tau")?;
    let e = |e: Error| format!("{e:?}");
    let ee = *forward_kinematics(model, data, &q).map_err(e)?;
    let links: Vec<Value> = data.link_poses().iter().map(pose_json).collect();
    let j = ee_jacobian(model, data, &q).map_err(e)?;
    let m = mass_matrix(model, data, &q).map_err(e)?;
    let tau_id = rnea(model, data, &q, &qd, &qdd).map_err(e)?;
    let g = gravity_torque(model, data, &q).map_err(e)?;
    let nle = nonlinear_effects(model, data, &q, &qd).map_err(e)?;
    let cqd = coriolis_torque(model, data, &q, &qd).map_err(e)?;
    let fd = forward_dynamics(model, data, &q, &qd, &tau).map_err(e)?;
    let ke = kinetic_energy(model, data, &q, &qd).map_err(e)?;
    let pe = potential_energy(model, data, &q).map_err(e)?;
    Ok(json!({
        "T_ee": pose_json(&ee),
        "T_links": links,
        "J_ee": mat_json(&j),
        "M": mat_json(&m),
        "rnea": vec_json(&tau_id),
        "G": vec_json(&g),
        "nle": vec_json(&nle),
        "coriolis": vec_json(&cqd),
        "aba": vec_json(&fd),
        "kinetic_energy": ke,
        "potential_energy": pe,
    }))
}

fn run<const N: usize>(model: &ArmModel<f64, N>, args: &Args) -> Result<Value, String> {
    let mut urdf = String::new();
    write_urdf(model, &args.robot_name(), &mut urdf).map_err(|e| e.to_string())?;
    let loaded;
    let model = match &args.payload {
        Some(p) => {
            loaded = model.with_payload(p).map_err(|e| format!("payload: {e}"))?;
            &loaded
        }
        None => model,
    };
    std::fs::write(&args.urdf, urdf).map_err(|e| format!("writing {}: {e}", args.urdf))?;
    let mut results = Vec::new();
    if let Some(path) = &args.states {
        let text = std::fs::read_to_string(path).map_err(|e| format!("reading {path}: {e}"))?;
        let v: Value = serde_json::from_str(&text).map_err(|e| format!("parsing {path}: {e}"))?;
        let states = v
            .get("states")
            .and_then(Value::as_array)
            .ok_or("states file has no array 'states'")?;
        let mut data = ArmData::new();
        for s in states {
            results.push(evaluate(model, &mut data, s)?);
        }
    }
    Ok(json!({
        "dof": N,
        "gravity": model.gravity().iter().copied().collect::<Vec<f64>>(),
        "urdf": args.urdf,
        "results": results,
    }))
}

struct Args {
    model: String,
    seed: u64,
    dof: usize,
    urdf: String,
    states: Option<String>,
    payload: Option<Payload<f64>>,
}

/// `m,cx,cy,cz,ixx,ixy,ixz,iyy,iyz,izz` (validated later by `with_payload`).
fn parse_payload(text: &str) -> Result<Payload<f64>, String> {
    let v: Vec<f64> = text
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|e| format!("--payload: {e}"))
        })
        .collect::<Result<_, _>>()?;
    let [m, cx, cy, cz, ixx, ixy, ixz, iyy, iyz, izz] = v[..] else {
        return Err(format!("--payload needs 10 numbers, got {}", v.len()));
    };
    Ok(Payload {
        mass: m,
        com: Vector3::new(cx, cy, cz),
        inertia: Matrix3::new(ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz),
    })
}

impl Args {
    fn robot_name(&self) -> String {
        if self.model == "gen3" {
            "gen3_eapf".into()
        } else {
            format!("random_dh_{}dof_seed{}", self.dof, self.seed)
        }
    }

    fn parse() -> Result<Self, String> {
        let mut a = Args {
            model: "gen3".into(),
            seed: 0,
            dof: 7,
            urdf: String::new(),
            states: None,
            payload: None,
        };
        let mut it = std::env::args().skip(1);
        while let Some(flag) = it.next() {
            let mut val = || it.next().ok_or(format!("{flag} needs a value"));
            match flag.as_str() {
                "--model" => a.model = val()?,
                "--seed" => a.seed = val()?.parse().map_err(|e| format!("--seed: {e}"))?,
                "--dof" => a.dof = val()?.parse().map_err(|e| format!("--dof: {e}"))?,
                "--urdf" => a.urdf = val()?,
                "--states" => a.states = Some(val()?),
                "--payload" => a.payload = Some(parse_payload(&val()?)?),
                other => return Err(format!("unknown argument {other}")),
            }
        }
        if a.urdf.is_empty() {
            return Err("--urdf PATH is required".into());
        }
        Ok(a)
    }
}

fn random_run<const N: usize>(args: &Args) -> Result<Value, String> {
    let model = random_model::<N>(args.seed).map_err(|e| format!("random model: {e:?}"))?;
    run(&model, args)
}

fn main() -> ExitCode {
    let result = Args::parse().and_then(|args| match (args.model.as_str(), args.dof) {
        ("gen3", 7) => run(&gen3::<f64>(), &args),
        ("gen3", _) => Err("the Gen3 has 7 joints".into()),
        ("random", 1) => random_run::<1>(&args),
        ("random", 2) => random_run::<2>(&args),
        ("random", 3) => random_run::<3>(&args),
        ("random", 6) => random_run::<6>(&args),
        ("random", 7) => random_run::<7>(&args),
        ("random", 9) => random_run::<9>(&args),
        ("random", n) => Err(format!("--dof {n} not built in (1, 2, 3, 6, 7, 9)")),
        (m, _) => Err(format!("unknown --model {m} (gen3 or random)")),
    });
    match result {
        Ok(v) => {
            println!("{v}");
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("write_urdf: {e}");
            ExitCode::FAILURE
        }
    }
}
