//! Named scenes: the paper's scenario (Section VI) as a preset, on the Gen3's
//! mounting table.

use crate::collision::gen3_mounting_table;
use crate::error::Error;
use crate::geometry::{Obstacle, Shape};
use crate::scalar::Real;
use nalgebra::{SVector, Vector3};

/// The paper's start configuration, rad: the home configuration
/// `[0, 0, 0, 0, 0, 0, 0]` (Section VI).
pub const PAPER_START: [f64; 7] = [0.0; 7];

/// The paper's goal configuration, rad: `[1.5, −0.8, 0.5, −0.9, 0.6, 0.3, −0.4]`
/// (Section VI).
pub const PAPER_GOAL: [f64; 7] = [1.5, -0.8, 0.5, -0.9, 0.6, 0.3, -0.4];

/// The paper's cylinder: radius 0.075 m, height 0.15 m at (0, 0.7, 0.90) m
/// (Section VI). Interpreted as centred at that point with its axis along
/// base z, spanning z ± h/2 (MATLAB's `collisionCylinder` convention; the
/// paper does not say).
pub const PAPER_CYLINDER: ([f64; 3], f64, f64) = ([0.0, 0.7, 0.90], 0.075, 0.15);

/// The paper's spheres: radius 0.1 m at (0, 0.3, 1.0) m and (−0.3, 0.1, 1.1) m
/// (Section VI).
pub const PAPER_SPHERES: [([f64; 3], f64); 2] = [([0.0, 0.3, 1.0], 0.1), ([-0.3, 0.1, 1.1], 0.1)];

fn v3<T: Real>(p: [f64; 3]) -> Vector3<T> {
    Vector3::new(T::lit(p[0]), T::lit(p[1]), T::lit(p[2]))
}

/// The paper's scene as the project runs it: the paper's three static
/// obstacles (cylinder, sphere 1, sphere 2) and the Gen3's mounting table
/// ([`gen3_mounting_table`]: the half-space z ≤ 0 the base stands on, base
/// capsule exempt) as the fourth. The paper has no table; a real arm stands on
/// one, and without it a plan may pass a link below the base plane. Drop the
/// last element (or use [`paper_obstacles_without_table`]) to switch it off.
pub fn paper_obstacles<T: Real>() -> Result<[Obstacle<T>; 4], Error> {
    let [c, s1, s2] = paper_obstacles_without_table()?;
    Ok([c, s1, s2, gen3_mounting_table()])
}

/// The paper's three static obstacles exactly (cylinder, sphere 1, sphere 2),
/// without the mounting table.
pub fn paper_obstacles_without_table<T: Real>() -> Result<[Obstacle<T>; 3], Error> {
    let (c, r, h) = PAPER_CYLINDER;
    Ok([
        Obstacle::fixed(Shape::cylinder_z(v3(c), T::lit(r), T::lit(h))?),
        Obstacle::fixed(Shape::sphere(
            v3(PAPER_SPHERES[0].0),
            T::lit(PAPER_SPHERES[0].1),
        )?),
        Obstacle::fixed(Shape::sphere(
            v3(PAPER_SPHERES[1].0),
            T::lit(PAPER_SPHERES[1].1),
        )?),
    ])
}

/// The paper's start configuration as a vector.
pub fn paper_start<T: Real>() -> SVector<T, 7> {
    SVector::from_fn(|i, _| T::lit(PAPER_START[i]))
}

/// The paper's goal configuration as a vector.
pub fn paper_goal<T: Real>() -> SVector<T, 7> {
    SVector::from_fn(|i, _| T::lit(PAPER_GOAL[i]))
}
