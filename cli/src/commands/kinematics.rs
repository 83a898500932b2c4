//! `oxotica kinematics`: pose and geometric Jacobian of one frame at given joint states.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use nalgebra::Matrix6xX;
use serde::Serialize;

use oxotica::{FrameRequest, Kinematics, Robot};

#[derive(Debug, clap::Args)]
pub struct KinematicsArgs {
    /// URDF file of the robot; the world frame is its root link.
    #[arg(long)]
    pub urdf: PathBuf,
    /// Link whose pose and Jacobian to print.
    #[arg(long)]
    pub frame: String,
    /// Express the frame (pose and Jacobian) in this link's frame instead of the world.
    #[arg(long, value_name = "LINK")]
    pub relative_to: Option<String>,
    /// One configuration, comma-separated, in the order of the controlled joints.
    #[arg(long, allow_hyphen_values = true, conflicts_with = "q_file", required_unless_present = "q_file")]
    pub q: Option<String>,
    /// JSON file holding an array of configurations (arrays of numbers).
    #[arg(long, value_name = "FILE.json")]
    pub q_file: Option<PathBuf>,
    /// Controlled joints, comma-separated (default: the URDF's movable joints in file order;
    /// the others are held at 0).
    #[arg(long, value_delimiter = ',')]
    pub joints: Option<Vec<String>>,
}

/// One configuration's result, in the CLI's JSON shape.
#[derive(Debug, Serialize, PartialEq)]
pub struct FrameReport {
    pub q: Vec<f64>,
    pub position: [f64; 3],
    /// Row-major.
    pub rotation: [[f64; 3]; 3],
    /// Six rows (linear first), one column per controlled joint.
    pub jacobian: Vec<Vec<f64>>,
}

/// Runs the command and returns the JSON text to print.
pub fn run(args: &KinematicsArgs) -> Result<String> {
    let mut robot = Robot::from_urdf_file(&args.urdf)?;
    if let Some(joints) = &args.joints {
        robot = robot.with_controlled_joints(joints)?;
    }
    let robot = Arc::new(robot);
    let mut kin = Kinematics::new(robot.clone());
    let mut request = FrameRequest::link(&args.frame);
    if let Some(base) = &args.relative_to {
        request = request.relative_to(base, nalgebra::Isometry3::identity());
    }
    let frame = kin.add_frame(request)?;

    let configurations = match (&args.q, &args.q_file) {
        (Some(q), _) => vec![parse_q(q)?],
        (None, Some(path)) => read_q_file(path)?,
        (None, None) => bail!("give the joint values with --q or --q-file"),
    };
    let mut jacobian = Matrix6xX::zeros(robot.dof());
    let mut reports = Vec::with_capacity(configurations.len());
    for (i, q) in configurations.into_iter().enumerate() {
        let context = || match &args.q_file {
            Some(path) => format!("configuration {i} of '{}'", path.display()),
            None => "--q".to_string(),
        };
        kin.update(&q).with_context(context)?;
        kin.jacobian(frame, &mut jacobian);
        let pose = kin.pose(frame);
        if !(pose.to_homogeneous().iter().chain(jacobian.iter()).all(|v| v.is_finite())) {
            bail!("{}: the pose of '{}' overflows (joint values too large for the model)", context(), args.frame);
        }
        let r = pose.rotation.to_rotation_matrix();
        reports.push(FrameReport {
            position: pose.translation.vector.into(),
            rotation: [0, 1, 2].map(|row| [0, 1, 2].map(|col| r[(row, col)])),
            jacobian: (0..6).map(|row| jacobian.row(row).iter().copied().collect()).collect(),
            q,
        });
    }
    let json = if args.q.is_some() {
        serde_json::to_string_pretty(&reports[0])
    } else {
        serde_json::to_string_pretty(&reports)
    };
    Ok(json?)
}

/// Parses `v1,v2,...`; every value must be a finite number.
pub fn parse_q(text: &str) -> Result<Vec<f64>> {
    text.split(',')
        .enumerate()
        .map(|(i, item)| {
            let item = item.trim();
            let value: f64 = item.parse().map_err(|_| anyhow::anyhow!("--q value {i} ('{item}') is not a number"))?;
            if !value.is_finite() {
                bail!("--q value {i} ('{item}') is not finite");
            }
            Ok(value)
        })
        .collect()
}

fn read_q_file(path: &Path) -> Result<Vec<Vec<f64>>> {
    let text =
        oxotica::model::files::read_text(path).with_context(|| format!("cannot read --q-file '{}'", path.display()))?;
    let configurations: Vec<Vec<f64>> = serde_json::from_str(&text).with_context(|| {
        format!("'{}' must hold a JSON array of configurations (arrays of numbers)", path.display())
    })?;
    if configurations.is_empty() {
        bail!("'{}' holds no configuration", path.display());
    }
    Ok(configurations)
}
