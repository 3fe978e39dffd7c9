//! A planning problem (start, goal, obstacles with their velocities), the
//! paper's one, and the whole-arm clearance the pipeline checks with.

use eapf_core::collision::{arm_clearance, ArmCapsules, CollisionData, GEN3_CAPSULE_COUNT};
use eapf_core::geometry::Obstacle;
use eapf_core::kinematics::ArmData;
use eapf_core::model::ArmModel;
use eapf_core::scene::{paper_goal, paper_obstacles, paper_start};
use nalgebra::SVector;

/// One planning problem.
#[derive(Debug, Clone)]
pub struct Scene {
    /// Label.
    pub name: String,
    /// Start configuration, rad.
    pub start: SVector<f64, 7>,
    /// Goal configuration, rad.
    pub goal: SVector<f64, 7>,
    /// Obstacles at t = 0 (with their velocities).
    pub obstacles: Vec<Obstacle<f64>>,
}

impl Scene {
    /// `true` when an obstacle moves.
    pub fn has_moving_obstacle(&self) -> bool {
        self.obstacles.iter().any(|o| o.velocity().norm() > 0.0)
    }
}

/// The paper's scene.
pub fn paper_scene() -> Scene {
    Scene {
        name: "paper".into(),
        start: paper_start(),
        goal: paper_goal(),
        obstacles: paper_obstacles()
            .expect("paper obstacles are valid")
            .to_vec(),
    }
}

/// Minimum whole-arm clearance (m) at `q` to `obstacles`, with the Gen3 capsules.
pub fn clearance(
    model: &ArmModel<f64, 7>,
    arm: &ArmCapsules<f64, GEN3_CAPSULE_COUNT>,
    data: &mut ArmData<f64, 7>,
    q: &SVector<f64, 7>,
    obstacles: &[Obstacle<f64>],
) -> f64 {
    // The collision module's whole-arm query: independent of the planner's own
    // pair loop, so checks built on it do not share the planner's code.
    let mut placed = CollisionData::new();
    match arm_clearance(arm, model, data, &mut placed, q, obstacles) {
        Ok(Some(report)) => report.min.clearance,
        Ok(None) => f64::INFINITY,
        Err(_) => f64::NAN,
    }
}
