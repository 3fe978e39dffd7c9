//! Host twin of the firmware's `values` image (`firmware/src/bin/values.rs`):
//! reads its `IN <ty> s<k> <name> <hex>...` records from stdin and prints, for
//! each type and state, the same `OUT <ty> s<k> <entry> <hex>...` records
//! computed by `eapf-core` on the host, in the same order and layout (matrices
//! row by row, floats as the hex of their IEEE bits).
//!
//! `tests/test_firmware.py` pipes the QEMU output through this program and
//! compares the two. Usage:
//! `cargo run -q -p eapf-core --example firmware_reference < values.txt`

use std::collections::BTreeMap;
use std::io::{self, BufRead, Write};

use eapf_core::gen3::{gen3, DOF};
use eapf_core::kinematics::{
    ee_jacobian, forward_kinematics, point_jacobian, point_jacobian_world,
};
use eapf_core::*;
use nalgebra::{SMatrix, SVector, Vector3};

/// The scalars the firmware prints.
trait Hex: Real {
    const NAME: &'static str;
    fn from_hex(s: &str) -> Self;
    fn to_hex(self) -> String;
}

impl Hex for f32 {
    const NAME: &'static str = "f32";
    fn from_hex(s: &str) -> Self {
        f32::from_bits(u32::from_str_radix(s, 16).expect("8 hex digits"))
    }
    fn to_hex(self) -> String {
        format!("{:08x}", self.to_bits())
    }
}

impl Hex for f64 {
    const NAME: &'static str = "f64";
    fn from_hex(s: &str) -> Self {
        f64::from_bits(u64::from_str_radix(s, 16).expect("16 hex digits"))
    }
    fn to_hex(self) -> String {
        format!("{:016x}", self.to_bits())
    }
}

/// Inputs of one state: name → hex words.
type Inputs = BTreeMap<String, Vec<String>>;

fn vector<T: Hex>(inp: &Inputs, name: &str) -> SVector<T, DOF> {
    let w = &inp[name];
    assert_eq!(w.len(), DOF, "{name}");
    SVector::from_fn(|i, _| T::from_hex(&w[i]))
}

fn row_major<T: Hex, const R: usize, const C: usize>(m: &SMatrix<T, R, C>) -> Vec<T> {
    (0..R)
        .flat_map(|r| (0..C).map(move |c| m[(r, c)]))
        .collect()
}

/// Every entry of the firmware's `ENTRIES` table (but `empty`), in its order.
fn outputs<T: Hex>(inp: &Inputs) -> Result<Vec<(&'static str, Vec<T>)>, Error> {
    let model = gen3::<T>();
    let q = vector::<T>(inp, "q");
    let qd = vector::<T>(inp, "qd");
    let qdd = vector::<T>(inp, "qdd");
    let tau = vector::<T>(inp, "tau");
    let p = &inp["point"];
    let point = Vector3::new(T::from_hex(&p[0]), T::from_hex(&p[1]), T::from_hex(&p[2]));
    let link: usize = inp["link"][0].parse().expect("decimal link index");
    // A fresh workspace per entry, as in the firmware.
    let d = || ArmData::<T, DOF>::new();
    let fk = *forward_kinematics(&model, &mut d(), &q)?;
    let mut fk_out = row_major(&fk.rot);
    fk_out.extend(fk.pos.iter().copied());
    let j = ee_jacobian(&model, &mut d(), &q)?;
    let (pp, pj) = point_jacobian(&model, &mut d(), &q, link, &point)?;
    let mut pj_out: Vec<T> = pp.iter().copied().collect();
    pj_out.extend(row_major(&pj));
    let pjw = point_jacobian_world(&model, &mut d(), &q, link, &point)?;
    let m = mass_matrix(&model, &mut d(), &q)?;
    let v = |x: SVector<T, DOF>| x.iter().copied().collect::<Vec<T>>();
    Ok(vec![
        ("forward_kinematics", fk_out),
        ("ee_jacobian", row_major(&j)),
        ("point_jacobian", pj_out),
        ("point_jacobian_world", row_major(&pjw)),
        ("rnea", v(rnea(&model, &mut d(), &q, &qd, &qdd)?)),
        ("gravity_torque", v(gravity_torque(&model, &mut d(), &q)?)),
        (
            "nonlinear_effects",
            v(nonlinear_effects(&model, &mut d(), &q, &qd)?),
        ),
        (
            "coriolis_torque",
            v(coriolis_torque(&model, &mut d(), &q, &qd)?),
        ),
        ("mass_matrix", row_major(&m)),
        (
            "forward_dynamics",
            v(forward_dynamics(&model, &mut d(), &q, &qd, &tau)?),
        ),
        (
            "kinetic_energy",
            vec![kinetic_energy(&model, &mut d(), &q, &qd)?],
        ),
        (
            "potential_energy",
            vec![potential_energy(&model, &mut d(), &q)?],
        ),
        ("planner_step", planner_step(&model, &q, &qd)?),
        ("ctc_step", ctc_step(&model, &q, &qd, &qdd)?),
        ("plant_step", plant_step(&model, &q, &qd, &tau)?),
    ])
}

fn emit<T: Hex>(out: &mut impl Write, state: &str, inp: &Inputs) -> io::Result<()> {
    let rows = outputs::<T>(inp).map_err(|e| io::Error::other(format!("{state}: {e}")))?;
    for (name, xs) in rows {
        let hex: Vec<String> = xs.iter().map(|x| x.to_hex()).collect();
        writeln!(out, "OUT {} {state} {name} {}", T::NAME, hex.join(" "))?;
    }
    Ok(())
}

fn main() -> io::Result<()> {
    // (type, state) → inputs, in first-seen order.
    let mut order: Vec<(String, String)> = Vec::new();
    let mut inputs: BTreeMap<(String, String), Inputs> = BTreeMap::new();
    for line in io::stdin().lock().lines() {
        let line = line?;
        let w: Vec<&str> = line.split_whitespace().collect();
        if w.len() < 4 || w[0] != "IN" {
            continue;
        }
        let key = (w[1].to_string(), w[2].to_string());
        if !inputs.contains_key(&key) {
            order.push(key.clone());
        }
        let words = w[4..].iter().map(|s| s.to_string()).collect();
        inputs
            .entry(key)
            .or_default()
            .insert(w[3].to_string(), words);
    }
    let stdout = io::stdout();
    let mut out = stdout.lock();
    for key in &order {
        let inp = &inputs[key];
        match key.0.as_str() {
            "f32" => emit::<f32>(&mut out, &key.1, inp)?,
            "f64" => emit::<f64>(&mut out, &key.1, inp)?,
            other => return Err(io::Error::other(format!("unknown type {other}"))),
        }
    }
    Ok(())
}

fn planner_step<T: Hex>(
    model: &ArmModel<T, DOF>,
    q: &SVector<T, DOF>,
    qd: &SVector<T, DOF>,
) -> Result<Vec<T>, Error> {
    use eapf_core::collision::gen3_capsules;
    use eapf_core::planner::{Goal, Planner, PlannerConfig};
    use eapf_core::scene::{paper_goal, paper_obstacles};
    let arm = gen3_capsules::<T>();
    let obstacles = paper_obstacles::<T>()?;
    let mut planner = Planner::new(
        model,
        PlannerConfig::eapf(model),
        Goal::Joint(paper_goal()),
        *q,
    )?;
    planner.sync(*q, *qd)?;
    let o = planner.step(model, &arm, &obstacles)?;
    Ok(o.q.iter().chain(o.qd.iter()).copied().collect())
}

fn ctc_step<T: Hex>(
    model: &ArmModel<T, DOF>,
    q: &SVector<T, DOF>,
    qd: &SVector<T, DOF>,
    qdd: &SVector<T, DOF>,
) -> Result<Vec<T>, Error> {
    use eapf_core::control::{ComputedTorque, CtcGains, JointReference};
    let ctc = ComputedTorque::new(CtcGains::paper_eapf(), true)?;
    let reference = JointReference {
        q: q.add_scalar(T::lit(0.01)),
        qd: *qd,
        qdd: *qdd,
    };
    let o = ctc.step(model, &mut ArmData::new(), q, qd, &reference)?;
    Ok(o.tau.iter().copied().collect())
}

fn plant_step<T: Hex>(
    model: &ArmModel<T, DOF>,
    q: &SVector<T, DOF>,
    qd: &SVector<T, DOF>,
    tau: &SVector<T, DOF>,
) -> Result<Vec<T>, Error> {
    use eapf_core::plant::{Integrator, Plant, PlantConfig};
    let mut plant = Plant::new(
        model,
        *q,
        *qd,
        PlantConfig {
            integrator: Integrator::FixedRk4, // fixed cost: one RK4 step
            ..PlantConfig::default()
        },
    )?;
    plant.step(tau, T::lit(1e-3))?;
    Ok(plant.q().iter().chain(plant.qd().iter()).copied().collect())
}
