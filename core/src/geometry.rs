//! Obstacle geometry: signed distances, nearest surface points and outward
//! normals of convex solids, to a point and to a segment.
//!
//! All positions are in metres in one common frame (the arm's base frame when
//! used by [`crate::collision`]); velocities in m/s in that frame.
//!
//! Conventions shared by every query:
//! - The *signed distance* is the Euclidean distance to the surface, negative
//!   inside the solid (minus the depth to the nearest surface point).
//! - The *normal* is a unit vector: outside, it points from the nearest surface
//!   point towards the query point; inside or on the surface, it is the
//!   outward surface normal at the nearest surface point. So
//!   `query ≈ surface + distance · normal` in both cases (exactly, away from
//!   edges approached from inside).
//! - A *segment* query returns the minimum of the signed distance over the
//!   segment `a + t (b − a)`, `t ∈ [0, 1]`, the parameter `t` and point where it
//!   is attained, and the point query there. For a segment that crosses the
//!   solid this is the deepest point of the segment (most negative distance).
//!
//! Every segment query is computed without searching along the segment.
//! Sphere and capsule: closed form (the segment point nearest the centre;
//! segment–segment closest points). Half-space: the signed distance is
//! linear along the segment, so its minimum is at an end. Cylinder and box:
//! exact piecewise minimisation of the signed distance along the segment
//! (`segment_distance`: closed forms on every piece; the rim of a cylinder
//! solves its quartic stationarity condition by safeguarded Newton to 4 ulp
//! of `t`), followed by the exact point query at the minimiser. The reported
//! distance is the exact signed distance of a point of the segment, so it is
//! never below the true minimum by more than rounding, and exceeds it by at
//! most [`SEGMENT_QUERY_RELATIVE_ERROR`] times the scale of the query (proven
//! against a brute-force reference in `core/tests/geometry_closed_forms.rs`).
//! Point queries are exact for every shape.
//!
//! Every query is finite for finite input, including points at the centre, on
//! the axis, on the surface, on edges and corners, and zero-length segments.

use crate::error::Error;
use crate::scalar::Real;
use crate::segment_distance::{segment_box_parameter, segment_cylinder_parameter};
use nalgebra::{Matrix3, Vector3};

/// Bound on the error of a cylinder or box segment query, relative to the
/// query's scale `S = max(|a − c|, |b − c|) + r` (`c` the shape's centre, `r`
/// its bounding radius): in f64 the reported distance is within
/// `SEGMENT_QUERY_RELATIVE_ERROR · S` of the minimum over the segment, in f32
/// within that times `ε_f32 / ε_f64` (1.1e-6·S). It is rounding of the
/// reduced coordinates, about 9 ε; measured worst 2.6e-16·S (f64) and
/// 3.6e-7·S (f32) in `core/tests/geometry_closed_forms.rs`, which proves it.
pub const SEGMENT_QUERY_RELATIVE_ERROR: f64 = 2.0e-15;

/// Result of a point query against a solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointQuery<T: Real> {
    /// Signed distance from the solid's surface, m (negative inside).
    pub distance: T,
    /// Nearest point on the solid's surface, m.
    pub surface: Vector3<T>,
    /// Unit normal (see the module conventions).
    pub normal: Vector3<T>,
}

/// Closest pair between a solid and a segment `a + t (b − a)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentQuery<T: Real> {
    /// Minimum over the segment of the signed distance, m (negative when the
    /// segment enters the solid: minus the largest penetration depth).
    pub distance: T,
    /// Nearest point on the solid's surface to `on_segment`, m.
    pub on_obstacle: Vector3<T>,
    /// Point of the segment where the minimum is attained, m.
    pub on_segment: Vector3<T>,
    /// Segment parameter of `on_segment`, in `[0, 1]`.
    pub t: T,
    /// Unit normal at `on_obstacle` (see the module conventions): outside, it
    /// points from the solid towards the segment.
    pub normal: Vector3<T>,
}

/// A ball.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere<T: Real> {
    centre: Vector3<T>,
    radius: T,
}

/// A finite solid circular cylinder with flat caps, centred at `centre`,
/// spanning `centre ± half_height · axis`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cylinder<T: Real> {
    centre: Vector3<T>,
    axis: Vector3<T>,
    radius: T,
    half_height: T,
}

/// A solid rectangular box (oriented bounding box).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cuboid<T: Real> {
    centre: Vector3<T>,
    /// Columns are the box axes in the common frame.
    rot: Matrix3<T>,
    half_extents: Vector3<T>,
}

/// A half-space: the solid `{x : n·x ≤ offset}` below the plane
/// `n·x = offset`, with `n` the unit normal pointing *out of* the solid (into
/// free space). A mounting table at z = 0 is `n = +z`, `offset = 0`: the solid
/// is everything at or below z = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfSpace<T: Real> {
    normal: Vector3<T>,
    offset: T,
}

/// A capsule: all points within `radius` of the segment `a`–`b`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Capsule<T: Real> {
    a: Vector3<T>,
    b: Vector3<T>,
    radius: T,
}

/// A convex obstacle shape. Build it with the validating constructors
/// ([`Shape::sphere`], [`Shape::cylinder`], [`Shape::cylinder_z`],
/// [`Shape::cuboid`], [`Shape::capsule`], [`Shape::half_space`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape<T: Real> {
    /// A ball.
    Sphere(Sphere<T>),
    /// A finite cylinder.
    Cylinder(Cylinder<T>),
    /// An oriented box.
    Cuboid(Cuboid<T>),
    /// A capsule.
    Capsule(Capsule<T>),
    /// A half-space (an unbounded solid: a floor, a table, a wall).
    HalfSpace(HalfSpace<T>),
}

/// An obstacle: a shape moving with constant linear velocity (no rotation),
/// and the arm capsules it does not count against.
///
/// *Exempt capsules*: bit `k` of [`Obstacle::exempt_capsules`] set means arm
/// capsule `k` ignores this obstacle (no clearance, no force, never a
/// collision). For fixtures the arm is built onto, such as the mounting table
/// under the base (see [`crate::collision::gen3_mounting_table`]). Capsules
/// with index ≥ 32 cannot be exempted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle<T: Real> {
    shape: Shape<T>,
    velocity: Vector3<T>,
    /// Radius of a ball about [`Shape::centre`] that contains the shape, m.
    bounding_radius: T,
    exempt_capsules: u32,
}

// ---------------------------------------------------------------- helpers

#[inline]
fn vec_finite<T: Real>(v: &Vector3<T>) -> bool {
    v[0].finite() && v[1].finite() && v[2].finite()
}

#[inline]
fn check_vec<T: Real>(v: &Vector3<T>, what: &'static str) -> Result<(), Error> {
    if vec_finite(v) {
        Ok(())
    } else {
        Err(Error::NonFinite(what))
    }
}

#[inline]
fn check_positive<T: Real>(x: T, what: &'static str) -> Result<(), Error> {
    if !x.finite() {
        Err(Error::NonFinite(what))
    } else if x <= T::zero() {
        Err(Error::OutOfRange(what))
    } else {
        Ok(())
    }
}

#[inline]
fn clamp01<T: Real>(x: T) -> T {
    if x < T::zero() {
        T::zero()
    } else if x > T::one() {
        T::one()
    } else {
        x
    }
}

#[inline]
fn max<T: Real>(a: T, b: T) -> T {
    if a > b {
        a
    } else {
        b
    }
}

/// Squared length below which a vector counts as zero, m²
/// (ε² of the scalar: 4.9e-32 for f64, 1.4e-14 for f32).
#[inline]
fn tiny_sq<T: Real>() -> T {
    T::default_epsilon() * T::default_epsilon()
}

/// A unit vector perpendicular to the unit vector `u`.
#[inline]
fn any_perpendicular<T: Real>(u: &Vector3<T>) -> Vector3<T> {
    let (x, y, z) = (u[0].abs(), u[1].abs(), u[2].abs());
    let e = if x <= y && x <= z {
        Vector3::x()
    } else if y <= z {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let p = u.cross(&e);
    let n = p.norm();
    // |u × e| ≥ sqrt(2/3) for the least-aligned basis vector e.
    p / n
}

/// Closest point parameter `t ∈ [0, 1]` on segment `a + t d` to `p`.
#[inline]
fn segment_param<T: Real>(a: &Vector3<T>, d: &Vector3<T>, p: &Vector3<T>) -> T {
    let dd = d.norm_squared();
    if dd <= tiny_sq() {
        T::zero()
    } else {
        clamp01((p - a).dot(d) / dd)
    }
}

/// Closest points of segments `p1 + s d1` and `p2 + t d2` (`s, t ∈ [0, 1]`):
/// returns `(s, t)`. Handles zero-length and parallel segments (then one of
/// the minimising pairs is returned).
pub fn segment_segment_params<T: Real>(
    p1: &Vector3<T>,
    d1: &Vector3<T>,
    p2: &Vector3<T>,
    d2: &Vector3<T>,
) -> (T, T) {
    let r = p1 - p2;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    let tiny = tiny_sq::<T>();
    if a <= tiny && e <= tiny {
        return (T::zero(), T::zero());
    }
    if a <= tiny {
        return (T::zero(), clamp01(f / e));
    }
    let c = d1.dot(&r);
    if e <= tiny {
        return (clamp01(-c / a), T::zero());
    }
    let b = d1.dot(d2);
    // a e − b² = |d1 × d2|² ≥ 0; relative test for (near-)parallel segments.
    let denom = a * e - b * b;
    let mut s = if denom > T::default_epsilon() * a * e {
        clamp01((b * f - c * e) / denom)
    } else {
        T::zero()
    };
    // Best t for this s, then re-clamp s if t left [0, 1].
    let mut t = (b * s + f) / e;
    if t < T::zero() {
        t = T::zero();
        s = clamp01(-c / a);
    } else if t > T::one() {
        t = T::one();
        s = clamp01((b - c) / a);
    }
    (s, t)
}

/// Segment query by exact minimisation: `param(a, d)` returns the parameter
/// of the minimiser for a non-degenerate segment; the point query there gives
/// the result.
fn segment_by_parameter<T: Real>(
    a: &Vector3<T>,
    b: &Vector3<T>,
    param: impl Fn(&Vector3<T>, &Vector3<T>) -> T,
    point: impl Fn(&Vector3<T>) -> PointQuery<T>,
) -> SegmentQuery<T> {
    let d = b - a;
    let t = if d.norm_squared() <= tiny_sq() {
        T::zero()
    } else {
        clamp01(param(a, &d))
    };
    let on_segment = a + d * t;
    let q = point(&on_segment);
    SegmentQuery {
        distance: q.distance,
        on_obstacle: q.surface,
        on_segment,
        t,
        normal: q.normal,
    }
}

// ---------------------------------------------------------------- sphere

impl<T: Real> Sphere<T> {
    /// Centre, m.
    pub fn centre(&self) -> &Vector3<T> {
        &self.centre
    }
    /// Radius, m.
    pub fn radius(&self) -> T {
        self.radius
    }
    /// Point query (exact). At the centre the normal is +z.
    pub fn point_query(&self, p: &Vector3<T>) -> PointQuery<T> {
        ball_point_query(&self.centre, self.radius, p, &Vector3::z())
    }
    /// Segment query (exact: the segment point nearest the centre).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> SegmentQuery<T> {
        let d = b - a;
        let t = segment_param(a, &d, &self.centre);
        let on_segment = a + d * t;
        let fallback = if d.norm_squared() > tiny_sq() {
            any_perpendicular(&d.normalize())
        } else {
            Vector3::z()
        };
        let q = ball_point_query(&self.centre, self.radius, &on_segment, &fallback);
        SegmentQuery {
            distance: q.distance,
            on_obstacle: q.surface,
            on_segment,
            t,
            normal: q.normal,
        }
    }
}

/// Point query of the ball (`c`, `r`); `fallback` is the unit normal used when
/// `p` is at the centre.
#[inline]
fn ball_point_query<T: Real>(
    c: &Vector3<T>,
    r: T,
    p: &Vector3<T>,
    fallback: &Vector3<T>,
) -> PointQuery<T> {
    let v = p - c;
    let n2 = v.norm_squared();
    let (normal, n) = if n2 > tiny_sq() {
        let n = n2.sqrt();
        (v / n, n)
    } else {
        (*fallback, T::zero())
    };
    PointQuery {
        distance: n - r,
        surface: c + normal * r,
        normal,
    }
}

// ---------------------------------------------------------------- capsule

impl<T: Real> Capsule<T> {
    /// A capsule from parts already known to be valid (finite, radius ≥ 0).
    pub(crate) fn new_unchecked(a: Vector3<T>, b: Vector3<T>, radius: T) -> Self {
        Self { a, b, radius }
    }
    /// First endpoint of the axis segment, m.
    pub fn a(&self) -> &Vector3<T> {
        &self.a
    }
    /// Second endpoint of the axis segment, m.
    pub fn b(&self) -> &Vector3<T> {
        &self.b
    }
    /// Radius, m.
    pub fn radius(&self) -> T {
        self.radius
    }
    fn fallback_normal(&self) -> Vector3<T> {
        let d = self.b - self.a;
        if d.norm_squared() > tiny_sq() {
            any_perpendicular(&d.normalize())
        } else {
            Vector3::z()
        }
    }
    /// Point query (exact). On the axis the normal is perpendicular to it.
    pub fn point_query(&self, p: &Vector3<T>) -> PointQuery<T> {
        let d = self.b - self.a;
        let s = segment_param(&self.a, &d, p);
        let c = self.a + d * s;
        ball_point_query(&c, self.radius, p, &self.fallback_normal())
    }
    /// Segment query (exact: segment–segment closest points). When the segment
    /// crosses the axis the normal is perpendicular to both (or to the axis).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> SegmentQuery<T> {
        let d1 = self.b - self.a;
        let d2 = b - a;
        let (s, t) = segment_segment_params(&self.a, &d1, a, &d2);
        let on_axis = self.a + d1 * s;
        let on_segment = a + d2 * t;
        let mut fallback = d1.cross(&d2);
        let f2 = fallback.norm_squared();
        fallback = if f2 > tiny_sq() {
            fallback / f2.sqrt()
        } else {
            self.fallback_normal()
        };
        let q = ball_point_query(&on_axis, self.radius, &on_segment, &fallback);
        SegmentQuery {
            distance: q.distance,
            on_obstacle: q.surface,
            on_segment,
            t,
            normal: q.normal,
        }
    }
}

// ---------------------------------------------------------------- half-space

impl<T: Real> HalfSpace<T> {
    /// A half-space from parts known to be valid (unit normal, finite offset).
    pub(crate) fn new_unchecked(normal: Vector3<T>, offset: T) -> Self {
        Self { normal, offset }
    }
    /// Unit normal, pointing out of the solid.
    pub fn normal(&self) -> &Vector3<T> {
        &self.normal
    }
    /// Signed distance of the boundary plane from the frame's origin along the
    /// normal, m (the plane is `normal · x = offset`).
    pub fn offset(&self) -> T {
        self.offset
    }
    /// Point query (exact): `distance = n·p − offset`, the surface point is the
    /// foot of the perpendicular, the normal is always `n`.
    pub fn point_query(&self, p: &Vector3<T>) -> PointQuery<T> {
        let distance = self.normal.dot(p) - self.offset;
        PointQuery {
            distance,
            surface: p - self.normal * distance,
            normal: self.normal,
        }
    }
    /// Segment query (exact): the signed distance is linear along the segment,
    /// so its minimum is at the lower end; a segment parallel to the plane
    /// reports its midpoint (every point is equally deep).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> SegmentQuery<T> {
        let da = self.normal.dot(a);
        let db = self.normal.dot(b);
        let t = if da < db {
            T::zero()
        } else if db < da {
            T::one()
        } else {
            T::lit(0.5)
        };
        let on_segment = a + (b - a) * t;
        let q = self.point_query(&on_segment);
        SegmentQuery {
            distance: q.distance,
            on_obstacle: q.surface,
            on_segment,
            t,
            normal: q.normal,
        }
    }
}

// ---------------------------------------------------------------- cylinder

impl<T: Real> Cylinder<T> {
    /// Centre (midpoint of the axis), m.
    pub fn centre(&self) -> &Vector3<T> {
        &self.centre
    }
    /// Unit axis.
    pub fn axis(&self) -> &Vector3<T> {
        &self.axis
    }
    /// Radius, m.
    pub fn radius(&self) -> T {
        self.radius
    }
    /// Half of the height, m (the caps are at `centre ± half_height · axis`).
    pub fn half_height(&self) -> T {
        self.half_height
    }
    /// Point query (exact). On the axis, the radial direction is an arbitrary
    /// perpendicular of the axis; at the centre of a cylinder whose caps are
    /// nearer than its side, the normal is `+axis`.
    pub fn point_query(&self, p: &Vector3<T>) -> PointQuery<T> {
        let u = self.axis;
        let v = p - self.centre;
        let z = v.dot(&u);
        let w = v - u * z;
        let w2 = w.norm_squared();
        let (e, rho) = if w2 > tiny_sq() {
            let rho = w2.sqrt();
            (w / rho, rho)
        } else {
            (any_perpendicular(&u), T::zero())
        };
        let sz = if z < T::zero() { -T::one() } else { T::one() };
        let dr = rho - self.radius;
        let dz = z.abs() - self.half_height;
        let zero = T::zero();
        if dr > zero && dz > zero {
            let d2 = dr * dr + dz * dz;
            if d2 > tiny_sq() {
                // Nearest the rim circle.
                let dist = d2.sqrt();
                return PointQuery {
                    distance: dist,
                    surface: self.centre + u * (sz * self.half_height) + e * self.radius,
                    normal: (e * dr + u * (sz * dz)) / dist,
                };
            }
        }
        if dr >= dz {
            // Side: outside radially within the caps' span, or inside nearer the side.
            PointQuery {
                distance: dr,
                surface: self.centre + u * z + e * self.radius,
                normal: e,
            }
        } else {
            // Cap.
            PointQuery {
                distance: dz,
                surface: self.centre + u * (sz * self.half_height) + w,
                normal: u * sz,
            }
        }
    }
    /// Segment query by exact piecewise minimisation (error bound: module docs).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> SegmentQuery<T> {
        segment_by_parameter(
            a,
            b,
            |a, d| {
                segment_cylinder_parameter(
                    &self.centre,
                    &self.axis,
                    self.radius,
                    self.half_height,
                    a,
                    d,
                )
            },
            |p| self.point_query(p),
        )
    }
}

// ---------------------------------------------------------------- box

impl<T: Real> Cuboid<T> {
    /// Centre, m.
    pub fn centre(&self) -> &Vector3<T> {
        &self.centre
    }
    /// Rotation: columns are the box axes.
    pub fn rotation(&self) -> &Matrix3<T> {
        &self.rot
    }
    /// Half extents along the box axes, m.
    pub fn half_extents(&self) -> &Vector3<T> {
        &self.half_extents
    }
    /// Point query (exact). Inside, the nearest face wins (ties: lowest axis
    /// index); at the centre of a cube that is the +x face.
    pub fn point_query(&self, p: &Vector3<T>) -> PointQuery<T> {
        let local = self.rot.tr_mul(&(p - self.centre));
        let h = &self.half_extents;
        // Component-wise without indexing (no bounds-check panic paths).
        let clamp = |x: T, e: T| {
            if x > e {
                e
            } else if x < -e {
                -e
            } else {
                x
            }
        };
        let clamped = Vector3::new(
            clamp(local.x, h.x),
            clamp(local.y, h.y),
            clamp(local.z, h.z),
        );
        let outside = clamped != local;
        let diff = local - clamped;
        let d2 = diff.norm_squared();
        if outside && d2 > tiny_sq() {
            let dist = d2.sqrt();
            PointQuery {
                distance: dist,
                surface: self.centre + self.rot * clamped,
                normal: self.rot * (diff / dist),
            }
        } else {
            // Inside or on the surface: the face with the largest (least
            // negative) gap; ties go to the lower axis.
            let sign = |x: T| if x < T::zero() { -T::one() } else { T::one() };
            let (gx, gy, gz) = (
                local.x.abs() - h.x,
                local.y.abs() - h.y,
                local.z.abs() - h.z,
            );
            let mut surf = local;
            let (gap, face) = if gx >= gy && gx >= gz {
                surf.x = h.x * sign(local.x);
                (gx, Vector3::x() * sign(local.x))
            } else if gy >= gz {
                surf.y = h.y * sign(local.y);
                (gy, Vector3::y() * sign(local.y))
            } else {
                surf.z = h.z * sign(local.z);
                (gz, Vector3::z() * sign(local.z))
            };
            PointQuery {
                distance: gap,
                surface: self.centre + self.rot * surf,
                normal: self.rot * face,
            }
        }
    }
    /// Segment query by exact piecewise minimisation (error bound: module docs).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> SegmentQuery<T> {
        segment_by_parameter(
            a,
            b,
            |a, d| segment_box_parameter(&self.centre, &self.rot, &self.half_extents, a, d),
            |p| self.point_query(p),
        )
    }
}

// ---------------------------------------------------------------- shape

impl<T: Real> Shape<T> {
    /// A ball of `radius` > 0 (m) about `centre` (m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf input, [`Error::OutOfRange`] for
    /// `radius ≤ 0`.
    pub fn sphere(centre: Vector3<T>, radius: T) -> Result<Self, Error> {
        check_vec(&centre, "sphere centre")?;
        check_positive(radius, "sphere radius")?;
        Ok(Shape::Sphere(Sphere { centre, radius }))
    }

    /// A finite cylinder about `centre` (m) along `axis` (any non-zero length;
    /// normalised here), spanning `centre ± half_height · axis`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf input; [`Error::OutOfRange`] for a
    /// zero axis, `radius ≤ 0` or `half_height ≤ 0`.
    pub fn cylinder(
        centre: Vector3<T>,
        axis: Vector3<T>,
        radius: T,
        half_height: T,
    ) -> Result<Self, Error> {
        check_vec(&centre, "cylinder centre")?;
        check_vec(&axis, "cylinder axis")?;
        check_positive(radius, "cylinder radius")?;
        check_positive(half_height, "cylinder half height")?;
        let n2 = axis.norm_squared();
        if !n2.finite() {
            return Err(Error::NonFinite("cylinder axis"));
        }
        if n2 <= tiny_sq() {
            return Err(Error::OutOfRange("cylinder axis (zero)"));
        }
        Ok(Shape::Cylinder(Cylinder {
            centre,
            axis: axis / n2.sqrt(),
            radius,
            half_height,
        }))
    }

    /// The paper's cylinder: centred at `centre` (m) with its axis along the
    /// frame's z, spanning `z ± height/2`, of `radius` (m).
    ///
    /// Interpretation: the paper gives a position, a radius and a height, not
    /// which point the position is; we read it as the centre of the solid
    /// (MATLAB's `collisionCylinder` convention: the pose is at the centre and
    /// the cylinder extends `±Length/2` along its z), not the base of the cylinder.
    pub fn cylinder_z(centre: Vector3<T>, radius: T, height: T) -> Result<Self, Error> {
        if !height.finite() {
            return Err(Error::NonFinite("cylinder height"));
        }
        Self::cylinder(centre, Vector3::z(), radius, height * T::lit(0.5))
    }

    /// An oriented box about `centre` (m) whose axes are the columns of `rot`
    /// (orthonormal, det +1 to within 1e-6 for f64, 1e-4 for f32), with
    /// `half_extents` > 0 (m) along them.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf; [`Error::OutOfRange`] for a
    /// non-rotation `rot` or a half extent ≤ 0.
    pub fn cuboid(
        centre: Vector3<T>,
        rot: Matrix3<T>,
        half_extents: Vector3<T>,
    ) -> Result<Self, Error> {
        check_vec(&centre, "box centre")?;
        if !rot.iter().all(|x| x.finite()) {
            return Err(Error::NonFinite("box rotation"));
        }
        check_vec(&half_extents, "box half extents")?;
        for e in half_extents.iter() {
            check_positive(*e, "box half extent")?;
        }
        let tol = max(T::lit(1e-6), T::default_epsilon() * T::lit(1000.0));
        let err = (rot.tr_mul(&rot) - Matrix3::identity()).amax();
        if err > tol || rot.determinant() <= T::zero() {
            return Err(Error::OutOfRange("box rotation (not orthonormal, det +1)"));
        }
        Ok(Shape::Cuboid(Cuboid {
            centre,
            rot,
            half_extents,
        }))
    }

    /// An axis-aligned box about `centre` with `half_extents` (m).
    pub fn aabb(centre: Vector3<T>, half_extents: Vector3<T>) -> Result<Self, Error> {
        Self::cuboid(centre, Matrix3::identity(), half_extents)
    }

    /// A capsule of `radius` > 0 (m) about the segment `a`–`b` (m; `a = b`
    /// gives a ball).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf; [`Error::OutOfRange`] for `radius ≤ 0`.
    pub fn capsule(a: Vector3<T>, b: Vector3<T>, radius: T) -> Result<Self, Error> {
        check_vec(&a, "capsule endpoint")?;
        check_vec(&b, "capsule endpoint")?;
        check_positive(radius, "capsule radius")?;
        if !(b - a).norm_squared().finite() {
            return Err(Error::NonFinite("capsule length"));
        }
        Ok(Shape::Capsule(Capsule { a, b, radius }))
    }

    /// A half-space: the solid `{x : n·x ≤ offset}`, `n = normal / |normal|`
    /// the outward unit normal (any non-zero length; normalised here) and
    /// `offset` (m) the signed distance of the boundary plane from the origin
    /// along `n`. The mounting table at z = 0 is `half_space(+z, 0)`.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for NaN/inf input; [`Error::OutOfRange`] for a
    /// zero normal.
    pub fn half_space(normal: Vector3<T>, offset: T) -> Result<Self, Error> {
        check_vec(&normal, "half-space normal")?;
        if !offset.finite() {
            return Err(Error::NonFinite("half-space offset"));
        }
        let n2 = normal.norm_squared();
        if !n2.finite() {
            return Err(Error::NonFinite("half-space normal"));
        }
        if n2 <= tiny_sq() {
            return Err(Error::OutOfRange("half-space normal (zero)"));
        }
        Ok(Shape::HalfSpace(HalfSpace {
            normal: normal / n2.sqrt(),
            offset,
        }))
    }

    /// The half-space whose boundary plane passes through `point` (m), solid
    /// on the side opposite `normal` (any non-zero length).
    ///
    /// # Errors
    /// As [`Shape::half_space`].
    pub fn half_space_through(point: Vector3<T>, normal: Vector3<T>) -> Result<Self, Error> {
        check_vec(&point, "half-space point")?;
        check_vec(&normal, "half-space normal")?;
        let n2 = normal.norm_squared();
        if !n2.finite() {
            return Err(Error::NonFinite("half-space normal"));
        }
        if n2 <= tiny_sq() {
            return Err(Error::OutOfRange("half-space normal (zero)"));
        }
        let n = normal / n2.sqrt();
        Self::half_space(n, n.dot(&point))
    }

    /// `true` for shapes without a bounding ball (the half-space).
    pub fn is_unbounded(&self) -> bool {
        matches!(self, Shape::HalfSpace(_))
    }

    /// The shape's reference centre, m (sphere/cylinder/box centre, capsule
    /// axis midpoint; for a half-space the point of its plane nearest the
    /// origin).
    pub fn centre(&self) -> Vector3<T> {
        match self {
            Shape::Sphere(s) => s.centre,
            Shape::Cylinder(c) => c.centre,
            Shape::Cuboid(b) => b.centre,
            Shape::Capsule(c) => (c.a + c.b) * T::lit(0.5),
            Shape::HalfSpace(h) => h.normal * h.offset,
        }
    }

    /// Radius of the smallest ball about [`Shape::centre`] containing the
    /// shape, m; `+∞` for a half-space (broad phases must then use the exact,
    /// cheap signed distance: see [`Shape::is_unbounded`]).
    pub fn bounding_radius(&self) -> T {
        match self {
            Shape::Sphere(s) => s.radius,
            Shape::Cylinder(c) => (c.radius * c.radius + c.half_height * c.half_height).sqrt(),
            Shape::Cuboid(b) => b.half_extents.norm(),
            Shape::Capsule(c) => (c.b - c.a).norm() * T::lit(0.5) + c.radius,
            Shape::HalfSpace(_) => T::lit(f64::INFINITY),
        }
    }

    /// The same shape moved by `delta` (m). Not validated (internal use).
    fn shifted(&self, delta: &Vector3<T>) -> Self {
        let mut s = *self;
        match &mut s {
            Shape::Sphere(x) => x.centre += delta,
            Shape::Cylinder(x) => x.centre += delta,
            Shape::Cuboid(x) => x.centre += delta,
            Shape::Capsule(x) => {
                x.a += delta;
                x.b += delta;
            }
            Shape::HalfSpace(x) => x.offset += x.normal.dot(delta),
        }
        s
    }

    /// Point query without input checks (for callers that validated `p`).
    #[inline]
    pub(crate) fn point_query_unchecked(&self, p: &Vector3<T>) -> PointQuery<T> {
        match self {
            Shape::Sphere(s) => s.point_query(p),
            Shape::Cylinder(c) => c.point_query(p),
            Shape::Cuboid(b) => b.point_query(p),
            Shape::Capsule(c) => c.point_query(p),
            Shape::HalfSpace(h) => h.point_query(p),
        }
    }

    /// Segment query without input checks (for callers that validated `a`, `b`).
    #[inline]
    pub(crate) fn segment_query_unchecked(
        &self,
        a: &Vector3<T>,
        b: &Vector3<T>,
    ) -> SegmentQuery<T> {
        match self {
            Shape::Sphere(s) => s.segment_query(a, b),
            Shape::Cylinder(c) => c.segment_query(a, b),
            Shape::Cuboid(x) => x.segment_query(a, b),
            Shape::Capsule(c) => c.segment_query(a, b),
            Shape::HalfSpace(h) => h.segment_query(a, b),
        }
    }

    /// Signed distance, nearest surface point and normal for the point `p` (m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] when `p` is not finite; [`Error::NumericalFailure`]
    /// when the result overflows.
    pub fn point_query(&self, p: &Vector3<T>) -> Result<PointQuery<T>, Error> {
        check_vec(p, "query point")?;
        let q = self.point_query_unchecked(p);
        if q.distance.finite() && vec_finite(&q.surface) && vec_finite(&q.normal) {
            Ok(q)
        } else {
            Err(Error::NumericalFailure("point query"))
        }
    }

    /// Closest pair between the shape and the segment `a`–`b` (m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] when an endpoint is not finite;
    /// [`Error::NumericalFailure`] when the result overflows.
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> Result<SegmentQuery<T>, Error> {
        check_vec(a, "segment endpoint")?;
        check_vec(b, "segment endpoint")?;
        let q = self.segment_query_unchecked(a, b);
        if q.distance.finite() && vec_finite(&q.on_obstacle) && vec_finite(&q.normal) {
            Ok(q)
        } else {
            Err(Error::NumericalFailure("segment query"))
        }
    }
}

// ---------------------------------------------------------------- obstacle

impl<T: Real> Obstacle<T> {
    /// An obstacle of `shape` moving with linear `velocity` (m/s, common frame).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite velocity.
    pub fn new(shape: Shape<T>, velocity: Vector3<T>) -> Result<Self, Error> {
        check_vec(&velocity, "obstacle velocity")?;
        let bounding_radius = shape.bounding_radius();
        if !bounding_radius.finite() && !shape.is_unbounded() {
            return Err(Error::NonFinite("obstacle size"));
        }
        Ok(Self {
            shape,
            velocity,
            bounding_radius,
            exempt_capsules: 0,
        })
    }

    /// A static obstacle (zero velocity).
    pub fn fixed(shape: Shape<T>) -> Self {
        Self {
            bounding_radius: shape.bounding_radius(),
            shape,
            velocity: Vector3::zeros(),
            exempt_capsules: 0,
        }
    }

    /// The same obstacle with the arm capsules of bit mask `mask` exempt
    /// from it (bit `k`: capsule `k`; see the type's documentation).
    pub fn with_exempt_capsules(mut self, mask: u32) -> Self {
        self.exempt_capsules = mask;
        self
    }

    /// Bit mask of the arm capsules exempt from this obstacle.
    pub fn exempt_capsules(&self) -> u32 {
        self.exempt_capsules
    }

    /// `true` when arm capsule `capsule` ignores this obstacle.
    #[inline]
    pub fn exempts(&self, capsule: usize) -> bool {
        capsule < 32 && self.exempt_capsules & (1u32 << capsule) != 0
    }

    /// The shape.
    pub fn shape(&self) -> &Shape<T> {
        &self.shape
    }
    /// Linear velocity, m/s.
    pub fn velocity(&self) -> &Vector3<T> {
        &self.velocity
    }
    /// Radius of a ball about [`Shape::centre`] containing the shape, m.
    pub fn bounding_radius(&self) -> T {
        self.bounding_radius
    }

    /// Sets the linear velocity (m/s).
    ///
    /// # Errors
    /// [`Error::NonFinite`] (the obstacle is unchanged).
    pub fn set_velocity(&mut self, velocity: Vector3<T>) -> Result<(), Error> {
        check_vec(&velocity, "obstacle velocity")?;
        self.velocity = velocity;
        Ok(())
    }

    /// Moves the obstacle by `delta` (m).
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `delta` or result (the obstacle
    /// is then unchanged).
    pub fn translate(&mut self, delta: &Vector3<T>) -> Result<(), Error> {
        check_vec(delta, "obstacle translation")?;
        let moved = self.shape.shifted(delta);
        check_vec(&moved.centre(), "obstacle position")?;
        if let Shape::Capsule(c) = &moved {
            check_vec(&c.a, "obstacle position")?;
            check_vec(&c.b, "obstacle position")?;
        }
        self.shape = moved;
        Ok(())
    }

    /// The obstacle after `dt` seconds of motion at its velocity.
    ///
    /// # Errors
    /// [`Error::NonFinite`] for a non-finite `dt` or result.
    pub fn advanced(&self, dt: T) -> Result<Self, Error> {
        if !dt.finite() {
            return Err(Error::NonFinite("time step"));
        }
        let mut o = *self;
        o.translate(&(self.velocity * dt))?;
        Ok(o)
    }

    /// Point query against the obstacle's shape (see [`Shape::point_query`]).
    pub fn point_query(&self, p: &Vector3<T>) -> Result<PointQuery<T>, Error> {
        self.shape.point_query(p)
    }

    /// Segment query against the obstacle's shape (see [`Shape::segment_query`]).
    pub fn segment_query(&self, a: &Vector3<T>, b: &Vector3<T>) -> Result<SegmentQuery<T>, Error> {
        self.shape.segment_query(a, b)
    }
}
