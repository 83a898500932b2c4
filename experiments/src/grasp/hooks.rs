//! What grasping adds to each cycle: intent prediction and repulsion points before shaping,
//! attach, carry and release after the solve, and the robot's clearance.

use nalgebra::{Isometry3, Point3};
use oxotica_autonomy::{BeforeShaping, CycleHooks};
use oxotica_core::collision::{PlacedShape, separation};
use oxotica_core::{FrameId, Goal};
use oxotica_problems::TaskId;

use super::config::{BinConfig, ToleranceConfig};
use super::grasp_frame::{grasp_rotation, nearest_grasp_yaw, yaw_error, yaw_of};
use super::objects::GraspState;
use oxotica_problems::TaskProblem;

/// Attach, carry and release objects; intent prediction and repulsion points (assisted).
pub struct Hooks {
    /// The grasp frame.
    pub frame: FrameId,
    /// The EffOri task that takes the grasp orientation.
    pub orient: TaskId,
    /// Intent prediction and repulsion on; otherwise the orientation follows the operator.
    pub assisted: bool,
    pub tolerance: ToleranceConfig,
    pub bin: BinConfig,
    pub dt: f64,
    /// The robot's collision shapes whose clearance is measured, on their link frames.
    pub robot_shapes: Vec<(FrameId, PlacedShape)>,
    pub repulsion_radius: f64,
    /// The cycle at which the trial is called off.
    pub t_end: usize,
}

impl CycleHooks<GraspState> for Hooks {
    fn before_shaping(&mut self, cycle: BeforeShaping<'_>, state: &mut GraspState) {
        let BeforeShaping { phi, problem, environment, .. } = cycle;
        let p = Point3::new(phi[0], phi[1], phi[2]);
        let yaw = if self.assisted {
            // Intent prediction: the closest object's grasp orientation (paper eq. 8).
            match (state.held, state.closest_object(&p)) {
                (None, Some(i)) if !state.objects[i].symmetric => {
                    nearest_grasp_yaw(yaw_of(&state.grasp_pose.rotation), state.objects[i].grasp_yaw)
                }
                _ => yaw_of(&state.grasp_pose.rotation),
            }
        } else {
            state.operator_yaw
        };
        let q = grasp_rotation(yaw);
        let quaternion = [q.i, q.j, q.k, q.w];
        // The orientation goal always fits EffOri; a refusal would be a scenario bug.
        let _ = problem.set_goal_of(self.orient, Goal::Values(&quaternion));
        if self.assisted {
            // Repulsion: the closest points of the obstacles within reach, as this cycle's e_tau.
            let target = if state.held.is_none() { state.closest_object(&p) } else { None };
            for (point, distance) in state.obstacle_points(&p, target) {
                if distance < self.repulsion_radius {
                    environment.extend_from_slice(point.coords.as_slice());
                }
            }
        }
    }

    fn after_solve(
        &mut self,
        t: usize,
        problem: &mut dyn TaskProblem,
        reached: &[f64],
        state: &mut GraspState,
    ) -> bool {
        let pose = *problem.kinematics().pose(self.frame);
        state.grasp_pose = pose;
        let p = Point3::new(reached[0], reached[1], reached[2]);
        match state.held {
            None => {
                if let Some(i) = state.closest_object(&p) {
                    let o = &state.objects[i];
                    let close = (o.grasp_point() - p).norm() < self.tolerance.position;
                    let aligned = yaw_error(yaw_of(&pose.rotation), o.grasp_yaw, o.symmetric) < self.tolerance.yaw;
                    if close && aligned {
                        let offset = pose.inv_mul(&o.pose);
                        state.held = Some(i);
                        state.held_offset = offset;
                        state.attach_times.push(t as f64 * self.dt);
                        state.events.push((t, format!("attach {}", state.objects[i].name)));
                    }
                }
            }
            Some(i) => {
                let carried = pose * state.held_offset;
                state.objects[i].pose = carried;
                problem.scene_mut().set_pose(state.objects[i].id, carried);
                state.moves.push((t, i, carried));
                let over = (p.x - self.bin.centre[0]).abs() < self.bin.half_size[0]
                    && (p.y - self.bin.centre[1]).abs() < self.bin.half_size[1]
                    && p.z < self.bin.release_height;
                if over {
                    let id = state.objects[i].id;
                    state.objects[i].in_bin = true;
                    problem.scene_mut().set_collides(id, false);
                    let in_bin = Isometry3::translation(self.bin.centre[0], self.bin.centre[1], 0.05);
                    problem.scene_mut().set_pose(id, in_bin);
                    state.moves.push((t, i, in_bin));
                    state.events.push((t, format!("release {} in the bin", state.objects[i].name)));
                    state.held = None;
                    state.placed += 1;
                }
            }
        }
        // Clearance of the robot to the posts and the objects it does not hold.
        let kinematics = problem.kinematics();
        let mut clearance = f64::INFINITY;
        for (frame, shape) in &self.robot_shapes {
            let link = kinematics.pose(*frame);
            for (_, post, post_pose) in &state.posts {
                if let Some(s) = separation(shape, link, post, post_pose) {
                    clearance = clearance.min(s.distance);
                }
            }
            for (k, o) in state.objects.iter().enumerate() {
                if o.in_bin || Some(k) == state.held {
                    continue;
                }
                if let Some(s) = separation(shape, link, &o.shape, &o.pose) {
                    clearance = clearance.min(s.distance);
                }
            }
        }
        state.clearance.push(clearance);
        state.placed == state.objects.len() || t + 1 >= self.t_end
    }
}
