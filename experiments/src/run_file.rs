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
        let version = value.get("version").and_then(|v| v.as_u64());
        if version != Some(RUN_VERSION as u64) {
            return Err(format!("run file version {version:?}; this build reads version {RUN_VERSION}"));
        }
        let run: RunFile =
            serde_path_to_error::deserialize(value).map_err(|e| format!("{}: {}", e.path(), e.inner()))?;
        run.check()?;
        Ok(run)
    }

    fn check(&self) -> Result<(), String> {
        let links = self.robot.links.len();
        let columns = self.robot.state.len();
        if self.robot.root >= links {
            return Err(format!("robot.root: {} is not a link (there are {links})", self.robot.root));
        }
        for (i, j) in self.robot.joints.iter().enumerate() {
            if j.parent >= links || j.child >= links {
                return Err(format!("robot.joints[{i}]: parent or child is not a link (there are {links})"));
            }
            if j.column.is_some_and(|c| c >= columns) {
                return Err(format!("robot.joints[{i}].column: beyond the {columns} state columns"));
            }
        }
        if !(self.rate.is_finite() && self.rate > 0.0) {
            return Err(format!("rate: must be positive, got {}", self.rate));
        }
        if let Some(wall) = &self.wall
            && wall.nozzle_link >= links
        {
            return Err(format!("wall.nozzle_link: {} is not a link", wall.nozzle_link));
        }
        for (r, run) in self.runs.iter().enumerate() {
            for (c, cycle) in run.cycles.iter().enumerate() {
                if cycle.x.len() != columns {
                    return Err(format!(
                        "runs[{r}].cycles[{c}].x: {} values for {columns} state columns",
                        cycle.x.len()
                    ));
                }
                if let Some((i, _)) = cycle.moved.iter().find(|(i, _)| *i >= self.scene.len()) {
                    return Err(format!("runs[{r}].cycles[{c}].moved: object {i} is not in the scene"));
                }
            }
        }
        Ok(())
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
