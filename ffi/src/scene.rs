//! Obstacle scenes, the arm's collision capsules and whole-arm clearance.
#![allow(unsafe_code)] // `#[no_mangle]` exports; pointer access is in `args` and `handle`

use crate::args::*;
use crate::code::{c_enum, Code};
use crate::handle::*;
use crate::model::{eapf_model_t, EapfModel};
use crate::status::{eapf_status_t, eapf_status_t::*, guard, Res};
use crate::{Prec, EAPF_DOF};
use core::ffi::c_void;
use eapf_core::collision::{
    gen3_capsules, gen3_mounting_table, ArmCapsules, Attachment, CollisionData, LinkCapsule,
};
use eapf_core::geometry::{Obstacle, Shape};
use eapf_core::{ArmData, Real};
use nalgebra::{Matrix3, Vector3};

/// Most obstacles a scene holds (the planner's capacity).
pub const EAPF_MAX_OBSTACLES: usize = 16;
/// Most arm capsules a scene holds.
pub const EAPF_MAX_CAPSULES: usize = 16;
const _: () = assert!(EAPF_MAX_OBSTACLES == eapf_core::planner::MAX_OBSTACLES);

/// `link` of `eapf_scene_add_capsule` for a capsule fixed to the base.
pub const EAPF_LINK_BASE: i32 = -1;

/// Obstacle shapes (`eapf_obstacle_t.shape`).
#[repr(u32)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum eapf_shape_t {
    /// Ball (`centre`, `radius`).
    EAPF_SHAPE_SPHERE = 0,
    /// Finite cylinder (`centre`, `axis` of any non-zero length, `radius`,
    /// `half_height` along the axis). The paper's cylinder is centred at its
    /// position, axis +z, spanning z ± h/2.
    EAPF_SHAPE_CYLINDER = 1,
    /// Oriented box (`centre`, `rotation` whose columns are the box axes,
    /// `half_extents`).
    EAPF_SHAPE_BOX = 2,
    /// Capsule (segment `centre`–`axis` used as endpoints a–b, `radius`).
    EAPF_SHAPE_CAPSULE = 3,
    /// Half-space (`centre`: a point of its boundary plane, `axis`: the
    /// outward normal, any non-zero length): the solid is the side opposite
    /// the normal, e.g. a table top at z = 0 is `centre` (0, 0, 0), `axis`
    /// (0, 0, 1).
    EAPF_SHAPE_HALF_SPACE = 4,
}
c_enum!(eapf_shape_t {
    EAPF_SHAPE_SPHERE,
    EAPF_SHAPE_CYLINDER,
    EAPF_SHAPE_BOX,
    EAPF_SHAPE_CAPSULE,
    EAPF_SHAPE_HALF_SPACE,
});

/// One obstacle, base frame, m. Fields a kind does not use are not read.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfObstacle<T> {
    /// The shape; fields it does not use are not read.
    pub shape: Code<eapf_shape_t>,
    /// Centre (sphere, cylinder, box) or first endpoint a (capsule), m.
    pub centre: [T; 3],
    /// Axis direction (cylinder; normalised by the library) or second
    /// endpoint b (capsule), m.
    pub axis: [T; 3],
    /// Radius (sphere, cylinder, capsule), m, > 0.
    pub radius: T,
    /// Half height along the axis (cylinder), m, > 0.
    pub half_height: T,
    /// Half extents along the box axes (box), m, > 0.
    pub half_extents: [T; 3],
    /// Box axes as the columns of a 3×3 rotation, row-major (box).
    pub rotation: [T; 9],
    /// Linear velocity, m/s (any kind; zero for a static obstacle).
    pub velocity: [T; 3],
    /// Arm capsules exempt from this obstacle, bit `k` for capsule `k`
    /// (0: none). For fixtures the arm is built onto: the Gen3 mounting
    /// table (`eapf_scene_add_table`) exempts the base and shoulder capsules
    /// (bits 0 and 1). Capsules from 32 on cannot be exempted.
    pub exempt_capsules: u32,
}
/// Obstacle, `double`.
pub type eapf_obstacle_t = EapfObstacle<f64>;
/// Obstacle, `float`.
pub type eapf_obstacle_f32_t = EapfObstacle<f32>;

/// The minimum whole-arm clearance of one configuration.
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub struct EapfClearance<T> {
    /// Minimum clearance over every capsule–obstacle pair, m (negative:
    /// penetration depth; `+INFINITY` with no obstacles or no capsules).
    pub clearance: T,
    /// 1 when the clearance is ≤ 0 (contact or penetration), else 0.
    pub colliding: u8,
    /// Index of the closest capsule, −1 when none.
    pub capsule: i32,
    /// Index of the closest obstacle, −1 when none.
    pub obstacle: i32,
    /// Closest point on the obstacle, base frame, m.
    pub on_obstacle: [T; 3],
    /// Closest point on the arm's capsule surface, base frame, m.
    pub on_arm: [T; 3],
    /// Unit normal from the obstacle towards the arm.
    pub normal: [T; 3],
    /// Minimum clearance over the scene's self-collision pairs, m
    /// (+INFINITY without pairs; negative: overlap).
    pub self_clearance: T,
    /// The lower capsule of that pair, −1 when none.
    pub self_capsule: i32,
    /// The higher capsule of that pair, −1 when none.
    pub self_other_capsule: i32,
}
/// Clearance report, `double`.
pub type eapf_clearance_t = EapfClearance<f64>;
/// Clearance report, `float`.
pub type eapf_clearance_f32_t = EapfClearance<f32>;

/// Obstacles plus the arm's collision capsules (opaque), with their own
/// workspace.
pub struct EapfScene<T> {
    _opaque: [u8; 0],
    _marker: core::marker::PhantomData<(*mut T, core::marker::PhantomPinned)>,
}
impl_handle!(EapfScene => SceneState, 0xEA9F_0200);
/// Scene handle, `double`.
pub type eapf_scene_t = EapfScene<f64>;
/// Scene handle, `float`.
pub type eapf_scene_f32_t = EapfScene<f32>;

/// What a scene handle holds.
pub(crate) struct SceneState<T: Real> {
    pub(crate) obstacles: heapless::Vec<Obstacle<T>, EAPF_MAX_OBSTACLES>,
    pub(crate) capsules: ArmCapsules<T, EAPF_MAX_CAPSULES>,
    cdata: CollisionData<T, EAPF_MAX_CAPSULES>,
    data: ArmData<T, EAPF_DOF>,
}

pub(crate) fn make_scene<T: Prec>(paper: bool) -> Res<SceneState<T>> {
    let mut capsules = ArmCapsules::new();
    let gen3 = gen3_capsules::<T>();
    for c in gen3.capsules() {
        capsules.push(*c)?;
    }
    capsules.set_self_pairs(gen3.self_pairs().clone())?;
    let mut obstacles = heapless::Vec::new();
    if paper {
        for o in eapf_core::scene::paper_obstacles::<T>()? {
            obstacles.push(o).map_err(|_| EAPF_ERR_CAPACITY)?;
        }
    }
    Ok(SceneState {
        obstacles,
        capsules,
        cdata: CollisionData::new(),
        data: ArmData::new(),
    })
}

fn obstacle_of<T: Real>(d: &EapfObstacle<T>) -> Res<Obstacle<T>> {
    let v = |a: [T; 3]| -> Res<Vector3<T>> {
        if a.iter().all(|x| x.finite()) {
            Ok(Vector3::from(a))
        } else {
            Err(EAPF_ERR_NON_FINITE)
        }
    };
    let kind = d.shape.get()?;
    let centre = v(d.centre)?;
    let shape = match kind {
        eapf_shape_t::EAPF_SHAPE_SPHERE => Shape::sphere(centre, d.radius)?,
        eapf_shape_t::EAPF_SHAPE_CYLINDER => {
            Shape::cylinder(centre, v(d.axis)?, d.radius, d.half_height)?
        }
        eapf_shape_t::EAPF_SHAPE_BOX => Shape::cuboid(
            centre,
            crate::model::matrix3(&d.rotation),
            v(d.half_extents)?,
        )?,
        eapf_shape_t::EAPF_SHAPE_CAPSULE => Shape::capsule(centre, v(d.axis)?, d.radius)?,
        eapf_shape_t::EAPF_SHAPE_HALF_SPACE => Shape::half_space_through(centre, v(d.axis)?)?,
    };
    Ok(Obstacle::new(shape, v(d.velocity)?)?.with_exempt_capsules(d.exempt_capsules))
}

fn desc_of<T: Real>(o: &Obstacle<T>) -> EapfObstacle<T> {
    let z = T::zero();
    let mut d = EapfObstacle {
        shape: Code::new(eapf_shape_t::EAPF_SHAPE_SPHERE),
        centre: [z; 3],
        axis: [z; 3],
        radius: z,
        half_height: z,
        half_extents: [z; 3],
        rotation: row_major::<T, 3, 3, 9>(&Matrix3::identity()),
        velocity: (*o.velocity()).into(),
        exempt_capsules: o.exempt_capsules(),
    };
    match o.shape() {
        Shape::Sphere(s) => {
            d.centre = (*s.centre()).into();
            d.radius = s.radius();
        }
        Shape::Cylinder(c) => {
            d.shape = Code::new(eapf_shape_t::EAPF_SHAPE_CYLINDER);
            d.centre = (*c.centre()).into();
            d.axis = (*c.axis()).into();
            d.radius = c.radius();
            d.half_height = c.half_height();
        }
        Shape::Cuboid(b) => {
            d.shape = Code::new(eapf_shape_t::EAPF_SHAPE_BOX);
            d.centre = (*b.centre()).into();
            d.rotation = row_major::<T, 3, 3, 9>(b.rotation());
            d.half_extents = (*b.half_extents()).into();
        }
        Shape::Capsule(c) => {
            d.shape = Code::new(eapf_shape_t::EAPF_SHAPE_CAPSULE);
            d.centre = (*c.a()).into();
            d.axis = (*c.b()).into();
            d.radius = c.radius();
        }
        Shape::HalfSpace(h) => {
            d.shape = Code::new(eapf_shape_t::EAPF_SHAPE_HALF_SPACE);
            d.centre = (*h.normal() * h.offset()).into();
            d.axis = (*h.normal()).into();
        }
    }
    d
}

pub(crate) fn add_obstacle<T: Prec>(
    s: *mut EapfScene<T>,
    obstacle: *const EapfObstacle<T>,
    index: *mut usize,
) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let o = obstacle_of(&read_struct(obstacle)?)?;
        let idx = OutOne::optional(index)?;
        s.obstacles.push(o).map_err(|_| EAPF_ERR_CAPACITY)?;
        if let Some(i) = idx {
            i.put(s.obstacles.len() - 1);
        }
        Ok(())
    })
}

pub(crate) fn add_table<T: Prec>(s: *mut EapfScene<T>, index: *mut usize) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let idx = OutOne::optional(index)?;
        s.obstacles
            .push(gen3_mounting_table())
            .map_err(|_| EAPF_ERR_CAPACITY)?;
        if let Some(i) = idx {
            i.put(s.obstacles.len() - 1);
        }
        Ok(())
    })
}

pub(crate) fn add_self_pair<T: Prec>(
    s: *mut EapfScene<T>,
    first: usize,
    second: usize,
) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let n = s.capsules.capsules().len();
        if first >= n || second >= n {
            return Err(EAPF_ERR_OUT_OF_RANGE);
        }
        let mut pairs = s.capsules.self_pairs().clone();
        pairs.push(first, second)?;
        s.capsules.set_self_pairs(pairs)?;
        Ok(())
    })
}

pub(crate) fn set_obstacle<T: Prec>(
    s: *mut EapfScene<T>,
    index: usize,
    obstacle: *const EapfObstacle<T>,
) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let o = obstacle_of(&read_struct(obstacle)?)?;
        let slot = s.obstacles.get_mut(index).ok_or(EAPF_ERR_OUT_OF_RANGE)?;
        *slot = o;
        Ok(())
    })
}

pub(crate) fn get_obstacle<T: Prec>(
    s: *const EapfScene<T>,
    index: usize,
    obstacle: *mut EapfObstacle<T>,
) -> eapf_status_t {
    guard(|| {
        let s = handle_ref(s)?;
        let out = OutOne::new(obstacle)?;
        let o = s.obstacles.get(index).ok_or(EAPF_ERR_OUT_OF_RANGE)?;
        out.put(desc_of(o));
        Ok(())
    })
}

pub(crate) fn counts<T: Prec>(
    s: *const EapfScene<T>,
    obstacles: *mut usize,
    capsules: *mut usize,
) -> eapf_status_t {
    guard(|| {
        let s = handle_ref(s)?;
        let o = OutOne::new(obstacles)?;
        let c = OutOne::new(capsules)?;
        o.put(s.obstacles.len());
        c.put(s.capsules.capsules().len());
        Ok(())
    })
}

pub(crate) fn clear<T: Prec>(s: *mut EapfScene<T>, capsules: bool) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        if capsules {
            s.capsules = ArmCapsules::new();
        } else {
            s.obstacles.clear();
        }
        Ok(())
    })
}

pub(crate) fn advance<T: Prec>(s: *mut EapfScene<T>, dt: T) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        finite(dt)?;
        // All or nothing: compute every moved obstacle first.
        let mut moved = s.obstacles.clone();
        for o in moved.iter_mut() {
            *o = o.advanced(dt)?;
        }
        s.obstacles = moved;
        Ok(())
    })
}

pub(crate) fn add_capsule<T: Prec>(
    s: *mut EapfScene<T>,
    link: i32,
    a: *const T,
    a_len: usize,
    b: *const T,
    b_len: usize,
    radius: T,
) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let attachment = match link {
            EAPF_LINK_BASE => Attachment::Base,
            l if (0..EAPF_DOF as i32).contains(&l) => Attachment::Link(l as usize),
            _ => return Err(EAPF_ERR_OUT_OF_RANGE),
        };
        let c = LinkCapsule::new(
            attachment,
            read_v3(a, a_len)?,
            read_v3(b, b_len)?,
            radius,
            "user",
        )?;
        s.capsules.push(c)?;
        Ok(())
    })
}

pub(crate) fn arm_clearance<T: Prec>(
    s: *mut EapfScene<T>,
    m: *const EapfModel<T>,
    q: *const T,
    q_len: usize,
    out: *mut EapfClearance<T>,
) -> eapf_status_t {
    guard(|| {
        let s = handle(s)?;
        let m = handle_ref(m)?;
        let q = read_q(q, q_len)?;
        let out = OutOne::new(out)?;
        let SceneState {
            obstacles,
            capsules,
            cdata,
            data,
            ..
        } = s;
        cdata.update(capsules, &m.model, data, &q)?;
        let z = [T::zero(); 3];
        let own = cdata.self_clearance(capsules)?;
        if let Some(p) = &own {
            finite_result(&[p.clearance])?;
        }
        let (self_clearance, self_capsule, self_other_capsule) = match own {
            Some(p) => (p.clearance, index32(p.first), index32(p.second)),
            None => (T::lit(f64::INFINITY), -1, -1),
        };
        let r = match cdata.clearance(obstacles)? {
            Some(r) => {
                finite_result(&[r.min.clearance])?;
                for v in [&r.min.on_obstacle, &r.min.on_arm, &r.min.normal] {
                    finite_result(v.as_slice())?;
                }
                EapfClearance {
                    clearance: r.min.clearance,
                    colliding: r.colliding as u8,
                    capsule: index32(r.min.capsule),
                    obstacle: index32(r.min.obstacle),
                    on_obstacle: r.min.on_obstacle.into(),
                    on_arm: r.min.on_arm.into(),
                    normal: r.min.normal.into(),
                    self_clearance,
                    self_capsule,
                    self_other_capsule,
                }
            }
            None => EapfClearance {
                clearance: T::lit(f64::INFINITY),
                colliding: 0,
                capsule: -1,
                obstacle: -1,
                on_obstacle: z,
                on_arm: z,
                normal: z,
                self_clearance,
                self_capsule,
                self_other_capsule,
            },
        };
        out.put(r);
        Ok(())
    })
}

// ===================================================================== exports (double)
// Every `#[no_mangle]` function below has a `float` twin in `src/float/scene.rs`,
// generated by `ffi/gen`.

/// Storage a scene handle needs: `*size` bytes aligned to `*align`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_storage(size: *mut usize, align: *mut usize) -> eapf_status_t {
    guard(|| storage_of::<eapf_scene_t>(size, align))
}

/// A scene in caller storage with the Gen3's collision capsules (9: base,
/// links, end-effector point; radii from `eapf_core::collision`) and no
/// obstacles. End it with `eapf_scene_deinit`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_init(
    storage: *mut c_void,
    storage_size: usize,
    scene: *mut *mut eapf_scene_t,
) -> eapf_status_t {
    guard(|| init_in(storage, storage_size, scene, || make_scene(false)))
}

/// As `eapf_scene_init`, with the paper's three obstacles (Section VI):
/// cylinder r 0.075 m h 0.15 m at (0, 0.7, 0.9), spheres r 0.1 m at
/// (0, 0.3, 1.0) and (−0.3, 0.1, 1.1); indices 0, 1, 2.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_init_paper(
    storage: *mut c_void,
    storage_size: usize,
    scene: *mut *mut eapf_scene_t,
) -> eapf_status_t {
    guard(|| init_in(storage, storage_size, scene, || make_scene(true)))
}

/// Ends a handle made by `eapf_scene_init*`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_deinit(scene: *mut eapf_scene_t) -> eapf_status_t {
    guard(|| deinit(scene))
}

/// Heap version of `eapf_scene_init` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_new(scene: *mut *mut eapf_scene_t) -> eapf_status_t {
    guard(|| new_boxed(scene, || make_scene(false)))
}

/// Heap version of `eapf_scene_init_paper` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_new_paper(scene: *mut *mut eapf_scene_t) -> eapf_status_t {
    guard(|| new_boxed(scene, || make_scene(true)))
}

/// Frees a handle made by `eapf_scene_new*` (std builds only).
#[cfg(feature = "std")]
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_free(scene: *mut eapf_scene_t) -> eapf_status_t {
    guard(|| free_boxed(scene))
}

/// Adds an obstacle (validated: finite, sizes > 0, a rotation for a box, a
/// known kind); its index goes to `*index` (optional, NULL skips).
/// `EAPF_ERR_CAPACITY` beyond `EAPF_MAX_OBSTACLES`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_add_obstacle(
    scene: *mut eapf_scene_t,
    obstacle: *const eapf_obstacle_t,
    index: *mut usize,
) -> eapf_status_t {
    add_obstacle(scene, obstacle, index)
}

/// Replaces obstacle `index` (e.g. a tracked moving obstacle's new pose and
/// velocity). `EAPF_ERR_OUT_OF_RANGE` for an index not in the scene.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_set_obstacle(
    scene: *mut eapf_scene_t,
    index: usize,
    obstacle: *const eapf_obstacle_t,
) -> eapf_status_t {
    set_obstacle(scene, index, obstacle)
}

/// Reads obstacle `index` back (a cylinder's axis normalised).
/// `EAPF_ERR_OUT_OF_RANGE` for an index not in the scene.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_get_obstacle(
    scene: *const eapf_scene_t,
    index: usize,
    obstacle: *mut eapf_obstacle_t,
) -> eapf_status_t {
    get_obstacle(scene, index, obstacle)
}

/// Number of obstacles and of arm capsules.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_counts(
    scene: *const eapf_scene_t,
    obstacles: *mut usize,
    capsules: *mut usize,
) -> eapf_status_t {
    counts(scene, obstacles, capsules)
}

/// Removes every obstacle.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_clear_obstacles(scene: *mut eapf_scene_t) -> eapf_status_t {
    clear(scene, false)
}

/// Moves every obstacle by its velocity times `dt` (s). All or nothing.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_advance(scene: *mut eapf_scene_t, dt: f64) -> eapf_status_t {
    advance(scene, dt)
}

/// Adds the Gen3's mounting table: the half-space z ≤ 0 of the base frame,
/// with the base and shoulder capsules (0, 1) exempt (the base stands on it;
/// the shoulder turns about the vertical only, 0.131 m above it). The paper
/// scene (`eapf_scene_init_paper`) has it as obstacle 3; remove it there with
/// `eapf_scene_clear_obstacles` and re-adding the others, or leave it out of
/// a scene of your own. Its index goes to `index` (may be NULL).
/// `EAPF_ERR_CAPACITY` beyond `EAPF_MAX_OBSTACLES`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_add_table(
    scene: *mut eapf_scene_t,
    index: *mut usize,
) -> eapf_status_t {
    add_table(scene, index)
}

/// Checks capsules `first` and `second` (indices of `eapf_scene_add_capsule`
/// order) against each other for self-collision. The Gen3 scenes come with
/// the Gen3's pairs (the 8 that can collide); `eapf_scene_clear_capsules`
/// removes them with the capsules. `EAPF_ERR_OUT_OF_RANGE` for an index not
/// held, equal indices or a pair already listed; `EAPF_ERR_CAPACITY` beyond
/// 64 pairs.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_add_self_pair(
    scene: *mut eapf_scene_t,
    first: usize,
    second: usize,
) -> eapf_status_t {
    add_self_pair(scene, first, second)
}

/// Removes every arm capsule and self-collision pair (to describe another arm
/// with `eapf_scene_add_capsule` and `eapf_scene_add_self_pair`).
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_clear_capsules(scene: *mut eapf_scene_t) -> eapf_status_t {
    clear(scene, true)
}

/// Adds an arm capsule of `radius` ≥ 0 (m) about the segment `a`–`b` (m, 3
/// each) in the frame of 0-based link `link` (0..6), or of the fixed base for
/// `link = EAPF_LINK_BASE`. `EAPF_ERR_CAPACITY` beyond `EAPF_MAX_CAPSULES`.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_add_capsule(
    scene: *mut eapf_scene_t,
    link: i32,
    a: *const f64,
    a_len: usize,
    b: *const f64,
    b_len: usize,
    radius: f64,
) -> eapf_status_t {
    add_capsule(scene, link, a, a_len, b, b_len, radius)
}

/// Minimum whole-arm clearance of the arm (`model`) at `q` (rad, 7) to the
/// scene's obstacles (exempt pairs left out), with the closest pair, and the
/// smallest self-collision pair clearance. Uses the scene's own workspace.
#[no_mangle]
pub unsafe extern "C" fn eapf_scene_clearance(
    scene: *mut eapf_scene_t,
    model: *const eapf_model_t,
    q: *const f64,
    q_len: usize,
    clearance: *mut eapf_clearance_t,
) -> eapf_status_t {
    arm_clearance(scene, model, q, q_len, clearance)
}
