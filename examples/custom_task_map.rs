//! A task map written outside the library: keep the elbow up.
//!
//! `ElbowHeight` is `phi = h_min - z_elbow(x)` (1 row, m): the height of a frame (by default
//! the LWR's elbow, `lwr_link_4`, at joint A4) below a minimum height. As an inequality
//! `phi <= 0` it keeps the elbow at least `h_min` high; as a cost it pulls it towards `h_min`.
//! Jacobian: `dz/dx` is the z row of the frame's linear Jacobian, so `J = -J_v[z]`.
//!
//! The example registers the map with one `inventory::submit!`, finds it in the registry by
//! name, builds it from a YAML parameter block, runs the finite-difference Jacobian suite on
//! it, and solves `examples/elbow_height.yaml`, a problem that uses it by name. Run it with
//! `cargo run --example custom_task_map`; it exits non-zero if the check or the solve fails.

use std::process::ExitCode;
use std::sync::Arc;

use oxotica::prelude::*;
use oxotica::problems::config::build_plugin;
use serde::Deserialize;

/// The YAML parameter block. `deny_unknown_fields` turns a typo into an error naming the key.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ElbowHeightParams {
    /// Frame whose height is kept (default: the LWR elbow).
    #[serde(default = "default_frame")]
    frame: String,
    /// Minimum height `h_min` (m).
    min_height: f64,
}

fn default_frame() -> String {
    "lwr_link_4".into()
}

struct ElbowHeight {
    frame_name: String,
    min_height: f64,
    frame: Option<FrameId>,
}

impl FromParams for ElbowHeight {
    type Params = ElbowHeightParams;
    fn from_params(params: ElbowHeightParams) -> Result<Self, ParamError> {
        if !params.min_height.is_finite() {
            return Err(ParamError::at("min_height", "must be finite"));
        }
        Ok(ElbowHeight { frame_name: params.frame, min_height: params.min_height, frame: None })
    }
}

impl TaskMap for ElbowHeight {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        // Register the frame once; every evaluation then reads the shared forward pass.
        self.frame = Some(kinematics.add_frame(FrameRequest::link(&self.frame_name))?);
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        1
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.expect("setup ran");
        phi[0] = self.min_height - ctx.kinematics.pose(frame).translation.z;
        if let Some(mut j) = jacobian {
            let z_row = ctx.kinematics.frame_jacobian(frame).row(2);
            for k in 0..z_row.len() {
                j[(0, k)] = -z_row[k];
            }
        }
    }

    /// The goal is the minimum height.
    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.min_height = goal.values(1)?[0];
        Ok(())
    }
}

// The one line that makes `ElbowHeight` a plugin: listed by the registry, usable by name.
oxotica::inventory::submit! { TaskMapPlugin::new::<ElbowHeight>("ElbowHeight", "Minimum height minus a frame's height (1 row, m).", "frame: lwr_link_4\nmin_height: 0.6\n") }

fn main() -> ExitCode {
    let names: Vec<&str> = oxotica::task_map_plugins().iter().map(|p| p.name).collect();
    println!("registered task maps: {}", names.join(", "));
    let plugin = match oxotica::task_map_plugin("ElbowHeight") {
        Ok(plugin) => plugin,
        Err(e) => {
            eprintln!("the custom map is not registered: {e}");
            return ExitCode::FAILURE;
        }
    };

    let params = serde_yaml_ng::from_str("frame: lwr_link_4\nmin_height: 0.7\n").expect("valid YAML");
    let mut map = build_plugin(plugin, &params).expect("valid params");
    let robot = Arc::new(Robot::from_urdf_str(oxotica::KUKA_LWR_URDF).expect("bundled model"));
    let report = oxotica::testing::check_jacobian(map.as_mut(), robot, 200, 1).expect("setup");
    println!(
        "ElbowHeight: {} states, max |J - J_fd| = {:.2e}, max relative error {:.2e}, skipped {}: {}",
        report.samples,
        report.max_abs_error,
        report.max_rel_error,
        report.skipped,
        if report.passed() { "ok" } else { "FAIL" }
    );

    let typo = build_plugin(plugin, &serde_yaml_ng::from_str("min_hieght: 0.7").expect("valid YAML"));
    if let Err(e) = typo {
        println!("a typo in the params is reported: {e}");
    }
    if !report.passed() {
        return ExitCode::FAILURE;
    }

    // The map by name in a YAML problem: reach low while the elbow stays up.
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/elbow_height.yaml");
    let mut composed = match oxotica::problems::load(&config).and_then(oxotica::problems::Composed::end_pose) {
        Ok(composed) => composed,
        Err(e) => {
            eprintln!("{e}");
            return ExitCode::FAILURE;
        }
    };
    let start = composed.problem.start().to_vec();
    let result = composed.solver.solve(&mut composed.problem, &start);
    let elbow = {
        use oxotica::solvers::Problem;
        composed.problem.evaluate(&result.x, false).expect("a valid state");
        let kinematics = composed.problem.kinematics();
        kinematics.pose(kinematics.frame_id("lwr_link_4").expect("registered by ElbowHeight")).translation.z
    };
    println!(
        "elbow_height.yaml with {}: {:?} in {} iterations, reach cost {:.2e}, elbow at {elbow:.3} m, constraint violation {:.1e}",
        composed.solver_name, result.status, result.iterations, result.cost, result.max_violation
    );
    if result.status == oxotica::solvers::Status::Converged && result.max_violation <= 1e-6 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
