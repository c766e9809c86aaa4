//! Forward kinematics: the per-configuration data (Pinocchio's `Data`) of a [`Chain`].

use nalgebra::{Isometry3, Matrix3, Matrix6xX, Point3, Quaternion, UnitQuaternion, UnitVector3, Vector3};

#[cfg(doc)]
use crate::chain::joint_motion;
use crate::chain::{Chain, JointKind};
use crate::error::{FramesProblem, KinematicsError, Result};
use crate::trig::{half_angle_block, BLOCK};
use crate::vector::vectorized;

/// Whether `t` is exactly the identity (a D-H `before` or a URDF `after`).
#[inline(always)]
fn is_identity(t: &Isometry3<f64>) -> bool {
    let q = t.rotation.quaternion();
    t.translation.vector == Vector3::zeros() && q.i == 0.0 && q.j == 0.0 && q.k == 0.0
}

/// The image of z under a unit quaternion's rotation, from its entries (R's third column).
#[inline(always)]
fn z_of(r: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, x, y, z) = (r.w, r.i, r.j, r.k);
    Vector3::new(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y))
}

/// The rotation about unit `axis` by the angle whose half has sine `s` and cosine `c`
/// ([`joint_motion`]'s rotation).
#[inline(always)]
fn turn(axis: &UnitVector3<f64>, (s, c): (f64, f64)) -> UnitQuaternion<f64> {
    let a = axis.into_inner() * s;
    UnitQuaternion::new_unchecked(Quaternion::new(c, a.x, a.y, a.z))
}

/// `r` turned about its own z axis by the angle whose half has sine `s` and cosine `c`:
/// r · (c, 0, 0, s), the product with the three zero entries left out (each entry of the
/// full product has two non-zero terms, so this is the full product's value bit for bit) —
/// Pinocchio's `JointModelRZ`.
#[inline(always)]
fn turn_z(r: &UnitQuaternion<f64>, (s, c): (f64, f64)) -> UnitQuaternion<f64> {
    let (w, x, y, z) = (r.w, r.i, r.j, r.k);
    UnitQuaternion::new_unchecked(Quaternion::new(w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s))
}

/// The product `r · b` of two unit quaternions, with the products by `b`'s zero entries left
/// out: a URDF origin's `rpy` is most often a turn about one principal axis (the Panda's
/// are all about x) or none, and so is a revolute joint's turn about an x or y axis. Each
/// entry of the full product then has at most two non-zero terms, so this is its value bit
/// for bit (8 multiplications instead of 16).
#[inline(always)]
fn compose(r: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> UnitQuaternion<f64> {
    let (w, x, y, z) = (r.w, r.i, r.j, r.k);
    let (bw, bx, by, bz) = (b.w, b.i, b.j, b.k);
    let q = match (bx == 0.0, by == 0.0, bz == 0.0) {
        (true, true, true) => return *r,
        (false, true, true) => {
            Quaternion::new(w * bw - x * bx, x * bw + w * bx, y * bw + z * bx, z * bw - y * bx)
        }
        (true, false, true) => {
            Quaternion::new(w * bw - y * by, x * bw - z * by, y * bw + w * by, z * bw + x * by)
        }
        (true, true, false) => {
            Quaternion::new(w * bw - z * bz, x * bw + y * bz, y * bw - x * bz, z * bw + w * bz)
        }
        _ => return r * b,
    };
    UnitQuaternion::new_unchecked(q)
}

/// `r t` with the products by `t`'s zero entries left out: a URDF origin's `xyz` is most
/// often zero or along one axis (5 of the Panda's 7). With at most one non-zero entry each
/// component of the full product has at most one non-zero term, so this is its value (up
/// to the sign of a zero).
#[inline(always)]
fn turned(r: &Matrix3<f64>, t: &Vector3<f64>) -> Vector3<f64> {
    match (t.x == 0.0, t.y == 0.0, t.z == 0.0) {
        (true, true, true) => Vector3::zeros(),
        (false, true, true) => r.column(0) * t.x,
        (true, false, true) => r.column(1) * t.y,
        (true, true, false) => r.column(2) * t.z,
        _ => r * t,
    }
}

/// A joint axis in the base frame: the line through `point` along unit `direction`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// A point on the axis (the joint frame's origin), m, base frame.
    pub point: Point3<f64>,
    /// The axis direction, unit, base frame (+ is the joint's positive sense).
    pub direction: UnitVector3<f64>,
}

/// Everything that depends on q: every link frame's pose and every joint's axis, in the
/// base (world) frame. Made once per chain with [`Frames::new`] and refilled in place by
/// [`Frames::update`], which does not allocate; or built from a user's own forward
/// kinematics by [`Frames::from_parts`]. The fields are private so that the poses, their
/// rotation matrices and the axes always agree; read them through the accessors.
#[derive(Debug, Clone, PartialEq)]
pub struct Frames {
    /// The configuration these frames are for (rad or m per joint).
    q: Vec<f64>,
    /// Pose of link frames 0..=n in the world frame (`link_poses[0]` is the base).
    link_poses: Vec<Isometry3<f64>>,
    /// `link_rotations[k]` = `link_poses[k].rotation.to_rotation_matrix()`: what the
    /// outboard passes rotate tensors with, computed once with the poses.
    link_rotations: Vec<Matrix3<f64>>,
    /// Axis of joints 1..=n in the world frame (`axes[i-1]` is joint i's, z_{i-1} through o_{i-1} for D-H).
    axes: Vec<Axis>,
    /// Joint kinds, copied from the chain so that consumers need only `Frames`.
    kinds: Vec<JointKind>,
    /// Pose of the tool (end) frame in the world frame.
    tool_pose: Isometry3<f64>,
}

impl Frames {
    /// Frames from a user's own forward kinematics (all in the base frame): the configuration
    /// `q` (n values, rad or m), the poses of link frames 0..=n (`link_poses[0]` the base),
    /// each joint's axis (`axes[i-1]` for joint i: a point on it, m, and its unit direction,
    /// the joint's positive sense), the joint kinds and the tool frame's pose. Checks the
    /// lengths (n + 1 poses for n axes, kinds and values), that every number is finite and
    /// every direction unit to 1e-9; the rotation matrices the passes read are computed here.
    ///
    /// ```
    /// use faultline_kinematics::{Axis, Frames, JointKind};
    /// use nalgebra::{Isometry3, Point3, Vector3};
    /// // one revolute joint about the base z axis, its link frame 1 m out along x
    /// let axes = vec![Axis { point: Point3::origin(), direction: Vector3::z_axis() }];
    /// let poses = vec![Isometry3::identity(), Isometry3::translation(1.0, 0.0, 0.0)];
    /// let frames = Frames::from_parts(vec![0.0], poses, axes, vec![JointKind::Revolute], Isometry3::translation(1.0, 0.0, 0.0)).unwrap();
    /// assert_eq!(frames.dof(), 1);
    /// assert!(Frames::from_parts(vec![0.0], vec![Isometry3::identity()], vec![], vec![], Isometry3::identity()).is_err());
    /// ```
    pub fn from_parts(
        q: Vec<f64>,
        link_poses: Vec<Isometry3<f64>>,
        axes: Vec<Axis>,
        kinds: Vec<JointKind>,
        tool_pose: Isometry3<f64>,
    ) -> Result<Frames> {
        let n = axes.len();
        for got in [q.len(), kinds.len(), link_poses.len().wrapping_sub(1)] {
            if got != n {
                return Err(KinematicsError::WrongLength { expected: n, got });
            }
        }
        let finite_pose = |p: &Isometry3<f64>| {
            p.translation.vector.iter().chain(p.rotation.coords.iter()).all(|v| v.is_finite())
        };
        if let Some(link) = link_poses.iter().position(|p| !finite_pose(p)) {
            return Err(KinematicsError::InvalidFrames { problem: FramesProblem::LinkPose { link } });
        }
        if !finite_pose(&tool_pose) {
            return Err(KinematicsError::InvalidFrames { problem: FramesProblem::ToolPose });
        }
        for (i, (axis, &value)) in axes.iter().zip(&q).enumerate() {
            let joint = i + 1;
            let finite = axis.point.iter().chain(axis.direction.iter()).all(|v| v.is_finite());
            if !finite || !value.is_finite() {
                return Err(KinematicsError::InvalidFrames { problem: FramesProblem::NotFinite { joint } });
            }
            let norm = axis.direction.norm();
            if (norm - 1.0).abs() > 1e-9 {
                return Err(KinematicsError::InvalidFrames {
                    problem: FramesProblem::NotUnit { joint, norm },
                });
            }
        }
        let link_rotations =
            link_poses.iter().map(|p| p.rotation.to_rotation_matrix().into_inner()).collect();
        Ok(Frames { q, link_poses, link_rotations, axes, kinds, tool_pose })
    }

    /// The configuration these frames are for (rad or m per joint, joint i at `[i-1]`).
    #[inline]
    pub fn q(&self) -> &[f64] {
        &self.q
    }

    /// Pose of link frames 0..=n in the base frame (`[0]` is the base, link k at `[k]`).
    #[inline]
    pub fn link_poses(&self) -> &[Isometry3<f64>] {
        &self.link_poses
    }

    /// The rotation matrix of each link pose (`[k]` for link k), base frame.
    #[inline]
    pub fn link_rotations(&self) -> &[Matrix3<f64>] {
        &self.link_rotations
    }

    /// Axis of each joint in the base frame, joint i's at `[i-1]` (z_{i-1} through o_{i-1} for D-H).
    #[inline]
    pub fn axes(&self) -> &[Axis] {
        &self.axes
    }

    /// Joint kinds, joint i's at `[i-1]`.
    #[inline]
    pub fn kinds(&self) -> &[JointKind] {
        &self.kinds
    }

    /// Pose of the tool (end) frame in the base frame.
    #[inline]
    pub fn tool_pose(&self) -> &Isometry3<f64> {
        &self.tool_pose
    }

    /// Allocates frames for `chain`, filled for q = 0.
    pub fn new(chain: &Chain) -> Self {
        let n = chain.dof();
        let mut f = Frames {
            q: vec![0.0; n],
            link_poses: vec![Isometry3::identity(); n + 1],
            link_rotations: vec![Matrix3::identity(); n + 1],
            axes: vec![Axis { point: Point3::origin(), direction: Vector3::z_axis() }; n],
            kinds: chain.joints.iter().map(|j| j.kind).collect(),
            tool_pose: Isometry3::identity(),
        };
        f.fill(chain);
        f
    }

    /// Forward kinematics at q, allocating a new value; see [`Frames::update`] for the loop form.
    pub fn at(chain: &Chain, q: &[f64]) -> Result<Self> {
        chain.check_q(q)?;
        let mut f = Frames::new(chain);
        f.q.copy_from_slice(q);
        f.fill(chain);
        Ok(f)
    }

    /// Recomputes every frame for q in place (no allocation), for `chain` (joint kinds
    /// included); checks length and finiteness.
    pub fn update(&mut self, chain: &Chain, q: &[f64]) -> Result<()> {
        chain.check_q(q)?;
        let n = chain.dof();
        if self.q.len() != n
            || self.axes.len() != n
            || self.kinds.len() != n
            || self.link_poses.len() != n + 1
            || self.link_rotations.len() != n + 1
        {
            return Err(KinematicsError::WrongLength { expected: n, got: self.q.len() });
        }
        self.q.copy_from_slice(q);
        self.fill(chain);
        Ok(())
    }

    /// Every frame for `self.q`, compiled for the CPU's widest vector instructions.
    fn fill(&mut self, chain: &Chain) {
        vectorized(
            #[inline(always)]
            || self.fill_frames(chain),
        )
    }

    #[inline(always)]
    fn fill_frames(&mut self, chain: &Chain) {
        let mut t = chain.base;
        let mut r = t.rotation.to_rotation_matrix().into_inner();
        self.link_poses[0] = t;
        self.link_rotations[0] = r;
        // one zip over the joints and every per-joint output (their lengths were checked
        // by `update`, or set by `new`): no bounds check per access
        let outputs = self
            .kinds
            .iter_mut()
            .zip(self.axes.iter_mut())
            .zip(self.q.iter())
            .zip(self.link_poses[1..].iter_mut().zip(self.link_rotations[1..].iter_mut()));
        // the half-angle sines and cosines of the joint turns, eight joints at a time
        let mut half = ([0.0; BLOCK], [1.0; BLOCK]);
        for (index, (j, (((kind, axis_out), &qi), (pose, rotation)))) in
            chain.joints.iter().zip(outputs).enumerate()
        {
            if index % BLOCK == 0 {
                half = half_angle_block(&self.q, index);
            }
            let half_turn = (half.0[index % BLOCK], half.1[index % BLOCK]);
            *kind = j.kind;
            // D-H joints have `before = I`, URDF joints `after = I`: skip the identity
            // products; `before`'s translation is turned by the previous link's matrix
            // (15 flops, against 30 for a quaternion)
            let joint_frame = if is_identity(&j.before) {
                t
            } else {
                let p = t.translation.vector + turned(&r, &j.before.translation.vector);
                Isometry3::from_parts(p.into(), compose(&t.rotation, &j.before.rotation))
            };
            let axis = j.axis.into_inner();
            let z_axis = axis == Vector3::z();
            let direction = if z_axis { z_of(&joint_frame.rotation) } else { joint_frame.rotation * axis };
            *axis_out = Axis {
                point: Point3::from(joint_frame.translation.vector),
                direction: UnitVector3::new_unchecked(direction),
            };
            // the joint's motion, without multiplying by its zero translation or unit rotation
            t = joint_frame;
            match j.kind {
                JointKind::Revolute if z_axis => t.rotation = turn_z(&t.rotation, half_turn),
                JointKind::Revolute => t.rotation = compose(&t.rotation, &turn(&j.axis, half_turn)),
                JointKind::Prismatic => t.translation.vector += direction * qi,
            }
            if !is_identity(&j.after) {
                t *= j.after;
            }
            r = t.rotation.to_rotation_matrix().into_inner();
            *pose = t;
            *rotation = r;
        }
        // t · tool, its two products with the tool's zero entries left out
        let tool = &chain.tool;
        self.tool_pose = Isometry3::from_parts(
            (t.translation.vector + turned(&r, &tool.translation.vector)).into(),
            compose(&t.rotation, &tool.rotation),
        );
    }

    /// Number of joints n.
    pub fn dof(&self) -> usize {
        self.axes.len()
    }

    /// The world position of a point given in link frame `link` (0..=n);
    /// [`KinematicsError::LinkOutOfRange`] for a link beyond n.
    pub fn point_in_world(&self, link: usize, point: &Point3<f64>) -> Result<Point3<f64>> {
        match self.link_poses.get(link) {
            Some(pose) => Ok(pose * point),
            None => Err(KinematicsError::LinkOutOfRange { link, n: self.dof() }),
        }
    }

    /// Fills `jacobian` (6 × n, linear rows first, world axes) with the geometric
    /// Jacobian of a point rigidly attached to link `link` (0..=n), given in world
    /// coordinates: column j is `[z × (p − o); z]` for a revolute joint j ≤ link,
    /// `[z; 0]` for a prismatic one, and zero for j > link. Does not allocate.
    pub fn jacobian_into(
        &self,
        link: usize,
        world_point: &Point3<f64>,
        jacobian: &mut Matrix6xX<f64>,
    ) -> Result<()> {
        let n = self.dof();
        if link > n {
            return Err(KinematicsError::LinkOutOfRange { link, n });
        }
        if jacobian.ncols() != n {
            return Err(KinematicsError::WrongLength { expected: n, got: jacobian.ncols() });
        }
        // column-major storage: column j is entries 6j..6j+6; each written once, in a zip
        // over the joints (no bounds checks)
        let columns = jacobian.as_mut_slice().chunks_exact_mut(6);
        vectorized(
            #[inline(always)]
            || {
                for (j, (col, (ax, kind))) in columns.zip(self.axes.iter().zip(&self.kinds)).enumerate() {
                    let z = ax.direction.into_inner();
                    let entries = if j >= link {
                        [0.0; 6]
                    } else {
                        match kind {
                            JointKind::Revolute => {
                                let lin = z.cross(&(world_point - ax.point));
                                [lin.x, lin.y, lin.z, z.x, z.y, z.z]
                            }
                            JointKind::Prismatic => [z.x, z.y, z.z, 0.0, 0.0, 0.0],
                        }
                    };
                    col.copy_from_slice(&entries);
                }
            },
        );
        Ok(())
    }

    /// The geometric Jacobian (6 × n) of the tool frame's origin, allocating.
    pub fn tool_jacobian(&self) -> Matrix6xX<f64> {
        let mut jac = Matrix6xX::zeros(self.dof());
        let p = Point3::from(self.tool_pose.translation.vector);
        self.jacobian_into(self.dof(), &p, &mut jac)
            .expect("tool link n is in range and the matrix has n columns");
        jac
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// `compose` skips only products by zero, so for a turn about a principal axis (and
        /// for no turn, and for any other) it equals nalgebra's full product bit for bit.
        #[test]
        fn compose_equals_the_full_product(
            r in (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
            angle in -7.0..7.0f64,
            axis in 0usize..5,
        ) {
            let r = UnitQuaternion::from_quaternion(Quaternion::new(r.0 + 1.5, r.1, r.2, r.3));
            let b = match axis {
                0 => UnitQuaternion::from_axis_angle(&Vector3::x_axis(), angle),
                1 => UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angle),
                2 => UnitQuaternion::from_axis_angle(&Vector3::z_axis(), angle),
                3 => UnitQuaternion::identity(),
                _ => UnitQuaternion::from_euler_angles(angle, 0.5 * angle, 0.3),
            };
            let (fast, full) = (compose(&r, &b), r * b);
            prop_assert_eq!(fast.coords, full.coords);
        }

        /// `turned` skips only products by zero: equal to the full product (`==`, which
        /// does not tell −0 from 0) for every pattern of zero entries.
        #[test]
        fn turned_equals_the_full_product(
            angles in (-7.0..7.0f64, -7.0..7.0f64, -7.0..7.0f64),
            t in (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64),
            zeros in 0usize..8,
        ) {
            let r = UnitQuaternion::from_euler_angles(angles.0, angles.1, angles.2).to_rotation_matrix().into_inner();
            let keep = |bit: usize, v: f64| if zeros >> bit & 1 == 1 { 0.0 } else { v };
            let t = Vector3::new(keep(0, t.0), keep(1, t.1), keep(2, t.2));
            prop_assert_eq!(turned(&r, &t), r * t);
        }
    }
}
