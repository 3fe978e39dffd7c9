//! The safe instance layer without C: every single-byte corruption of a
//! serialised state is refused and leaves the instance unchanged; a state
//! restores bit-identically; FMI 2.0 and FMI 3.0 instances of a model run
//! bit-identically; a model-exchange plant's derivatives are those of the
//! co-simulation plant's right-hand side.

mod common;
use common::{instance, instance_of, ByName};
use eapf_fmu::fmi::{FmiVersion, Instance, Interface, Mode};

fn start(mut i: Instance) -> Instance {
    i.set_reals("q0[2]", &[-0.7]);
    i.set_reals("qd0[4]", &[0.4]);
    i.setup_experiment(None, 0.0, None).unwrap();
    i.enter_initialization_mode().unwrap();
    i.exit_initialization_mode().unwrap();
    i.set_reals("tau[1]", &[1.5]);
    i.set_reals("tau[4]", &[-2.0]);
    i
}

fn started() -> Instance {
    let mut i = start(instance("Gen3Plant"));
    for k in 0..20 {
        i.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    i
}

fn outputs(i: &mut Instance) -> Vec<u64> {
    let mut v = i.reals("q");
    v.extend(i.reals("qd"));
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn every_corrupted_byte_is_refused_and_nothing_changes() {
    let mut a = started();
    let blob = a.snapshot().unwrap();
    let before = outputs(&mut a);
    for k in 0..blob.len() {
        let mut bad = blob.clone();
        bad[k] ^= 0x10;
        assert!(a.restore(&bad).is_err(), "byte {k} flipped was accepted");
        assert_eq!(outputs(&mut a), before, "byte {k}: state changed");
    }
    assert!(a.restore(&blob[..blob.len() - 1]).is_err());
    let mut longer = blob.clone();
    longer.push(0);
    assert!(a.restore(&longer).is_err());
    assert!(a.restore(&[]).is_err());
    assert_eq!(a.mode(), Mode::StepMode);
}

#[test]
fn restored_state_continues_bit_identically() {
    let mut a = started();
    let blob = a.snapshot().unwrap();
    let mut b = instance("Gen3Plant");
    b.restore(&blob).unwrap();
    assert_eq!(b.mode(), Mode::StepMode);
    for k in 20..60 {
        let t = k as f64 * 1e-3;
        a.do_step(t, 1e-3).unwrap();
        b.do_step(t, 1e-3).unwrap();
        assert_eq!(outputs(&mut a), outputs(&mut b));
    }
    assert_eq!(a.snapshot().unwrap(), b.snapshot().unwrap());
}

#[test]
fn a_state_restores_only_in_its_own_version_and_interface() {
    let a = started();
    let blob = a.snapshot().unwrap();
    for (v, i) in [
        (FmiVersion::V3, Interface::CoSimulation),
        (FmiVersion::V2, Interface::ModelExchange),
    ] {
        let mut b = instance_of("Gen3Plant", v, i);
        let err = b.restore(&blob).unwrap_err();
        assert!(
            err.contains("belongs to model") || err.contains("interface"),
            "{err}"
        );
    }
}

#[test]
fn fmi3_and_fmi2_instances_step_bit_identically() {
    let mut a = start(instance("Gen3Plant"));
    let mut b = start(instance_of(
        "Gen3Plant",
        FmiVersion::V3,
        Interface::CoSimulation,
    ));
    for k in 0..50 {
        let t = k as f64 * 1e-3;
        a.do_step(t, 1e-3).unwrap();
        b.do_step(t, 1e-3).unwrap();
        assert_eq!(outputs(&mut a), outputs(&mut b));
    }
}

/// The model-exchange derivatives at the co-simulation plant's state are
/// the slope of its trajectory: a Richardson-extrapolated forward
/// difference of co-simulation steps of 10 µs and 20 µs (RK4 under held
/// torques; error O(h²) ≈ 1e-8) agrees to 1e-6.
#[test]
fn model_exchange_derivatives_are_the_co_simulation_right_hand_side() {
    let mut cs = started();
    let mut me = instance_of("Gen3Plant", FmiVersion::V2, Interface::ModelExchange);
    me.set_reals("q0[2]", &[-0.7]);
    me.set_reals("qd0[4]", &[0.4]);
    me.setup_experiment(None, 0.0, None).unwrap();
    me.enter_initialization_mode().unwrap();
    me.exit_initialization_mode().unwrap();
    me.enter_continuous_time_mode().unwrap();
    let tau = cs.reals("tau");
    me.set_reals("tau", &tau);
    let mut x: Vec<f64> = cs.reals("q");
    x.extend(cs.reals("qd"));
    me.set_time(0.02).unwrap();
    me.set_continuous_states(&x).unwrap();
    let mut dx = vec![0.0; 14];
    me.get_derivatives(&mut dx).unwrap();
    assert_eq!(&dx[..7], &x[7..], "der(q) = qd");
    assert_eq!(me.reals("der(qd)"), dx[7..].to_vec());
    let mut got = vec![0.0; 14];
    me.get_continuous_states(&mut got).unwrap();
    assert_eq!(got, x);

    let blob = cs.snapshot().unwrap();
    let state_after = |h: f64| -> Vec<f64> {
        let mut b = instance("Gen3Plant");
        b.restore(&blob).unwrap();
        b.do_step(0.02, h).unwrap();
        let mut y = b.reals("q");
        y.extend(b.reals("qd"));
        y
    };
    let h = 1e-5;
    let (y1, y2) = (state_after(h), state_after(2.0 * h));
    for k in 0..14 {
        let d1 = (y1[k] - x[k]) / h;
        let d2 = (y2[k] - x[k]) / (2.0 * h);
        let slope = 2.0 * d1 - d2;
        assert!(
            (slope - dx[k]).abs() < 1e-6 * (1.0 + dx[k].abs()),
            "state {k}: derivative {} vs slope {slope}",
            dx[k]
        );
    }
}
