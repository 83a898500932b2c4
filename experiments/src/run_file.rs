//! Run files: what the browser viewer replays (`oxotica view`, `spray --view`, `grasp --view`,
//! `solve --run-file`, the live session's recording). One JSON document, format
//! `oxotica-run`, version [`RUN_VERSION`] (documented in `docs/run-file.md`):
//!
//! - `robot`: its links' visual shapes (in the link frame) and its joints (origin, axis and how
//!   the state drives each: `q = multiplier * x[column] + offset`), so the viewer computes the
//!   forward kinematics of each cycle's state `x` itself: a cycle is a handful of numbers;
//! - `scene`: the problem's objects with their start poses;
//! - `wall` (spraying): the wall's frame, the deposition grid and the nominal layer, so the
//!   viewer builds the paint layer with the same Gaussian deposit as the heat maps;
//! - `runs`: one per mode, each cycle's state, human point, shaped target and reached point
//!   (world coordinates), the objects moved that cycle, and events (attach, release, a failed
//!   solve, a rejected input).
//!
//! Numbers are rounded to 1e-6 (a micrometre, a microradian): the file stays small and a
//! replay is exact to far below a pixel.

use nalgebra::{Isometry3, Point3};
use oxotica_core::robot::MAX_SHAPE_SIZE;
use oxotica_core::{Geometry, JointKind, Robot, Scene};
use serde::{Deserialize, Serialize};

/// The format name every run file starts with.
pub const RUN_FORMAT: &str = "oxotica-run";
/// The version this build writes and reads.
pub const RUN_VERSION: u32 = 1;

/// A pose as `[x, y, z, qx, qy, qz, qw]`.
pub type Pose = [f64; 7];

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunFile {
    pub format: String,
    pub version: u32,
    /// `spray`, `grasp`, `solve` or `live`.
    pub kind: String,
    pub title: String,
    /// Cycles per second (the replay's real-time speed).
    pub rate: f64,
    pub robot: RobotView,
    pub scene: Vec<ShapeView>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wall: Option<WallView>,
    /// The grasping bin (centre and half size on the table, release height).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bin: Option<BinView>,
    pub runs: Vec<RunView>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotView {
    pub name: String,
    /// The root link's pose in the world.
    pub base: Pose,
    pub links: Vec<LinkView>,
    /// In an order where a joint's parent link is placed before it.
    pub joints: Vec<JointView>,
    /// Names of the state's columns.
    pub state: Vec<String>,
    /// The link drawn at the root.
    pub root: usize,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinkView {
    pub name: String,
    pub visuals: Vec<ShapeView>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointView {
    pub name: String,
    /// `revolute` (also continuous), `prismatic` or `fixed`.
    pub kind: String,
    pub parent: usize,
    pub child: usize,
    /// The child's frame in the parent's at `q = 0`.
    pub origin: Pose,
    pub axis: [f64; 3],
    /// `q = multiplier * x[column] + offset`; `offset` alone without a column.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub column: Option<usize>,
    pub multiplier: f64,
    pub offset: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeView {
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub name: String,
    /// In the link frame (robot visuals) or the world (scene objects).
    pub pose: Pose,
    pub geometry: GeometryView,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rgba: Option<[f64; 4]>,
}

/// Shapes in URDF conventions: cylinders and capsules along z, boxes by full size.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum GeometryView {
    Box {
        size: [f64; 3],
    },
    Sphere {
        radius: f64,
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Capsule {
        radius: f64,
        length: f64,
    },
    /// The plane through the pose's origin with this normal (drawn as a large square).
    Plane {
        normal: [f64; 3],
    },
    /// Triangles: `vertices` flat xyz, `triangles` flat vertex indices.
    Mesh {
        vertices: Vec<f64>,
        triangles: Vec<u32>,
    },
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallView {
    /// World position of wall coordinate (0, 0) and the unit axes of `a` and `b`.
    pub origin: [f64; 3],
    pub u: [f64; 3],
    pub v: [f64; 3],
    pub size: [f64; 2],
    /// Deposition grid cell (m) and Gaussian footprint sigma (m).
    pub cell: f64,
    pub sigma: f64,
    /// One nominal layer's thickness (units/m^2): the paint is coloured in these units.
    pub nominal_layer: f64,
    pub target_area: [[f64; 2]; 2],
    /// The link whose +z axis sprays, and the spray cone's half-angle (rad).
    pub nozzle_link: usize,
    pub cone_half_angle: f64,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BinView {
    pub centre: [f64; 2],
    pub half_size: [f64; 2],
    pub release_height: f64,
}

/// One mode's run (or one trial).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunView {
    pub name: String,
    pub cycles: Vec<CycleView>,
    /// The mode's metrics as its experiment reports them.
    #[serde(default)]
    pub metrics: serde_json::Value,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CycleView {
    pub t: usize,
    /// The state after the cycle.
    pub x: Vec<f64>,
    /// The human's point and the shaped target, world coordinates (absent for a plain solve).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub human: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<[f64; 3]>,
    /// Where the task value landed after the cycle (the sprayed point, the grasp point);
    /// absent where it was undefined.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reached: Option<[f64; 3]>,
    /// Scene objects moved this cycle: `(index into scene, pose)`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub moved: Vec<(usize, Pose)>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<String>,
    /// Shaping, goals and solve, microseconds.
    pub cycle_us: f64,
}

/// Rounds to 1e-6: below any visible difference, and short in JSON.
pub fn round6(v: f64) -> f64 {
    (v * 1e6).round() / 1e6
}

pub fn point(p: &Point3<f64>) -> [f64; 3] {
    [round6(p.x), round6(p.y), round6(p.z)]
}

pub fn pose(p: &Isometry3<f64>) -> Pose {
    let (t, q) = (p.translation.vector, p.rotation.quaternion());
    [t.x, t.y, t.z, q.i, q.j, q.k, q.w].map(round6)
}

/// A geometry as the viewer draws it; `None` for what it cannot draw (a mesh whose triangles
/// were not loaded).
pub fn geometry(g: &Geometry, mesh: Option<&oxotica_core::mesh::MeshData>) -> Option<GeometryView> {
    Some(match g {
        Geometry::Box { size } => GeometryView::Box { size: [size.x, size.y, size.z] },
        &Geometry::Sphere { radius } => GeometryView::Sphere { radius },
        &Geometry::Cylinder { radius, length } => GeometryView::Cylinder { radius, length },
        &Geometry::Capsule { radius, length } => GeometryView::Capsule { radius, length },
        Geometry::HalfSpace { normal } => GeometryView::Plane { normal: [normal.x, normal.y, normal.z] },
        Geometry::Mesh { .. } | Geometry::Convex(_) => {
            let mesh = mesh?;
            GeometryView::Mesh {
                vertices: mesh.vertices.iter().flat_map(point).collect(),
                triangles: mesh.triangles.iter().flatten().copied().collect(),
            }
        }
    })
}

/// The robot's links, visual shapes and joints. A link none of whose visuals can be drawn (no
/// `<visual>`, or meshes whose triangles were not loaded) is drawn by its collision shapes, in
/// grey: the arm never shows gaps.
pub fn robot_view(robot: &Robot) -> RobotView {
    const COLLISION_GREY: [f64; 4] = [0.62, 0.64, 0.67, 1.0];
    let model = robot.model();
    let links = model
        .links()
        .iter()
        .map(|link| {
            let mut visuals: Vec<ShapeView> = link
                .visuals()
                .iter()
                .filter_map(|v| {
                    Some(ShapeView {
                        name: String::new(),
                        pose: pose(&v.origin),
                        geometry: geometry(&v.geometry, v.mesh.as_deref())?,
                        rgba: v.rgba,
                    })
                })
                .collect();
            if visuals.is_empty() {
                visuals = link
                    .collisions()
                    .iter()
                    .filter_map(|c| {
                        let surface = match &c.geometry {
                            Geometry::Convex(mesh) => Some(mesh.surface()),
                            _ => None,
                        };
                        Some(ShapeView {
                            name: String::new(),
                            pose: pose(&c.origin),
                            geometry: geometry(&c.geometry, surface.as_ref())?,
                            rgba: Some(COLLISION_GREY),
                        })
                    })
                    .collect();
            }
            LinkView { name: link.name().to_string(), visuals }
        })
        .collect();
    let joints = model
        .topological_order()
        .iter()
        .map(|&j| {
            let joint = &model.joints()[j];
            let drive = robot.drives()[j];
            let kind = match joint.kind() {
                JointKind::Revolute | JointKind::Continuous => "revolute",
                JointKind::Prismatic => "prismatic",
                JointKind::Fixed => "fixed",
            };
            let axis = joint.axis();
            JointView {
                name: joint.name().to_string(),
                kind: kind.into(),
                parent: joint.parent_link(),
                child: joint.child_link(),
                origin: pose(joint.origin()),
                axis: [axis.x, axis.y, axis.z],
                column: drive.column,
                multiplier: drive.multiplier,
                offset: drive.offset,
            }
        })
        .collect();
    RobotView {
        name: model.name().to_string(),
        base: pose(robot.base_pose()),
        links,
        joints,
        state: robot.controlled_joint_names().iter().map(|s| s.to_string()).collect(),
        root: model.root_link(),
    }
}

/// The scene's drawable objects (markers without geometry are left out), in scene order; the
/// index of each object in the returned list, by scene index.
pub fn scene_view(scene: &Scene) -> (Vec<ShapeView>, Vec<Option<usize>>) {
    let mut shapes = Vec::new();
    let mut index = Vec::new();
    for (_, object) in scene.objects() {
        let drawn = object.geometry().and_then(|g| geometry(g, None));
        index.push(drawn.as_ref().map(|_| shapes.len()));
        if let Some(geometry) = drawn {
            shapes.push(ShapeView { name: object.name().to_string(), pose: pose(object.pose()), geometry, rgba: None });
        }
    }
    (shapes, index)
}

impl RunFile {
    /// An empty run file of `kind` for `robot` in `scene`.
    pub fn new(kind: &str, title: &str, rate: f64, robot: &Robot, scene: &Scene) -> Self {
        RunFile {
            format: RUN_FORMAT.into(),
            version: RUN_VERSION,
            kind: kind.into(),
            title: title.into(),
            rate,
            robot: robot_view(robot),
            scene: scene_view(scene).0,
            wall: None,
            bin: None,
            runs: Vec::new(),
        }
    }

    /// Reads and checks a run file: the format, the version and that every index in it
    /// points where it should, so the viewer never meets a broken file.
    pub fn from_json(text: &str) -> Result<Self, String> {
        let value: serde_json::Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
        let format = value.get("format").and_then(|f| f.as_str());
        if format != Some(RUN_FORMAT) {
            return Err(format!("not an oxotica run file (format: {format:?}, expected \"{RUN_FORMAT}\")"));
        }
        let version = value.get("version");
        if version.and_then(|v| v.as_u64()) != Some(RUN_VERSION as u64) {
            let given = version.map_or_else(|| "none given".to_string(), |v| v.to_string());
            return Err(format!("version: {given}; this build reads run files of version {RUN_VERSION}"));
        }
        let run: RunFile =
            serde_path_to_error::deserialize(value).map_err(|e| format!("{}: {}", e.path(), e.inner()))?;
        run.check()?;
        Ok(run)
    }

    /// Every promise of `docs/run-file.md`, the first one broken named by its key.
    fn check(&self) -> Result<(), String> {
        if !RUN_KINDS.contains(&self.kind.as_str()) {
            return Err(format!("kind: '{}' is not one of {}", self.kind, RUN_KINDS.join(", ")));
        }
        if !(self.rate.is_finite() && self.rate > 0.0) {
            return Err(format!("rate: must be positive, got {}", self.rate));
        }
        self.check_robot()?;
        for (i, shape) in self.scene.iter().enumerate() {
            check_shape(&format!("scene[{i}]"), shape)?;
        }
        match (&self.wall, self.kind.as_str()) {
            (None, "spray") => return Err("wall: a spraying run file needs its wall".into()),
            (Some(wall), _) => self.check_wall(wall)?,
            (None, _) => {}
        }
        if let Some(bin) = &self.bin {
            check_finite("bin.centre", &bin.centre)?;
            check_size("bin.half_size", &bin.half_size)?;
            check_finite("bin.release_height", &[bin.release_height])?;
        }
        if self.runs.is_empty() {
            return Err("runs: a run file holds at least one run".into());
        }
        let columns = self.robot.state.len();
        for (r, run) in self.runs.iter().enumerate() {
            for (c, cycle) in run.cycles.iter().enumerate() {
                let at = format!("runs[{r}].cycles[{c}]");
                if cycle.x.len() != columns {
                    return Err(format!("{at}.x: {} values for {columns} state columns", cycle.x.len()));
                }
                check_finite(&format!("{at}.x"), &cycle.x)?;
                for (key, point) in [("human", &cycle.human), ("target", &cycle.target), ("reached", &cycle.reached)] {
                    if let Some(point) = point {
                        check_finite(&format!("{at}.{key}"), point)?;
                    }
                }
                for (m, (i, pose)) in cycle.moved.iter().enumerate() {
                    if *i >= self.scene.len() {
                        return Err(format!("{at}.moved[{m}]: object {i} is not in the scene"));
                    }
                    check_pose(&format!("{at}.moved[{m}]"), pose)?;
                }
            }
        }
        Ok(())
    }

    /// Links, and joints in an order where each one's parent is placed (the root, or the child
    /// of an earlier joint): so no link has two parents and no joint closes a cycle.
    fn check_robot(&self) -> Result<(), String> {
        let robot = &self.robot;
        let (links, columns) = (robot.links.len(), robot.state.len());
        if robot.root >= links {
            return Err(format!("robot.root: {} is not a link (there are {links})", robot.root));
        }
        check_pose("robot.base", &robot.base)?;
        for (l, link) in robot.links.iter().enumerate() {
            for (v, visual) in link.visuals.iter().enumerate() {
                check_shape(&format!("robot.links[{l}].visuals[{v}]"), visual)?;
            }
        }
        let mut placed = vec![false; links];
        placed[robot.root] = true;
        for (i, j) in robot.joints.iter().enumerate() {
            let at = format!("robot.joints[{i}]");
            if j.parent >= links || j.child >= links {
                return Err(format!("{at}: parent or child is not a link (there are {links})"));
            }
            if !placed[j.parent] {
                return Err(format!(
                    "{at}.parent: link {} is not placed yet (joints come parents first, from the root)",
                    j.parent
                ));
            }
            if placed[j.child] {
                return Err(format!("{at}.child: link {} already has a parent (or is the root)", j.child));
            }
            placed[j.child] = true;
            if !JOINT_KINDS.contains(&j.kind.as_str()) {
                return Err(format!("{at}.kind: '{}' is not one of {}", j.kind, JOINT_KINDS.join(", ")));
            }
            check_pose(&format!("{at}.origin"), &j.origin)?;
            check_finite(&format!("{at}.axis"), &j.axis)?;
            if j.kind != "fixed" && j.axis.iter().map(|a| a * a).sum::<f64>() < 1e-12 {
                return Err(format!("{at}.axis: a {} joint needs a non-zero axis", j.kind));
            }
            if j.column.is_some_and(|c| c >= columns) {
                return Err(format!("{at}.column: beyond the {columns} state columns"));
            }
            check_finite(&format!("{at}.multiplier"), &[j.multiplier])?;
            check_finite(&format!("{at}.offset"), &[j.offset])?;
        }
        Ok(())
    }

    fn check_wall(&self, wall: &WallView) -> Result<(), String> {
        check_finite("wall.origin", &wall.origin)?;
        for (key, axis) in [("wall.u", &wall.u), ("wall.v", &wall.v)] {
            check_finite(key, axis)?;
            if axis.iter().map(|a| a * a).sum::<f64>() < 1e-12 {
                return Err(format!("{key}: must be a non-zero direction"));
            }
        }
        check_size("wall.size", &wall.size)?;
        check_size("wall.cell", &[wall.cell])?;
        check_size("wall.sigma", &[wall.sigma])?;
        check_size("wall.nominal_layer", &[wall.nominal_layer])?;
        let [min, max] = wall.target_area;
        check_finite("wall.target_area", &[min[0], min[1], max[0], max[1]])?;
        if !(min[0] < max[0] && min[1] < max[1]) {
            return Err("wall.target_area: min must be below max".into());
        }
        if wall.nozzle_link >= self.robot.links.len() {
            return Err(format!("wall.nozzle_link: {} is not a link", wall.nozzle_link));
        }
        if !(wall.cone_half_angle > 0.0 && wall.cone_half_angle < std::f64::consts::FRAC_PI_2) {
            return Err(format!("wall.cone_half_angle: must be in (0, pi/2), got {}", wall.cone_half_angle));
        }
        Ok(())
    }
}

/// What a run file's `kind` may be.
pub const RUN_KINDS: [&str; 4] = ["spray", "grasp", "solve", "live"];
/// What a joint's `kind` may be (a continuous joint is written as revolute).
pub const JOINT_KINDS: [&str; 3] = ["revolute", "prismatic", "fixed"];

fn check_finite(key: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().position(|v| !oxotica_core::params::is_moderate(*v)) {
        Some(i) => Err(format!("{key}: {} is not a moderate finite number", values[i])),
        None => Ok(()),
    }
}

/// Sizes: positive and at most [`MAX_SHAPE_SIZE`] m, as for a URDF's primitives.
fn check_size(key: &str, values: &[f64]) -> Result<(), String> {
    match values.iter().find(|v| !(v.is_finite() && **v > 0.0 && **v <= MAX_SHAPE_SIZE)) {
        Some(v) => Err(format!("{key}: must be positive and at most {MAX_SHAPE_SIZE}, got {v}")),
        None => Ok(()),
    }
}

/// A position and a quaternion that is not zero (the viewer normalises it).
fn check_pose(key: &str, pose: &Pose) -> Result<(), String> {
    check_finite(key, pose)?;
    if pose[3..].iter().map(|q| q * q).sum::<f64>() < 1e-12 {
        return Err(format!("{key}: the quaternion [qx, qy, qz, qw] is zero"));
    }
    Ok(())
}

fn check_shape(key: &str, shape: &ShapeView) -> Result<(), String> {
    check_pose(&format!("{key}.pose"), &shape.pose)?;
    if let Some(rgba) = &shape.rgba
        && let Some(c) = rgba.iter().find(|c| !(0.0..=1.0).contains(*c))
    {
        return Err(format!("{key}.rgba: components are 0 to 1, got {c}"));
    }
    let at = format!("{key}.geometry");
    match &shape.geometry {
        GeometryView::Box { size } => check_size(&at, size),
        GeometryView::Sphere { radius } => check_size(&at, &[*radius]),
        GeometryView::Cylinder { radius, length } => check_size(&at, &[*radius, *length]),
        // A capsule of length 0 is a sphere.
        GeometryView::Capsule { radius, length } => {
            check_size(&at, &[*radius])?;
            if !(*length >= 0.0 && *length <= MAX_SHAPE_SIZE) {
                return Err(format!("{at}: a capsule's length is 0 to {MAX_SHAPE_SIZE}, got {length}"));
            }
            Ok(())
        }
        GeometryView::Plane { normal } => {
            check_finite(&at, normal)?;
            if normal.iter().map(|a| a * a).sum::<f64>() < 1e-12 {
                return Err(format!("{at}.plane.normal: must be a non-zero direction"));
            }
            Ok(())
        }
        GeometryView::Mesh { vertices, triangles } => {
            if vertices.len() % 3 != 0 || triangles.len() % 3 != 0 {
                return Err(format!("{at}.mesh: vertices and triangles come in threes"));
            }
            if let Some(v) = vertices.iter().find(|v| !(v.is_finite() && v.abs() <= MAX_SHAPE_SIZE)) {
                return Err(format!("{at}.mesh.vertices: coordinates are at most {MAX_SHAPE_SIZE} m, got {v}"));
            }
            let count = vertices.len() / 3;
            if let Some(i) = triangles.iter().find(|i| **i as usize >= count) {
                return Err(format!("{at}.mesh.triangles: vertex {i} of {count}"));
            }
            Ok(())
        }
    }
}

/// A policy-loop cycle as the viewer replays it; `to_world` maps task-space points.
pub fn cycle_view(c: &oxotica_autonomy::Cycle, to_world: &dyn Fn(&[f64]) -> Point3<f64>) -> CycleView {
    let mut events = Vec::new();
    if !c.accepted {
        events.push(format!("failed solve ({:?})", c.status));
    }
    if c.input_rejected {
        events.push("input rejected (not finite)".into());
    }
    if c.task_value_undefined {
        events.push("task value undefined".into());
    }
    let defined = c.reached.iter().all(|v| v.is_finite());
    CycleView {
        t: c.t,
        x: c.x.iter().copied().map(round6).collect(),
        human: Some(point(&to_world(&c.h))),
        target: Some(point(&to_world(&c.goal))),
        reached: defined.then(|| point(&to_world(&c.reached))),
        moved: Vec::new(),
        events,
        cycle_us: round6(c.time_us()),
    }
}
