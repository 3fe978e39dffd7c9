//! The Gen3 capsules contain Kinova's collision meshes.
//!
//! Every vertex of Kinova's collision mesh of each link (`data/meshes/`, binary
//! STL in metres in the URDF link frame; source and license in
//! `data/meshes/README.md`) lies inside that link's capsule of
//! `gen3_capsules()` by at least `GEN3_CAPSULE_MESH_MARGIN` (5 mm), the fit has
//! no slack (a smaller radius or a shorter axis breaks the margin), and the
//! URDF-link-frame → DH-frame shift used to bring the meshes onto the capsules
//! agrees with Pinocchio's frames (`gen3_reference.json`). The placement of the
//! meshes by Pinocchio on Kinova's URDF at random configurations is checked in
//! `tests/test_capsule_fit.py`.

use eapf_core::collision::{
    gen3_capsules, Attachment, GEN3_CAPSULE_FIT, GEN3_CAPSULE_MESH_MARGIN, GEN3_C_SHIFT,
};
use eapf_core::gen3::gen3;
use eapf_core::kinematics::forward_kinematics;
use eapf_core::ArmData;
use nalgebra::{Matrix3, SVector, Vector3};
use serde_json::Value;
use std::path::PathBuf;

type V = Vector3<f64>;

/// Mesh file of each capsule 0…7 of `gen3_capsules()`.
const MESHES: [&str; 8] = [
    "base_link",
    "shoulder_link",
    "half_arm_1_link",
    "half_arm_2_link",
    "forearm_link",
    "spherical_wrist_1_link",
    "spherical_wrist_2_link",
    "bracelet_no_vision_link",
];

/// The vertices of a binary STL file (three per triangle, as stored).
fn read_binary_stl(name: &str) -> Vec<V> {
    let path: PathBuf = [
        env!("CARGO_MANIFEST_DIR"),
        "tests",
        "data",
        "meshes",
        &format!("{name}.STL"),
    ]
    .iter()
    .collect();
    let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(bytes.len() >= 84, "{name}: too short");
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n, "{name}: not a binary STL");
    let f = |o: usize| f32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as f64;
    let mut out = Vec::with_capacity(3 * n);
    for t in 0..n {
        // 12 bytes normal, then three vertices of 12 bytes, then 2 attribute bytes.
        let base = 84 + 50 * t + 12;
        for k in 0..3 {
            let o = base + 12 * k;
            let p = V::new(f(o), f(o + 4), f(o + 8));
            assert!(p.iter().all(|x| x.is_finite()), "{name}: vertex {t}");
            out.push(p);
        }
    }
    out
}

/// The mesh of capsule `k` in the capsule's attachment frame: the base mesh is
/// in `base_link` (the base frame of `gen3()`); link `i`'s mesh moves from URDF
/// link frame `i+1` to DH frame `i+1` by `(0, 0, −c_{i+1})` (same axes).
fn mesh_in_attachment_frame(k: usize) -> Vec<V> {
    let shift = if k == 0 {
        V::zeros()
    } else {
        V::new(0.0, 0.0, -GEN3_C_SHIFT[k - 1])
    };
    read_binary_stl(MESHES[k])
        .into_iter()
        .map(|p| p + shift)
        .collect()
}

fn segment_distance(p: &V, a: &V, b: &V) -> f64 {
    let d = b - a;
    let dd = d.norm_squared();
    let t = if dd > 0.0 {
        ((p - a).dot(&d) / dd).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm()
}

/// Smallest `radius − distance(vertex, axis)` over the vertices, m.
fn worst_margin(points: &[V], a: &V, b: &V, radius: f64) -> f64 {
    points
        .iter()
        .map(|p| radius - segment_distance(p, a, b))
        .fold(f64::INFINITY, f64::min)
}

fn capsule_volume(a: &V, b: &V, r: f64) -> f64 {
    std::f64::consts::PI * r * r * ((b - a).norm() + 4.0 / 3.0 * r)
}

#[test]
fn every_mesh_vertex_lies_inside_its_capsule_with_the_margin() {
    let caps = gen3_capsules::<f64>();
    println!("link                      vertices  worst margin (mm)  capsule / mesh box volume");
    for (k, cap) in caps.capsules().iter().enumerate().take(8) {
        let expected = if k == 0 {
            Attachment::Base
        } else {
            Attachment::Link(k - 1)
        };
        assert_eq!(cap.attachment(), expected);
        let pts = mesh_in_attachment_frame(k);
        assert!(pts.len() > 1000, "{}: {} vertices", cap.name(), pts.len());
        let m = worst_margin(&pts, cap.a(), cap.b(), cap.radius());
        let lo = pts.iter().fold(V::repeat(f64::INFINITY), |l, p| l.inf(p));
        let hi = pts
            .iter()
            .fold(V::repeat(f64::NEG_INFINITY), |h, p| h.sup(p));
        let ratio = capsule_volume(cap.a(), cap.b(), cap.radius()) / (hi - lo).product();
        println!(
            "{:25} {:8}  {:17.3}  {ratio:.2}",
            cap.name(),
            pts.len(),
            m * 1e3
        );
        assert!(
            m >= GEN3_CAPSULE_MESH_MARGIN,
            "{}: a vertex is only {:.3} mm inside",
            cap.name(),
            m * 1e3
        );
    }
}

/// No slack: 0.1 mm less radius, or either axis end pulled 1 mm towards the
/// other, leaves a vertex closer than the margin to the capsule surface; and
/// the capsule is at most 1.7× the mesh's bounding box in its frame.
#[test]
fn the_fit_has_no_slack() {
    let caps = gen3_capsules::<f64>();
    for (k, cap) in caps.capsules().iter().enumerate().take(8) {
        let (a, b, r) = (*cap.a(), *cap.b(), cap.radius());
        let pts = mesh_in_attachment_frame(k);
        // Radius rounded up to 0.1 mm: less by 0.1 mm breaks the margin.
        assert!(
            worst_margin(&pts, &a, &b, r - 1e-4) < GEN3_CAPSULE_MESH_MARGIN,
            "{}: radius has slack",
            cap.name()
        );
        let len = (b - a).norm();
        if len > 2e-3 {
            let u = (b - a) / len;
            for (a2, b2, end) in [(a + u * 1e-3, b, "a"), (a, b - u * 1e-3, "b")] {
                assert!(
                    worst_margin(&pts, &a2, &b2, r) < GEN3_CAPSULE_MESH_MARGIN,
                    "{}: end {end} has slack",
                    cap.name()
                );
            }
        }
        let lo = pts.iter().fold(V::repeat(f64::INFINITY), |l, p| l.inf(p));
        let hi = pts
            .iter()
            .fold(V::repeat(f64::NEG_INFINITY), |h, p| h.sup(p));
        let ratio = capsule_volume(&a, &b, r) / (hi - lo).product();
        assert!(ratio < 1.7, "{}: {ratio:.2}× the mesh box", cap.name());
    }
    // The table the capsules are built from is the one documented.
    for (k, (a, b, r)) in GEN3_CAPSULE_FIT.iter().enumerate() {
        let cap = &caps.capsules()[k];
        assert_eq!(cap.a(), &V::from(*a));
        assert_eq!(cap.b(), &V::from(*b));
        assert_eq!(cap.radius(), *r);
    }
}

/// The mesh placement rule agrees with Pinocchio on Kinova's URDF: the URDF
/// link frame `i` origin (Pinocchio's `joint_origins_world`) is DH frame `i`
/// applied to `(0, 0, −c_i)`, and the bracelet frame's axes (Pinocchio's end
/// effector turned back by the URDF's `end_effector` rpy (π, 0, 0)) are DH
/// frame 7's axes, at the reference's twelve configurations.
#[test]
fn mesh_frames_agree_with_pinocchio() {
    let refd: Value =
        serde_json::from_str(include_str!("data/gen3_reference.json")).expect("reference JSON");
    let model = gen3::<f64>();
    let mut data = ArmData::<f64, 7>::new();
    let mut cases: Vec<&Value> = refd["cases"].as_array().unwrap().iter().collect();
    cases.push(&refd["named_cases"]["zero"]);
    cases.push(&refd["named_cases"]["goal"]);
    let num = |x: &Value| x.as_f64().unwrap();
    for case in cases {
        let q = SVector::<f64, 7>::from_iterator(case["q"].as_array().unwrap().iter().map(num));
        forward_kinematics(&model, &mut data, &q).unwrap();
        for (i, o) in case["joint_origins_world"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let urdf_origin = V::new(num(&o[0]), num(&o[1]), num(&o[2]));
            let pose = data.link_pose(i).unwrap();
            let ours = pose.transform_point(&V::new(0.0, 0.0, -GEN3_C_SHIFT[i]));
            assert!((ours - urdf_origin).norm() < 1e-12, "link frame {}", i + 1);
        }
        let t = &case["T_base_ee"];
        let r_ee = Matrix3::from_fn(|r, c| num(&t[r][c]));
        let rx_pi = Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
        let r_bracelet = r_ee * rx_pi.transpose();
        assert!((data.link_pose(6).unwrap().rot - r_bracelet).amax() < 1e-12);
    }
}
