//! Goal sets: `[{"task name": goal, ...}, ...]` in JSON (`oxotica solve --goals`, batch solves),
//! each goal a list of numbers or a pose `{position, rpy | quaternion}` as in the YAML.

use std::path::Path;

use oxotica_core::Goal;

use crate::config::{ConfigError, GoalConfig};
use crate::end_pose::EndPoseProblem;
use crate::problem_core::TaskProblem;
use crate::task_stack::ProblemError;

/// One goal set: task names and their goals, in file order.
pub type GoalSet = Vec<(String, GoalConfig)>;

/// Parses a JSON array of goal sets; `file` names it in errors, with the set and the task.
pub fn parse_goal_sets(text: &str, file: &Path) -> Result<Vec<GoalSet>, ConfigError> {
    let raw: Vec<serde_json::Map<String, serde_json::Value>> = serde_json::from_str(text).map_err(|e| {
        ConfigError::new(file, "", format!("must hold a JSON array of goal sets ({{\"task\": goal}}): {e}"))
    })?;
    if raw.is_empty() {
        return Err(ConfigError::new(file, "", "holds no goal set"));
    }
    raw.into_iter()
        .enumerate()
        .map(|(i, set)| {
            set.into_iter()
                .map(|(task, goal)| {
                    let goal = serde_json::from_value(goal).map_err(|e| {
                        ConfigError::new(
                            file,
                            format!("[{i}].{task}"),
                            format!("a list of numbers or a pose {{position, rpy | quaternion}}: {e}"),
                        )
                    })?;
                    Ok((task, goal))
                })
                .collect()
        })
        .collect()
}

/// Sets every goal of `set` (set `index` of `file`, for errors) on the problem.
pub fn apply_goal_set(
    problem: &mut EndPoseProblem,
    set: &GoalSet,
    file: &Path,
    index: usize,
) -> Result<(), ConfigError> {
    apply_goal_set_with(set, file, index, |task, goal| problem.set_goal(task, goal))
}

/// Sets every goal of `set` through `set_goal` (any problem's: a trajectory's sets each goal
/// at every step).
pub fn apply_goal_set_with(
    set: &GoalSet,
    file: &Path,
    index: usize,
    mut set_goal: impl FnMut(&str, Goal<'_>) -> Result<(), ProblemError>,
) -> Result<(), ConfigError> {
    for (task, goal) in set {
        let err = |message: String| ConfigError::new(file, format!("[{index}].{task}"), message);
        goal.with_goal(|goal| set_goal(task, goal)).map_err(err)?.map_err(|e| err(e.to_string()))?;
    }
    Ok(())
}
