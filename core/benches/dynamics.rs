//! Criterion benchmarks of the core's kinematics and dynamics on the Gen3, f64
//! and f32. Every iteration takes the next of 256 seeded random states, so the
//! configuration changes on every call and the kinematics cache in `ArmData`
//! never hits: each figure includes the forward kinematics the operation needs
//! (as Pinocchio's algorithms do). `all_point_jacobians` is FK plus a 3×7
//! position Jacobian of one point on each of the 7 links (the planner's use).
//! `ee_jacobian_cached` is the one exception, stated in its name: the Jacobian
//! alone, with FK of the same q already in the cache.
//!
//! Run: `cargo bench -p eapf-core --bench dynamics`.
#![allow(missing_docs)] // criterion_group! defines an undocumented `pub fn`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use eapf_core::gen3::gen3;
use eapf_core::kinematics::{ee_jacobian, forward_kinematics, point_jacobian};
use eapf_core::*;
use nalgebra::{SVector, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

const S: usize = 256;
type States<T> = Vec<[SVector<T, 7>; 4]>;

fn states<T: Real>() -> States<T> {
    let mut rng = StdRng::seed_from_u64(20240607);
    let scales = [core::f64::consts::PI, 2.0, 5.0, 10.0]; // q rad, q̇ rad/s, q̈ rad/s², τ N·m
    (0..S)
        .map(|_| scales.map(|s| SVector::from_fn(|_, _| T::lit(s * rng.gen_range(-1.0..1.0)))))
        .collect()
}

fn bench_scalar<T: Real>(c: &mut Criterion, name: &str) {
    let model = gen3::<T>();
    let mut data = ArmData::<T, 7>::new();
    let st = states::<T>();
    let point = Vector3::new(T::lit(0.0), T::lit(-0.05), T::lit(0.05));
    let mut g = c.benchmark_group(format!("gen3_{name}"));
    let mut k = 0usize;
    let mut next = || {
        k = (k + 1) % S;
        &st[k]
    };
    g.bench_function(BenchmarkId::from_parameter("forward_kinematics"), |b| {
        b.iter(|| {
            let [q, ..] = next();
            black_box(
                forward_kinematics(&model, &mut data, black_box(q))
                    .map(|p| p.pos)
                    .ok(),
            )
        })
    });
    g.bench_function(BenchmarkId::from_parameter("ee_jacobian"), |b| {
        b.iter(|| {
            let [q, ..] = next();
            black_box(ee_jacobian(&model, &mut data, black_box(q)).ok())
        })
    });
    g.bench_function(BenchmarkId::from_parameter("ee_jacobian_cached"), |b| {
        let q = st[0][0];
        let _ = forward_kinematics(&model, &mut data, &q);
        b.iter(|| black_box(ee_jacobian(&model, &mut data, black_box(&q)).ok()))
    });
    g.bench_function(BenchmarkId::from_parameter("all_point_jacobians"), |b| {
        b.iter(|| {
            let [q, ..] = next();
            for link in 0..7 {
                black_box(point_jacobian(&model, &mut data, black_box(q), link, &point).ok());
            }
        })
    });
    g.bench_function(BenchmarkId::from_parameter("rnea"), |b| {
        b.iter(|| {
            let [q, qd, qdd, _] = next();
            black_box(rnea(&model, &mut data, black_box(q), qd, qdd).ok())
        })
    });
    g.bench_function(BenchmarkId::from_parameter("mass_matrix_crba"), |b| {
        b.iter(|| {
            let [q, ..] = next();
            black_box(mass_matrix(&model, &mut data, black_box(q)).ok())
        })
    });
    g.bench_function(BenchmarkId::from_parameter("nonlinear_effects"), |b| {
        b.iter(|| {
            let [q, qd, ..] = next();
            black_box(nonlinear_effects(&model, &mut data, black_box(q), qd).ok())
        })
    });
    g.bench_function(BenchmarkId::from_parameter("gravity_torque"), |b| {
        b.iter(|| {
            let [q, ..] = next();
            black_box(gravity_torque(&model, &mut data, black_box(q)).ok())
        })
    });
    g.bench_function(BenchmarkId::from_parameter("forward_dynamics"), |b| {
        b.iter(|| {
            let [q, qd, _, tau] = next();
            black_box(forward_dynamics(&model, &mut data, black_box(q), qd, tau).ok())
        })
    });
    g.finish();
}

fn benches(c: &mut Criterion) {
    bench_scalar::<f64>(c, "f64");
    bench_scalar::<f32>(c, "f32");
}

criterion_group!(dynamics, benches);
criterion_main!(dynamics);
