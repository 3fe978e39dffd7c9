//! The first-order scheme through the C ABI: the presets and the scheme
//! fields of `eapf_planner_config_t` give exactly the core planner's steps on
//! the paper's scene, and bad scheme values are refused with a status.
#![allow(unsafe_code)]

use eapf::model::*;
use eapf::planner::*;
use eapf::scene::*;
use eapf::status::eapf_status_t::*;
use eapf::Code;
use eapf_core::collision::gen3_capsules;
use eapf_core::gen3::gen3;
use eapf_core::planner::{
    AttractionPoint, FirstOrder, FirstOrderCommand, Goal, IntegrationScheme, Planner,
    PlannerConfig, VelocityDifference,
};
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use std::mem::MaybeUninit;
use std::ptr::null_mut;

fn preset(model: *const eapf_model_t, p: eapf_planner_preset_t) -> eapf_planner_config_t {
    let mut c = MaybeUninit::<eapf_planner_config_t>::uninit();
    assert_eq!(
        unsafe { eapf_planner_config_preset(model, Code::new(p), c.as_mut_ptr()) },
        EAPF_OK
    );
    unsafe { c.assume_init() }
}

fn new_planner(
    model: *const eapf_model_t,
    c: &eapf_planner_config_t,
) -> (eapf::status::eapf_status_t, *mut eapf_planner_t) {
    let goal: [f64; 7] = paper_goal::<f64>().into();
    let q0 = [0.0f64; 7];
    let mut p = null_mut();
    let s = unsafe {
        eapf_planner_new(
            model,
            c,
            Code::new(eapf_goal_kind_t::EAPF_GOAL_KIND_JOINT),
            goal.as_ptr(),
            7,
            q0.as_ptr(),
            7,
            &mut p,
        )
    };
    (s, p)
}

/// `steps` C steps against the core planner with `core`, bitwise.
fn same_steps(model: *const eapf_model_t, c: &eapf_planner_config_t, core: PlannerConfig<f64, 7>) {
    let mut scene = null_mut();
    assert_eq!(unsafe { eapf_scene_new_paper(&mut scene) }, EAPF_OK);
    let (s, p) = new_planner(model, c);
    assert_eq!(s, EAPF_OK);
    let m = gen3::<f64>();
    let arm = gen3_capsules::<f64>();
    let obstacles = paper_obstacles::<f64>().unwrap();
    let mut native = Planner::new(&m, core, Goal::Joint(paper_goal()), paper_start()).unwrap();
    for k in 0..400 {
        let mut out = MaybeUninit::<eapf_planner_output_t>::uninit();
        assert_eq!(
            unsafe { eapf_planner_step(p, model, scene, out.as_mut_ptr()) },
            EAPF_OK
        );
        let out = unsafe { out.assume_init() };
        let n = native.step(&m, &arm, &obstacles).unwrap();
        let q: [f64; 7] = n.q.into();
        assert_eq!(out.q, q, "step {k}");
        if out.status.get().unwrap() == eapf_step_status_t::EAPF_STEP_STATUS_REACHED {
            break;
        }
    }
    assert_eq!(unsafe { eapf_planner_free(p) }, EAPF_OK);
    assert_eq!(unsafe { eapf_scene_free(scene) }, EAPF_OK);
}

#[test]
fn first_order_presets_step_like_the_core_planner() {
    let mut model = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3(&mut model) }, EAPF_OK);
    let m = gen3::<f64>();
    use eapf_planner_preset_t::*;
    for (p, core) in [
        (
            EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_EAPF,
            PlannerConfig::first_order_step_eapf(&m),
        ),
        (
            EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_APF,
            PlannerConfig::first_order_step_apf(&m),
        ),
        (
            EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_EAPF,
            PlannerConfig::first_order_velocity_eapf(&m),
        ),
        (
            EAPF_PLANNER_PRESET_FIRST_ORDER_VELOCITY_APF,
            PlannerConfig::first_order_velocity_apf(&m),
        ),
    ] {
        let c = preset(model, p);
        assert_eq!(
            c.scheme.get().unwrap(),
            eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_FIRST_ORDER
        );
        same_steps(model, &c, core);
    }
    // Every scheme field, edited on the default preset: the scheme switched,
    // end-effector attraction, both terms, per second.
    let mut c = preset(model, EAPF_PLANNER_PRESET_EAPF);
    assert_eq!(
        c.scheme.get().unwrap(),
        eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_SECOND_ORDER
    );
    c.scheme = Code::new(eapf_integration_scheme_t::EAPF_INTEGRATION_SCHEME_FIRST_ORDER);
    c.first_order_attraction =
        Code::new(eapf_attraction_point_t::EAPF_ATTRACTION_POINT_END_EFFECTOR);
    c.first_order_repulsive_term = 1;
    c.first_order_difference =
        Code::new(eapf_velocity_difference_t::EAPF_VELOCITY_DIFFERENCE_PER_SECOND);
    c.first_order_step = 0.02;
    c.first_order_braking = 0.1;
    let mut core = PlannerConfig::eapf(&m);
    core.scheme = IntegrationScheme::FirstOrder(FirstOrder {
        command: FirstOrderCommand::NormalisedStep {
            step: 0.02,
            braking: 0.1,
        },
        attraction: AttractionPoint::EndEffector,
        attractive_velocity_term: true,
        repulsive_velocity_term: true,
        difference: VelocityDifference::PerSecond,
    });
    same_steps(model, &c, core);
    assert_eq!(unsafe { eapf_model_free(model) }, EAPF_OK);
}

#[test]
fn bad_scheme_values_are_refused_with_a_status() {
    let mut model = null_mut();
    assert_eq!(unsafe { eapf_model_new_gen3(&mut model) }, EAPF_OK);
    let base = preset(
        model,
        eapf_planner_preset_t::EAPF_PLANNER_PRESET_FIRST_ORDER_STEP_EAPF,
    );
    let cases: [(fn(&mut eapf_planner_config_t), _); 7] = [
        (|c| c.scheme = Code::raw(2), EAPF_ERR_OUT_OF_RANGE),
        (
            |c| c.first_order_command = Code::raw(9),
            EAPF_ERR_OUT_OF_RANGE,
        ),
        (
            |c| c.first_order_attraction = Code::raw(2),
            EAPF_ERR_OUT_OF_RANGE,
        ),
        (
            |c| c.first_order_difference = Code::raw(2),
            EAPF_ERR_OUT_OF_RANGE,
        ),
        (|c| c.first_order_step = 0.0, EAPF_ERR_OUT_OF_RANGE),
        (|c| c.first_order_braking = -1.0, EAPF_ERR_OUT_OF_RANGE),
        (|c| c.first_order_step = f64::NAN, EAPF_ERR_NON_FINITE),
    ];
    for (k, (edit, status)) in cases.into_iter().enumerate() {
        let mut c = base;
        edit(&mut c);
        let (s, p) = new_planner(model, &c);
        assert_eq!(s, status, "case {k}");
        assert!(p.is_null());
    }
    // The second-order scheme ignores the first-order fields.
    let mut c = preset(model, eapf_planner_preset_t::EAPF_PLANNER_PRESET_EAPF);
    c.first_order_step = 0.0;
    let (s, p) = new_planner(model, &c);
    assert_eq!(s, EAPF_OK);
    assert_eq!(unsafe { eapf_planner_free(p) }, EAPF_OK);
    assert_eq!(unsafe { eapf_model_free(model) }, EAPF_OK);
}
