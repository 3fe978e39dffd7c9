//! Prints the Gen3 capsules (`collision::gen3_capsules`) placed in the base
//! frame at given joint configurations, as JSON on stdout, for checks against
//! peers (`tests/test_capsule_fit.py`: Kinova's meshes placed by Pinocchio).
//!
//! ```text
//! cargo run --release -p eapf-core --example gen3_capsules -- CONFIGS.json
//! ```
//!
//! `CONFIGS.json` is `{"q": [[q1, …, q7], …]}` (rad). The output is
//! `{"capsules": [{"name", "radius", "attachment", "a_local", "b_local"}, …], "placed": [[{"a": [x, y, z],
//! "b": [x, y, z]}, …], …]}` (m, base frame), one list of capsules per configuration;
//! `attachment` is `"base"` or the 0-based link index; `a_local`, `b_local` are the
//! axis endpoints in the attachment frame (base frame or the link's DH frame, m).

use eapf_core::collision::{gen3_capsules, Attachment, CollisionData, GEN3_CAPSULE_COUNT};
use eapf_core::gen3::gen3;
use eapf_core::ArmData;
use nalgebra::SVector;
use serde_json::{json, Value};
use std::process::ExitCode;

fn main() -> ExitCode {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: gen3_capsules CONFIGS.json");
        return ExitCode::from(2);
    };
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("{path}: {e}");
            return ExitCode::from(2);
        }
    };
    let input: Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("{path}: {e}");
            return ExitCode::from(2);
        }
    };
    let Some(configs) = input["q"].as_array() else {
        eprintln!("{path}: no \"q\" list");
        return ExitCode::from(2);
    };
    let model = gen3::<f64>();
    let caps = gen3_capsules::<f64>();
    let mut data = ArmData::<f64, 7>::new();
    let mut cdata = CollisionData::<f64, GEN3_CAPSULE_COUNT>::new();
    let mut placed = Vec::new();
    for (i, c) in configs.iter().enumerate() {
        let q: Vec<f64> = c
            .as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default();
        if q.len() != 7 {
            eprintln!("{path}: configuration {i} does not have 7 numbers");
            return ExitCode::from(2);
        }
        let q = SVector::<f64, 7>::from_column_slice(&q);
        match cdata.update(&caps, &model, &mut data, &q) {
            Ok(w) => placed.push(
                w.iter()
                    .map(|c| json!({"a": [c.a.x, c.a.y, c.a.z], "b": [c.b.x, c.b.y, c.b.z]}))
                    .collect::<Vec<_>>(),
            ),
            Err(e) => {
                eprintln!("configuration {i}: {e:?}");
                return ExitCode::from(1);
            }
        }
    }
    let capsules: Vec<Value> = caps
        .capsules()
        .iter()
        .map(|c| {
            let attachment = match c.attachment() {
                Attachment::Base => json!("base"),
                Attachment::Link(i) => json!(i),
            };
            let (a, b) = (c.a(), c.b());
            json!({"name": c.name(), "radius": c.radius(), "attachment": attachment,
                   "a_local": [a.x, a.y, a.z], "b_local": [b.x, b.y, b.z]})
        })
        .collect();
    println!("{}", json!({"capsules": capsules, "placed": placed}));
    ExitCode::SUCCESS
}
