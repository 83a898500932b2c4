//! Forward kinematics and geometric Jacobians for registered frames.
//!
//! Frames are registered once at set-up ([`Kinematics::add_frame`]); [`Kinematics::update`]
//! then runs one forward pass over the tree, in topological order, visiting only the joints
//! that some registered frame depends on, and caches every frame's pose. Jacobians are filled
//! into caller-owned `6 x n` buffers. Nothing on this path allocates.
//!
//! # Conventions
//! * World axes: the root link placed at the robot's base pose.
//! * Jacobian `J = [J_v; J_w]` (linear rows first): for a point `p` rigidly attached to the
//!   frame, `dp/dt = J_v xdot`, and the frame's angular velocity is `w = J_w xdot`.
//!   Column `i` collects every joint driven by state entry `i` (a mimic joint adds its
//!   contribution times its multiplier):
//!   - revolute/continuous joint with world axis `a` through `o`: `J_v += m a x (p - o)`, `J_w += m a`;
//!   - prismatic joint with world axis `a`: `J_v += m a`.
//! * A frame `A` relative to a frame `B`: pose `T = T_B^-1 T_A`; Jacobian in `B`'s axes,
//!   `J_v = R_B^T (J_v^A(p) - J_v^B(p))`, `J_w = R_B^T (J_w^A - J_w^B)`, where `J^B(p)` is the
//!   Jacobian of `B`'s chain evaluated at the same point `p` (so `d/dt R_B^T (p - p_B)` is
//!   matched exactly). Joints the two chains share cancel and are skipped.

use std::sync::Arc;

use nalgebra::{Isometry3, Matrix6xX, Point3, Quaternion, Unit, UnitQuaternion, Vector3};

use crate::error::KinematicsError;
use crate::robot::{JointDrive, JointKind, Robot};

/// Handle of a registered frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameId(usize);

impl FrameId {
    pub fn index(self) -> usize {
        self.0
    }
}

/// A frame to compute: a link, a fixed offset on it, and optionally a frame it is expressed in.
#[derive(Debug, Clone, PartialEq)]
pub struct FrameRequest {
    pub link: String,
    /// Pose of the frame in the link frame.
    pub offset: Isometry3<f64>,
    /// `(link, offset)` of the frame this one is expressed in; `None` for world.
    pub base: Option<(String, Isometry3<f64>)>,
}

impl FrameRequest {
    /// The link's own frame, in world coordinates.
    pub fn link(name: impl Into<String>) -> Self {
        FrameRequest { link: name.into(), offset: Isometry3::identity(), base: None }
    }
    /// A frame at a fixed pose in the link frame.
    pub fn with_offset(mut self, offset: Isometry3<f64>) -> Self {
        self.offset = offset;
        self
    }
    /// Expresses the frame (pose and Jacobian) in the frame `offset` on `link`.
    pub fn relative_to(mut self, link: impl Into<String>, offset: Isometry3<f64>) -> Self {
        self.base = Some((link.into(), offset));
        self
    }
    /// A readable name: `link`, with `@base` when relative.
    pub fn label(&self) -> String {
        match &self.base {
            Some((b, _)) => format!("{}@{}", self.link, b),
            None => self.link.clone(),
        }
    }
}

/// How a joint moves its child, specialised at set-up: most URDF axes are a signed
/// coordinate axis, whose rotation composes with a sparse quaternion product.
#[derive(Debug, Clone, Copy)]
enum Motion {
    Fixed,
    /// Rotation about `sign * e_axis`.
    RevoluteAbout {
        axis: usize,
        sign: f64,
    },
    Revolute {
        axis: Unit<Vector3<f64>>,
    },
    Prismatic {
        axis: Unit<Vector3<f64>>,
    },
}

/// One joint of the forward pass with everything it needs in one place.
#[derive(Debug, Clone, Copy)]
struct JointStep {
    joint: usize,
    parent_link: usize,
    child_link: usize,
    origin_translation: Vector3<f64>,
    /// `None` when the origin has no rotation (saves a quaternion product).
    origin_rotation: Option<UnitQuaternion<f64>>,
    motion: Motion,
    drive: JointDrive,
}

impl JointStep {
    fn new(robot: &Robot, j: usize) -> Self {
        let joint = &robot.model().joints()[j];
        let axis = *joint.axis();
        let basis = (0..3).find(|&k| (axis[k].abs() - 1.0).abs() < 1e-15);
        let motion = match (joint.kind(), basis) {
            (JointKind::Fixed, _) => Motion::Fixed,
            (JointKind::Prismatic, _) => Motion::Prismatic { axis },
            (_, Some(k)) => Motion::RevoluteAbout { axis: k, sign: axis[k].signum() },
            (_, None) => Motion::Revolute { axis },
        };
        let rotation = joint.origin().rotation;
        JointStep {
            joint: j,
            parent_link: joint.parent_link(),
            child_link: joint.child_link(),
            origin_translation: joint.origin().translation.vector,
            origin_rotation: (rotation != UnitQuaternion::identity()).then_some(rotation),
            motion,
            drive: robot.drives()[j],
        }
    }
}

/// `r * (c + s e_k)`: `r` composed with a rotation about basis axis `k` given by the half-angle
/// cosine `c` and sine `s`. Expands `w' = w c - s v_k`, `v' = c v + s (w e_k + v x e_k)`.
#[inline]
fn rotate_about_basis(r: &UnitQuaternion<f64>, k: usize, c: f64, s: f64) -> UnitQuaternion<f64> {
    let (w, x, y, z) = (r.w, r.i, r.j, r.k);
    let q = match k {
        0 => Quaternion::new(w * c - x * s, x * c + w * s, y * c + z * s, z * c - y * s),
        1 => Quaternion::new(w * c - y * s, x * c - z * s, y * c + w * s, z * c + x * s),
        _ => Quaternion::new(w * c - z * s, x * c + y * s, y * c - x * s, z * c + w * s),
    };
    UnitQuaternion::new_unchecked(q)
}

/// Column `k` of `r`'s rotation matrix: the image of basis axis `e_k`.
#[inline]
fn basis_column(r: &UnitQuaternion<f64>, k: usize) -> Vector3<f64> {
    let (w, x, y, z) = (r.w, r.i, r.j, r.k);
    match k {
        0 => Vector3::new(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)),
        1 => Vector3::new(2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x)),
        _ => Vector3::new(2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y)),
    }
}

/// A joint contributing to a frame's Jacobian.
#[derive(Debug, Clone, Copy)]
struct ChainJoint {
    joint: usize,
    column: usize,
    multiplier: f64,
    prismatic: bool,
}

#[derive(Debug, Clone)]
struct Frame {
    request: FrameRequest,
    link: usize,
    /// The request's offset, `None` when it is the identity (most frames: saves a product).
    offset: Option<Isometry3<f64>>,
    /// Driven joints from the root to `link` not shared with the base chain.
    chain: Vec<ChainJoint>,
    base: Option<BaseFrame>,
}

#[derive(Debug, Clone)]
struct BaseFrame {
    link: usize,
    offset: Isometry3<f64>,
    chain: Vec<ChainJoint>,
}

/// Forward kinematics cache for a set of registered frames.
#[derive(Debug, Clone)]
pub struct Kinematics {
    robot: Arc<Robot>,
    frames: Vec<Frame>,
    /// Joints the registered frames depend on, in topological order, ready to apply.
    joint_pass: Vec<JointStep>,
    link_world: Vec<Isometry3<f64>>,
    joint_axis_world: Vec<Vector3<f64>>,
    joint_origin_world: Vec<Vector3<f64>>,
    /// World pose of each frame (the frame itself, not relative).
    frame_world: Vec<Isometry3<f64>>,
    /// World pose of each frame's base (identity without one).
    base_world: Vec<Isometry3<f64>>,
    /// Pose returned by [`Kinematics::pose`]: relative to the base where there is one.
    frame_pose: Vec<Isometry3<f64>>,
    /// Jacobian of each frame at its origin, filled by [`Kinematics::update_jacobians`].
    frame_jacobians: Vec<Matrix6xX<f64>>,
    state: Vec<f64>,
}

impl Kinematics {
    /// Kinematics with no frames yet.
    pub fn new(robot: Arc<Robot>) -> Self {
        let n_links = robot.model().links().len();
        let n_joints = robot.model().joints().len();
        let dof = robot.dof();
        Kinematics {
            robot,
            frames: Vec::new(),
            joint_pass: Vec::new(),
            link_world: vec![Isometry3::identity(); n_links],
            joint_axis_world: vec![Vector3::zeros(); n_joints],
            joint_origin_world: vec![Vector3::zeros(); n_joints],
            frame_world: Vec::new(),
            base_world: Vec::new(),
            frame_pose: Vec::new(),
            frame_jacobians: Vec::new(),
            state: vec![0.0; dof],
        }
    }

    /// Kinematics with one frame per link, in the URDF's link order (`FrameId(i)` is link `i`).
    pub fn with_all_links(robot: Arc<Robot>) -> Self {
        let names: Vec<String> = robot.model().links().iter().map(|l| l.name().to_string()).collect();
        let mut kin = Kinematics::new(robot);
        for name in names {
            kin.add_frame(FrameRequest::link(name)).expect("every link name is a valid frame");
        }
        kin
    }

    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// Number of state entries (columns of every Jacobian).
    pub fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// Registers a frame (set-up; allocates). The same request twice gives the same id.
    /// The new frame's pose is valid after the next [`Kinematics::update`].
    pub fn add_frame(&mut self, request: FrameRequest) -> Result<FrameId, KinematicsError> {
        if let Some(i) = self.frames.iter().position(|f| f.request == request) {
            return Ok(FrameId(i));
        }
        let finite = |iso: &Isometry3<f64>| iso.to_homogeneous().iter().all(|v| v.is_finite());
        if !finite(&request.offset) || request.base.as_ref().is_some_and(|(_, o)| !finite(o)) {
            return Err(KinematicsError::NonFiniteOffset { name: request.label() });
        }
        let link = self.find_link(&request.link)?;
        let mut chain = self.chain_to(link);
        let base = match &request.base {
            None => None,
            Some((name, offset)) => {
                let base_link = self.find_link(name)?;
                let mut base_chain = self.chain_to(base_link);
                let shared = chain.iter().zip(&base_chain).take_while(|(a, b)| a.joint == b.joint).count();
                chain.drain(..shared);
                base_chain.drain(..shared);
                Some(BaseFrame { link: base_link, offset: *offset, chain: base_chain })
            }
        };
        let offset = (request.offset != Isometry3::identity()).then_some(request.offset);
        self.frames.push(Frame { request, link, offset, chain, base });
        self.frame_world.push(Isometry3::identity());
        self.base_world.push(Isometry3::identity());
        self.frame_pose.push(Isometry3::identity());
        self.frame_jacobians.push(Matrix6xX::zeros(self.robot.dof()));
        self.joint_pass = self.joints_needed().into_iter().map(|j| JointStep::new(&self.robot, j)).collect();
        Ok(FrameId(self.frames.len() - 1))
    }

    /// Looks up a registered frame by its request's label (`link` or `link@base`).
    pub fn frame_id(&self, label: &str) -> Option<FrameId> {
        self.frames.iter().position(|f| f.request.label() == label).map(FrameId)
    }

    pub fn frame_request(&self, id: FrameId) -> &FrameRequest {
        &self.frames[id.0].request
    }

    /// Every registered frame, in registration order.
    pub fn frame_ids(&self) -> impl Iterator<Item = FrameId> + use<> {
        (0..self.frames.len()).map(FrameId)
    }

    pub fn frame_count(&self) -> usize {
        self.frames.len()
    }

    fn find_link(&self, name: &str) -> Result<usize, KinematicsError> {
        let model = self.robot.model();
        model.link_index(name).ok_or_else(|| {
            let mut names: Vec<&str> = model.links().iter().map(|l| l.name()).collect();
            if names.len() > 40 {
                names.truncate(40);
                names.push("...");
            }
            KinematicsError::UnknownFrame { name: name.into(), valid: names.join(", ") }
        })
    }

    /// Driven joints on the path root -> link, root first.
    fn chain_to(&self, link: usize) -> Vec<ChainJoint> {
        let model = self.robot.model();
        let mut chain = Vec::new();
        let mut current = link;
        while let Some(j) = model.links()[current].parent_joint() {
            let joint = &model.joints()[j];
            let drive = self.robot.drives()[j];
            if let (true, Some(column)) = (joint.kind().is_movable(), drive.column) {
                chain.push(ChainJoint {
                    joint: j,
                    column,
                    multiplier: drive.multiplier,
                    prismatic: joint.kind() == JointKind::Prismatic,
                });
            }
            current = joint.parent_link();
        }
        chain.reverse();
        chain
    }

    /// Every joint on a path from the root to a registered frame or base, topologically ordered.
    fn joints_needed(&self) -> Vec<usize> {
        let model = self.robot.model();
        let mut needed = vec![false; model.joints().len()];
        let links = self.frames.iter().flat_map(|f| std::iter::once(f.link).chain(f.base.as_ref().map(|b| b.link)));
        for link in links {
            let mut current = link;
            while let Some(j) = model.links()[current].parent_joint() {
                if needed[j] {
                    break;
                }
                needed[j] = true;
                current = model.joints()[j].parent_link();
            }
        }
        model.topological_order().iter().copied().filter(|&j| needed[j]).collect()
    }

    /// Validates the state and runs the forward pass for every registered frame.
    pub fn update(&mut self, x: &[f64]) -> Result<(), KinematicsError> {
        if x.len() != self.dof() {
            return Err(KinematicsError::StateLength {
                got: x.len(),
                expected: self.dof(),
                names: self.robot.controlled_joint_names().join(", "),
            });
        }
        if let Some(index) = x.iter().position(|v| !v.is_finite()) {
            let joint = self.robot.controlled_joint_names()[index].to_string();
            return Err(KinematicsError::NonFiniteState { index, joint, value: x[index] });
        }
        self.state.copy_from_slice(x);
        self.forward_pass();
        Ok(())
    }

    /// The state of the last successful [`Kinematics::update`].
    pub fn state(&self) -> &[f64] {
        &self.state
    }

    fn forward_pass(&mut self) {
        self.link_world[self.robot.model().root_link()] = *self.robot.base_pose();
        for step in &self.joint_pass {
            let parent = &self.link_world[step.parent_link];
            let joint_translation = parent.translation.vector + parent.rotation * step.origin_translation;
            let joint_rotation = match &step.origin_rotation {
                Some(r) => parent.rotation * r,
                None => parent.rotation,
            };
            let q = step.drive.value(&self.state);
            let (axis_world, child) = match step.motion {
                Motion::Fixed => (Vector3::zeros(), Isometry3::from_parts(joint_translation.into(), joint_rotation)),
                Motion::RevoluteAbout { axis, sign } => {
                    let (s, c) = (0.5 * q).sin_cos();
                    let rotation = rotate_about_basis(&joint_rotation, axis, c, sign * s);
                    (
                        basis_column(&joint_rotation, axis) * sign,
                        Isometry3::from_parts(joint_translation.into(), rotation),
                    )
                }
                Motion::Revolute { axis } => {
                    let rotation = joint_rotation * UnitQuaternion::from_axis_angle(&axis, q);
                    (joint_rotation * axis.into_inner(), Isometry3::from_parts(joint_translation.into(), rotation))
                }
                Motion::Prismatic { axis } => {
                    let axis_world = joint_rotation * axis.into_inner();
                    let translation = joint_translation + axis_world * q;
                    (axis_world, Isometry3::from_parts(translation.into(), joint_rotation))
                }
            };
            self.joint_axis_world[step.joint] = axis_world;
            self.joint_origin_world[step.joint] = joint_translation;
            self.link_world[step.child_link] = child;
        }
        for (i, frame) in self.frames.iter().enumerate() {
            let link = &self.link_world[frame.link];
            let world = match &frame.offset {
                Some(offset) => link * offset,
                None => *link,
            };
            self.frame_world[i] = world;
            match &frame.base {
                None => self.frame_pose[i] = world,
                Some(base) => {
                    let base_world = self.link_world[base.link] * base.offset;
                    self.base_world[i] = base_world;
                    self.frame_pose[i] = base_world.inv_mul(&world);
                }
            }
        }
    }

    /// Fills the cached Jacobian of every registered frame (at its origin) for the state of
    /// the last [`Kinematics::update`]; read them with [`Kinematics::frame_jacobian`].
    pub fn update_jacobians(&mut self) {
        let mut cache = std::mem::take(&mut self.frame_jacobians);
        for (i, jacobian) in cache.iter_mut().enumerate() {
            self.jacobian(FrameId(i), jacobian);
        }
        self.frame_jacobians = cache;
    }

    /// The Jacobian cached by the last [`Kinematics::update_jacobians`].
    #[inline]
    pub fn frame_jacobian(&self, id: FrameId) -> &Matrix6xX<f64> {
        &self.frame_jacobians[id.0]
    }

    /// Pose of the frame: in world, or in its base frame for a relative request.
    #[inline]
    pub fn pose(&self, id: FrameId) -> &Isometry3<f64> {
        &self.frame_pose[id.0]
    }

    /// Pose of the frame in world, also for a relative request.
    #[inline]
    pub fn world_pose(&self, id: FrameId) -> &Isometry3<f64> {
        &self.frame_world[id.0]
    }

    /// Jacobian at the frame's origin.
    pub fn jacobian(&self, id: FrameId, out: &mut Matrix6xX<f64>) {
        let origin = self.frame_world[id.0].translation.vector;
        self.fill_jacobian(id, &origin, out);
    }

    /// Jacobian at a point given in the frame's own coordinates, rigidly attached to it.
    pub fn jacobian_at(&self, id: FrameId, point_in_frame: &Point3<f64>, out: &mut Matrix6xX<f64>) {
        let world = (self.frame_world[id.0] * point_in_frame).coords;
        self.fill_jacobian(id, &world, out);
    }

    /// Jacobian at a point given in world coordinates, rigidly attached to the frame
    /// (a collision witness point, say).
    pub fn jacobian_at_world_point(&self, id: FrameId, point_world: &Point3<f64>, out: &mut Matrix6xX<f64>) {
        self.fill_jacobian(id, &point_world.coords, out);
    }

    fn fill_jacobian(&self, id: FrameId, p: &Vector3<f64>, out: &mut Matrix6xX<f64>) {
        assert_eq!(out.ncols(), self.dof(), "Jacobian buffer must have one column per controlled joint");
        out.fill(0.0);
        let frame = &self.frames[id.0];
        self.accumulate(&frame.chain, p, 1.0, out);
        if let Some(base) = &frame.base {
            self.accumulate(&base.chain, p, -1.0, out);
            let r_t = self.base_world[id.0].rotation.inverse();
            for mut column in out.column_iter_mut() {
                let v = r_t * Vector3::new(column[0], column[1], column[2]);
                let w = r_t * Vector3::new(column[3], column[4], column[5]);
                column.fixed_rows_mut::<3>(0).copy_from(&v);
                column.fixed_rows_mut::<3>(3).copy_from(&w);
            }
        }
    }

    #[inline]
    fn accumulate(&self, chain: &[ChainJoint], p: &Vector3<f64>, sign: f64, out: &mut Matrix6xX<f64>) {
        for c in chain {
            let a = self.joint_axis_world[c.joint] * (sign * c.multiplier);
            let mut column = out.column_mut(c.column);
            if c.prismatic {
                column[0] += a.x;
                column[1] += a.y;
                column[2] += a.z;
            } else {
                let v = a.cross(&(p - self.joint_origin_world[c.joint]));
                column[0] += v.x;
                column[1] += v.y;
                column[2] += v.z;
                column[3] += a.x;
                column[4] += a.y;
                column[5] += a.z;
            }
        }
    }
}
