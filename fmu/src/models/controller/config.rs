//! The controller's configuration, read and checked once from the
//! parameters when the model is built.

use super::obstacles::{slot_shape, SlotValues};
use super::variables::{kind, ControllerVars, OBSTACLE_SLOTS};
use crate::fmi::{ModelError, Values};
use eapf_core::control::{ComputedTorque, CtcGains, IntegralAction};
use eapf_core::gen3::{self, DOF};
use eapf_core::geometry::Obstacle;
use eapf_core::planner::{
    AttractionPoint, FirstOrder, FirstOrderCommand, IntegrationScheme, PlannerConfig,
    VelocityDifference,
};
use eapf_core::Payload;
use eapf_trajopt::{Limits, Options};
use nalgebra::{Matrix3, SVector, Vector3};

/// One active obstacle slot.
#[derive(Debug, Clone, Copy)]
pub struct Slot {
    /// Slot number, 1-based.
    pub number: usize,
    /// The obstacle at its `position0`, moving with `velocity0`.
    pub obstacle: Obstacle<f64>,
    /// `position0`, m.
    pub position0: Vector3<f64>,
}

/// The controller's configuration, read from the parameters.
#[derive(Debug, Clone)]
pub struct ControllerConfig {
    /// 0 plan-then-track, 1 reactive.
    pub reactive: bool,
    /// Goal, rad.
    pub goal: SVector<f64, DOF>,
    /// Start of the plan when not the measured q.
    pub start: Option<SVector<f64, DOF>>,
    /// Planner.
    pub planner: PlannerConfig<f64, DOF>,
    /// Computed torque.
    pub controller: ComputedTorque<f64, DOF>,
    /// Optimiser limits.
    pub limits: Limits<DOF>,
    /// Optimiser options.
    pub options: Options,
    /// Goal tolerance, rad.
    pub goal_tolerance: f64,
    /// Obstacles from the inputs.
    pub obstacles_from_inputs: bool,
    /// Active slots in slot order (at most [`OBSTACLE_SLOTS`]).
    pub slots: heapless::Vec<Slot, OBSTACLE_SLOTS>,
    /// Reactive resynchronisation threshold, rad.
    pub resync_threshold: f64,
    /// The payload the controller's model carries.
    pub model_payload: Payload<f64>,
}

/// The symmetric inertia of `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]`, kg·m².
pub fn inertia_matrix(i: [f64; 6]) -> Matrix3<f64> {
    Matrix3::new(i[0], i[3], i[4], i[3], i[1], i[5], i[4], i[5], i[2])
}

impl ControllerConfig {
    /// Reads and checks the parameters.
    pub fn from_values(vars: &ControllerVars, values: &Values) -> Result<Self, ModelError> {
        let p = &vars.params;
        let model = gen3::gen3::<f64>();
        let gamma = values.get(p.gamma)?;
        // γ = 0: exactly `PlannerConfig::apf` (consistent sign, m_v = 1);
        // γ > 0: `PlannerConfig::eapf` (paper sign, m_v = 1 + γ k_a). The same
        // presets the native closed loop uses, so the two agree bit for bit.
        let mut planner = if gamma == 0.0 {
            PlannerConfig::apf(&model)
        } else {
            PlannerConfig::eapf(&model)
        };
        planner.field.gamma = gamma;
        planner.field.k_a = values.get(p.k_a)?;
        planner.field.k_r = values.get(p.k_r)?;
        planner.field.rho_o = values.get(p.rho_o)?;
        if gamma > 0.0 {
            planner = planner.with_paper_velocity_sign();
        }
        planner.goal_factor.enabled = values.get(p.goal_factor)?;
        planner.escape.enabled = values.get(p.escape)?;
        if values.get(p.scheme)? == 1 {
            planner.scheme = IntegrationScheme::FirstOrder(FirstOrder {
                command: if values.get(p.first_order_command)? == 1 {
                    FirstOrderCommand::NormalisedStep {
                        step: values.get(p.first_order_step)?,
                        braking: values.get(p.first_order_braking)?,
                    }
                } else {
                    FirstOrderCommand::Velocity
                },
                attraction: if values.get(p.first_order_attraction)? == 1 {
                    AttractionPoint::EndEffector
                } else {
                    AttractionPoint::Joint
                },
                attractive_velocity_term: values.get(p.first_order_attractive_term)?,
                repulsive_velocity_term: values.get(p.first_order_repulsive_term)?,
                difference: if values.get(p.first_order_difference)? == 1 {
                    VelocityDifference::PerSecond
                } else {
                    VelocityDifference::PerTick
                },
            });
            // The first-order presets' sign (`first_order_step_eapf`).
            planner = planner.with_inertia_velocity_sign();
        }
        match values.get(p.velocity_sign)? {
            1 => planner = planner.with_paper_velocity_sign(),
            2 => planner = planner.with_inertia_velocity_sign(),
            _ => {}
        }
        let reactive = values.get(p.mode)? == 1;
        if reactive {
            planner.dt = values.get(p.planner_dt)?;
        }
        planner
            .validate()
            .map_err(|e| ModelError::new(format!("planner parameters: {e}")))?;
        let gains = CtcGains::uniform(values.get(p.kp)?, values.get(p.kd)?);
        let mut controller = ComputedTorque::new(gains, values.get(p.saturate)?)?;
        if values.get(p.integral_action)? {
            controller = controller
                .with_integral(IntegralAction::uniform(
                    values.get(p.ki)?,
                    values.get(p.integral_limit)?,
                ))
                .map_err(|e| ModelError::new(format!("integral action: {e}")))?;
        }
        let model_payload = Payload::new(
            values.get(p.model_payload_mass)?,
            Vector3::from(values.get(p.model_payload_com)?),
            inertia_matrix(values.get(p.model_payload_inertia)?),
        )
        .map_err(|e| ModelError::new(format!("model_payload: {e}")))?;
        let limits = Limits {
            velocity: values.get(p.velocity_limit)?,
            acceleration: values.get(p.acceleration_limit)?,
            position: None,
        };
        let options = Options {
            lambda: values.get(p.lambda)?,
            ..Options::default()
        };
        let start = match (p.plan_from_q0, p.plan_q0) {
            (Some(flag), Some(q0)) if values.get(flag)? => Some(SVector::from(values.get(q0)?)),
            _ => None,
        };
        let mut slots = heapless::Vec::new();
        for (k, s) in vars.slots.iter().enumerate() {
            let kind_ = values.get(s.kind)?;
            if kind_ == kind::NONE {
                continue;
            }
            let sv = SlotValues {
                kind: kind_,
                radius: values.get(s.radius)?,
                half_length: values.get(s.half_length)?,
                half_extents: values.get(s.half_extents)?,
                centre: values.get(s.position0)?,
                rpy: values.get(s.orientation0)?,
            };
            let bad = |e: ModelError| ModelError::new(format!("obstacle{}: {e}", k + 1));
            let shape = slot_shape(&sv).map_err(bad)?;
            let exempt = values.get(s.exempt_capsules)?;
            // The declared range (0 to MAX_EXEMPT_CAPSULES) keeps it a mask.
            let exempt = u32::try_from(exempt)
                .map_err(|_| bad(ModelError::new(format!("exempt_capsules {exempt} < 0"))))?;
            let obstacle = Obstacle::new(shape, Vector3::from(values.get(s.velocity0)?))
                .map_err(|e| bad(e.into()))?
                .with_exempt_capsules(exempt);
            // At most OBSTACLE_SLOTS slots exist, so this never overflows.
            let _ = slots.push(Slot {
                number: k + 1,
                obstacle,
                position0: Vector3::from(sv.centre),
            });
        }
        Ok(Self {
            reactive,
            goal: SVector::from(values.get(p.q_goal)?),
            start,
            planner,
            controller,
            limits,
            options,
            goal_tolerance: values.get(p.goal_tolerance)?,
            obstacles_from_inputs: values.get(p.obstacles_from_inputs)?,
            slots,
            resync_threshold: values.get(p.resync_threshold)?,
            model_payload,
        })
    }
}
