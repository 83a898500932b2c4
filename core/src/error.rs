//! Typed errors of the core crate. Every message names the file, joint, link or frame it is about.

use std::path::PathBuf;

/// Errors building a robot model from a URDF or configuring which joints it controls.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("cannot read URDF '{path}': {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("cannot parse URDF{}: {message}", origin_suffix(.origin))]
    Parse { origin: Option<PathBuf>, message: String },
    #[error("URDF has no links")]
    NoLinks,
    #[error("duplicate {kind} name '{name}' in the URDF")]
    DuplicateName { kind: &'static str, name: String },
    #[error("joint '{joint}' refers to unknown {role} link '{link}'")]
    UnknownLink { joint: String, role: &'static str, link: String },
    #[error("link '{link}' has two parent joints: '{first}' and '{second}'")]
    TwoParents { link: String, first: String, second: String },
    #[error("the URDF has {count} root links ({names}); a robot needs exactly one (links with no parent joint)")]
    RootCount { count: usize, names: String },
    #[error("the joints form a cycle through link '{link}'")]
    Cycle { link: String },
    #[error("joint '{joint}' has unsupported joint type '{kind}' (supported: revolute, continuous, prismatic, fixed)")]
    UnsupportedJointType { joint: String, kind: &'static str },
    #[error("joint '{joint}': {what}")]
    InvalidJoint { joint: String, what: String },
    #[error("link '{link}': {what}")]
    InvalidLink { link: String, what: String },
    #[error("joint '{joint}' mimics unknown joint '{master}'")]
    UnknownMimicMaster { joint: String, master: String },
    #[error("mimic joints form a cycle through joint '{joint}'")]
    MimicCycle { joint: String },
    #[error("unknown joint '{name}'; movable joints are: {valid}")]
    UnknownJoint { name: String, valid: String },
    #[error("joint '{name}' cannot be controlled: {why}")]
    NotControllable { name: String, why: String },
    #[error("joint '{name}' is listed twice among the controlled joints")]
    DuplicateControlled { name: String },
    #[error("link '{link}' of '{}': {what}", urdf.display())]
    Mesh { link: String, urdf: PathBuf, what: String },
    #[error("SRDF '{}': {what}", path.display())]
    Srdf { path: PathBuf, what: String },
    #[error("joint '{name}' is controlled: held values are for the joints left out of the state")]
    HeldControlled { name: String },
    #[error("held value of joint '{name}' is not finite ({value})")]
    NonFiniteHeldValue { name: String, value: f64 },
    /// Any of the above, found in the URDF file `path`.
    #[error("URDF '{}': {source}", path.display())]
    InFile {
        path: PathBuf,
        #[source]
        source: Box<ModelError>,
    },
}

fn origin_suffix(origin: &Option<PathBuf>) -> String {
    origin.as_ref().map(|p| format!(" '{}'", p.display())).unwrap_or_default()
}

/// Errors registering frames with the kinematics or evaluating a state.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum KinematicsError {
    #[error("unknown frame '{name}'; frames are the robot's links: {valid}")]
    UnknownFrame { name: String, valid: String },
    #[error("state has {got} values, the robot controls {expected} joints ({names})")]
    StateLength { got: usize, expected: usize, names: String },
    #[error("state value {index} (joint '{joint}') is not finite ({value})")]
    NonFiniteState { index: usize, joint: String, value: f64 },
    #[error("frame offset of '{name}' is not finite")]
    NonFiniteOffset { name: String },
}

/// A bad plugin parameter block: where in the block (`frame`, `weights[2]`) and what is wrong.
/// Config loading prefixes the path with the entry's own (`problem.cost[2].params.`).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}{message}", if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct ParamError {
    /// Path inside the parameter block; empty for the block as a whole.
    pub path: String,
    pub message: String,
}

impl ParamError {
    pub fn at(path: impl Into<String>, message: impl Into<String>) -> Self {
        ParamError { path: path.into(), message: message.into() }
    }
}

/// An error and its causes as `context: error: cause`, each text once: oxotica's errors print
/// their source in their own message, which a plain walk of the chain would print again.
pub fn chain_text(err: &(dyn std::error::Error + 'static)) -> String {
    let mut text = String::new();
    let mut cause = Some(err);
    while let Some(e) = cause {
        let part = e.to_string();
        if !text.contains(&part) {
            if !text.is_empty() {
                text.push_str(": ");
            }
            text.push_str(&part);
        }
        cause = e.source();
    }
    text
}
