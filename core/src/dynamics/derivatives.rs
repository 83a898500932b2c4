//! Analytic derivatives of RNEA, in the world frame, and of ABA through `-M^-1 dRNEA`.
//!
//! # RNEA's derivatives
//! Everything below is in world axes about the world origin: `J_i` joint `i`'s motion subspace
//! (the column of the body Jacobian), `v_i`, `a_i` (with `a_root = -g`), `Y_i` the body's
//! inertia, `h_i = Y_i v_i`, `f_i = Y_i a_i + v_i x* h_i`, `F_i = sum_{j >= i} f_j` (`j >= i`:
//! `j` in `i`'s subtree), `tau_i = J_i . F_i`. Turning joint `k` moves `k`'s subtree rigidly
//! about `J_k` and adds to the velocities below it:
//! * with `w_k = J_k x v_p` and `c_k = -J_k x a_p + w_k x v_p` (`p` the parent of `k`), for
//!   `j >= k`: `dv_j/dq_k = J_k x v_j - w_k`, `da_j/dq_k = J_k x a_j + c_k - w_k x v_j`;
//!   `dv_j/dqd_k = J_k`, `da_j/dqd_k = J_k x v_j - 2 w_k`;
//! * the rigid part turns every force with it (`d f = J_k x* f`), and what is left is linear in
//!   `w_k` through `B_j x = Y_j (v_j x x) - x x* h_j - v_j x* (Y_j x)`, so that with composites
//!   `Yc_i = sum_{j >= i} Y_j`, `Bc_i = sum_{j >= i} B_j`:
//!   `dF_i/dq_k = J_k x* F_i + Yc_i c_k + Bc_i w_k`, `dF_i/dqd_k = -Bc_i J_k - 2 Yc_i w_k`
//!   for `i >= k`, and `dF_i = dF_k` for `i` above `k`;
//! * `(J_k x J_i) . F_i + J_i . (J_k x* F_i) = 0` removes the turning of `J_i` itself, so for
//!   `i >= k`: `dtau_i/dq_k = c_k . Yc_i J_i + w_k . Bc_i^T J_i` and
//!   `dtau_i/dqd_k = -J_k . Bc_i^T J_i - 2 w_k . Yc_i J_i`; for `i` above `k`:
//!   `dtau_i/d{q,qd}_k = J_i . dF_k/d{q,qd}_k`.
//!
//! `B_j` is sparse: with `Y = [[m 1, -[s]x], [[s]x, I_o]]` (`s = m c`, `I_o` about the origin)
//! and `v = (nu, w)`, `B = [[0, 2 [h_lin]x], [0, nu s^T + s nu^T - 2 (s . nu) 1 + I_o [w]x -
//! [w]x I_o + [h_ang]x]]`: it reads only the angular part of what it multiplies. The
//! composites are plain sums (one frame), so one forward and one backward pass give every
//! `n`-vector the `O(n^2)` products need.

use nalgebra::{Matrix3, Vector3};

use super::spatial::{Force, Motion, Placement, SpatialInertia};
use super::{Dynamics, DynamicsError};

/// A body's inertia in world axes about the world origin: mass, first moment `s = m c` and the
/// rotational inertia about the origin, so that sums of bodies are sums of the three.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct WorldInertia {
    pub mass: f64,
    pub moment: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

impl WorldInertia {
    /// `inertia` (given in world axes) about the world origin.
    pub(super) fn of(inertia: &SpatialInertia) -> Self {
        let com = inertia.com;
        WorldInertia {
            mass: inertia.mass,
            moment: com * inertia.mass,
            inertia: inertia.inertia_com
                + (Matrix3::identity() * com.norm_squared() - com * com.transpose()) * inertia.mass,
        }
    }

    /// `Y (nu, w) = (m nu - s x w, s x nu + I_o w)`.
    #[inline]
    pub(super) fn apply(&self, m: &Motion) -> Force {
        Force {
            linear: m.linear * self.mass - self.moment.cross(&m.angular),
            angular: self.moment.cross(&m.linear) + self.inertia * m.angular,
        }
    }

    #[inline]
    pub(super) fn add(&mut self, o: &WorldInertia) {
        self.mass += o.mass;
        self.moment += o.moment;
        self.inertia += o.inertia;
    }
}

/// The nonzero blocks of `B` (see the module's doc): `B x = (2 h_lin x x_ang, angular x_ang)`.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct CoriolisBlocks {
    pub linear_momentum: Vector3<f64>,
    pub angular: Matrix3<f64>,
}

impl CoriolisBlocks {
    #[inline]
    fn apply(&self, x: &Motion) -> Force {
        Force { linear: self.linear_momentum.cross(&x.angular) * 2.0, angular: self.angular * x.angular }
    }

    /// `B^T x`, paired with motions: `(0, -2 h_lin x x_lin + angular^T x_ang)`.
    #[inline]
    fn apply_transpose(&self, x: &Motion) -> Force {
        Force {
            linear: Vector3::zeros(),
            angular: self.angular.tr_mul(&x.angular) - self.linear_momentum.cross(&x.linear) * 2.0,
        }
    }

    #[inline]
    fn add(&mut self, o: &CoriolisBlocks) {
        self.linear_momentum += o.linear_momentum;
        self.angular += o.angular;
    }
}

/// Per body, the world-frame terms of the derivative passes.
#[derive(Debug, Clone, Default)]
pub(super) struct WorldTerms {
    pub placement: Placement,
    pub axis: Motion,
    pub velocity: Motion,
    pub acceleration: Motion,
    /// `w_k = J_k x v_parent` and `c_k = -J_k x a_parent + w_k x v_parent`.
    pub w: Motion,
    pub c: Motion,
    pub force: Force,
    pub inertia: WorldInertia,
    pub coriolis: CoriolisBlocks,
    /// `Yc_i J_i` and `Bc_i^T J_i` (as motions: they are dotted with motions).
    pub inertia_axis: Force,
    pub coriolis_axis: Force,
    /// `dF_k/dq_k` and `dF_k/dqd_k`.
    pub d_force_q: Force,
    pub d_force_v: Force,
}

impl Dynamics {
    /// `dtau_dq` and `dtau_dv` at `(q, v, a)` (placements already made for `q`), and `tau`;
    /// with `mass`, also `M` (`M_ik = J_k . Yc_i J_i` for `k` above or at `i`: the CRBA).
    pub(super) fn run_rnea_derivatives(&mut self, v: &[f64], a: &[f64], mass: bool) {
        let root = Placement::from_isometry(self.robot.base_pose());
        let gravity = Motion::new(-self.gravity_world, Vector3::zeros());
        let n = self.bodies.len();
        for b in 0..n {
            let body = &self.bodies[b];
            let (qd, qdd) = (v[body.column], a[body.column]);
            let (parent_placement, v_parent, a_parent) = match body.parent {
                Some(p) => {
                    let t = &self.world[p];
                    (t.placement, t.velocity, t.acceleration)
                }
                None => (root, Motion::ZERO, gravity),
            };
            let placement = parent_placement.compose(&self.placements[b]);
            let axis = placement.act_motion(&body.subspace);
            let velocity = v_parent + axis * qd;
            let acceleration = a_parent + axis * qdd + velocity.cross(&axis) * qd;
            let w = axis.cross(&v_parent);
            let c = w.cross(&v_parent) - axis.cross(&a_parent);
            let inertia = WorldInertia::of(&body.inertia.placed(&placement));
            let moment = inertia.moment;
            let momentum = inertia.apply(&velocity);
            let force = inertia.apply(&acceleration) + velocity.cross_force(&momentum);
            let (nu, omega) = (velocity.linear, velocity.angular);
            let spin = omega.cross_matrix();
            let coriolis = CoriolisBlocks {
                linear_momentum: momentum.linear,
                angular: nu * moment.transpose() + moment * nu.transpose()
                    - Matrix3::identity() * (2.0 * moment.dot(&nu))
                    + inertia.inertia * spin
                    - spin * inertia.inertia
                    + momentum.angular.cross_matrix(),
            };
            self.world[b] = WorldTerms {
                placement,
                axis,
                velocity,
                acceleration,
                w,
                c,
                force,
                inertia,
                coriolis,
                ..WorldTerms::default()
            };
        }
        // Backward: composites (sums), then each body's vectors of the products.
        for b in (0..n).rev() {
            let t = &self.world[b];
            let (axis, w) = (t.axis, t.w);
            let inertia_axis = t.inertia.apply(&axis);
            let coriolis_axis = t.coriolis.apply_transpose(&axis);
            let d_force_q = axis.cross_force(&t.force) + t.inertia.apply(&t.c) + t.coriolis.apply(&w);
            let d_force_v = -(t.coriolis.apply(&axis) + t.inertia.apply(&w) * 2.0);
            let column = self.bodies[b].column;
            self.tau[column] = axis.dot(&t.force) + self.bodies[b].passive_torque(v[column]);
            let (force, inertia, coriolis) = (t.force, t.inertia, t.coriolis);
            let t = &mut self.world[b];
            t.inertia_axis = inertia_axis;
            t.coriolis_axis = coriolis_axis;
            t.d_force_q = d_force_q;
            t.d_force_v = d_force_v;
            if let Some(p) = self.bodies[b].parent {
                let parent = &mut self.world[p];
                parent.force += force;
                parent.inertia.add(&inertia);
                parent.coriolis.add(&coriolis);
            }
        }
        for k in 0..n {
            let (column, end) = (self.bodies[k].column, self.bodies[k].subtree_end);
            let (axis, w, c) = (self.world[k].axis, self.world[k].w, self.world[k].c);
            for i in k..end {
                let t = &self.world[i];
                let row = self.bodies[i].column;
                self.dtau_dq[(row, column)] = c.dot(&t.inertia_axis) + w.dot(&t.coriolis_axis);
                self.dtau_dv[(row, column)] = -axis.dot(&t.coriolis_axis) - 2.0 * w.dot(&t.inertia_axis);
            }
            let (d_force_q, d_force_v) = (self.world[k].d_force_q, self.world[k].d_force_v);
            let mut j = k;
            while let Some(p) = self.bodies[j].parent {
                let (row, axis) = (self.bodies[p].column, self.world[p].axis);
                self.dtau_dq[(row, column)] = axis.dot(&d_force_q);
                self.dtau_dv[(row, column)] = axis.dot(&d_force_v);
                j = p;
            }
        }
        for body in &self.bodies {
            self.dtau_dv[(body.column, body.column)] += body.passive_slope(v[body.column]);
        }
        if mass {
            self.fill_mass();
        }
    }

    /// `M` from the world terms' axes and composite inertias: `M_ik = J_k . Yc_i J_i` for `k`
    /// above or at `i` (the composite-rigid-body algorithm's entries).
    pub(super) fn fill_mass(&mut self) {
        for i in 0..self.bodies.len() {
            let (column, inertia_axis) = (self.bodies[i].column, self.world[i].inertia_axis);
            self.mass[(column, column)] = self.world[i].axis.dot(&inertia_axis);
            let mut j = i;
            while let Some(p) = self.bodies[j].parent {
                let entry = self.world[p].axis.dot(&inertia_axis);
                self.mass[(self.bodies[p].column, column)] = entry;
                self.mass[(column, self.bodies[p].column)] = entry;
                j = p;
            }
        }
    }

    /// From the last [`Dynamics::run_aba`] (`ddq`, placements for `q`): the RNEA derivatives at
    /// `(q, v, ddq)` with `M`, its inverse, and the products `-M^-1 dRNEA`.
    pub(super) fn run_aba_derivatives(&mut self, v: &[f64]) -> Result<(), DynamicsError> {
        let a = std::mem::take(&mut self.ddq);
        self.run_rnea_derivatives(v, a.as_slice(), true);
        self.ddq = a;
        self.invert_mass()?;
        crate::dense::gemm(-1.0, &self.minv, &self.dtau_dq, 0.0, &mut self.ddq_dq);
        crate::dense::gemm(-1.0, &self.minv, &self.dtau_dv, 0.0, &mut self.ddq_dv);
        Ok(())
    }

    /// `minv = M^-1` by a Cholesky factor `M = L L^T` held in `cholesky`'s lower triangle.
    fn invert_mass(&mut self) -> Result<(), DynamicsError> {
        let n = self.dof();
        self.cholesky.copy_from(&self.mass);
        if let Err(j) = crate::dense::cholesky_in_place(self.cholesky.as_mut_slice(), n) {
            let b = self.bodies.iter().position(|b| b.column == j).unwrap_or(0);
            return Err(DynamicsError::Singular { joint: self.joint_name(b), pivot: self.cholesky[(j, j)] });
        }
        crate::dense::invert_from_cholesky(self.cholesky.as_slice(), self.minv.as_mut_slice(), n);
        Ok(())
    }
}
