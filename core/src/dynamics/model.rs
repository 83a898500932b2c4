//! The robot as rigid bodies for the dynamics: one body per controlled joint, carrying every
//! link that joint moves rigidly (links below it through fixed joints and held joints), its
//! inertia summed in the joint's frame, and its place in the parent body.

use nalgebra::{Matrix3, SymmetricEigen, Vector3};

use super::DynamicsError;
use super::spatial::{Motion, Placement, SpatialInertia};
use crate::robot::{Inertial, JointKind, Robot};

/// One controlled joint and the rigid body it moves.
#[derive(Debug, Clone)]
pub(crate) struct Body {
    /// The parent body (the nearest controlled joint above); `None` when fixed to the root.
    pub parent: Option<usize>,
    /// This joint's entry in the state vector.
    pub column: usize,
    /// Index of the joint in the robot model.
    pub joint: usize,
    /// The joint's frame in the parent body's frame at zero joint value.
    pub tree: Placement,
    /// Unit axis in the joint's frame.
    pub axis: Vector3<f64>,
    pub revolute: bool,
    /// The joint's motion subspace `S`: `(0, axis)` for revolute, `(axis, 0)` for prismatic.
    pub subspace: Motion,
    /// Everything this joint moves rigidly, in its frame.
    pub inertia: SpatialInertia,
    /// The same as a 6x6 matrix (ABA starts from it).
    pub inertia_matrix: nalgebra::Matrix6<f64>,
    /// Viscous damping `d` (torque `-d qd`); 0 unless [`super::Dynamics::with_joint_damping`].
    pub damping: f64,
    /// Coulomb friction `f` smoothed over `friction_speed` `s` (torque `-f tanh(qd / s)`); 0
    /// unless [`super::Dynamics::with_joint_friction`].
    pub friction: f64,
    pub friction_speed: f64,
    /// Bodies `b..subtree_end` are this body and its descendants (bodies in depth-first order).
    pub subtree_end: usize,
}

impl Body {
    /// The torque the joint's damping and friction take at speed `qd` (`d qd + f tanh(qd / s)`,
    /// which the motor must supply on top of the rigid bodies' own).
    #[inline]
    pub fn passive_torque(&self, qd: f64) -> f64 {
        // Most models have no friction: no tanh on the hot path for them.
        match self.friction == 0.0 {
            true => self.damping * qd,
            false => self.damping * qd + self.friction * (qd / self.friction_speed).tanh(),
        }
    }

    /// Its derivative in `qd`: `d + f / s (1 - tanh^2(qd / s))`.
    #[inline]
    pub fn passive_slope(&self, qd: f64) -> f64 {
        if self.friction == 0.0 {
            return self.damping;
        }
        let t = (qd / self.friction_speed).tanh();
        self.damping + self.friction / self.friction_speed * (1.0 - t * t)
    }

    /// The joint's frame in the parent body's frame at joint value `q`: `tree * exp(S q)`.
    #[inline]
    pub fn placement(&self, q: f64) -> Placement {
        if self.revolute {
            let rotation = nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(self.axis), q);
            Placement { rotation: self.tree.rotation * rotation.matrix(), translation: self.tree.translation }
        } else {
            Placement {
                rotation: self.tree.rotation,
                translation: self.tree.translation + self.tree.rotation * (self.axis * q),
            }
        }
    }
}

/// Relative tolerance of the physical-consistency checks of an inertia tensor.
const INERTIA_TOLERANCE: f64 = 1e-9;

/// The bodies of `robot`'s controlled joints in depth-first order, with `order[column] = body`.
pub(crate) fn build_bodies(robot: &Robot) -> Result<Vec<Body>, DynamicsError> {
    let model = robot.model();
    let (links, joints) = (model.links(), model.joints());
    // Each link's body (None: fixed to the root) and its placement in that body's frame.
    let mut link_body: Vec<Option<(Option<usize>, Placement)>> = vec![None; links.len()];
    link_body[model.root_link()] = Some((None, Placement::IDENTITY));
    let mut bodies: Vec<Body> = Vec::new();
    for &j in model.topological_order() {
        let joint = &joints[j];
        let Some((parent_body, in_parent)) = link_body[joint.parent_link()] else { continue };
        let origin = in_parent.compose(&Placement::from_isometry(joint.origin()));
        let drive = robot.drives()[j];
        let controlled = joint.kind().is_movable() && drive.column.is_some();
        if controlled && !robot.controlled_joints().contains(&j) {
            let master = joint.mimic().map_or("?", |m| joints[m.master].name());
            return Err(DynamicsError::MimicDriven { joint: joint.name().into(), master: master.into() });
        }
        if controlled {
            let revolute = joint.kind() != JointKind::Prismatic;
            let axis = joint.axis().into_inner();
            let subspace =
                if revolute { Motion::new(Vector3::zeros(), axis) } else { Motion::new(axis, Vector3::zeros()) };
            link_body[joint.child_link()] = Some((Some(bodies.len()), Placement::IDENTITY));
            bodies.push(Body {
                parent: parent_body,
                column: drive.column.unwrap_or_default(),
                joint: j,
                tree: origin,
                axis,
                revolute,
                subspace,
                inertia: SpatialInertia::ZERO,
                inertia_matrix: nalgebra::Matrix6::zeros(),
                damping: 0.0,
                friction: 0.0,
                friction_speed: 1.0,
                subtree_end: 0,
            });
            let child = &links[joint.child_link()];
            match child.inertial() {
                None => {
                    return Err(DynamicsError::MissingInertial {
                        link: child.name().into(),
                        joint: joint.name().into(),
                    });
                }
                // A sensor or flange fixed below may be a point mass; the link a joint moves
                // given a zero tensor with a mass is a URDF left unfinished.
                Some(i) if i.mass > 0.0 && i.inertia == Matrix3::zeros() => {
                    return Err(DynamicsError::BadInertial {
                        link: child.name().into(),
                        what: format!(
                            "<inertia> is zero for a mass of {} kg (moved by joint '{}'): give the link's rotational inertia",
                            i.mass,
                            joint.name()
                        ),
                    });
                }
                Some(_) => {}
            }
        } else {
            // Fixed, or held at its value: a rigid connection.
            let held = drive.value(&[]);
            let motion = match joint.kind() {
                JointKind::Fixed => Placement::IDENTITY,
                JointKind::Prismatic => {
                    Placement { rotation: Matrix3::identity(), translation: joint.axis().into_inner() * held }
                }
                JointKind::Revolute | JointKind::Continuous => Placement {
                    rotation: nalgebra::Rotation3::from_axis_angle(joint.axis(), held).into_inner(),
                    translation: Vector3::zeros(),
                },
            };
            link_body[joint.child_link()] = Some((parent_body, origin.compose(&motion)));
        }
    }
    for (l, link) in links.iter().enumerate() {
        let (Some((Some(b), placement)), Some(inertial)) = (link_body[l], link.inertial()) else { continue };
        let inertia =
            checked_inertia(inertial).map_err(|what| DynamicsError::BadInertial { link: link.name().into(), what })?;
        bodies[b].inertia = bodies[b].inertia + inertia.placed(&placement);
    }
    for body in &mut bodies {
        body.inertia_matrix = body.inertia.matrix();
        if body.inertia.mass <= 0.0 {
            return Err(DynamicsError::Massless { joint: joints[body.joint].name().into() });
        }
    }
    Ok(depth_first(bodies))
}

/// The inertial as a spatial inertia, if it is physical: finite, mass >= 0, a symmetric
/// tensor with eigenvalues >= 0 that satisfy the triangle inequalities (`l1 + l2 >= l3`:
/// a real mass distribution's principal moments do).
fn checked_inertia(inertial: &Inertial) -> Result<SpatialInertia, String> {
    let Inertial { mass, com, inertia } = *inertial;
    if !mass.is_finite() || mass < 0.0 {
        return Err(format!("<inertial> mass {mass} is not a finite non-negative number"));
    }
    if !com.iter().chain(inertia.iter()).all(|v| v.is_finite()) {
        return Err("<inertial> origin or inertia is not finite".into());
    }
    // The eigenvalues of the tensor scaled to entries of at most 1 (an iterative solver on
    // entries near f64::MAX would overflow), scaled back.
    let scale = inertia.abs().max().max(f64::MIN_POSITIVE);
    let mut moments: Vec<f64> = SymmetricEigen::new(inertia / scale).eigenvalues.iter().map(|m| m * scale).collect();
    moments.sort_by(f64::total_cmp);
    let tolerance = INERTIA_TOLERANCE * scale;
    let tensor = || {
        format!(
            "ixx {} iyy {} izz {} ixy {} ixz {} iyz {}",
            inertia[(0, 0)],
            inertia[(1, 1)],
            inertia[(2, 2)],
            inertia[(0, 1)],
            inertia[(0, 2)],
            inertia[(1, 2)]
        )
    };
    if moments[0] < -tolerance {
        return Err(format!(
            "<inertia> ({}) is not positive semi-definite (principal moment {:.3e})",
            tensor(),
            moments[0]
        ));
    }
    if moments[0] + moments[1] < moments[2] - tolerance {
        return Err(format!(
            "<inertia> ({}) is not a mass distribution's: principal moments {:.3e} + {:.3e} < {:.3e}",
            tensor(),
            moments[0],
            moments[1],
            moments[2]
        ));
    }
    Ok(SpatialInertia { mass, com, inertia_com: inertia })
}

/// The bodies renumbered depth first (children in their order), so that each body's subtree is
/// the contiguous range `b..subtree_end`; parents keep coming before children.
fn depth_first(bodies: Vec<Body>) -> Vec<Body> {
    let n = bodies.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut roots = Vec::new();
    for (b, body) in bodies.iter().enumerate() {
        match body.parent {
            Some(p) => children[p].push(b),
            None => roots.push(b),
        }
    }
    let mut order = Vec::with_capacity(n);
    let mut stack: Vec<usize> = roots.into_iter().rev().collect();
    while let Some(b) = stack.pop() {
        order.push(b);
        stack.extend(children[b].iter().rev());
    }
    let mut new_index = vec![0; n];
    for (i, &b) in order.iter().enumerate() {
        new_index[b] = i;
    }
    let mut sorted: Vec<Body> = order
        .iter()
        .map(|&b| {
            let mut body = bodies[b].clone();
            body.parent = body.parent.map(|p| new_index[p]);
            body
        })
        .collect();
    // In depth-first order a subtree is contiguous: it ends where its last child's does.
    for (b, body) in sorted.iter_mut().enumerate() {
        body.subtree_end = b + 1;
    }
    for b in (0..n).rev() {
        if let Some(p) = sorted[b].parent {
            sorted[p].subtree_end = sorted[p].subtree_end.max(sorted[b].subtree_end);
        }
    }
    sorted
}
