//! Analytic derivatives of RNEA (forward-mode through the recursion) and of ABA (through
//! `-M^-1 dRNEA`), as the module's doc derives them.

use super::{Dynamics, DynamicsError};

/// Which input of RNEA a forward-mode pass perturbs.
#[derive(Clone, Copy, PartialEq)]
enum Perturbed {
    Position,
    Velocity,
}

impl Dynamics {
    /// Fills `dtau_dq` and `dtau_dv` from the last [`Dynamics::run_rnea`] (its placements,
    /// twists, accelerations, momenta and joint wrenches).
    pub(super) fn run_rnea_derivatives(&mut self) {
        for k in 0..self.bodies.len() {
            self.perturb(k, Perturbed::Position);
            self.perturb(k, Perturbed::Velocity);
        }
    }

    /// One column of `dtau/dq` or `dtau/dv`: RNEA's recursion differentiated by `q_k` or `v_k`.
    fn perturb(&mut self, k: usize, by: Perturbed) {
        let end = self.bodies[k].subtree_end;
        let s_k = self.bodies[k].subspace;
        let column = self.bodies[k].column;
        // Forward over k's subtree: only there do twists and accelerations move.
        for b in k..end {
            let body = &self.bodies[b];
            let joint_velocity = body.subspace * self.speeds[b];
            let (dv, da) = if b == k {
                let v = self.velocities[k];
                match by {
                    // d(X^-1 m)/dq_k = -S_k x (X^-1 m), with X^-1 v_p = v_k - S qd (S x S = 0).
                    Perturbed::Position => {
                        let dv = v.cross(&s_k);
                        let from_parent = self.parent_seen_from(k, &self.accelerations, self.root_acceleration);
                        (dv, from_parent.cross(&s_k) + dv.cross(&joint_velocity))
                    }
                    // d(S qd)/dqd = S, and d(v x S qd)/dqd = S x S qd + v x S = v x S.
                    Perturbed::Velocity => (s_k, v.cross(&s_k)),
                }
            } else {
                let p = body.parent.unwrap_or(k);
                let placement = &self.placements[b];
                let dv = placement.inv_act_motion(&self.d_velocity[p]);
                (dv, placement.inv_act_motion(&self.d_acceleration[p]) + dv.cross(&joint_velocity))
            };
            let inertia = &body.inertia;
            self.d_force[b] = inertia.apply(&da)
                + dv.cross_force(&self.momenta[b])
                + self.velocities[b].cross_force(&inertia.apply(&dv));
            self.d_velocity[b] = dv;
            self.d_acceleration[b] = da;
        }
        let out = match by {
            Perturbed::Position => &mut self.dtau_dq,
            Perturbed::Velocity => &mut self.dtau_dv,
        };
        // Backward over the subtree, then up the chain from k to the root.
        for b in (k + 1..end).rev() {
            let body = &self.bodies[b];
            out[(body.column, column)] = body.subspace.dot(&self.d_force[b]);
            let carried = self.placements[b].act_force(&self.d_force[b]);
            let p = body.parent.unwrap_or(k);
            self.d_force[p] += carried;
        }
        out[(column, column)] = s_k.dot(&self.d_force[k]);
        let mut wrench = self.d_force[k];
        if by == Perturbed::Position {
            // d(X_k F_k)/dq_k = X_k (S_k x* F_k).
            wrench += s_k.cross_force(&self.forces[k]);
        }
        let mut j = k;
        while let Some(p) = self.bodies[j].parent {
            wrench = self.placements[j].act_force(&wrench);
            out[(self.bodies[p].column, column)] = self.bodies[p].subspace.dot(&wrench);
            j = p;
        }
    }

    /// From the last [`Dynamics::run_aba`] (`ddq`): `M`, its inverse, the RNEA derivatives at
    /// `(q, v, ddq)` and the products `-M^-1 dRNEA`.
    pub(super) fn run_aba_derivatives(&mut self, q: &[f64], v: &[f64]) -> Result<(), DynamicsError> {
        let a = std::mem::take(&mut self.ddq);
        self.run_rnea(q, v, a.as_slice());
        self.ddq = a;
        self.run_rnea_derivatives();
        self.run_crba(q);
        self.invert_mass()?;
        self.ddq_dq.gemm(-1.0, &self.minv, &self.dtau_dq, 0.0);
        self.ddq_dv.gemm(-1.0, &self.minv, &self.dtau_dv, 0.0);
        Ok(())
    }

    /// `minv = M^-1` by a Cholesky factor `M = L L^T` held in `cholesky`'s lower triangle.
    fn invert_mass(&mut self) -> Result<(), DynamicsError> {
        let n = self.dof();
        let l = &mut self.cholesky;
        l.copy_from(&self.mass);
        for j in 0..n {
            let mut pivot = l[(j, j)];
            for k in 0..j {
                pivot -= l[(j, k)] * l[(j, k)];
            }
            if pivot.is_nan() || pivot <= 0.0 {
                let b = self.bodies.iter().position(|b| b.column == j).unwrap_or(0);
                return Err(DynamicsError::Singular { joint: self.joint_name(b), pivot });
            }
            let diagonal = pivot.sqrt();
            l[(j, j)] = diagonal;
            for i in j + 1..n {
                let mut sum = l[(i, j)];
                for k in 0..j {
                    sum -= l[(i, k)] * l[(j, k)];
                }
                l[(i, j)] = sum / diagonal;
            }
        }
        // Columns of the identity through L y = e, then L^T x = y.
        let minv = &mut self.minv;
        minv.fill(0.0);
        for c in 0..n {
            for i in c..n {
                let mut sum = if i == c { 1.0 } else { 0.0 };
                for k in c..i {
                    sum -= l[(i, k)] * minv[(k, c)];
                }
                minv[(i, c)] = sum / l[(i, i)];
            }
            for i in (0..n).rev() {
                let mut sum = minv[(i, c)];
                for k in i + 1..n {
                    sum -= l[(k, i)] * minv[(k, c)];
                }
                minv[(i, c)] = sum / l[(i, i)];
            }
        }
        Ok(())
    }
}
