//! Spatial algebra (Featherstone's, in Pinocchio's order: linear part first) on nalgebra's
//! fixed-size types.
//!
//! * A [`Motion`] `(v, w)` is a twist: the velocity `v` of the body point at the frame's origin
//!   and the angular velocity `w`. A [`Force`] `(f, n)` is a wrench: the force and the moment
//!   about the frame's origin.
//! * A [`Placement`] `(R, p)` is a child frame in its parent: `x_parent = R x_child + p`.
//!   `act` carries a child's coordinates into the parent's, `inv_act` the reverse:
//!   motions `w' = R w, v' = R v + p x w'`; forces `f' = R f, n' = R n + p x f'`.
//! * Cross products: `m1 x m2 = (w1 x v2 + v1 x w2, w1 x w2)` and the dual
//!   `m x* f = (w x f, w x n + v x f)`, so that `d/dt (X f) = X (m x* f)` for a frame moving
//!   with twist `m`.
//! * A [`SpatialInertia`] `(m, c, I_c)`: mass, centre of mass and rotational inertia about it;
//!   applied to a twist it gives the momentum about the origin,
//!   `f = m (v - c x w)`, `n = I_c w + c x f`.

use std::ops::{Add, AddAssign, Mul, Neg, Sub};

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// A twist: the linear velocity of the point at the frame's origin, the angular velocity.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Motion {
    pub linear: Vector3<f64>,
    pub angular: Vector3<f64>,
}

/// A wrench: the force, and the moment about the frame's origin.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Force {
    pub linear: Vector3<f64>,
    pub angular: Vector3<f64>,
}

impl Motion {
    pub const ZERO: Motion = Motion { linear: Vector3::new(0.0, 0.0, 0.0), angular: Vector3::new(0.0, 0.0, 0.0) };

    pub fn new(linear: Vector3<f64>, angular: Vector3<f64>) -> Self {
        Motion { linear, angular }
    }

    /// `self x other` (the derivative of a twist `other` carried by a frame moving with `self`).
    #[inline]
    pub fn cross(&self, other: &Motion) -> Motion {
        Motion {
            linear: self.angular.cross(&other.linear) + self.linear.cross(&other.angular),
            angular: self.angular.cross(&other.angular),
        }
    }

    /// `self x* force`.
    #[inline]
    pub fn cross_force(&self, force: &Force) -> Force {
        Force {
            linear: self.angular.cross(&force.linear),
            angular: self.angular.cross(&force.angular) + self.linear.cross(&force.linear),
        }
    }

    /// The power `v . f + w . n` of this twist against a wrench.
    #[inline]
    pub fn dot(&self, force: &Force) -> f64 {
        self.linear.dot(&force.linear) + self.angular.dot(&force.angular)
    }

    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.linear.x, self.linear.y, self.linear.z, self.angular.x, self.angular.y, self.angular.z)
    }

    pub fn from_vector(v: &Vector6<f64>) -> Self {
        Motion { linear: Vector3::new(v[0], v[1], v[2]), angular: Vector3::new(v[3], v[4], v[5]) }
    }
}

impl Force {
    pub const ZERO: Force = Force { linear: Vector3::new(0.0, 0.0, 0.0), angular: Vector3::new(0.0, 0.0, 0.0) };

    pub fn to_vector(&self) -> Vector6<f64> {
        Vector6::new(self.linear.x, self.linear.y, self.linear.z, self.angular.x, self.angular.y, self.angular.z)
    }

    pub fn from_vector(v: &Vector6<f64>) -> Self {
        Force { linear: Vector3::new(v[0], v[1], v[2]), angular: Vector3::new(v[3], v[4], v[5]) }
    }
}

macro_rules! vector_ops {
    ($t:ident) => {
        impl Add for $t {
            type Output = $t;
            #[inline]
            fn add(self, o: $t) -> $t {
                $t { linear: self.linear + o.linear, angular: self.angular + o.angular }
            }
        }
        impl Sub for $t {
            type Output = $t;
            #[inline]
            fn sub(self, o: $t) -> $t {
                $t { linear: self.linear - o.linear, angular: self.angular - o.angular }
            }
        }
        impl AddAssign for $t {
            #[inline]
            fn add_assign(&mut self, o: $t) {
                self.linear += o.linear;
                self.angular += o.angular;
            }
        }
        impl Mul<f64> for $t {
            type Output = $t;
            #[inline]
            fn mul(self, s: f64) -> $t {
                $t { linear: self.linear * s, angular: self.angular * s }
            }
        }
        impl Neg for $t {
            type Output = $t;
            #[inline]
            fn neg(self) -> $t {
                $t { linear: -self.linear, angular: -self.angular }
            }
        }
    };
}
vector_ops!(Motion);
vector_ops!(Force);

/// A child frame placed in its parent: `x_parent = rotation x_child + translation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    pub rotation: Matrix3<f64>,
    pub translation: Vector3<f64>,
}

impl Default for Placement {
    fn default() -> Self {
        Placement::IDENTITY
    }
}

impl Placement {
    pub const IDENTITY: Placement = Placement {
        rotation: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        translation: Vector3::new(0.0, 0.0, 0.0),
    };

    pub fn from_isometry(iso: &nalgebra::Isometry3<f64>) -> Self {
        Placement { rotation: iso.rotation.to_rotation_matrix().into_inner(), translation: iso.translation.vector }
    }

    /// `self * child`: the child's placement in this frame's parent.
    #[inline]
    pub fn compose(&self, child: &Placement) -> Placement {
        Placement {
            rotation: self.rotation * child.rotation,
            translation: self.translation + self.rotation * child.translation,
        }
    }

    /// A child twist in parent coordinates.
    #[inline]
    pub fn act_motion(&self, m: &Motion) -> Motion {
        let angular = self.rotation * m.angular;
        Motion { linear: self.rotation * m.linear + self.translation.cross(&angular), angular }
    }

    /// A parent twist in child coordinates.
    #[inline]
    pub fn inv_act_motion(&self, m: &Motion) -> Motion {
        let rt = self.rotation.transpose();
        Motion { linear: rt * (m.linear - self.translation.cross(&m.angular)), angular: rt * m.angular }
    }

    /// A child wrench in parent coordinates.
    #[inline]
    pub fn act_force(&self, f: &Force) -> Force {
        let linear = self.rotation * f.linear;
        Force { linear, angular: self.rotation * f.angular + self.translation.cross(&linear) }
    }

    /// The 6x6 matrix of [`Placement::inv_act_motion`]: `[[R^T, -R^T [p]x], [0, R^T]]`.
    pub fn inv_motion_matrix(&self) -> Matrix6<f64> {
        let rt = self.rotation.transpose();
        let mut x = Matrix6::zeros();
        x.fixed_view_mut::<3, 3>(0, 0).copy_from(&rt);
        x.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-rt * self.translation.cross_matrix()));
        x.fixed_view_mut::<3, 3>(3, 3).copy_from(&rt);
        x
    }

    /// An articulated (6x6, symmetric) inertia of the child in parent coordinates,
    /// `X^-T I X^-1` with `X^-1` the child-from-parent motion transform, by 3x3 blocks: with
    /// `I = [[A, B], [B^T, C]]` turned (`A' = R A R^T`, ...) and `P = [p]x`, the result is
    /// `[[A', B' - A' P], [., C' + P B' - (P A' + B'^T) P]]` (`P A' = -(A' P)^T`).
    pub fn act_articulated(&self, inertia: &Matrix6<f64>) -> Matrix6<f64> {
        let r = &self.rotation;
        let turn = |block: Matrix3<f64>| r * block * r.transpose();
        let a = turn(inertia.fixed_view::<3, 3>(0, 0).into_owned());
        let b = turn(inertia.fixed_view::<3, 3>(0, 3).into_owned());
        let c = turn(inertia.fixed_view::<3, 3>(3, 3).into_owned());
        let p = self.translation.cross_matrix();
        let ap = a * p;
        let top_right = b - ap;
        let left = b.transpose() - ap.transpose(); // P A' + B'^T
        let bottom_right = c + p * b - left * p;
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&a);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&top_right);
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&top_right.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&bottom_right);
        out
    }
}

/// Mass, centre of mass and rotational inertia about the centre of mass, in one frame's axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpatialInertia {
    pub mass: f64,
    pub com: Vector3<f64>,
    pub inertia_com: Matrix3<f64>,
}

impl Default for SpatialInertia {
    fn default() -> Self {
        SpatialInertia::ZERO
    }
}

impl SpatialInertia {
    pub const ZERO: SpatialInertia = SpatialInertia {
        mass: 0.0,
        com: Vector3::new(0.0, 0.0, 0.0),
        inertia_com: Matrix3::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
    };

    /// The momentum of the body moving with twist `m`: `f = m (v - c x w)`, `n = I_c w + c x f`.
    #[inline]
    pub fn apply(&self, m: &Motion) -> Force {
        let linear = (m.linear - self.com.cross(&m.angular)) * self.mass;
        Force { linear, angular: self.inertia_com * m.angular + self.com.cross(&linear) }
    }

    /// The same body seen from the parent of `placement` (this inertia given in its child).
    pub fn placed(&self, placement: &Placement) -> SpatialInertia {
        let r = &placement.rotation;
        SpatialInertia {
            mass: self.mass,
            com: r * self.com + placement.translation,
            inertia_com: r * self.inertia_com * r.transpose(),
        }
    }

    /// The 6x6 matrix: `[[m 1, -m [c]x], [m [c]x, I_c - m [c]x [c]x]]`.
    pub fn matrix(&self) -> Matrix6<f64> {
        let cx = self.com.cross_matrix();
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&(Matrix3::identity() * self.mass));
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&(-cx * self.mass));
        out.fixed_view_mut::<3, 3>(3, 0).copy_from(&(cx * self.mass));
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&(self.inertia_com - cx * cx * self.mass));
        out
    }
}

impl Add for SpatialInertia {
    type Output = SpatialInertia;
    /// Two bodies as one, by the parallel-axis theorem about their joint centre of mass.
    fn add(self, o: SpatialInertia) -> SpatialInertia {
        let mass = self.mass + o.mass;
        if mass == 0.0 {
            return SpatialInertia { inertia_com: self.inertia_com + o.inertia_com, ..SpatialInertia::ZERO };
        }
        let com = (self.com * self.mass + o.com * o.mass) / mass;
        let shift = |d: Vector3<f64>, m: f64| (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m;
        SpatialInertia {
            mass,
            com,
            inertia_com: self.inertia_com
                + shift(self.com - com, self.mass)
                + o.inertia_com
                + shift(o.com - com, o.mass),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Isometry3, Translation3, UnitQuaternion};

    fn placement() -> Placement {
        Placement::from_isometry(&Isometry3::from_parts(
            Translation3::new(0.3, -0.2, 0.5),
            UnitQuaternion::from_euler_angles(0.4, -1.1, 2.0),
        ))
    }

    fn motion() -> Motion {
        Motion::new(Vector3::new(0.1, -0.7, 0.3), Vector3::new(1.2, 0.4, -0.5))
    }

    fn inertia() -> SpatialInertia {
        SpatialInertia {
            mass: 2.5,
            com: Vector3::new(0.05, -0.1, 0.2),
            inertia_com: Matrix3::new(0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25),
        }
    }

    #[test]
    fn inverse_action_undoes_the_action_and_the_matrix_agrees() {
        let (x, m) = (placement(), motion());
        let back = x.inv_act_motion(&x.act_motion(&m));
        assert!((back.to_vector() - m.to_vector()).norm() < 1e-14);
        let by_matrix = x.inv_motion_matrix() * m.to_vector();
        assert!((by_matrix - x.inv_act_motion(&m).to_vector()).norm() < 1e-14);
    }

    #[test]
    fn power_is_the_same_in_every_frame() {
        // (X m) . (X* f) = m . f: the force action is the dual of the motion action.
        let (x, m) = (placement(), motion());
        let f = Force { linear: Vector3::new(0.4, 0.9, -1.3), angular: Vector3::new(-0.2, 0.6, 0.1) };
        assert!((x.act_motion(&m).dot(&x.act_force(&f)) - m.dot(&f)).abs() < 1e-14);
    }

    #[test]
    fn placed_inertia_gives_the_momentum_carried_over() {
        // h_parent(X m) = X* h_child(m), and the 6x6 forms agree.
        let (x, m, body) = (placement(), motion(), inertia());
        let in_parent = body.placed(&x).apply(&x.act_motion(&m));
        let carried = x.act_force(&body.apply(&m));
        assert!((in_parent.to_vector() - carried.to_vector()).norm() < 1e-13);
        assert!((body.matrix() * m.to_vector() - body.apply(&m).to_vector()).norm() < 1e-14);
        let articulated = x.act_articulated(&body.matrix());
        assert!((articulated - body.placed(&x).matrix()).norm() < 1e-13);
    }

    #[test]
    fn two_bodies_added_have_the_sum_of_their_momenta() {
        let (m, a) = (motion(), inertia());
        let b = SpatialInertia { mass: 0.7, com: Vector3::new(-0.3, 0.2, 0.0), ..inertia() };
        let sum = (a + b).apply(&m).to_vector();
        assert!((sum - a.apply(&m).to_vector() - b.apply(&m).to_vector()).norm() < 1e-14);
    }

    #[test]
    fn cross_products_are_the_derivatives_of_the_actions() {
        // d/dt X(t) m with X(t) = X exp(t s): X (s x m); and for forces X (s x* f).
        let (x, m, s) = (placement(), motion(), Motion::new(Vector3::zeros(), Vector3::new(0.0, 0.0, 1.0)));
        let f = Force { linear: Vector3::new(0.4, 0.9, -1.3), angular: Vector3::new(-0.2, 0.6, 0.1) };
        let h = 1e-6;
        let turned = |t: f64| {
            x.compose(&Placement {
                rotation: nalgebra::Rotation3::from_axis_angle(&Vector3::z_axis(), t).into_inner(),
                translation: Vector3::zeros(),
            })
        };
        let dm = (turned(h).act_motion(&m) - turned(-h).act_motion(&m)) * (0.5 / h);
        assert!((dm.to_vector() - x.act_motion(&s.cross(&m)).to_vector()).norm() < 1e-8);
        let df = (turned(h).act_force(&f) - turned(-h).act_force(&f)) * (0.5 / h);
        assert!((df.to_vector() - x.act_force(&s.cross_force(&f)).to_vector()).norm() < 1e-8);
    }
}
