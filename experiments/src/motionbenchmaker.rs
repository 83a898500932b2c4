//! MotionBenchMaker problems (Chamzas et al., RA-L 2022) as VAMP's repository ships them: a
//! `problems.tar.bz2` (or the folder it unpacks to) holding `problems/<family>/sceneNNNN.yaml`
//! (a MoveIt planning scene: the world's collision objects) and `requestNNNN.yaml` (a MoveIt
//! motion-plan request: the start state and a joint-space goal) for each problem.
//!
//! What is read of them: every collision object's primitives (box, sphere, cylinder: MoveIt's
//! `SolidPrimitive` dimensions), placed at the object's `pose` times each primitive's pose, in
//! the robot's root frame (an object in another frame is refused); the start's joint state; the
//! first goal's joint constraints. Meshes, cones, planes and attached objects are refused with
//! the file and the object named. The scene's allowed-collision matrix is not read: the robot's
//! SRDF says which of its links are checked against each other, and every robot link is
//! checked against every object.

use std::collections::BTreeMap;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use nalgebra::Isometry3;
use oxotica_problems::SamplingProblem;
use oxotica_problems::config::{Config, ObjectConfig, PoseConfig, ProblemKind, ShapeConfig, parse_yaml};
use oxotica_solvers::StateSpace;
use serde::Deserialize;

/// How far outside a joint limit a start or goal may be and still count, clamped onto it (the
/// archives round to 1e-5 rad; MoveIt itself takes 0.05 rad, `start_state_max_bounds_error`).
const LIMIT_TOLERANCE: f64 = 1e-4;

/// The most a problem file may hold, and the most the archive may unpack to (a bzip2 bomb is
/// refused, not unpacked).
const FILE_LIMIT: u64 = 16 << 20;
const ARCHIVE_LIMIT: u64 = 1 << 30;

/// One problem: a scene and a request.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The folder's name, e.g. `bookshelf_small_ur5`.
    pub family: String,
    pub index: u32,
    /// The scene's collision objects as oxotica scene objects (`<id>` or `<id>/<k>` for an
    /// object of several primitives).
    pub objects: Vec<ObjectConfig>,
    /// The start state's joint values, by joint name.
    pub start: BTreeMap<String, f64>,
    /// The goal's joint values, by joint name.
    pub goal: BTreeMap<String, f64>,
    /// The request's planning group.
    pub group: String,
}

/// What is wrong where.
#[derive(Debug, thiserror::Error)]
#[error("{file}: {why}")]
pub struct Error {
    pub file: String,
    pub why: String,
}

fn error(file: impl Into<String>, why: impl Into<String>) -> Error {
    Error { file: file.into(), why: why.into() }
}

#[derive(Deserialize)]
struct Scene {
    world: World,
    #[serde(default)]
    robot_state: Option<RobotState>,
}

#[derive(Deserialize)]
struct RobotState {
    #[serde(default)]
    attached_collision_objects: Vec<serde_yaml_ng::Value>,
}

#[derive(Deserialize)]
struct World {
    #[serde(default)]
    collision_objects: Vec<CollisionObject>,
}

#[derive(Deserialize)]
struct Header {
    #[serde(default)]
    frame_id: String,
}

#[derive(Deserialize)]
struct CollisionObject {
    id: String,
    #[serde(default)]
    header: Option<Header>,
    #[serde(default)]
    pose: Option<Pose>,
    #[serde(default)]
    primitives: Vec<Primitive>,
    #[serde(default)]
    primitive_poses: Vec<Pose>,
    #[serde(default)]
    meshes: Vec<serde_yaml_ng::Value>,
    #[serde(default)]
    planes: Vec<serde_yaml_ng::Value>,
}

#[derive(Deserialize)]
struct Primitive {
    #[serde(rename = "type")]
    kind: String,
    dimensions: Vec<f64>,
}

/// A ROS pose: a position and an `[x, y, z, w]` quaternion.
#[derive(Deserialize)]
struct Pose {
    position: [f64; 3],
    orientation: [f64; 4],
}

impl Pose {
    /// Checked as a config's pose is (finite, moderate, a non-zero quaternion).
    fn isometry(&self) -> Result<Isometry3<f64>, String> {
        PoseConfig { position: self.position, rpy: None, quaternion: Some(self.orientation) }.to_isometry()
    }
}

#[derive(Deserialize)]
struct Request {
    #[serde(default)]
    group_name: String,
    start_state: StartState,
    goal_constraints: Vec<GoalConstraints>,
}

#[derive(Deserialize)]
struct StartState {
    joint_state: JointState,
}

#[derive(Deserialize)]
struct JointState {
    name: Vec<String>,
    position: Vec<f64>,
}

#[derive(Deserialize)]
struct GoalConstraints {
    #[serde(default)]
    joint_constraints: Vec<JointConstraint>,
    #[serde(default)]
    position_constraints: Vec<serde_yaml_ng::Value>,
    #[serde(default)]
    orientation_constraints: Vec<serde_yaml_ng::Value>,
}

#[derive(Deserialize)]
struct JointConstraint {
    joint_name: String,
    position: f64,
}

/// The scene's collision objects as oxotica objects; `root` is the robot's root link (the
/// frame the objects must be given in, or none).
fn scene_objects(scene: &Scene, file: &str, root: &str) -> Result<Vec<ObjectConfig>, Error> {
    if scene.robot_state.as_ref().is_some_and(|s| !s.attached_collision_objects.is_empty()) {
        return Err(error(file, "robot_state.attached_collision_objects: attached objects are not supported"));
    }
    let mut objects = Vec::new();
    for (i, object) in scene.world.collision_objects.iter().enumerate() {
        let at = format!("world.collision_objects[{i}] ('{}')", object.id);
        let frame = object.header.as_ref().map_or("", |h| h.frame_id.as_str());
        if !(frame.is_empty() || frame == root) {
            return Err(error(file, format!("{at}: in frame '{frame}'; only the robot's root '{root}' is supported")));
        }
        if !object.meshes.is_empty() || !object.planes.is_empty() {
            return Err(error(file, format!("{at}: meshes and planes are not supported, only primitives")));
        }
        if object.primitives.len() != object.primitive_poses.len() {
            let why =
                format!("{} primitives but {} primitive_poses", object.primitives.len(), object.primitive_poses.len());
            return Err(error(file, format!("{at}: {why}")));
        }
        let base = match &object.pose {
            Some(pose) => pose.isometry().map_err(|e| error(file, format!("{at}.pose: {e}")))?,
            None => Isometry3::identity(),
        };
        for (k, (primitive, pose)) in object.primitives.iter().zip(&object.primitive_poses).enumerate() {
            let at = format!("{at}.primitives[{k}]");
            let pose = base * pose.isometry().map_err(|e| error(file, format!("{at}: {e}")))?;
            let shape = primitive_shape(primitive).map_err(|e| error(file, format!("{at}: {e}")))?;
            let name = if object.primitives.len() == 1 { object.id.clone() } else { format!("{}/{k}", object.id) };
            let q = pose.rotation.into_inner().coords;
            let t = pose.translation.vector;
            objects.push(ObjectConfig {
                name,
                shape: Some(shape),
                pose: PoseConfig { position: [t.x, t.y, t.z], rpy: None, quaternion: Some([q.x, q.y, q.z, q.w]) },
                collides: true,
            });
        }
    }
    Ok(objects)
}

/// MoveIt's `SolidPrimitive`: a box's three sides, a sphere's radius, a cylinder's height
/// and radius (along z, as ours).
fn primitive_shape(p: &Primitive) -> Result<ShapeConfig, String> {
    let d = &p.dimensions;
    if let Some(bad) = d.iter().find(|v| !(v.is_finite() && **v > 0.0)) {
        return Err(format!("dimensions must be positive and finite, got {bad}"));
    }
    let want = |n: usize| {
        if d.len() == n { Ok(()) } else { Err(format!("a {} takes {n} dimensions, got {}", p.kind, d.len())) }
    };
    match p.kind.as_str() {
        "box" => want(3).map(|_| ShapeConfig::Box { size: [d[0], d[1], d[2]] }),
        "sphere" => want(1).map(|_| ShapeConfig::Sphere { radius: d[0] }),
        "cylinder" => want(2).map(|_| ShapeConfig::Cylinder { radius: d[1], length: d[0] }),
        other => Err(format!("primitive type '{other}' is not supported (box, sphere, cylinder)")),
    }
}

/// Joint values by name.
type JointValues = BTreeMap<String, f64>;

/// The request's start state and goal.
fn request_states(request: &Request, file: &str) -> Result<(JointValues, JointValues), Error> {
    let js = &request.start_state.joint_state;
    if js.name.len() != js.position.len() {
        let why = format!("start_state.joint_state: {} names but {} positions", js.name.len(), js.position.len());
        return Err(error(file, why));
    }
    let finite = |name: &str, v: f64, at: &str| {
        if v.is_finite() { Ok(v) } else { Err(error(file, format!("{at}: joint '{name}' is not finite ({v})"))) }
    };
    let mut start = BTreeMap::new();
    for (name, &v) in js.name.iter().zip(&js.position) {
        start.insert(name.clone(), finite(name, v, "start_state.joint_state")?);
    }
    let Some(goal) = request.goal_constraints.first() else {
        return Err(error(file, "goal_constraints: no goal"));
    };
    if !goal.position_constraints.is_empty() || !goal.orientation_constraints.is_empty() {
        return Err(error(file, "goal_constraints[0]: only joint constraints are supported"));
    }
    if goal.joint_constraints.is_empty() {
        return Err(error(file, "goal_constraints[0].joint_constraints: empty"));
    }
    let mut values = BTreeMap::new();
    for c in &goal.joint_constraints {
        values.insert(c.joint_name.clone(), finite(&c.joint_name, c.position, "goal_constraints[0]")?);
    }
    Ok((start, values))
}

/// Each problem file's text and the name it is shown by, by `(family, file name)`.
type ProblemFiles = BTreeMap<(String, String), (String, String)>;

/// The problem files from an archive or a folder.
fn problem_files(path: &Path) -> Result<ProblemFiles, Error> {
    let shown = path.display().to_string();
    let mut files = BTreeMap::new();
    // A member is shown as `archive:member`, a file of a folder by its path.
    let mut keep = |member: &Path, shown_as: String, text: String| {
        let parts: Vec<&str> = member.iter().filter_map(|p| p.to_str()).collect();
        if let [.., family, name] = parts[..]
            && name.ends_with(".yaml")
        {
            files.insert((family.to_string(), name.to_string()), (shown_as, text));
        }
    };
    if path.is_dir() {
        for family in read_dir(path.join("problems").as_path()).or_else(|_| read_dir(path))? {
            if !family.is_dir() {
                continue;
            }
            for file in read_dir(&family)? {
                if file.extension().is_some_and(|e| e == "yaml") {
                    let text = oxotica_core::files::read_text(&file)
                        .map_err(|e| error(file.display().to_string(), e.to_string()))?;
                    keep(&file, file.display().to_string(), text);
                }
            }
        }
        return Ok(files);
    }
    let archive = fs::File::open(path).map_err(|e| error(&shown, format!("cannot open: {e}")))?;
    let unpacked = bzip2::read::BzDecoder::new(archive).take(ARCHIVE_LIMIT);
    let mut tar = tar::Archive::new(unpacked);
    let entries = tar.entries().map_err(|e| error(&shown, format!("not a tar.bz2 archive: {e}")))?;
    for entry in entries {
        let mut entry = entry.map_err(|e| error(&shown, format!("not a readable tar.bz2 archive: {e}")))?;
        if !entry.header().entry_type().is_file() {
            continue;
        }
        let member = entry.path().map_err(|e| error(&shown, format!("a member's name: {e}")))?.into_owned();
        if entry.size() > FILE_LIMIT {
            return Err(error(&shown, format!("{}: larger than {} MB", member.display(), FILE_LIMIT >> 20)));
        }
        let mut text = String::new();
        entry
            .read_to_string(&mut text)
            .map_err(|e| error(&shown, format!("{}: cannot read as UTF-8 text: {e}", member.display())))?;
        let shown_as = format!("{shown}:{}", member.display());
        keep(&member, shown_as, text);
    }
    Ok(files)
}

fn read_dir(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    let entries =
        fs::read_dir(dir).map_err(|e| error(dir.display().to_string(), format!("cannot read the folder: {e}")))?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    paths.sort();
    Ok(paths)
}

/// The index in a `sceneNNNN.yaml` / `requestNNNN.yaml` name, and which of the two it is.
fn classify(name: &str) -> Option<(bool, u32)> {
    let stem = name.strip_suffix(".yaml")?;
    let (is_scene, digits) = match (stem.strip_prefix("scene"), stem.strip_prefix("request")) {
        (Some(d), _) => (true, d),
        (_, Some(d)) => (false, d),
        _ => return None,
    };
    Some((is_scene, digits.parse().ok()?))
}

/// One problem from a scene's and a request's text (the files' names for errors); `root` is
/// the robot's root link. Its family and index are left empty.
pub fn parse(
    scene_text: &str,
    scene_file: &str,
    request_text: &str,
    request_file: &str,
    root: &str,
) -> Result<Problem, Error> {
    let scene: Scene = parse_yaml(scene_text, Path::new(scene_file)).map_err(|e| error(scene_file, e.to_string()))?;
    let request: Request =
        parse_yaml(request_text, Path::new(request_file)).map_err(|e| error(request_file, e.to_string()))?;
    let (start, goal) = request_states(&request, request_file)?;
    Ok(Problem {
        family: String::new(),
        index: 0,
        objects: scene_objects(&scene, scene_file, root)?,
        start,
        goal,
        group: request.group_name,
    })
}

/// Every problem of the archive or folder at `path`, by family and index; `root` is the
/// robot's root link. A scene without its request (or the other way round) is an error.
pub fn read(path: &Path, root: &str) -> Result<Vec<Problem>, Error> {
    let files = problem_files(path)?;
    let mut scenes = BTreeMap::new();
    let mut requests = BTreeMap::new();
    for ((family, name), (shown, text)) in &files {
        match classify(name) {
            Some((true, index)) => scenes.insert((family.clone(), index), (shown, text)),
            Some((false, index)) => requests.insert((family.clone(), index), (shown, text)),
            None => None,
        };
    }
    if scenes.is_empty() {
        return Err(error(path.display().to_string(), "no problems/<family>/sceneNNNN.yaml in it"));
    }
    let mut problems = Vec::with_capacity(scenes.len());
    for ((family, index), (scene_file, scene_text)) in &scenes {
        let Some((request_file, request_text)) = requests.remove(&(family.clone(), *index)) else {
            return Err(error(scene_file.as_str(), format!("no request{index:04}.yaml beside it")));
        };
        let mut problem = parse(scene_text, scene_file, request_text, request_file, root)?;
        (problem.family, problem.index) = (family.clone(), *index);
        problems.push(problem);
    }
    if let Some(((family, index), (file, _))) = requests.into_iter().next() {
        return Err(error(file.as_str(), format!("no scene{index:04}.yaml beside it in '{family}'")));
    }
    Ok(problems)
}

/// The problem's config: `base` (a Sampling config of the robot; `space` is its problem) with the problem's scene, start, goal and the
/// non-group joints held where its start state has them.
pub fn config(base: &Config, problem: &Problem, space: &SamplingProblem) -> Result<Config, String> {
    let robot = space.kinematics().robot();
    let group: Vec<String> = robot.controlled_joint_names().iter().map(|s| s.to_string()).collect();
    let (lower, upper) = space.bounds();
    let state = |values: &BTreeMap<String, f64>, what: &str| -> Result<Vec<f64>, String> {
        group
            .iter()
            .enumerate()
            .map(|(j, name)| {
                let v = *values.get(name).ok_or_else(|| format!("the {what} does not give joint '{name}'"))?;
                // Within the tolerance a value is moved onto its limit; beyond it the
                // problem's composition refuses it, naming the joint.
                let inside = v >= lower[j] - LIMIT_TOLERANCE && v <= upper[j] + LIMIT_TOLERANCE;
                Ok(if inside { v.clamp(lower[j], upper[j]) } else { v })
            })
            .collect()
    };
    let mut config = base.clone();
    config.robot.start = Some(state(&problem.start, "start state")?);
    let goal = state(&problem.goal, "goal")?;
    let model = robot.model();
    config.robot.held = problem
        .start
        .iter()
        .filter(|(name, _)| !group.contains(name))
        .filter(|(name, _)| {
            model
                .joint_index(name)
                .is_some_and(|j| model.joints()[j].kind().is_movable() && model.joints()[j].mimic().is_none())
        })
        .map(|(name, v)| (name.clone(), *v))
        .collect();
    config.scene = problem.objects.clone();
    let ProblemKind::Sampling(sampling) = &mut config.problem.kind else {
        return Err("problem.type must be Sampling".into());
    };
    sampling.goals = vec![goal];
    Ok(config)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCENE: &str = "
world:
  collision_objects:
    - id: shelf
      header: {frame_id: base_link}
      pose: {position: [1, 0, 0], orientation: [0, 0, 0, 1]}
      primitives:
        - {type: box, dimensions: [0.2, 0.4, 0.6]}
        - {type: cylinder, dimensions: [0.14, 0.03]}
      primitive_poses:
        - {position: [0, 0, 0.5], orientation: [0, 0, 0, 1]}
        - {position: [0, 0.1, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
";

    fn scene(text: &str) -> Result<Vec<ObjectConfig>, Error> {
        let scene: Scene = parse_yaml(text, Path::new("s.yaml")).map_err(|e| error("s.yaml", e.to_string()))?;
        scene_objects(&scene, "s.yaml", "base_link")
    }

    #[test]
    fn primitives_are_placed_by_the_object_pose_times_their_own() {
        let objects = scene(SCENE).unwrap();
        assert_eq!(objects.len(), 2);
        assert_eq!(objects[0].name, "shelf/0");
        assert_eq!(objects[0].pose.position, [1.0, 0.0, 0.5]);
        assert!(matches!(objects[0].shape, Some(ShapeConfig::Box { size: [0.2, 0.4, 0.6] })));
        // MoveIt's cylinder is [height, radius].
        assert!(matches!(objects[1].shape, Some(ShapeConfig::Cylinder { radius: 0.03, length: 0.14 })));
        assert_eq!(objects[1].pose.position, [1.0, 0.1, 0.0]);
    }

    #[test]
    fn what_cannot_be_represented_is_refused_with_the_object_named() {
        let other_frame = SCENE.replace("frame_id: base_link", "frame_id: table");
        assert!(scene(&other_frame).unwrap_err().to_string().contains("'shelf'): in frame 'table'"));
        let cone = SCENE.replace("type: cylinder", "type: cone");
        assert!(scene(&cone).unwrap_err().to_string().contains("primitive type 'cone'"));
        let flat = SCENE.replace("[0.2, 0.4, 0.6]", "[0.2, 0.0, 0.6]");
        assert!(scene(&flat).unwrap_err().to_string().contains("positive and finite"));
        let missing_pose = SCENE.replace(
            "        - {position: [0, 0.1, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}\n",
            "",
        );
        assert!(scene(&missing_pose).unwrap_err().to_string().contains("2 primitives but 1 primitive_poses"));
        let zero_quaternion = SCENE
            .replace("orientation: [0, 0, 0, 1]}\n      primitives", "orientation: [0, 0, 0, 0]}\n      primitives");
        assert!(
            scene(&zero_quaternion)
                .unwrap_err()
                .to_string()
                .contains("pose: quaternion [x, y, z, w] must be finite and non-zero")
        );
    }

    #[test]
    fn a_request_gives_the_start_and_the_joint_goal() {
        let text = "
group_name: manipulator
start_state: {joint_state: {name: [a, b], position: [0.5, -1]}}
goal_constraints:
  - joint_constraints: [{joint_name: a, position: 1.5}, {joint_name: b, position: 0.25}]
";
        let request: Request = parse_yaml(text, Path::new("r.yaml")).unwrap();
        let (start, goal) = request_states(&request, "r.yaml").unwrap();
        assert_eq!((start["a"], start["b"], goal["a"], goal["b"]), (0.5, -1.0, 1.5, 0.25));
        let short = text.replace("position: [0.5, -1]", "position: [0.5]");
        let request: Request = parse_yaml(&short, Path::new("r.yaml")).unwrap();
        assert!(request_states(&request, "r.yaml").unwrap_err().to_string().contains("2 names but 1 positions"));
    }

    #[test]
    fn file_names_give_the_index() {
        assert_eq!(classify("scene0042.yaml"), Some((true, 42)));
        assert_eq!(classify("request0007.yaml"), Some((false, 7)));
        assert_eq!(classify("notes.yaml"), None);
    }
}
