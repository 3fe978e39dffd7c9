//! The C ABI's payload (`eapf_model_add_payload`) and integral action
//! (`eapf_controller_set_integral` and friends), checked against the core
//! they wrap and for their refusals (status, nothing changed), in both
//! precisions.
#![allow(unsafe_code)]

use eapf::controller::*;
use eapf::float::{controller::*, model::*};
use eapf::model::*;
use eapf::status::eapf_status_t::*;
use eapf_core::control::{ComputedTorque, CtcGains, CtcState, IntegralAction, JointReference};
use eapf_core::gen3::gen3;
use eapf_core::{gravity_torque, ArmData, Payload};
use nalgebra::{Matrix3, SVector, Vector3};
use std::ptr::{null, null_mut};

const GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

fn box_payload() -> eapf_payload_t {
    eapf_payload_t {
        mass: 0.8,
        com: [0.01, -0.02, 0.06],
        inertia: [2e-3, 1e-4, 0.0, 1e-4, 3e-3, 0.0, 0.0, 0.0, 4e-3],
    }
}

fn gravity(m: *mut eapf_model_t) -> [f64; 7] {
    let mut g = [0.0; 7];
    let s = unsafe { eapf_model_gravity_torque(m, GOAL.as_ptr(), 7, g.as_mut_ptr(), 7) };
    assert_eq!(s, EAPF_OK);
    g
}

#[test]
fn payload_through_the_c_abi_equals_the_core() {
    let mut m = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3(&mut m) }, EAPF_OK);
    let bare = gravity(m);
    let p = box_payload();
    assert_eq!(unsafe { eapf_model_add_payload(m, &p) }, EAPF_OK);
    let loaded = gravity(m);
    let core = gen3::<f64>()
        .with_payload(&Payload {
            mass: p.mass,
            com: Vector3::from(p.com),
            inertia: Matrix3::from_row_slice(&p.inertia),
        })
        .unwrap();
    let expected = gravity_torque(&core, &mut ArmData::new(), &SVector::from(GOAL)).unwrap();
    for i in 0..7 {
        assert_eq!(loaded[i], expected[i]);
    }
    assert!(
        (0..7).any(|i| (loaded[i] - bare[i]).abs() > 0.1),
        "the payload matters"
    );
    // Refusals leave the model as it was.
    let bad = [
        (
            eapf_payload_t {
                mass: -0.1,
                ..box_payload()
            },
            EAPF_ERR_MASS,
        ),
        (
            eapf_payload_t {
                mass: f64::NAN,
                ..box_payload()
            },
            EAPF_ERR_NON_FINITE,
        ),
        (
            eapf_payload_t {
                com: [0.0, 0.0, f64::INFINITY],
                ..box_payload()
            },
            EAPF_ERR_NON_FINITE,
        ),
        (
            eapf_payload_t {
                inertia: [1e-3, 0.0, 0.0, 0.0, 1e-3, 0.0, 0.0, 0.0, -1e-3],
                ..box_payload()
            },
            EAPF_ERR_INERTIA,
        ),
        (
            eapf_payload_t {
                inertia: [5e-3, 0.0, 0.0, 0.0, 1e-3, 0.0, 0.0, 0.0, 1e-3],
                ..box_payload()
            },
            EAPF_ERR_INERTIA,
        ),
        (
            eapf_payload_t {
                mass: 0.0,
                ..box_payload()
            },
            EAPF_ERR_INERTIA,
        ),
    ];
    for (p, status) in bad {
        assert_eq!(unsafe { eapf_model_add_payload(m, &p) }, status, "{p:?}");
        assert_eq!(gravity(m), loaded, "unchanged after {p:?}");
    }
    assert_eq!(unsafe { eapf_model_add_payload(m, null()) }, EAPF_ERR_NULL);
    assert_eq!(
        unsafe { eapf_model_add_payload(null_mut(), &box_payload()) },
        EAPF_ERR_NULL
    );
    assert_eq!(unsafe { eapf_model_free(m) }, EAPF_OK);

    // The float twin accepts a point mass.
    let mut mf = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3_f32(&mut mf) }, EAPF_OK);
    let pf = eapf_payload_f32_t {
        mass: 0.5,
        com: [0.0; 3],
        inertia: [0.0; 9],
    };
    assert_eq!(unsafe { eapf_model_add_payload_f32(mf, &pf) }, EAPF_OK);
    assert_eq!(unsafe { eapf_model_free_f32(mf) }, EAPF_OK);
}

#[test]
fn integral_action_through_the_c_abi_equals_the_core() {
    let mut m = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3(&mut m) }, EAPF_OK);
    let (mut kp, mut kd) = ([0.0; 7], [0.0; 7]);
    let s = unsafe {
        eapf_controller_gains_preset(
            eapf::Code::from(eapf_gains_preset_t::EAPF_GAINS_PRESET_PAPER_EAPF),
            kp.as_mut_ptr(),
            7,
            kd.as_mut_ptr(),
            7,
        )
    };
    assert_eq!(s, EAPF_OK);
    let (mut ki, mut limit) = ([0.0; 7], [0.0; 7]);
    let s = unsafe {
        eapf_controller_integral_preset(
            kp.as_ptr(),
            7,
            kd.as_ptr(),
            7,
            ki.as_mut_ptr(),
            7,
            limit.as_mut_ptr(),
            7,
        )
    };
    assert_eq!(s, EAPF_OK);
    let gains = CtcGains::<f64, 7>::paper_eapf();
    let ia = IntegralAction::for_gains(&gains);
    assert_eq!(SVector::from(ki), ia.ki);
    assert_eq!(SVector::from(limit), ia.limit);

    let mut c = null_mut();
    assert_eq!(
        unsafe { eapf_controller_new(kp.as_ptr(), 7, kd.as_ptr(), 7, 1, &mut c) },
        EAPF_OK
    );
    let period = 2e-3;
    assert_eq!(
        unsafe { eapf_controller_set_integral(c, 1, ki.as_ptr(), 7, limit.as_ptr(), 7, period) },
        EAPF_OK
    );
    // The same steps through the core.
    let core = ComputedTorque::new(gains, true)
        .unwrap()
        .with_integral(ia)
        .unwrap();
    let model = gen3::<f64>();
    let mut data = ArmData::new();
    let mut state = CtcState::new();
    let goal = SVector::from(GOAL);
    let r = JointReference::hold(goal);
    let zero = [0.0; 7];
    for k in 0..5 {
        let q = goal - SVector::repeat(0.01 * (k + 1) as f64);
        let qa: [f64; 7] = q.into();
        let mut out = std::mem::MaybeUninit::<eapf_controller_output_t>::zeroed();
        let s = unsafe {
            eapf_controller_step(
                c,
                m,
                qa.as_ptr(),
                7,
                zero.as_ptr(),
                7,
                GOAL.as_ptr(),
                7,
                zero.as_ptr(),
                7,
                zero.as_ptr(),
                7,
                out.as_mut_ptr(),
            )
        };
        assert_eq!(s, EAPF_OK);
        let out = unsafe { out.assume_init() };
        let expected = core
            .step_with_state(
                &model,
                &mut data,
                &mut state,
                &q,
                &SVector::zeros(),
                &r,
                period,
            )
            .unwrap();
        assert_eq!(SVector::from(out.tau), expected.tau);
    }
    let mut z = [0.0; 7];
    assert_eq!(
        unsafe { eapf_controller_get_integral(c, z.as_mut_ptr(), 7) },
        EAPF_OK
    );
    assert_eq!(SVector::from(z), *state.integral());
    assert!(z.iter().all(|x| *x > 0.0));
    // Bad settings are refused and change nothing.
    let neg = [-1.0; 7];
    let nan = [f64::NAN; 7];
    for (k, l, p, status) in [
        (&neg, &limit, period, EAPF_ERR_OUT_OF_RANGE),
        (&ki, &zero, period, EAPF_ERR_OUT_OF_RANGE),
        (&nan, &limit, period, EAPF_ERR_NON_FINITE),
        (&ki, &limit, 0.0, EAPF_ERR_OUT_OF_RANGE),
        (&ki, &limit, f64::NAN, EAPF_ERR_NON_FINITE),
    ] {
        let s = unsafe { eapf_controller_set_integral(c, 1, k.as_ptr(), 7, l.as_ptr(), 7, p) };
        assert_eq!(s, status);
        let mut z2 = [0.0; 7];
        assert_eq!(
            unsafe { eapf_controller_get_integral(c, z2.as_mut_ptr(), 7) },
            EAPF_OK
        );
        assert_eq!(z2, z, "unchanged");
    }
    assert_eq!(unsafe { eapf_controller_reset_integral(c) }, EAPF_OK);
    assert_eq!(
        unsafe { eapf_controller_get_integral(c, z.as_mut_ptr(), 7) },
        EAPF_OK
    );
    assert_eq!(z, [0.0; 7]);
    assert_eq!(
        unsafe { eapf_controller_get_integral(c, z.as_mut_ptr(), 6) },
        EAPF_ERR_LENGTH
    );
    assert_eq!(unsafe { eapf_controller_free(c) }, EAPF_OK);
    assert_eq!(unsafe { eapf_model_free(m) }, EAPF_OK);

    // The float twins exist and run.
    let kpf = [49.0f32; 7];
    let kdf = [11.2f32; 7];
    let mut cf = null_mut();
    assert_eq!(
        unsafe { eapf_controller_new_f32(kpf.as_ptr(), 7, kdf.as_ptr(), 7, 1, &mut cf) },
        EAPF_OK
    );
    let kif = [27.0f32; 7];
    let lf = [2.0f32; 7];
    assert_eq!(
        unsafe { eapf_controller_set_integral_f32(cf, 1, kif.as_ptr(), 7, lf.as_ptr(), 7, 1e-3) },
        EAPF_OK
    );
    assert_eq!(unsafe { eapf_controller_free_f32(cf) }, EAPF_OK);
}
