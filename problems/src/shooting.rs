//! `DynamicTimeIndexedShooting` (EXOTica's name): a robot's rigid-body dynamics over `T` nodes
//! of `tau` seconds, state `x = (q, v)`, control `u = tau` (joint torques), solved by FDDP.
//!
//! * Transition (semi-implicit Euler, the integrator of Crocoddyl's `IntegratedActionModelEuler`):
//!   `a = ABA(q, v, u)`, `v' = v + tau a`, `q' = q + tau v'`, so that
//!   `F_x = [[1 + tau^2 a_q, tau 1 + tau^2 a_v], [tau a_q, 1 + tau a_v]]`,
//!   `F_u = [[tau^2 M^-1], [tau M^-1]]` from the ABA derivatives. Or classic Runge-Kutta
//!   (`rk4`): with `f(x) = (v, ABA(q, v, u))`, `k1 = f(x)`, `k2 = f(x + tau/2 k1)`,
//!   `k3 = f(x + tau/2 k2)`, `k4 = f(x + tau k3)`, `x' = x + tau/6 (k1 + 2 k2 + 2 k3 + k4)`; by
//!   the chain rule, with `A_i = [[0, 1], [a_q, a_v]]` and `B_i = [[0], [M^-1]]` at stage `i`,
//!   `dk_i/dx = A_i (1 + c_i dk_{i-1}/dx)`, `dk_i/du = A_i c_i dk_{i-1}/du + B_i`
//!   (`c = 0, tau/2, tau/2, tau`). The costs are taken at the node's start either way.
//! * Running cost, integrated over the node: `l = tau (1/2 sum_i w_t,i |r_i(q)|^2 +
//!   1/2 |x - x_ref|^2_Q + 1/2 |u|^2_R)`, with `r_i` the cost tasks' residuals (any task map,
//!   evaluated on `q`: Gauss-Newton, `l_qq ~ tau sum w J^T J`), `x_ref = (q_start, 0)`, `Q`, `R`
//!   diagonal. Terminal cost `1/2 sum_i w_T,i |r_i|^2 + 1/2 |x - x_ref|^2_Qf`.
//! * A task's weight is its `rho` at every node unless its schedule sets it: step `s` of
//!   `1..=T` is the node at `x_s` (`final` the terminal node); node 0 keeps `rho`.
//! * Actuation: `u` drives the `actuated` joints (all by default), `tau = S^T u` with `S` the
//!   selection (Crocoddyl's actuation model); the others are passive (an acrobot's shoulder).
//!   `F_u` is `F_tau S^T`: the actuated columns of `M^-1`.
//! * Control limits: the URDF's effort limits by default (Box-FDDP keeps them exactly).
//! * State bounds (by default the URDF's position limits; velocity limits when asked): a barrier
//!   cost `1/2 w_b sum_i (max(0, x_i - ub_i)^2 + max(0, lb_i - x_i)^2)` at every node
//!   (Crocoddyl's `ActivationModelQuadraticBarrier` on the state), integrated over running nodes
//!   like the other costs: zero inside the bounds, so a motion that keeps them is solved as
//!   without them; a penalty, not a constraint: a motion pressed against a bound exceeds it by
//!   about `force / w_b` ([`DynamicShootingProblem::state_bound_violation`] reports it).
//! * Joint damping `d qd` and Coulomb friction smoothed as `f tanh(qd / s)` from the URDF, when
//!   asked (`damping: urdf`, `friction: urdf`): in the dynamics, so in their derivatives.
//! * Robust losses per cost task ([`RobustLoss`]: L2, Huber, pseudo-Huber on `|r|^2`).

use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use oxotica_core::{Dynamics, DynamicsError, EvalContext, Goal, RecentStates, Robot, Scene};
use oxotica_solvers::ddp::{NodeDerivatives, NodeError, ShootingProblem};

use crate::problem_core::{Allowed, ProblemCore};
use crate::robust_loss::RobustLoss;
use crate::task_stack::{ProblemError, Task, TaskId, TaskKind};

/// How a node integrates the dynamics.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// `v' = v + tau a`, `q' = q + tau v'`.
    SemiImplicitEuler,
    /// Classic fourth-order Runge-Kutta (four ABA evaluations a node).
    RungeKutta4,
}

/// What the Runge-Kutta nodes work in (sized once).
struct StageBuffers {
    point: Vec<f64>,
    k: [Vec<f64>; 4],
    dk_x: DMatrix<f64>,
    dk_u: DMatrix<f64>,
    previous_x: DMatrix<f64>,
    previous_u: DMatrix<f64>,
    sum_x: DMatrix<f64>,
    sum_u: DMatrix<f64>,
    a_q: DMatrix<f64>,
    a_v: DMatrix<f64>,
    minv: DMatrix<f64>,
}

impl StageBuffers {
    /// For `n` joints of which `na` are actuated.
    fn new(n: usize, na: usize) -> Self {
        let (square, tall) = (|| DMatrix::zeros(2 * n, 2 * n), || DMatrix::zeros(2 * n, na));
        StageBuffers {
            point: vec![0.0; 2 * n],
            k: std::array::from_fn(|_| vec![0.0; 2 * n]),
            dk_x: square(),
            dk_u: tall(),
            previous_x: square(),
            previous_u: tall(),
            sum_x: square(),
            sum_u: tall(),
            a_q: DMatrix::zeros(n, n),
            a_v: DMatrix::zeros(n, n),
            minv: DMatrix::zeros(n, n),
        }
    }
}

/// `out = A m` with `A = [[0, 1], [a_q, a_v]]` (`m` has `2n` rows).
fn apply_stage(a_q: &DMatrix<f64>, a_v: &DMatrix<f64>, m: &DMatrix<f64>, out: &mut DMatrix<f64>) {
    let n = a_q.nrows();
    out.rows_mut(0, n).copy_from(&m.rows(n, n));
    let mut bottom = out.rows_mut(n, n);
    oxotica_core::dense::gemm(1.0, a_q, &m.rows(0, n), 0.0, &mut bottom);
    oxotica_core::dense::gemm(1.0, a_v, &m.rows(n, n), 1.0, &mut bottom);
}

/// Semi-implicit Euler: `v' = v + tau a`, `q' = q + tau v'`, into `next = (q', v')`.
fn euler_step(q: &[f64], v: &[f64], a: &[f64], tau: f64, next: &mut [f64]) {
    let n = q.len();
    for i in 0..n {
        let v_next = v[i] + tau * a[i];
        next[n + i] = v_next;
        next[i] = q[i] + tau * v_next;
    }
}

/// The stage weights and offsets of classic Runge-Kutta (offsets in units of `tau`).
const RK4_WEIGHTS: [f64; 4] = [1.0, 2.0, 2.0, 1.0];
const RK4_OFFSETS: [f64; 4] = [0.0, 0.5, 0.5, 1.0];

/// The keys of a shooting problem.
#[derive(Debug, Clone, PartialEq)]
pub struct ShootingSettings {
    pub steps: usize,
    pub tau: f64,
    pub integrator: Integrator,
    /// Diagonal of `Q` (`2n`: positions then velocities), of `R` (`n`) and of `Qf` (`2n`).
    pub state_weight: Vec<f64>,
    pub control_weight: Vec<f64>,
    pub terminal_state_weight: Vec<f64>,
    /// `(lower, upper)` per joint; `None`: no limits.
    pub control_limits: Option<(Vec<f64>, Vec<f64>)>,
    /// The initial velocity (zeros by default).
    pub start_velocity: Vec<f64>,
    /// Whether the dynamics include the URDF's joint damping.
    pub joint_damping: bool,
    /// The URDF's Coulomb friction, smoothed over this speed (`None`: no friction).
    pub joint_friction: Option<f64>,
    /// The joints `u` drives (indices of controlled joints, increasing); `control_weight` and
    /// `control_limits` have one value per actuated joint.
    pub actuated: Vec<usize>,
    /// Position and velocity bounds kept by the barrier cost (`None`: none).
    pub state_bounds: Option<StateBounds>,
}

/// Bounds on `x = (q, v)` (`2n` each, infinite where a joint has none) and the barrier's
/// weight `w_b`.
#[derive(Debug, Clone, PartialEq)]
pub struct StateBounds {
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    pub weight: f64,
}

/// A shooting problem: the dynamics, the cost tasks on `q` and the weights per node.
pub struct DynamicShootingProblem {
    core: ProblemCore,
    dynamics: Dynamics,
    settings: ShootingSettings,
    x0: Vec<f64>,
    x_ref: Vec<f64>,
    /// `weights[t][i] / rho_i`: the multiple of task `i`'s stacked (`sqrt(rho)`-weighted) rows
    /// at node `t` (`t = T` the terminal node).
    multipliers: Vec<Vec<f64>>,
    /// Per task, goals per node given by [`Self::set_goal_at`]: `(values per node, values)`
    /// for nodes `0..=T` (`None`: the task's own goal at every node).
    node_goals: Vec<Option<(usize, Vec<f64>)>>,
    recent: RecentStates,
    /// Per cost task, the loss on its residual (L2 unless set).
    losses: Vec<RobustLoss>,
    /// `S^T u`: the joint torques of the last control expanded.
    joint_torques: Vec<f64>,
    /// Per running node, the last `running` call's `(x, u)` and the accelerations ABA gave
    /// there (`2n + na + n` values): a rollout's derivatives at the same point reuse them.
    rollout: Vec<f64>,
    rollout_valid: Vec<bool>,
    stages: StageBuffers,
    // Scratch.
    residual_gradient: DVector<f64>,
    loss_gradient: DVector<f64>,
    gauss_newton: DMatrix<f64>,
}

impl DynamicShootingProblem {
    pub fn new(
        robot: Arc<Robot>,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
        settings: ShootingSettings,
    ) -> Result<Self, ProblemError> {
        let n = robot.dof();
        let na = settings.actuated.len();
        let trajectory = |key: &str, why: String| ProblemError::Trajectory { key: key.into(), why };
        if na == 0 || settings.actuated.windows(2).any(|w| w[0] >= w[1]) || settings.actuated[na - 1] >= n {
            return Err(trajectory(
                "actuated",
                format!("{:?}: give distinct controlled joints, at least one (of {n})", settings.actuated),
            ));
        }
        if settings.steps == 0 {
            return Err(trajectory("steps", "must be at least 1".into()));
        }
        if !(settings.tau.is_finite() && settings.tau > 0.0) {
            return Err(trajectory("tau", format!("must be a positive time step in seconds, got {}", settings.tau)));
        }
        for (key, values, len) in [
            ("state_weight", &settings.state_weight, 2 * n),
            ("control_weight", &settings.control_weight, na),
            ("terminal_state_weight", &settings.terminal_state_weight, 2 * n),
            ("start_velocity", &settings.start_velocity, n),
        ] {
            if values.len() != len {
                return Err(trajectory(
                    key,
                    format!("{} values; give {len} (the robot controls {n} joints, {na} actuated)", values.len()),
                ));
            }
            if let Some(i) = values.iter().position(|w| !w.is_finite() || (key != "start_velocity" && *w < 0.0)) {
                return Err(trajectory(&format!("{key}[{i}]"), format!("must be finite and >= 0, got {}", values[i])));
            }
        }
        let names = robot.controlled_joint_names();
        if let Some((lower, upper)) = &settings.control_limits {
            if lower.len() != na || upper.len() != na {
                return Err(trajectory("control_limits", format!("{} values; give {na}", lower.len())));
            }
            for i in 0..na {
                if lower[i].is_nan() || upper[i].is_nan() || lower[i] > upper[i] {
                    return Err(trajectory(
                        &format!("control_limits[{i}]"),
                        format!(
                            "[{}, {}] is not an interval (joint '{}')",
                            lower[i], upper[i], names[settings.actuated[i]]
                        ),
                    ));
                }
            }
        }
        if let Some(bounds) = &settings.state_bounds {
            if bounds.lower.len() != 2 * n || bounds.upper.len() != 2 * n {
                return Err(trajectory("state_bounds", format!("{} values; give {}", bounds.lower.len(), 2 * n)));
            }
            if let Some(i) = (0..2 * n)
                .find(|&i| bounds.lower[i].is_nan() || bounds.upper[i].is_nan() || bounds.lower[i] > bounds.upper[i])
            {
                let what = if i < n { "position" } else { "velocity" };
                return Err(trajectory(
                    "state_bounds",
                    format!(
                        "the {what} bounds of joint '{}', [{}, {}], are not an interval",
                        names[i % n],
                        bounds.lower[i],
                        bounds.upper[i]
                    ),
                ));
            }
            if !(bounds.weight.is_finite() && bounds.weight > 0.0) {
                return Err(trajectory("state_bound_weight", format!("must be positive, got {}", bounds.weight)));
            }
        }
        let mut dynamics = Dynamics::new(robot.clone()).map_err(|e| trajectory("robot", e.to_string()))?;
        if settings.joint_damping {
            dynamics = dynamics.with_joint_damping().map_err(|e| trajectory("robot", e.to_string()))?;
        }
        if let Some(speed) = settings.joint_friction {
            if !(speed.is_finite() && speed > 0.0) {
                return Err(trajectory("friction_speed", format!("must be a positive speed, got {speed}")));
            }
            dynamics = dynamics.with_joint_friction(speed).map_err(|e| trajectory("robot", e.to_string()))?;
        }
        let allowed =
            Allowed { name: "DynamicTimeIndexedShooting", bounded: false, constraints: false, recent_states: false };
        let recent = RecentStates::at_rest(&start);
        let core = ProblemCore::new(allowed, robot, scene, tasks, start.clone())?;
        let x0: Vec<f64> = start.iter().chain(&settings.start_velocity).copied().collect();
        let x_ref: Vec<f64> = start.iter().copied().chain(std::iter::repeat_n(0.0, n)).collect();
        let multipliers = vec![vec![1.0; core.tasks().len()]; settings.steps + 1];
        let node_goals = vec![None; core.tasks().len()];
        let losses = vec![RobustLoss::L2; core.tasks().len()];
        Ok(DynamicShootingProblem {
            core,
            dynamics,
            x0,
            x_ref,
            node_goals,
            multipliers,
            recent,
            losses,
            joint_torques: vec![0.0; n],
            rollout: vec![0.0; settings.steps * (3 * n + na)],
            rollout_valid: vec![false; settings.steps],
            stages: StageBuffers::new(n, na),
            residual_gradient: DVector::zeros(n),
            loss_gradient: DVector::zeros(n),
            gauss_newton: DMatrix::zeros(n, n),
            settings,
        })
    }

    pub fn settings(&self) -> &ShootingSettings {
        &self.settings
    }
    pub fn core(&self) -> &ProblemCore {
        &self.core
    }
    pub fn dynamics(&self) -> &Dynamics {
        &self.dynamics
    }
    /// The robot's controlled joints `n` (`x` has `2n` values; `u` one per actuated joint).
    pub fn dof(&self) -> usize {
        self.dynamics.dof()
    }
    /// The names of the joints the controls drive, in `u`'s order.
    pub fn actuated_joint_names(&self) -> Vec<&str> {
        let names = self.core.kinematics().robot().controlled_joint_names();
        self.settings.actuated.iter().map(|&j| names[j]).collect()
    }

    /// The loss on cost task `task`'s residual (L2 until set).
    pub fn set_loss(&mut self, task: &str, loss: RobustLoss) -> Result<(), ProblemError> {
        let id = self.core.task_id(task)?;
        loss.check().map_err(|why| ProblemError::Trajectory { key: "loss".into(), why })?;
        self.losses[id.index()] = loss;
        Ok(())
    }

    /// The largest amount by which `x` leaves its state bounds (0 inside, or without bounds).
    pub fn state_bound_violation(&self, x: &[f64]) -> f64 {
        let Some(bounds) = &self.settings.state_bounds else { return 0.0 };
        (0..x.len()).map(|i| (x[i] - bounds.upper[i]).max(bounds.lower[i] - x[i]).max(0.0)).fold(0.0, f64::max)
    }

    /// Sets task `task`'s weight at node `node` (`0..=T`, `T` terminal; 0 leaves it out there).
    pub fn set_weight_at(&mut self, task: &str, node: usize, weight: f64) -> Result<(), ProblemError> {
        let id = self.core.task_id(task)?;
        let rho = self.core.tasks()[id.index()].rho();
        if !(weight.is_finite() && weight >= 0.0) {
            return Err(ProblemError::Weight { task: task.into(), index: Some(id.index()), rho: weight });
        }
        let Some(weights) = self.multipliers.get_mut(node) else {
            return Err(ProblemError::Trajectory {
                key: "node".into(),
                why: format!("node {node}: the problem has nodes 0 to {}", self.settings.steps),
            });
        };
        weights[id.index()] = weight / rho;
        Ok(())
    }

    /// A task's goal, at every node (allocation-free with a [`TaskId`]; forgets its goals per
    /// node).
    pub fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError> {
        self.node_goals[id.index()] = None;
        self.core.stack_mut().set_goal_of(id, goal)
    }

    /// A task's goal at one node (`0..=T`, `T` the terminal node), as numbers (a point, a
    /// posture): the other nodes keep the task's goal until given theirs. Allocation-free after
    /// the first call for the task.
    pub fn set_goal_at(&mut self, id: TaskId, node: usize, goal: &[f64]) -> Result<(), ProblemError> {
        let nodes = self.settings.steps + 1;
        if node >= nodes {
            return Err(ProblemError::Trajectory {
                key: "node".into(),
                why: format!("node {node}: the problem has nodes 0 to {}", nodes - 1),
            });
        }
        // Checked by the map itself (its length and values).
        self.core.stack_mut().set_goal_of(id, Goal::Values(goal))?;
        let dim = goal.len();
        let slot = &mut self.node_goals[id.index()];
        if slot.as_ref().is_none_or(|(d, _)| *d != dim) {
            // Every node starts at the goal just given.
            *slot = Some((dim, goal.repeat(nodes)));
        }
        if let Some((_, values)) = slot {
            values[node * dim..(node + 1) * dim].copy_from_slice(goal);
        }
        Ok(())
    }

    pub fn task_id(&self, name: &str) -> Result<TaskId, ProblemError> {
        self.core.task_id(name)
    }

    /// Task `id`'s residual `phi(q)` (unweighted) at `q`.
    pub fn task_residual(&mut self, id: TaskId, q: &[f64]) -> Result<Vec<f64>, ProblemError> {
        let error = |e: String| ProblemError::Start(e);
        self.core.kinematics_mut().update(q).map_err(|e| error(e.to_string()))?;
        let (kinematics, scene, stack) = self.core.parts();
        let ctx = EvalContext { x: q, kinematics, scene, recent: &self.recent, dt: self.settings.tau };
        stack.evaluate_blocks(&ctx, false, true).map_err(|e| error(e.to_string()))?;
        let rows = stack.task_rows();
        let offset: usize =
            (0..id.index()).filter(|&i| stack.tasks()[i].kind() == TaskKind::Cost).map(|i| rows[i]).sum();
        let weight = stack.tasks()[id.index()].rho().sqrt();
        Ok(stack.values(TaskKind::Cost)[offset..offset + rows[id.index()]].iter().map(|v| v / weight).collect())
    }

    /// The state the first node starts from (a model-predictive loop's measured state).
    pub fn set_initial_state(&mut self, x: &[f64]) -> Result<(), ProblemError> {
        if x.len() != self.x0.len() || x.iter().any(|v| !v.is_finite()) {
            return Err(ProblemError::Start(format!(
                "the initial state needs {} finite values (q then v), got {:?}",
                self.x0.len(),
                x
            )));
        }
        self.x0.copy_from_slice(x);
        Ok(())
    }

    /// The torques that hold the start still: gravity compensation at the actuated joints, a
    /// natural first guess (an underactuated robot may not be held by them).
    pub fn gravity_controls(&mut self) -> Result<Vec<f64>, DynamicsError> {
        let n = self.dynamics.dof();
        let gravity = self.dynamics.gravity_torques(&self.x0[..n])?;
        Ok(self.settings.actuated.iter().map(|&j| gravity[j]).collect())
    }

    /// The joint torques `S^T u` of a control (zero at the passive joints), into `out` (`n`):
    /// what a plant integrating the robot applies.
    pub fn joint_torques_of(&self, u: &[f64], out: &mut [f64]) {
        Self::expand_controls(out, &self.settings.actuated, u);
    }

    /// `S^T u` into `joint_torques`.
    fn expand_controls(joint_torques: &mut [f64], actuated: &[usize], u: &[f64]) {
        joint_torques.fill(0.0);
        for (&j, &value) in actuated.iter().zip(u) {
            joint_torques[j] = value;
        }
    }

    /// Evaluates the cost tasks at `q`; returns `1/2 sum_i m_i |s_i|^2`, and with `derivatives`
    /// fills `residual_gradient = sum m_i J_i^T s_i`, `gauss_newton = sum m_i J_i^T J_i`.
    fn task_cost(&mut self, node: usize, q: &[f64], derivatives: bool) -> Result<f64, NodeError> {
        let error = |message: String| NodeError { node, message: message.into() };
        for (i, goals) in self.node_goals.iter().enumerate() {
            if let Some((dim, values)) = goals {
                let goal = Goal::Values(&values[node * dim..(node + 1) * dim]);
                let id = TaskId::from_index(i);
                self.core.stack_mut().set_goal_of(id, goal).map_err(|e| error(e.to_string()))?;
            }
        }
        let kinematics = self.core.kinematics_mut();
        kinematics.update(q).map_err(|e| error(e.to_string()))?;
        if derivatives {
            kinematics.update_jacobians();
        }
        let (kinematics, scene, stack) = self.core.parts();
        let ctx = EvalContext { x: q, kinematics, scene, recent: &self.recent, dt: self.settings.tau };
        stack.evaluate_blocks(&ctx, derivatives, true).map_err(|e| error(e.to_string()))?;
        let values = stack.values(TaskKind::Cost);
        let jacobian = stack.jacobian(TaskKind::Cost);
        let multipliers = &self.multipliers[node];
        let mut cost = 0.0;
        if derivatives {
            self.residual_gradient.fill(0.0);
            self.gauss_newton.fill(0.0);
        }
        let mut row = 0;
        for (i, &rows) in stack.task_rows().iter().enumerate() {
            if stack.tasks()[i].kind() != TaskKind::Cost {
                continue;
            }
            let (m, s) = (multipliers[i], &values[row..row + rows]);
            let j = jacobian.rows(row, rows);
            row += rows;
            let squared = s.iter().map(|v| v * v).sum::<f64>();
            let rho = stack.tasks()[i].rho();
            if self.losses[i] == RobustLoss::L2 || rho == 0.0 {
                cost += 0.5 * m * squared;
                if derivatives && m != 0.0 {
                    for (c, g) in self.residual_gradient.iter_mut().enumerate() {
                        *g += m * j.column(c).iter().zip(s).map(|(a, b)| a * b).sum::<f64>();
                    }
                    self.gauss_newton.gemm_tr(m, &j, &j, 1.0);
                }
                continue;
            }
            // The stacked rows are `s = sqrt(rho) r`, `m = w / rho` (the module's doc and
            // robust_loss's): cost `1/2 w f(|r|^2)`, gradient `m f' J_s^T s`, Hessian
            // `m f' J_s^T J_s + (2 m f'' / rho) (J_s^T s)(J_s^T s)^T`.
            let [f, f1, f2] = self.losses[i].evaluate(squared / rho);
            cost += 0.5 * m * rho * f;
            if derivatives && m != 0.0 {
                let g = &mut self.loss_gradient;
                for (c, g) in g.iter_mut().enumerate() {
                    *g = j.column(c).iter().zip(s).map(|(a, b)| a * b).sum::<f64>();
                }
                self.residual_gradient.axpy(m * f1, g, 1.0);
                self.gauss_newton.gemm_tr(m * f1, &j, &j, 1.0);
                self.gauss_newton.ger(2.0 * m * f2 / rho, g, g, 1.0);
            }
        }
        Ok(cost)
    }

    /// `1/2 |x - x_ref|^2_W` plus the state bounds' barrier and, with `derivatives`, adds
    /// `scale` times their gradients and (diagonal) Hessians to `lx`, `lxx`.
    fn state_cost(&self, x: &[f64], weight: &[f64], d: Option<(&mut DVector<f64>, &mut DMatrix<f64>, f64)>) -> f64 {
        let mut cost = 0.0;
        let mut d = d;
        for i in 0..x.len() {
            let e = x[i] - self.x_ref[i];
            cost += 0.5 * weight[i] * e * e;
            if let Some((lx, lxx, scale)) = d.as_mut() {
                lx[i] += *scale * weight[i] * e;
                lxx[(i, i)] += *scale * weight[i];
            }
        }
        if let Some(bounds) = &self.settings.state_bounds {
            for i in 0..x.len() {
                // The signed distance outside the bound it crosses (0 inside both).
                let outside = (x[i] - bounds.upper[i]).max(0.0) + (x[i] - bounds.lower[i]).min(0.0);
                if outside != 0.0 {
                    cost += 0.5 * bounds.weight * outside * outside;
                    if let Some((lx, lxx, scale)) = d.as_mut() {
                        lx[i] += *scale * bounds.weight * outside;
                        lxx[(i, i)] += *scale * bounds.weight;
                    }
                }
            }
        }
        cost
    }

    /// `a = ABA(q, v, u)` and the semi-implicit Euler step into `next`; `(x, u, a)` kept for
    /// the node's derivatives.
    fn integrate(&mut self, node: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<(), NodeError> {
        let n = self.dynamics.dof();
        let (q, v) = x.split_at(n);
        self.rollout_valid[node] = false;
        if self.settings.integrator == Integrator::RungeKutta4 {
            return self.runge_kutta(node, x, u, next, false);
        }
        Self::expand_controls(&mut self.joint_torques, &self.settings.actuated, u);
        let a = self
            .dynamics
            .aba(q, v, &self.joint_torques)
            .map_err(|e| NodeError { node, message: e.to_string().into() })?;
        let stride = 3 * n + u.len();
        let kept = &mut self.rollout[node * stride..(node + 1) * stride];
        kept[..2 * n].copy_from_slice(x);
        kept[2 * n..2 * n + u.len()].copy_from_slice(u);
        kept[2 * n + u.len()..].copy_from_slice(a.as_slice());
        self.rollout_valid[node] = true;
        euler_step(q, v, a.as_slice(), self.settings.tau, next);
        Ok(())
    }
}

impl ShootingProblem for DynamicShootingProblem {
    fn horizon(&self) -> usize {
        self.settings.steps
    }
    fn state_dim(&self) -> usize {
        2 * self.dynamics.dof()
    }
    fn control_dim(&self) -> usize {
        self.settings.actuated.len()
    }
    fn initial_state(&self) -> &[f64] {
        &self.x0
    }
    fn control_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.settings.control_limits.as_ref().map(|(lo, hi)| (lo.as_slice(), hi.as_slice()))
    }

    fn running(&mut self, t: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<f64, NodeError> {
        self.integrate(t, x, u, next)?;
        let n = self.dynamics.dof();
        let tasks = self.task_cost(t, &x[..n], false)?;
        let state = self.state_cost(x, &self.settings.state_weight, None);
        let control: f64 = u.iter().zip(&self.settings.control_weight).map(|(u, r)| 0.5 * r * u * u).sum();
        Ok(self.settings.tau * (tasks + state + control))
    }

    fn running_derivatives(
        &mut self,
        t: usize,
        x: &[f64],
        u: &[f64],
        d: &mut NodeDerivatives,
    ) -> Result<(), NodeError> {
        let n = self.dynamics.dof();
        let tau = self.settings.tau;
        let (q, v) = x.split_at(n);
        if self.settings.integrator == Integrator::RungeKutta4 {
            self.runge_kutta(t, x, u, d.next.as_mut_slice(), true)?;
            let s = &self.stages;
            d.fx.copy_from(&s.sum_x);
            d.fx *= tau / 6.0;
            for i in 0..2 * n {
                d.fx[(i, i)] += 1.0;
            }
            d.fu.copy_from(&s.sum_u);
            d.fu *= tau / 6.0;
            return self.running_cost_derivatives(t, x, u, d);
        }
        // The rollout's accelerations at this very (x, u), if it left them: ABA is not run again.
        let na = u.len();
        let stride = 3 * n + na;
        let kept = &self.rollout[t * stride..(t + 1) * stride];
        let same = self.rollout_valid[t] && kept[..2 * n] == *x && kept[2 * n..2 * n + na] == *u;
        let derivatives = match same {
            true => self.dynamics.aba_derivatives_from(q, v, &kept[2 * n + na..]),
            false => {
                Self::expand_controls(&mut self.joint_torques, &self.settings.actuated, u);
                self.dynamics.aba_derivatives(q, v, &self.joint_torques)
            }
        };
        let derivatives = derivatives.map_err(|e| NodeError { node: t, message: e.to_string().into() })?;
        let (a, a_q, a_v, minv) = (derivatives.ddq, derivatives.ddq_dq, derivatives.ddq_dv, derivatives.minv);
        euler_step(q, v, a.as_slice(), tau, d.next.as_mut_slice());
        // F_x, F_u of the module's doc.
        d.fx.fill(0.0);
        for c in 0..n {
            for r in 0..n {
                d.fx[(r, c)] = tau * tau * a_q[(r, c)];
                d.fx[(r, n + c)] = tau * tau * a_v[(r, c)];
                d.fx[(n + r, c)] = tau * a_q[(r, c)];
                d.fx[(n + r, n + c)] = tau * a_v[(r, c)];
            }
            d.fx[(c, c)] += 1.0;
            d.fx[(c, n + c)] += tau;
            d.fx[(n + c, n + c)] += 1.0;
        }
        // F_u: the actuated columns of M^-1.
        for (c, &j) in self.settings.actuated.iter().enumerate() {
            for r in 0..n {
                d.fu[(r, c)] = tau * tau * minv[(r, j)];
                d.fu[(n + r, c)] = tau * minv[(r, j)];
            }
        }
        self.running_cost_derivatives(t, x, u, d)
    }

    fn terminal(&mut self, x: &[f64]) -> Result<f64, NodeError> {
        let n = self.dynamics.dof();
        let tasks = self.task_cost(self.settings.steps, &x[..n], false)?;
        Ok(tasks + self.state_cost(x, &self.settings.terminal_state_weight, None))
    }

    fn terminal_derivatives(&mut self, x: &[f64], d: &mut NodeDerivatives) -> Result<(), NodeError> {
        let n = self.dynamics.dof();
        let tasks = self.task_cost(self.settings.steps, &x[..n], true)?;
        self.task_derivatives_into(d, 1.0);
        let state = self.state_cost(x, &self.settings.terminal_state_weight, Some((&mut d.lx, &mut d.lxx, 1.0)));
        d.cost = tasks + state;
        Ok(())
    }
}

impl DynamicShootingProblem {
    /// `lx = scale (g, 0)`, `lxx = scale [[H, 0], [0, 0]]` from the last [`Self::task_cost`]'s
    /// gradient `g` and Gauss-Newton Hessian `H` (on `q`).
    fn task_derivatives_into(&self, d: &mut NodeDerivatives, scale: f64) {
        let n = self.dynamics.dof();
        d.lx.fill(0.0);
        d.lxx.fill(0.0);
        for c in 0..n {
            d.lx[c] = scale * self.residual_gradient[c];
            for r in 0..n {
                d.lxx[(r, c)] = scale * self.gauss_newton[(r, c)];
            }
        }
    }

    /// A running node's cost and its derivatives (`lx`, `lu`, `lxx`, `luu`, `lxu`, `cost`).
    fn running_cost_derivatives(
        &mut self,
        t: usize,
        x: &[f64],
        u: &[f64],
        d: &mut NodeDerivatives,
    ) -> Result<(), NodeError> {
        let n = self.dynamics.dof();
        let tau = self.settings.tau;
        let tasks = self.task_cost(t, &x[..n], true)?;
        self.task_derivatives_into(d, tau);
        let state = self.state_cost(x, &self.settings.state_weight, Some((&mut d.lx, &mut d.lxx, tau)));
        let mut control = 0.0;
        d.luu.fill(0.0);
        for (i, (&r, &u)) in self.settings.control_weight.iter().zip(u).enumerate() {
            control += 0.5 * r * u * u;
            d.lu[i] = tau * r * u;
            d.luu[(i, i)] = tau * r;
        }
        d.lxu.fill(0.0);
        d.cost = tau * (tasks + state + control);
        Ok(())
    }

    /// One Runge-Kutta node at `(x, u)`: `next`, and with `derivatives` the weighted sums
    /// `sum_i w_i dk_i/dx`, `sum_i w_i dk_i/du` in the stage buffers (the module's doc).
    fn runge_kutta(
        &mut self,
        node: usize,
        x: &[f64],
        u: &[f64],
        next: &mut [f64],
        derivatives: bool,
    ) -> Result<(), NodeError> {
        let n = self.dynamics.dof();
        let tau = self.settings.tau;
        let error = |e: oxotica_core::DynamicsError| NodeError { node, message: e.to_string().into() };
        Self::expand_controls(&mut self.joint_torques, &self.settings.actuated, u);
        let (s, torques) = (&mut self.stages, &self.joint_torques);
        if derivatives {
            s.sum_x.fill(0.0);
            s.sum_u.fill(0.0);
        }
        for stage in 0..4 {
            let offset = RK4_OFFSETS[stage] * tau;
            s.point.copy_from_slice(x);
            if stage > 0 {
                for (p, k) in s.point.iter_mut().zip(&s.k[stage - 1]) {
                    *p += offset * k;
                }
            }
            let (q, v) = s.point.split_at(n);
            let a = if derivatives {
                let d = self.dynamics.aba_derivatives(q, v, torques).map_err(error)?;
                s.a_q.copy_from(d.ddq_dq);
                s.a_v.copy_from(d.ddq_dv);
                s.minv.copy_from(d.minv);
                d.ddq
            } else {
                self.dynamics.aba(q, v, torques).map_err(error)?
            };
            s.k[stage][..n].copy_from_slice(v);
            s.k[stage][n..].copy_from_slice(a.as_slice());
            if derivatives {
                // P = 1 + c dk_{i-1}/dx (1 at the first stage), then dk_i/dx = A_i P.
                if stage == 0 {
                    s.previous_x.fill_with_identity();
                    s.previous_u.fill(0.0);
                } else {
                    s.previous_x.copy_from(&s.dk_x);
                    s.previous_x *= offset;
                    for i in 0..2 * n {
                        s.previous_x[(i, i)] += 1.0;
                    }
                    s.previous_u.copy_from(&s.dk_u);
                    s.previous_u *= offset;
                }
                apply_stage(&s.a_q, &s.a_v, &s.previous_x, &mut s.dk_x);
                apply_stage(&s.a_q, &s.a_v, &s.previous_u, &mut s.dk_u);
                // + B_i = [[0], [M^-1 S^T]]: the actuated columns.
                for (c, &j) in self.settings.actuated.iter().enumerate() {
                    for r in 0..n {
                        s.dk_u[(n + r, c)] += s.minv[(r, j)];
                    }
                }
                // Weighted sums, in place (nalgebra's axpy is for vectors).
                let w = RK4_WEIGHTS[stage];
                s.sum_x.zip_apply(&s.dk_x, |sum, dk| *sum += w * dk);
                s.sum_u.zip_apply(&s.dk_u, |sum, dk| *sum += w * dk);
            }
        }
        for i in 0..2 * n {
            let slope: f64 = (0..4).map(|stage| RK4_WEIGHTS[stage] * s.k[stage][i]).sum();
            next[i] = x[i] + tau / 6.0 * slope;
        }
        Ok(())
    }
}
