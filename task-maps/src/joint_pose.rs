//! JointPose, the paper's Nominal (eq. 12): joint positions minus a nominal posture.
//!
//! `phi = x_S - x_n` (one row per selected joint, rad or m), where `S` are the selected
//! controlled joints (`joints`, default all, in state order) and `x_n` the nominal values.
//! `J` is the selection matrix: `J[k, S_k] = 1`. Linear, never singular.
//! Goal: the nominal values (one per selected joint).

use nalgebra::DMatrixViewMut;
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::finite;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointPoseParams {
    /// Controlled joints to hold (default: all, in state order).
    #[serde(default)]
    pub joints: Option<Vec<String>>,
    /// Nominal values, one per selected joint (default zeros).
    #[serde(default)]
    pub nominal: Option<Vec<f64>>,
}

pub struct JointPose {
    joint_names: Option<Vec<String>>,
    nominal: Vec<f64>,
    /// State index of each row.
    columns: Vec<usize>,
    /// Whether the params gave the nominal posture.
    nominal_given: bool,
    set_up: bool,
}

impl FromParams for JointPose {
    type Params = JointPoseParams;
    fn from_params(params: JointPoseParams) -> Result<Self, ParamError> {
        if let Some(nominal) = &params.nominal {
            finite("nominal", nominal)?;
        }
        if let (Some(joints), Some(nominal)) = (&params.joints, &params.nominal)
            && joints.len() != nominal.len()
        {
            return Err(ParamError::at("nominal", format!("{} values for {} joints", nominal.len(), joints.len())));
        }
        let nominal_given = params.nominal.is_some();
        let nominal = params.nominal.unwrap_or_default();
        Ok(JointPose { joint_names: params.joints, nominal, nominal_given, columns: Vec::new(), set_up: false })
    }
}

impl TaskMap for JointPose {
    fn goal_param(&self) -> Option<&'static str> {
        self.nominal_given.then_some("nominal")
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        let controlled = kinematics.robot().controlled_joint_names();
        self.columns = match &self.joint_names {
            None => (0..controlled.len()).collect(),
            Some(names) => names
                .iter()
                .map(|name| {
                    controlled.iter().position(|c| c == name).ok_or_else(|| {
                        TaskMapError::Invalid(format!(
                            "joint '{name}' is not controlled; controlled joints: {}",
                            controlled.join(", ")
                        ))
                    })
                })
                .collect::<Result<_, _>>()?,
        };
        if self.nominal.is_empty() {
            self.nominal = vec![0.0; self.columns.len()];
        } else if self.nominal.len() != self.columns.len() {
            return Err(TaskMapError::Invalid(format!(
                "the nominal posture (its goal) has {} values for {} joints",
                self.nominal.len(),
                self.columns.len()
            )));
        }
        self.set_up = true;
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        self.columns.len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        for (k, (&c, &nominal)) in self.columns.iter().zip(&self.nominal).enumerate() {
            phi[k] = ctx.x[c] - nominal;
        }
        if let Some(mut j) = jacobian {
            j.fill(0.0);
            for (k, &c) in self.columns.iter().enumerate() {
                j[(k, c)] = 1.0;
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        if !self.set_up {
            // A config's `goal:` comes before set-up, when the joints are not yet counted (with
            // `joints` they are): set-up checks the count against the robot.
            let count = match (&self.joint_names, goal) {
                (Some(names), _) => names.len(),
                (None, Goal::Values(v)) => v.len(),
                (None, Goal::Pose(_)) => {
                    return Err(GoalError::Shape("a posture needs joint values, got a pose".into()));
                }
            };
            self.nominal = goal.values(count)?.to_vec();
            return Ok(());
        }
        let values = goal.values(self.columns.len())?;
        self.nominal.copy_from_slice(values);
        Ok(())
    }
}

inventory::submit! { TaskMapPlugin::new::<JointPose>("JointPose", "Joint positions minus a nominal posture (the paper's Nominal; one row per joint).", "nominal: [0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0]\n") }
