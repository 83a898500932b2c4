//! Robot model from URDF: the kinematic tree, joint limits, mimic joints, collision geometry,
//! and the choice of which joints the optimisation controls.
//!
//! [`RobotModel`] is the URDF as a validated tree. [`Robot`] adds the controlled-joint
//! selection (the state vector `x`), the values at which the other joints are held, and the
//! pose of the root link in the world. Both are immutable once built; the kinematics
//! ([`crate::Kinematics`]) share a `Robot` through an `Arc`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{Isometry3, Matrix3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::error::ModelError;
use crate::mesh::{self, ConvexMesh, Convexity, MeshData};
use crate::package;
use crate::urdf_scan;
pub use crate::urdf_scan::{MAX_ORIGIN_COORDINATE, MAX_URDF_DEPTH};

/// Kind of a joint, as far as kinematics care.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the axis, bounded by position limits.
    Revolute,
    /// Rotation about the axis, unbounded.
    Continuous,
    /// Translation along the axis.
    Prismatic,
    /// Rigid connection.
    Fixed,
}

impl JointKind {
    /// True for joints that move (everything but `Fixed`).
    pub fn is_movable(self) -> bool {
        self != JointKind::Fixed
    }
}

/// `q_joint = multiplier * q_master + offset`, as in the URDF `<mimic>` tag.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mimic {
    /// Index of the joint followed.
    pub master: usize,
    pub multiplier: f64,
    pub offset: f64,
}

/// One URDF joint, validated: finite origin, unit axis, ordered limits.
#[derive(Debug, Clone)]
pub struct Joint {
    name: String,
    kind: JointKind,
    parent_link: usize,
    child_link: usize,
    origin: Isometry3<f64>,
    axis: Unit<Vector3<f64>>,
    lower: f64,
    upper: f64,
    velocity: f64,
    effort: f64,
    damping: f64,
    friction: f64,
    mimic: Option<Mimic>,
}

impl Joint {
    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn kind(&self) -> JointKind {
        self.kind
    }
    /// Index of the parent link in [`RobotModel::links`].
    pub fn parent_link(&self) -> usize {
        self.parent_link
    }
    /// Index of the child link in [`RobotModel::links`].
    pub fn child_link(&self) -> usize {
        self.child_link
    }
    /// Pose of the joint frame in the parent link frame (the URDF `<origin>`).
    pub fn origin(&self) -> &Isometry3<f64> {
        &self.origin
    }
    /// Joint axis in the joint frame (unit length).
    pub fn axis(&self) -> &Unit<Vector3<f64>> {
        &self.axis
    }
    /// Position limits; `-inf..inf` for continuous joints and for limits a URDF 1.2 file omits.
    pub fn position_limits(&self) -> (f64, f64) {
        (self.lower, self.upper)
    }
    /// Velocity limit (rad/s or m/s); `inf` when the URDF gives none.
    pub fn velocity_limit(&self) -> f64 {
        self.velocity
    }
    /// Effort limit (N m or N, the URDF `<limit effort>`); `inf` when the URDF gives none or 0.
    pub fn effort_limit(&self) -> f64 {
        self.effort
    }
    /// Viscous damping and Coulomb friction of the URDF `<dynamics>` (0 when absent), as
    /// read: checked when dynamics are built.
    pub fn damping_and_friction(&self) -> (f64, f64) {
        (self.damping, self.friction)
    }
    pub fn mimic(&self) -> Option<&Mimic> {
        self.mimic.as_ref()
    }
}

/// A link's mass properties (the URDF `<inertial>`), in the link frame: the mass, the centre of
/// mass and the rotational inertia about the centre of mass (the URDF tensor, given in the
/// `<inertial><origin>` frame, rotated into the link's axes: `R I R^T`). Stored as read;
/// [`crate::dynamics::Dynamics::new`] checks that it is physical.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    pub mass: f64,
    pub com: Vector3<f64>,
    pub inertia: Matrix3<f64>,
}

impl Inertial {
    fn from_urdf(inertial: &urdf_rs::Inertial) -> Self {
        let i = &inertial.inertia;
        let tensor = Matrix3::new(i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz);
        let [r, p, y] = inertial.origin.rpy.0;
        let rotation = UnitQuaternion::from_euler_angles(r, p, y).to_rotation_matrix().into_inner();
        Inertial {
            mass: inertial.mass.value,
            com: Vector3::from(inertial.origin.xyz.0),
            inertia: rotation * tensor * rotation.transpose(),
        }
    }
}

/// A primitive or mesh collision shape, in URDF conventions (cylinder and capsule along z).
#[derive(Debug, Clone, PartialEq)]
pub enum Geometry {
    Box {
        size: Vector3<f64>,
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Capsule {
        radius: f64,
        length: f64,
    },
    Sphere {
        radius: f64,
    },
    /// A mesh file as the URDF names it (`package://`, `file://`, a path), not loaded: what
    /// kinematics keeps, and what [`RobotModel::with_meshes`] turns into [`Geometry::Convex`].
    Mesh {
        filename: String,
        scale: Vector3<f64>,
    },
    /// A mesh loaded and made convex (hull or decomposition), scale applied.
    Convex(Arc<ConvexMesh>),
    /// The half-space below the plane through the origin with this outward unit normal
    /// (scene objects only; URDF has no planes).
    HalfSpace {
        normal: Vector3<f64>,
    },
}

/// The largest extent a shape may have, m: far beyond any robot's scene, and the range in which
/// the collision queries (GJK/EPA) stay accurate; past about 1e100 they fail outright.
pub const MAX_SHAPE_SIZE: f64 = 1e3;

impl Geometry {
    /// Sizes positive (a capsule's length may be 0), finite and at most [`MAX_SHAPE_SIZE`];
    /// a mesh scale finite, non-zero and at most as large; a plane normal a unit vector.
    pub fn check(&self) -> Result<(), String> {
        let size = |what: &str, v: f64, zero_ok: bool| {
            if v.is_finite() && (v > 0.0 || (zero_ok && v == 0.0)) && v <= MAX_SHAPE_SIZE {
                Ok(())
            } else {
                Err(format!("{what} must be positive and at most {MAX_SHAPE_SIZE} m, got {}", crate::params::show(v)))
            }
        };
        match self {
            Geometry::Box { size: s } => s.iter().try_for_each(|&v| size("box size", v, false)),
            &Geometry::Cylinder { radius, length } => {
                size("cylinder radius", radius, false).and(size("cylinder length", length, false))
            }
            &Geometry::Capsule { radius, length } => {
                size("capsule radius", radius, false).and(size("capsule length", length, true))
            }
            &Geometry::Sphere { radius } => size("sphere radius", radius, false),
            Geometry::Mesh { scale, .. } => scale.iter().try_for_each(|&v| {
                if v.is_finite() && v != 0.0 && v.abs() <= MAX_SHAPE_SIZE {
                    Ok(())
                } else {
                    Err(format!(
                        "mesh scale must be finite, non-zero and at most {MAX_SHAPE_SIZE}, got {}",
                        crate::params::show(v)
                    ))
                }
            }),
            Geometry::Convex(_) => Ok(()),
            Geometry::HalfSpace { normal } => {
                if normal.iter().all(|v| v.is_finite()) && (normal.norm() - 1.0).abs() < 1e-9 {
                    Ok(())
                } else {
                    Err(format!("a plane normal must be a unit vector, got {normal:?}"))
                }
            }
        }
    }
}

/// A collision shape rigidly attached to a link.
#[derive(Debug, Clone)]
pub struct CollisionShape {
    /// Pose of the shape in the link frame.
    pub origin: Isometry3<f64>,
    pub geometry: Geometry,
}

/// A shape drawn for a link (a viewer's, not the collision queries').
#[derive(Debug, Clone)]
pub struct VisualShape {
    /// Pose of the shape in the link frame.
    pub origin: Isometry3<f64>,
    pub geometry: Geometry,
    /// RGBA from the visual's material (or the robot's material of that name).
    pub rgba: Option<[f64; 4]>,
    /// The triangles of a mesh geometry, once loaded ([`MeshOptions::visuals`]).
    pub mesh: Option<Arc<MeshData>>,
}

/// One URDF link.
#[derive(Debug, Clone)]
pub struct Link {
    name: String,
    parent_joint: Option<usize>,
    collisions: Vec<CollisionShape>,
    visuals: Vec<VisualShape>,
    inertial: Option<Inertial>,
}

impl Link {
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The joint whose child this link is; `None` for the root.
    pub fn parent_joint(&self) -> Option<usize> {
        self.parent_joint
    }
    pub fn collisions(&self) -> &[CollisionShape] {
        &self.collisions
    }
    pub fn visuals(&self) -> &[VisualShape] {
        &self.visuals
    }
    /// The URDF `<inertial>`; `None` when the link has none.
    pub fn inertial(&self) -> Option<&Inertial> {
        self.inertial.as_ref()
    }
}

/// The URDF as a validated kinematic tree.
#[derive(Debug, Clone)]
pub struct RobotModel {
    name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    root_link: usize,
    /// Joint indices such that a parent joint always comes before its descendants.
    topological_order: Vec<usize>,
    /// Link pairs never checked against each other (an SRDF's `<disable_collisions>`), each
    /// as `(lower index, higher index)`, sorted.
    disabled_collisions: Vec<(usize, usize)>,
}

/// How [`RobotModel::with_meshes`] finds and shapes a URDF's mesh files.
#[derive(Debug, Clone, Default)]
pub struct MeshOptions {
    /// Folders searched first for `package://` names (see [`crate::package`]).
    pub package_paths: Vec<PathBuf>,
    /// How meshes become convex (default: their hull).
    pub convexity: Convexity,
    /// Links whose meshes get a convex decomposition instead.
    pub decompose: Vec<String>,
    /// Also load the visual meshes' triangles (for drawing; off by default: a collision
    /// config should not fail on a missing visual file).
    pub visuals: bool,
    /// How large each mesh, and all of them together, may be.
    pub limits: crate::mesh::MeshLimits,
}

impl RobotModel {
    /// Reads and validates a URDF file. Mesh files it names are not opened (see
    /// [`RobotModel::with_meshes`]).
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, ModelError> {
        let path = path.as_ref();
        let text =
            crate::files::read_text(path).map_err(|source| ModelError::Io { path: path.to_path_buf(), source })?;
        Self::parse(&text, Some(path))
    }

    /// Parses and validates URDF text.
    pub fn from_urdf_str(text: &str) -> Result<Self, ModelError> {
        Self::parse(text, None)
    }

    fn parse(text: &str, origin: Option<&Path>) -> Result<Self, ModelError> {
        let text = text.trim_start_matches('\u{feff}'); // a byte-order mark is not XML
        let parse_error = |message: String| ModelError::Parse { origin: origin.map(Path::to_path_buf), message };
        let scan = urdf_scan::scan_urdf(text).map_err(parse_error)?;
        let urdf = urdf_rs::read_from_string(text).map_err(|e| parse_error(e.to_string()))?;
        let mut model = Self::from_urdf(&urdf).map_err(|source| match origin {
            Some(path) => ModelError::InFile { path: path.to_path_buf(), source: Box::new(source) },
            None => source,
        })?;
        for link in &mut model.links {
            let present = scan.links_with_inertial.contains(&link.name);
            link.inertial = match (present, link.inertial) {
                (false, _) => None,
                (true, Some(inertial)) => Some(inertial),
                (true, None) => Some(Inertial { mass: 0.0, com: Vector3::zeros(), inertia: Matrix3::zeros() }),
            };
        }
        // urdf-rs reads an absent `lower` / `upper` as 0; the URDF means "no limit given".
        for (joint, lower, upper) in scan.missing_limits {
            if let Some(j) = model.joint_index(&joint) {
                let joint = &mut model.joints[j];
                if lower {
                    joint.lower = f64::NEG_INFINITY;
                }
                if upper {
                    joint.upper = f64::INFINITY;
                }
            }
        }
        Ok(model)
    }

    /// Loads the mesh files the collision geometry names (`urdf` is the file they are relative
    /// to) as convex shapes; an error names the link, the URDF and every place searched.
    pub fn with_meshes(mut self, urdf: &Path, options: &MeshOptions) -> Result<Self, ModelError> {
        let limits = &options.limits;
        let mut triangles = 0usize;
        for link in &mut self.links {
            let convexity =
                if options.decompose.contains(&link.name) { Convexity::Decomposition } else { options.convexity };
            for collision in &mut link.collisions {
                let Geometry::Mesh { filename, scale } = &collision.geometry else { continue };
                let error = |what: String| ModelError::Mesh { link: link.name.clone(), urdf: urdf.to_path_buf(), what };
                let path =
                    package::resolve(filename, urdf, &options.package_paths).map_err(|e| error(e.to_string()))?;
                let mesh = mesh::convex_mesh(&path, *scale, convexity, limits).map_err(|e| error(e.to_string()))?;
                triangles += mesh.triangle_count;
                collision.geometry = Geometry::Convex(mesh);
            }
            for visual in link.visuals.iter_mut().filter(|_| options.visuals) {
                let Geometry::Mesh { filename, scale } = &visual.geometry else { continue };
                let error = |what: String| ModelError::Mesh { link: link.name.clone(), urdf: urdf.to_path_buf(), what };
                let path =
                    package::resolve(filename, urdf, &options.package_paths).map_err(|e| error(e.to_string()))?;
                let mesh = mesh::triangle_mesh(&path, *scale, limits).map_err(|e| error(e.to_string()))?;
                triangles += mesh.triangles.len();
                visual.mesh = Some(mesh);
            }
            if triangles > limits.robot_triangles {
                return Err(ModelError::Mesh {
                    link: link.name.clone(),
                    urdf: urdf.to_path_buf(),
                    what: format!(
                        "the robot's meshes hold {triangles} triangles up to this link, more than the limit of {} \
                         (simplify them, or raise robot.mesh_limits.robot_triangles)",
                        limits.robot_triangles
                    ),
                });
            }
        }
        Ok(self)
    }

    /// Adds the `<disable_collisions>` pairs of an SRDF file (as MoveIt writes them); an
    /// unknown link is an error naming the file.
    pub fn with_srdf(self, srdf: &Path) -> Result<Self, ModelError> {
        let text = crate::files::read_text(srdf)
            .map_err(|e| ModelError::Srdf { path: srdf.to_path_buf(), what: format!("cannot read: {e}") })?;
        self.with_srdf_text(&text, srdf)
    }

    /// [`RobotModel::with_srdf`] on SRDF text; errors name `srdf`.
    pub fn with_srdf_text(mut self, text: &str, srdf: &Path) -> Result<Self, ModelError> {
        let error = |what: String| ModelError::Srdf { path: srdf.to_path_buf(), what };
        crate::urdf_scan::check_depth(text).map_err(error)?;
        let doc = roxmltree::Document::parse(text).map_err(|e| error(e.to_string()))?;
        for pair in doc.root_element().children().filter(|n| n.has_tag_name("disable_collisions")) {
            let link = |attribute: &str| {
                let name = pair
                    .attribute(attribute)
                    .ok_or_else(|| error(format!("<disable_collisions> without {attribute}")))?;
                self.link_index(name).ok_or_else(|| error(format!("unknown link '{name}' in <disable_collisions>")))
            };
            let (a, b) = (link("link1")?, link("link2")?);
            self.disable_collisions(a, b);
        }
        Ok(self)
    }

    /// Never checks links `a` and `b` against each other.
    pub fn disable_collisions(&mut self, a: usize, b: usize) {
        let pair = (a.min(b), a.max(b));
        if let Err(at) = self.disabled_collisions.binary_search(&pair) {
            self.disabled_collisions.insert(at, pair);
        }
    }

    /// Whether links `a` and `b` are checked against each other. Links joined by fixed joints
    /// move as one body; two bodies joined by a joint meet at it by construction. So a pair is
    /// checked unless its links are on the same body, on adjacent bodies, or disabled.
    pub fn collisions_checked(&self, a: usize, b: usize) -> bool {
        let (body_a, body_b) = (self.rigid_body_root(a), self.rigid_body_root(b));
        let adjacent = |root: usize, other: usize| {
            self.links[root].parent_joint.is_some_and(|j| self.rigid_body_root(self.joints[j].parent_link) == other)
        };
        body_a != body_b
            && !adjacent(body_a, body_b)
            && !adjacent(body_b, body_a)
            && self.disabled_collisions.binary_search(&(a.min(b), a.max(b))).is_err()
    }

    /// The link at the top of the fixed-joint chain that holds `link` (itself if its parent
    /// joint moves): the links of one rigid body share it.
    pub fn rigid_body_root(&self, mut link: usize) -> usize {
        while let Some(j) = self.links[link].parent_joint
            && self.joints[j].kind == JointKind::Fixed
        {
            link = self.joints[j].parent_link;
        }
        link
    }

    /// Builds the tree from an already parsed `urdf_rs::Robot`.
    pub fn from_urdf(urdf: &urdf_rs::Robot) -> Result<Self, ModelError> {
        if urdf.links.is_empty() {
            return Err(ModelError::NoLinks);
        }
        let mut link_index = HashMap::new();
        let mut links = Vec::with_capacity(urdf.links.len());
        for link in &urdf.links {
            if link_index.insert(link.name.clone(), links.len()).is_some() {
                return Err(ModelError::DuplicateName { kind: "link", name: link.name.clone() });
            }
            links.push(Link {
                name: link.name.clone(),
                parent_joint: None,
                collisions: convert_collisions(link)?,
                visuals: convert_visuals(link, &urdf.materials)?,
                // urdf-rs reads an absent `<inertial>` as all zeros: parsed text corrects this
                // from the elements present (`parse`); a zero inertial reads as none.
                inertial: Some(Inertial::from_urdf(&link.inertial))
                    .filter(|i| i.mass != 0.0 || i.inertia != Matrix3::zeros()),
            });
        }

        let mut joint_index = HashMap::new();
        let mut joints: Vec<Joint> = Vec::with_capacity(urdf.joints.len());
        for joint in &urdf.joints {
            if joint_index.insert(joint.name.clone(), joints.len()).is_some() {
                return Err(ModelError::DuplicateName { kind: "joint", name: joint.name.clone() });
            }
            let find_link = |role: &'static str, name: &str| {
                link_index.get(name).copied().ok_or_else(|| ModelError::UnknownLink {
                    joint: joint.name.clone(),
                    role,
                    link: name.to_string(),
                })
            };
            let parent_link = find_link("parent", &joint.parent.link)?;
            let child_link = find_link("child", &joint.child.link)?;
            if let Some(first) = links[child_link].parent_joint {
                return Err(ModelError::TwoParents {
                    link: links[child_link].name.clone(),
                    first: joints[first].name.clone(),
                    second: joint.name.clone(),
                });
            }
            links[child_link].parent_joint = Some(joints.len());
            joints.push(convert_joint(joint, parent_link, child_link)?);
        }

        // Mimic references are resolved once every joint is known.
        for (urdf_joint, joint) in urdf.joints.iter().zip(joints.iter_mut()) {
            let Some(mimic) = &urdf_joint.mimic else { continue };
            if !joint.kind.is_movable() {
                continue; // a fixed joint has nothing to mimic with
            }
            let master = *joint_index.get(&mimic.joint).ok_or_else(|| ModelError::UnknownMimicMaster {
                joint: joint.name.clone(),
                master: mimic.joint.clone(),
            })?;
            let multiplier = mimic.multiplier.unwrap_or(1.0);
            let offset = mimic.offset.unwrap_or(0.0);
            if !multiplier.is_finite() || !offset.is_finite() {
                return Err(ModelError::InvalidJoint {
                    joint: joint.name.clone(),
                    what: "mimic multiplier and offset must be finite".into(),
                });
            }
            joint.mimic = Some(Mimic { master, multiplier, offset });
        }
        for (j, joint) in joints.iter().enumerate() {
            if let Some(m) = &joint.mimic
                && !joints[m.master].kind.is_movable()
            {
                return Err(ModelError::InvalidJoint {
                    joint: joints[j].name.clone(),
                    what: format!("mimics fixed joint '{}'", joints[m.master].name),
                });
            }
        }

        let roots: Vec<usize> = (0..links.len()).filter(|&l| links[l].parent_joint.is_none()).collect();
        if roots.len() != 1 {
            let mut names: Vec<&str> = roots.iter().map(|&l| links[l].name.as_str()).collect();
            if names.len() > 8 {
                names.truncate(8);
                names.push("...");
            }
            // No root at all means every link has a parent: the joints must loop.
            if roots.is_empty() {
                return Err(ModelError::Cycle { link: links[0].name.clone() });
            }
            return Err(ModelError::RootCount { count: roots.len(), names: names.join(", ") });
        }
        let root_link = roots[0];
        let topological_order = topological_joint_order(&links, &joints, root_link)?;
        let model = RobotModel {
            name: urdf.name.clone(),
            links,
            joints,
            root_link,
            topological_order,
            disabled_collisions: Vec::new(),
        };
        for j in 0..model.joints.len() {
            model.resolve_mimic(j)?; // rejects mimic cycles up front
        }
        Ok(model)
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn links(&self) -> &[Link] {
        &self.links
    }
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    pub fn root_link(&self) -> usize {
        self.root_link
    }
    /// Joint indices, parents before children.
    pub fn topological_order(&self) -> &[usize] {
        &self.topological_order
    }
    pub fn link_index(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|l| l.name == name)
    }
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Movable joints that are not mimic joints, in URDF file order: the default state vector.
    pub fn independent_joints(&self) -> Vec<usize> {
        (0..self.joints.len()).filter(|&j| self.joints[j].kind.is_movable() && self.joints[j].mimic.is_none()).collect()
    }

    /// Follows a mimic chain to the independent joint it ends at:
    /// `q_j = multiplier * q_root + offset`. Returns `(root, multiplier, offset)`.
    fn resolve_mimic(&self, joint: usize) -> Result<(usize, f64, f64), ModelError> {
        let (mut current, mut multiplier, mut offset) = (joint, 1.0, 0.0);
        for _ in 0..=self.joints.len() {
            match self.joints[current].mimic {
                None => return Ok((current, multiplier, offset)),
                // q_current = m q_master + o, so q_joint = multiplier (m q_master + o) + offset.
                Some(m) => {
                    offset += multiplier * m.offset;
                    multiplier *= m.multiplier;
                    current = m.master;
                }
            }
        }
        Err(ModelError::MimicCycle { joint: self.joints[joint].name.clone() })
    }

    fn movable_names(&self) -> String {
        let names: Vec<&str> = self.independent_joints().iter().map(|&j| self.joints[j].name.as_str()).collect();
        if names.is_empty() { "(none)".into() } else { names.join(", ") }
    }
}

fn topological_joint_order(links: &[Link], joints: &[Joint], root: usize) -> Result<Vec<usize>, ModelError> {
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); links.len()];
    for (j, joint) in joints.iter().enumerate() {
        children[joint.parent_link].push(j);
    }
    let mut order = Vec::with_capacity(joints.len());
    let mut stack: Vec<usize> = children[root].iter().rev().copied().collect();
    while let Some(j) = stack.pop() {
        order.push(j);
        stack.extend(children[joints[j].child_link].iter().rev());
    }
    if order.len() != joints.len() {
        // Joints not reached from the root hang off a loop (every link has one parent).
        let unreached = (0..joints.len()).find(|j| !order.contains(j)).unwrap_or(0);
        return Err(ModelError::Cycle { link: links[joints[unreached].child_link].name.clone() });
    }
    Ok(order)
}

fn finite_pose(pose: &urdf_rs::Pose) -> Option<Isometry3<f64>> {
    let [x, y, z] = pose.xyz.0;
    let [r, p, yaw] = pose.rpy.0;
    if [x, y, z, r, p, yaw].iter().all(|v| v.is_finite()) {
        // URDF rpy: fixed-axis roll about x, then pitch about y, then yaw about z.
        Some(Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(r, p, yaw)))
    } else {
        None
    }
}

fn convert_joint(joint: &urdf_rs::Joint, parent_link: usize, child_link: usize) -> Result<Joint, ModelError> {
    let invalid = |what: String| ModelError::InvalidJoint { joint: joint.name.clone(), what };
    let kind = match joint.joint_type {
        urdf_rs::JointType::Revolute => JointKind::Revolute,
        urdf_rs::JointType::Continuous => JointKind::Continuous,
        urdf_rs::JointType::Prismatic => JointKind::Prismatic,
        urdf_rs::JointType::Fixed => JointKind::Fixed,
        urdf_rs::JointType::Floating => return Err(unsupported(joint, "floating")),
        urdf_rs::JointType::Planar => return Err(unsupported(joint, "planar")),
        urdf_rs::JointType::Spherical => return Err(unsupported(joint, "spherical")),
    };
    if parent_link == child_link {
        return Err(invalid("parent and child are the same link".into()));
    }
    let origin = finite_pose(&joint.origin).ok_or_else(|| invalid("origin has non-finite values".into()))?;
    let raw_axis = Vector3::from(joint.axis.xyz.0);
    let axis = if kind.is_movable() {
        if !raw_axis.iter().all(|v| v.is_finite()) || raw_axis.norm() < 1e-12 {
            return Err(invalid(format!("axis {:?} is zero or not finite", joint.axis.xyz.0)));
        }
        Unit::new_normalize(raw_axis)
    } else {
        Vector3::z_axis()
    };
    let limit = &joint.limit;
    let (lower, upper) = match kind {
        JointKind::Revolute | JointKind::Prismatic => (limit.lower, limit.upper),
        JointKind::Continuous | JointKind::Fixed => (f64::NEG_INFINITY, f64::INFINITY),
    };
    if lower.is_nan() || upper.is_nan() || lower > upper {
        return Err(invalid(format!("position limits [{lower}, {upper}] are not an interval")));
    }
    if limit.velocity.is_nan() || limit.velocity < 0.0 {
        return Err(invalid(format!("velocity limit {} is negative or NaN", limit.velocity)));
    }
    // URDF < 1.2 defaults a missing velocity limit to 0; read that as "no limit given".
    let velocity = if limit.velocity > 0.0 { limit.velocity } else { f64::INFINITY };
    // The same for effort (the fixed and continuous joints of many URDFs leave it at 0).
    let effort = if limit.effort != 0.0 { limit.effort } else { f64::INFINITY };
    let (damping, friction) = joint.dynamics.as_ref().map_or((0.0, 0.0), |d| (d.damping, d.friction));
    Ok(Joint {
        name: joint.name.clone(),
        kind,
        parent_link,
        child_link,
        origin,
        axis,
        lower,
        upper,
        velocity,
        effort,
        damping,
        friction,
        mimic: None,
    })
}

fn unsupported(joint: &urdf_rs::Joint, kind: &'static str) -> ModelError {
    ModelError::UnsupportedJointType { joint: joint.name.clone(), kind }
}

fn convert_collisions(link: &urdf_rs::Link) -> Result<Vec<CollisionShape>, ModelError> {
    let invalid = |what: String| ModelError::InvalidLink { link: link.name.clone(), what };
    link.collision
        .iter()
        .map(|c| {
            let origin =
                finite_pose(&c.origin).ok_or_else(|| invalid("collision origin has non-finite values".into()))?;
            Ok(CollisionShape { origin, geometry: convert_geometry(&c.geometry).map_err(invalid)? })
        })
        .collect()
}

/// A link's visual shapes, their colour from the visual's material or the robot's named one.
fn convert_visuals(link: &urdf_rs::Link, materials: &[urdf_rs::Material]) -> Result<Vec<VisualShape>, ModelError> {
    let invalid = |what: String| ModelError::InvalidLink { link: link.name.clone(), what };
    link.visual
        .iter()
        .map(|v| {
            let origin = finite_pose(&v.origin).ok_or_else(|| invalid("visual origin has non-finite values".into()))?;
            let geometry = convert_geometry(&v.geometry).map_err(|e| invalid(format!("visual {e}")))?;
            let colour = v.material.as_ref().and_then(|m| {
                let named = || materials.iter().find(|n| n.name == m.name).and_then(|n| n.color.as_ref());
                m.color.as_ref().or_else(named).map(|c| c.rgba.0)
            });
            if let Some(rgba) = colour
                && !rgba.iter().all(|c| c.is_finite())
            {
                return Err(invalid(format!("material colour {rgba:?} is not finite")));
            }
            Ok(VisualShape { origin, geometry, rgba: colour, mesh: None })
        })
        .collect()
}

fn convert_geometry(geometry: &urdf_rs::Geometry) -> Result<Geometry, String> {
    let geometry = match geometry {
        urdf_rs::Geometry::Box { size } => Geometry::Box { size: Vector3::from(size.0) },
        &urdf_rs::Geometry::Cylinder { radius, length } => Geometry::Cylinder { radius, length },
        &urdf_rs::Geometry::Capsule { radius, length } => Geometry::Capsule { radius, length },
        &urdf_rs::Geometry::Sphere { radius } => Geometry::Sphere { radius },
        urdf_rs::Geometry::Mesh { filename, scale } => Geometry::Mesh {
            filename: filename.clone(),
            scale: scale.map(|s| Vector3::from(s.0)).unwrap_or_else(|| Vector3::repeat(1.0)),
        },
    };
    geometry.check()?;
    Ok(geometry)
}

/// How one joint's value follows from the state: `q_j = multiplier * x[column] + offset`,
/// or `q_j = offset` when no controlled joint drives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointDrive {
    pub column: Option<usize>,
    pub multiplier: f64,
    pub offset: f64,
}

impl JointDrive {
    #[inline]
    pub fn value(&self, x: &[f64]) -> f64 {
        match self.column {
            Some(c) => self.multiplier * x[c] + self.offset,
            None => self.offset,
        }
    }
}

/// A robot model with the joints the optimisation controls (the state `x`), the values the
/// other joints are held at, and the pose of its root link in the world.
#[derive(Debug, Clone)]
pub struct Robot {
    model: RobotModel,
    controlled: Vec<usize>,
    held: Vec<f64>,
    drives: Vec<JointDrive>,
    base_pose: Isometry3<f64>,
}

impl Robot {
    /// A robot controlling every independent movable joint, in URDF file order, held values 0.
    pub fn new(model: RobotModel) -> Self {
        let controlled = model.independent_joints();
        let held = vec![0.0; model.joints.len()];
        let mut robot = Robot { model, controlled, held, drives: Vec::new(), base_pose: Isometry3::identity() };
        robot.drives = robot.compute_drives();
        robot
    }

    /// Reads a URDF file, its meshes unloaded; see [`Robot::new`] for the defaults.
    pub fn from_urdf_file(path: impl AsRef<Path>) -> Result<Self, ModelError> {
        Ok(Self::new(RobotModel::from_urdf_file(path)?))
    }

    /// The same robot with an SRDF's disabled collision pairs (see [`RobotModel::with_srdf`]).
    pub fn with_srdf(mut self, srdf: &Path) -> Result<Self, ModelError> {
        self.model = self.model.with_srdf(srdf)?;
        Ok(self)
    }

    /// Reads a URDF file and loads its collision meshes as convex shapes.
    pub fn from_urdf_file_with_meshes(path: impl AsRef<Path>, options: &MeshOptions) -> Result<Self, ModelError> {
        let path = path.as_ref();
        Ok(Self::new(RobotModel::from_urdf_file(path)?.with_meshes(path, options)?))
    }

    /// Parses URDF text; see [`Robot::new`] for the defaults.
    pub fn from_urdf_str(text: &str) -> Result<Self, ModelError> {
        Ok(Self::new(RobotModel::from_urdf_str(text)?))
    }

    /// Chooses the controlled joints and their order in the state vector. Every other movable
    /// joint is held at its held value (0 unless set by [`Robot::with_held_value`]).
    pub fn with_controlled_joints<S: AsRef<str>>(mut self, names: &[S]) -> Result<Self, ModelError> {
        let mut controlled = Vec::with_capacity(names.len());
        for name in names {
            let name = name.as_ref();
            let j = self.find_joint(name)?;
            let joint = &self.model.joints[j];
            if !joint.kind.is_movable() {
                return Err(ModelError::NotControllable { name: name.into(), why: "it is a fixed joint".into() });
            }
            if let Some(m) = &joint.mimic {
                return Err(ModelError::NotControllable {
                    name: name.into(),
                    why: format!("it mimics '{}'; control that joint instead", self.model.joints[m.master].name),
                });
            }
            if controlled.contains(&j) {
                return Err(ModelError::DuplicateControlled { name: name.into() });
            }
            controlled.push(j);
        }
        self.controlled = controlled;
        self.drives = self.compute_drives();
        Ok(self)
    }

    /// Sets the value a non-controlled joint is held at.
    pub fn with_held_value(mut self, name: &str, value: f64) -> Result<Self, ModelError> {
        if !value.is_finite() {
            return Err(ModelError::NonFiniteHeldValue { name: name.into(), value });
        }
        let j = self.find_joint(name)?;
        if self.controlled.contains(&j) {
            return Err(ModelError::HeldControlled { name: name.into() });
        }
        self.held[j] = value;
        self.drives = self.compute_drives();
        Ok(self)
    }

    /// Places the root link in the world.
    pub fn with_base_pose(mut self, base_pose: Isometry3<f64>) -> Self {
        self.base_pose = base_pose;
        self
    }

    fn find_joint(&self, name: &str) -> Result<usize, ModelError> {
        self.model
            .joint_index(name)
            .ok_or_else(|| ModelError::UnknownJoint { name: name.into(), valid: self.model.movable_names() })
    }

    fn compute_drives(&self) -> Vec<JointDrive> {
        (0..self.model.joints.len())
            .map(|j| {
                if !self.model.joints[j].kind.is_movable() {
                    return JointDrive { column: None, multiplier: 0.0, offset: 0.0 };
                }
                // Cycles were rejected when the model was built.
                let (root, multiplier, offset) = self.model.resolve_mimic(j).unwrap_or((j, 1.0, 0.0));
                match self.controlled.iter().position(|&c| c == root) {
                    Some(column) => JointDrive { column: Some(column), multiplier, offset },
                    None => JointDrive { column: None, multiplier: 0.0, offset: multiplier * self.held[root] + offset },
                }
            })
            .collect()
    }

    pub fn model(&self) -> &RobotModel {
        &self.model
    }
    pub fn base_pose(&self) -> &Isometry3<f64> {
        &self.base_pose
    }
    /// Number of controlled joints: the length of the state vector.
    pub fn dof(&self) -> usize {
        self.controlled.len()
    }
    /// Joint indices of the state vector's entries.
    pub fn controlled_joints(&self) -> &[usize] {
        &self.controlled
    }
    /// Names of the state vector's entries.
    pub fn controlled_joint_names(&self) -> Vec<&str> {
        self.controlled.iter().map(|&j| self.model.joints[j].name.as_str()).collect()
    }
    /// How each joint (by model index) follows from the state.
    pub fn drives(&self) -> &[JointDrive] {
        &self.drives
    }
    /// Whether the state moves links `a` and `b` (model indices) relative to each other: some
    /// joint between them in the tree follows the state (a controlled joint or a mimic of
    /// one). Links with none between them keep one relative pose whatever the state.
    pub fn moves_relative(&self, a: usize, b: usize) -> bool {
        let driven_above = |mut link: usize| {
            let mut joints = Vec::new();
            while let Some(j) = self.model.links[link].parent_joint {
                if self.drives[j].column.is_some() {
                    joints.push(j);
                }
                link = self.model.joints[j].parent_link;
            }
            joints.sort_unstable();
            joints
        };
        driven_above(a) != driven_above(b)
    }

    /// Lower and upper position limits of the state vector's entries.
    pub fn position_limits(&self) -> (Vec<f64>, Vec<f64>) {
        self.controlled.iter().map(|&j| self.model.joints[j].position_limits()).unzip()
    }
    /// Which of the state vector's entries are revolute joints whose limits span a full turn
    /// or more (MotionBenchMaker's UR5: every joint within [-pi, pi]): at either limit the
    /// same angle as 2 pi inside it.
    pub fn full_turns(&self) -> Vec<bool> {
        self.controlled
            .iter()
            .map(|&j| {
                let joint = &self.model.joints[j];
                let (lo, hi) = joint.position_limits();
                // (URDFs round pi: 3.14159265 leaves a span 7e-9 short of 2 pi.)
                joint.kind() == JointKind::Revolute && hi - lo >= std::f64::consts::TAU - 1e-6
            })
            .collect()
    }
    /// Velocity limits of the state vector's entries (`inf` where the URDF gives none).
    pub fn velocity_limits(&self) -> Vec<f64> {
        self.controlled.iter().map(|&j| self.model.joints[j].velocity).collect()
    }

    /// Maps a point of the unit cube to a state within the position limits; unbounded joints
    /// (continuous, or limits omitted) map to `[-pi, pi]`. Random states for tests and
    /// benchmarks come from here so that every sampler respects the same limits.
    pub fn state_from_unit_cube(&self, unit: &[f64]) -> Vec<f64> {
        assert_eq!(unit.len(), self.dof(), "one unit-cube coordinate per controlled joint");
        self.controlled
            .iter()
            .zip(unit)
            .map(|(&j, &u)| {
                let (lo, hi) = self.model.joints[j].position_limits();
                // Unbounded, or so wide that the span overflows: a turn around zero, within the limits.
                let (lo, hi) = if (hi - lo).is_finite() {
                    (lo, hi)
                } else {
                    (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                };
                lo + u * (hi - lo)
            })
            .collect()
    }
}
