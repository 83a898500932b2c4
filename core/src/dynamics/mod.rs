//! Rigid-body dynamics from the URDF's inertials: inverse dynamics (RNEA), the joint-space
//! mass matrix (CRBA), forward dynamics (ABA) and their analytic derivatives.
//!
//! # Model
//! One rigid body per controlled joint (the state's joints, in the state's order): the joint's
//! child link and every link below it through fixed or held joints, their `<inertial>`s summed
//! in the joint's frame. Links fixed to the root do not move and carry no dynamics. Gravity is
//! `(0, 0, -9.81)` m/s^2 in the world ([`Dynamics::with_gravity`]); the root link stands at the
//! robot's base pose. A joint that mimics a controlled joint couples two bodies to one
//! coordinate: refused ([`DynamicsError::MimicDriven`]); hold it or control it instead.
//!
//! # Conventions (those of Pinocchio, so results compare one to one)
//! `q`, `v`, `a` are joint positions, velocities and accelerations, `tau` joint torques (forces
//! for prismatic joints), each indexed like the state. Inverse dynamics
//! `tau = M(q) a + C(q, v) v + g(q)`; forward dynamics `a = M(q)^-1 (tau - C(q, v) v - g(q))`.
//! Spatial quantities are expressed in each body's own frame, linear part first
//! ([`spatial`]).
//!
//! # Algorithms (Featherstone, "Rigid Body Dynamics Algorithms", 2008)
//! With `X_i` body `i`'s placement in its parent `p`, `S_i` its motion subspace:
//! * RNEA: `v_i = X_i^-1 v_p + S_i qd_i`, `a_i = X_i^-1 a_p + S_i qdd_i + v_i x S_i qd_i`
//!   (`a_root = -g`, so gravity enters as an acceleration of the root),
//!   `f_i = I_i a_i + v_i x* I_i v_i`; backwards `tau_i = S_i . F_i`, `F_p += X_i F_i`.
//! * CRBA: in world axes, where composite inertias are sums, `Yc_p += Yc_i`, and
//!   `M_ik = J_k . Yc_i J_i` for `k` above or at `i` (`J` the world axes' motion subspaces).
//! * ABA: articulated inertias `IA` and bias forces `pA` backwards
//!   (`U = IA S`, `D = S . U`, `u = tau - S . pA`, `Ia = IA - U U^T / D`,
//!   `pa = pA + Ia c + U u / D`), then `qdd = (u - U . (X^-1 a_p + c)) / D` forwards.
//! * Derivatives of RNEA ([`Dynamics::rnea_derivatives`]): in world axes, where turning joint
//!   `k` moves its subtree rigidly about its axis; one forward and one backward pass give
//!   per-body vectors, and each entry of `dtau/dq`, `dtau/dv` is two dot products
//!   (derived in `derivatives.rs`; Carpentier & Mansard, RSS 2018, reach the same cost
//!   another way). `d tau / d a = M`.
//! * Derivatives of ABA ([`Dynamics::aba_derivatives`]): `a = FD(q, v, tau)` satisfies
//!   `RNEA(q, v, a) = tau`, so `da/dq = -M^-1 dRNEA/dq`, `da/dv = -M^-1 dRNEA/dv`,
//!   `da/dtau = M^-1`, all at `(q, v, a)`; `M^-1` from a Cholesky factor of the CRBA's `M`.
//!
//! Nothing on these paths allocates: every buffer is sized when the dynamics are built.

mod algorithms;
mod derivatives;
mod model;
pub mod spatial;

use std::sync::Arc;

use nalgebra::{DMatrix, DVector, Matrix6, Vector3, Vector6};

use crate::robot::Robot;
use model::Body;
use spatial::{Force, Motion, Placement};

/// Standard gravity, m/s^2 (Pinocchio's default too).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// What stops the dynamics of a robot being built or evaluated.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    #[error(
        "link '{link}' has no <inertial>: the dynamics need the mass of every link a controlled \
         joint moves ('{link}' is moved by joint '{joint}'; an <inertial> with its mass, origin and inertia)"
    )]
    MissingInertial { link: String, joint: String },
    #[error("link '{link}': {what}")]
    BadInertial { link: String, what: String },
    #[error("the links joint '{joint}' moves have no mass: its acceleration under a torque is undefined")]
    Massless { joint: String },
    #[error(
        "joint '{joint}' mimics the controlled joint '{master}': dynamics of coupled joints are not \
         supported; control '{joint}' as well or hold '{master}'"
    )]
    MimicDriven { joint: String, master: String },
    #[error("{what} has {got} values, the robot controls {expected} joints ({names})")]
    Length { what: &'static str, got: usize, expected: usize, names: String },
    #[error("{what}[{index}] (joint '{joint}') is not finite ({value})")]
    NonFinite { what: &'static str, index: usize, joint: String, value: f64 },
    #[error("joint '{joint}': <dynamics damping=\"{value}\"> must be finite and >= 0")]
    BadDamping { joint: String, value: f64 },
    #[error("joint '{joint}': <dynamics friction=\"{value}\"> must be finite and >= 0")]
    BadFriction { joint: String, value: f64 },
    #[error("the friction's smoothing speed must be positive, got {speed}")]
    BadFrictionSpeed { speed: f64 },
    #[error(
        "the mass matrix is singular at this state (joint '{joint}': pivot {pivot:e}): a body's \
         inertia about its joint axis is zero"
    )]
    Singular { joint: String, pivot: f64 },
}

/// The derivatives of inverse dynamics at `(q, v, a)`, `n x n`, rows and columns in state order.
pub struct RneaDerivatives<'a> {
    pub dtau_dq: &'a DMatrix<f64>,
    pub dtau_dv: &'a DMatrix<f64>,
}

/// The derivatives of forward dynamics at `(q, v, tau)`, rows and columns in state order.
pub struct AbaDerivatives<'a> {
    /// `a = FD(q, v, tau)`.
    pub ddq: &'a DVector<f64>,
    pub ddq_dq: &'a DMatrix<f64>,
    pub ddq_dv: &'a DMatrix<f64>,
    /// `d a / d tau = M^-1`.
    pub minv: &'a DMatrix<f64>,
}

/// The dynamics of a robot, with every buffer its algorithms need.
#[derive(Debug, Clone)]
pub struct Dynamics {
    robot: Arc<Robot>,
    bodies: Vec<Body>,
    /// `-g` in the root link's axes: the root's fictitious acceleration.
    root_acceleration: Motion,
    /// `g` in world axes.
    gravity_world: Vector3<f64>,
    // Per body, in body order: the last evaluation's kinematics and forces.
    placements: Vec<Placement>,
    /// Joint velocities `qd_b`, in body order.
    speeds: Vec<f64>,
    velocities: Vec<Motion>,
    accelerations: Vec<Motion>,
    momenta: Vec<Force>,
    forces: Vec<Force>,
    // ABA's per-body terms.
    articulated: Vec<Matrix6<f64>>,
    bias: Vec<Force>,
    coriolis: Vec<Motion>,
    inertia_axis: Vec<Vector6<f64>>,
    pivot: Vec<f64>,
    reduced_torque: Vec<f64>,
    // The derivative passes' world-frame terms.
    world: Vec<derivatives::WorldTerms>,
    // Results, in state order.
    tau: DVector<f64>,
    ddq: DVector<f64>,
    mass: DMatrix<f64>,
    cholesky: DMatrix<f64>,
    minv: DMatrix<f64>,
    dtau_dq: DMatrix<f64>,
    dtau_dv: DMatrix<f64>,
    ddq_dq: DMatrix<f64>,
    ddq_dv: DMatrix<f64>,
}

impl Dynamics {
    /// Builds the bodies of `robot`'s controlled joints from its inertials (checked: see
    /// [`DynamicsError`]).
    pub fn new(robot: Arc<Robot>) -> Result<Self, DynamicsError> {
        let bodies = model::build_bodies(&robot)?;
        let (n, b) = (robot.dof(), bodies.len());
        debug_assert_eq!(n, b, "one body per controlled joint");
        let square = || DMatrix::zeros(n, n);
        let mut dynamics = Dynamics {
            root_acceleration: Motion::ZERO,
            placements: vec![Placement::IDENTITY; b],
            speeds: vec![0.0; b],
            velocities: vec![Motion::ZERO; b],
            accelerations: vec![Motion::ZERO; b],
            momenta: vec![Force::ZERO; b],
            forces: vec![Force::ZERO; b],
            articulated: vec![Matrix6::zeros(); b],
            bias: vec![Force::ZERO; b],
            coriolis: vec![Motion::ZERO; b],
            inertia_axis: vec![Vector6::zeros(); b],
            pivot: vec![0.0; b],
            reduced_torque: vec![0.0; b],
            world: vec![derivatives::WorldTerms::default(); b],
            gravity_world: Vector3::zeros(),
            tau: DVector::zeros(n),
            ddq: DVector::zeros(n),
            mass: square(),
            cholesky: square(),
            minv: square(),
            dtau_dq: square(),
            dtau_dv: square(),
            ddq_dq: square(),
            ddq_dv: square(),
            robot,
            bodies,
        };
        dynamics.set_gravity(Vector3::new(0.0, 0.0, -STANDARD_GRAVITY));
        Ok(dynamics)
    }

    /// The same dynamics with the URDF's joint damping (`<dynamics damping>`): a torque
    /// `-d qd` at each joint, so `tau = M a + C v + g + D v` (`d tau/d v` gains `D`).
    pub fn with_joint_damping(mut self) -> Result<Self, DynamicsError> {
        let joints = self.robot.model().joints();
        for body in &mut self.bodies {
            let (damping, _) = joints[body.joint].damping_and_friction();
            if !(damping.is_finite() && damping >= 0.0) {
                return Err(DynamicsError::BadDamping { joint: joints[body.joint].name().into(), value: damping });
            }
            body.damping = damping;
        }
        Ok(self)
    }

    /// The same dynamics with the URDF's Coulomb friction (`<dynamics friction>`), smoothed so
    /// that it has derivatives: a torque `-f tanh(qd / speed)` at each joint (within ~1 % of
    /// `-f sign(qd)` beyond `2.6 speed`; `d tau / d v` gains `f / speed (1 - tanh^2)`). At rest
    /// it is zero: a smooth model cannot hold a joint still against a torque below `f`.
    pub fn with_joint_friction(mut self, speed: f64) -> Result<Self, DynamicsError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(DynamicsError::BadFrictionSpeed { speed });
        }
        let joints = self.robot.model().joints();
        for body in &mut self.bodies {
            let (_, friction) = joints[body.joint].damping_and_friction();
            if !(friction.is_finite() && friction >= 0.0) {
                return Err(DynamicsError::BadFriction { joint: joints[body.joint].name().into(), value: friction });
            }
            (body.friction, body.friction_speed) = (friction, speed);
        }
        Ok(self)
    }

    /// The same dynamics under gravity `g` (world axes, m/s^2).
    pub fn with_gravity(mut self, g: Vector3<f64>) -> Self {
        self.set_gravity(g);
        self
    }

    fn set_gravity(&mut self, g: Vector3<f64>) {
        self.gravity_world = g;
        let in_root = self.robot.base_pose().rotation.inverse() * g;
        self.root_acceleration = Motion::new(-in_root, Vector3::zeros());
    }

    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// Number of joints: the length of `q`, `v`, `a` and `tau`.
    pub fn dof(&self) -> usize {
        self.bodies.len()
    }

    /// The URDF's effort limits of the state's joints (`inf` where it gives none).
    pub fn effort_limits(&self) -> Vec<f64> {
        let joints = self.robot.model().joints();
        self.robot.controlled_joints().iter().map(|&j| joints[j].effort_limit()).collect()
    }

    /// Inverse dynamics: the torques `tau = M a + C v + g` that give accelerations `a`.
    pub fn rnea(&mut self, q: &[f64], v: &[f64], a: &[f64]) -> Result<&DVector<f64>, DynamicsError> {
        self.check("q", q)?;
        self.check("v", v)?;
        self.check("a", a)?;
        self.run_rnea(q, v, a);
        Ok(&self.tau)
    }

    /// The torques that hold the robot still against gravity at `q`: `g(q)`.
    pub fn gravity_torques(&mut self, q: &[f64]) -> Result<&DVector<f64>, DynamicsError> {
        self.check("q", q)?;
        self.run_rnea_without_motion(q);
        Ok(&self.tau)
    }

    /// The joint-space mass matrix `M(q)` (symmetric, both triangles filled).
    pub fn mass_matrix(&mut self, q: &[f64]) -> Result<&DMatrix<f64>, DynamicsError> {
        self.check("q", q)?;
        self.run_crba(q);
        Ok(&self.mass)
    }

    /// Forward dynamics: the accelerations `a = M^-1 (tau - C v - g)` that torques `tau` give.
    pub fn aba(&mut self, q: &[f64], v: &[f64], tau: &[f64]) -> Result<&DVector<f64>, DynamicsError> {
        self.check("q", q)?;
        self.check("v", v)?;
        self.check("tau", tau)?;
        self.run_aba(q, v, tau)?;
        Ok(&self.ddq)
    }

    /// `d tau / d q` and `d tau / d v` of [`Dynamics::rnea`] at `(q, v, a)` (analytic; `d tau /
    /// d a` is [`Dynamics::mass_matrix`]).
    pub fn rnea_derivatives(&mut self, q: &[f64], v: &[f64], a: &[f64]) -> Result<RneaDerivatives<'_>, DynamicsError> {
        self.check("q", q)?;
        self.check("v", v)?;
        self.check("a", a)?;
        self.place(q);
        self.run_rnea_derivatives(v, a, false);
        Ok(RneaDerivatives { dtau_dq: &self.dtau_dq, dtau_dv: &self.dtau_dv })
    }

    /// Forward dynamics and its derivatives at `(q, v, tau)` (analytic).
    pub fn aba_derivatives(&mut self, q: &[f64], v: &[f64], tau: &[f64]) -> Result<AbaDerivatives<'_>, DynamicsError> {
        self.check("q", q)?;
        self.check("v", v)?;
        self.check("tau", tau)?;
        self.run_aba(q, v, tau)?;
        self.run_aba_derivatives(v)?;
        Ok(AbaDerivatives { ddq: &self.ddq, ddq_dq: &self.ddq_dq, ddq_dv: &self.ddq_dv, minv: &self.minv })
    }

    /// [`Dynamics::aba_derivatives`] at `(q, v, tau)` given `ddq`, the accelerations an earlier
    /// [`Dynamics::aba`] at that same `(q, v, tau)` gave (a rollout's, reused by its
    /// derivatives): the articulated-body pass is skipped. A `ddq` that is not `FD(q, v, tau)`
    /// gives the derivatives at another point.
    pub fn aba_derivatives_from(
        &mut self,
        q: &[f64],
        v: &[f64],
        ddq: &[f64],
    ) -> Result<AbaDerivatives<'_>, DynamicsError> {
        self.check("q", q)?;
        self.check("v", v)?;
        self.check("ddq", ddq)?;
        self.place(q);
        self.ddq.copy_from_slice(ddq);
        self.run_aba_derivatives(v)?;
        Ok(AbaDerivatives { ddq: &self.ddq, ddq_dq: &self.ddq_dq, ddq_dv: &self.ddq_dv, minv: &self.minv })
    }

    /// `x` has one finite value per joint.
    fn check(&self, what: &'static str, x: &[f64]) -> Result<(), DynamicsError> {
        let names = || self.robot.controlled_joint_names();
        if x.len() != self.dof() {
            return Err(DynamicsError::Length { what, got: x.len(), expected: self.dof(), names: names().join(", ") });
        }
        match x.iter().position(|v| !v.is_finite()) {
            Some(index) => {
                Err(DynamicsError::NonFinite { what, index, joint: names()[index].to_string(), value: x[index] })
            }
            None => Ok(()),
        }
    }

    fn joint_name(&self, body: usize) -> String {
        self.robot.model().joints()[self.bodies[body].joint].name().to_string()
    }
}
