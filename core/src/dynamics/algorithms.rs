//! RNEA, CRBA and ABA over the bodies (the recursions of the module's doc), on checked inputs.

use super::derivatives::WorldInertia;
use super::spatial::{Force, Motion, Placement};
use super::{Dynamics, DynamicsError};

impl Dynamics {
    /// Every body's placement in its parent at `q`.
    pub(super) fn place(&mut self, q: &[f64]) {
        for (placement, body) in self.placements.iter_mut().zip(&self.bodies) {
            *placement = body.placement(q[body.column]);
        }
    }

    /// The parent's twist or acceleration in body `b`'s frame (`root` for a body on the root).
    #[inline]
    pub(super) fn parent_seen_from(&self, b: usize, of: &[Motion], root: Motion) -> Motion {
        let parent = self.bodies[b].parent.map_or(root, |p| of[p]);
        self.placements[b].inv_act_motion(&parent)
    }

    /// Forward: velocities, accelerations, each body's own force; backward: the forces each
    /// joint carries and the torques. Leaves `forces[b]` = the wrench through joint `b`.
    pub(super) fn run_rnea(&mut self, q: &[f64], v: &[f64], a: &[f64]) {
        self.place(q);
        for b in 0..self.bodies.len() {
            let body = &self.bodies[b];
            let (qd, qdd) = (v[body.column], a[body.column]);
            let joint_velocity = body.subspace * qd;
            let velocity = self.parent_seen_from(b, &self.velocities, Motion::ZERO) + joint_velocity;
            let acceleration = self.parent_seen_from(b, &self.accelerations, self.root_acceleration)
                + body.subspace * qdd
                + velocity.cross(&joint_velocity);
            let momentum = body.inertia.apply(&velocity);
            self.forces[b] = body.inertia.apply(&acceleration) + velocity.cross_force(&momentum);
            self.speeds[b] = qd;
            self.velocities[b] = velocity;
            self.accelerations[b] = acceleration;
            self.momenta[b] = momentum;
        }
        self.accumulate_forces();
    }

    /// RNEA at zero velocity and acceleration: the gravity torques.
    pub(super) fn run_rnea_without_motion(&mut self, q: &[f64]) {
        self.place(q);
        for b in 0..self.bodies.len() {
            let acceleration = self.parent_seen_from(b, &self.accelerations, self.root_acceleration);
            self.velocities[b] = Motion::ZERO;
            self.speeds[b] = 0.0;
            self.momenta[b] = Force::ZERO;
            self.accelerations[b] = acceleration;
            self.forces[b] = self.bodies[b].inertia.apply(&acceleration);
        }
        self.accumulate_forces();
    }

    /// Backward pass of RNEA: `tau_b = S_b . F_b`, `F_parent += X_b F_b`.
    fn accumulate_forces(&mut self) {
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            self.tau[body.column] = body.subspace.dot(&self.forces[b]) + body.passive_torque(self.speeds[b]);
            if let Some(p) = body.parent {
                let carried = self.placements[b].act_force(&self.forces[b]);
                self.forces[p] += carried;
            }
        }
    }

    /// The composite-rigid-body algorithm, in world axes: `M(q)`, both triangles. Composite
    /// inertias in one frame are plain sums (see `derivatives.rs`).
    pub(super) fn run_crba(&mut self, q: &[f64]) {
        self.place(q);
        let root = Placement::from_isometry(self.robot.base_pose());
        for b in 0..self.bodies.len() {
            let body = &self.bodies[b];
            let parent = body.parent.map_or(root, |p| self.world[p].placement);
            let placement = parent.compose(&self.placements[b]);
            let t = &mut self.world[b];
            t.axis = placement.act_motion(&body.subspace);
            t.inertia = WorldInertia::of(&body.inertia.placed(&placement));
            t.placement = placement;
        }
        for b in (0..self.bodies.len()).rev() {
            let t = &mut self.world[b];
            t.inertia_axis = t.inertia.apply(&t.axis);
            let inertia = t.inertia;
            if let Some(p) = self.bodies[b].parent {
                self.world[p].inertia.add(&inertia);
            }
        }
        self.fill_mass();
    }

    /// The articulated-body algorithm: `ddq = FD(q, v, tau)`.
    pub(super) fn run_aba(&mut self, q: &[f64], v: &[f64], tau: &[f64]) -> Result<(), DynamicsError> {
        self.place(q);
        for b in 0..self.bodies.len() {
            let body = &self.bodies[b];
            let joint_velocity = body.subspace * v[body.column];
            let velocity = self.parent_seen_from(b, &self.velocities, Motion::ZERO) + joint_velocity;
            self.coriolis[b] = velocity.cross(&joint_velocity);
            self.articulated[b] = body.inertia_matrix;
            let momentum = body.inertia.apply(&velocity);
            self.bias[b] = velocity.cross_force(&momentum);
            self.velocities[b] = velocity;
        }
        for b in (0..self.bodies.len()).rev() {
            let body = &self.bodies[b];
            let s = body.subspace.to_vector();
            let u_vec = self.articulated[b] * s;
            let pivot = s.dot(&u_vec);
            if pivot.is_nan() || pivot <= 0.0 {
                return Err(DynamicsError::Singular { joint: self.joint_name(b), pivot });
            }
            let u = tau[body.column] - body.passive_torque(v[body.column]) - body.subspace.dot(&self.bias[b]);
            self.inertia_axis[b] = u_vec;
            self.pivot[b] = pivot;
            self.reduced_torque[b] = u;
            if let Some(p) = body.parent {
                let reduced = self.articulated[b] - u_vec * u_vec.transpose() / pivot;
                let bias = self.bias[b].to_vector() + reduced * self.coriolis[b].to_vector() + u_vec * (u / pivot);
                let placement = &self.placements[b];
                self.articulated[p] += placement.act_articulated(&reduced);
                let carried = placement.act_force(&Force::from_vector(&bias));
                self.bias[p] += carried;
            }
        }
        for b in 0..self.bodies.len() {
            let body = &self.bodies[b];
            let acceleration = self.parent_seen_from(b, &self.accelerations, self.root_acceleration) + self.coriolis[b];
            let qdd = (self.reduced_torque[b] - self.inertia_axis[b].dot(&acceleration.to_vector())) / self.pivot[b];
            self.ddq[body.column] = qdd;
            self.accelerations[b] = acceleration + body.subspace * qdd;
        }
        Ok(())
    }
}
