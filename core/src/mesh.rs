//! Mesh files as collision geometry: STL (binary and ASCII), OBJ and COLLADA read through the
//! `mesh-loader` crate, in metres with z up, the URDF's `scale` applied, and made convex for
//! parry: the convex hull of the vertices, or an approximate convex decomposition (VHACD) for
//! concave parts. Each `(file, scale, convex)` is loaded once and cached.
//!
//! COLLADA is corrected for what the loader leaves out: `<unit meter>` is applied to the whole
//! document (the loader scales vertices but not node translations), and `<up_axis>` `Y_UP` /
//! `X_UP` is turned to z up.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, LazyLock, Mutex};

use nalgebra::{Point3, Vector3};
use parry3d_f64::math::Vector;
use parry3d_f64::shape::{SharedShape, SupportMap};
use parry3d_f64::transformation::vhacd::VHACDParameters;

use crate::collision::to_parry_vector;
use crate::robot::MAX_SHAPE_SIZE;

/// How a mesh becomes convex pieces for the distance queries.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Convexity {
    /// One piece: the convex hull (exact distances outside the hull; concavities are filled).
    #[default]
    Hull,
    /// Several convex pieces from VHACD (follows concavities; slower to load: tens of ms).
    Decomposition,
}

/// How large a mesh may be: past a limit, loading it is an error naming the limit and the
/// config key that raises it (`robot.mesh_limits.<key>`; scene meshes take the robot's). The
/// defaults hold every vendor mesh we know (a Panda link is ~20 000 triangles) with room, and
/// keep the worst case near a second: a hull's cost grows faster than its vertex count
/// (100 000 vertices all on the hull, ~1 s; 300 000, ~8 s), VHACD's about linearly.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeshLimits {
    /// Triangles in one mesh file (its size is checked first: at most 512 bytes a triangle).
    pub triangles: usize,
    /// Distinct vertices of a mesh made into one convex hull.
    pub hull_vertices: usize,
    /// Triangles of a mesh given a convex decomposition.
    pub decomposition_triangles: usize,
    /// Triangles in all of one robot's meshes, collision and visual.
    pub robot_triangles: usize,
}

impl Default for MeshLimits {
    fn default() -> Self {
        MeshLimits {
            triangles: 1_000_000,
            hull_vertices: 100_000,
            decomposition_triangles: 100_000,
            robot_triangles: 4_000_000,
        }
    }
}

/// The bytes a mesh file may take per triangle of [`MeshLimits::triangles`] (ASCII STL, the
/// wordiest format, takes ~250).
const BYTES_PER_TRIANGLE: u64 = 512;

/// A triangle mesh in metres, z up.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshData {
    pub vertices: Vec<Point3<f64>>,
    pub triangles: Vec<[u32; 3]>,
}

#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    #[error("cannot read mesh '{path}': {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("cannot parse mesh '{path}': {message}")]
    Parse { path: PathBuf, message: String },
    #[error("mesh '{path}': unsupported format (supported: .stl, .obj, .dae)")]
    Unsupported { path: PathBuf },
    #[error("mesh '{path}' has no triangles")]
    Empty { path: PathBuf },
    #[error("mesh '{path}': vertex {index} is not finite")]
    NonFinite { path: PathBuf, index: usize },
    #[error("mesh '{path}': scale {scale:?} must be finite and non-zero")]
    Scale { path: PathBuf, scale: [f64; 3] },
    #[error("mesh '{path}' is flat or degenerate: it has no convex volume")]
    Degenerate { path: PathBuf },
    #[error(
        "mesh '{path}': {count} {what}, more than the limit of {limit} (simplify the mesh, or raise robot.mesh_limits.{key})"
    )]
    TooLarge { path: PathBuf, what: &'static str, count: u64, limit: u64, key: &'static str },
    #[error(
        "mesh '{path}': vertex {index} lies {distance:.3e} m from the mesh's origin; meshes reach at most {MAX_SHAPE_SIZE} m"
    )]
    TooFar { path: PathBuf, index: usize, distance: f64 },
}

impl MeshError {
    fn too_large(path: &Path, what: &'static str, count: usize, limit: usize, key: &'static str) -> Self {
        MeshError::TooLarge { path: path.to_path_buf(), what, count: count as u64, limit: limit as u64, key }
    }
}

/// The mesh file's format, from its extension (case-insensitive).
fn format_of(path: &Path) -> Option<&'static str> {
    let extension = path.extension()?.to_str()?.to_ascii_lowercase();
    ["stl", "obj", "dae"].into_iter().find(|&e| e == extension)
}

/// Reads a mesh file: metres, z up, within `limits`. One rule for every format: each vertex
/// finite, each triangle naming vertices the file has (else the file is broken), triangles of
/// zero area dropped, at least one triangle left.
pub fn load_mesh(path: &Path, limits: &MeshLimits) -> Result<MeshData, MeshError> {
    format_of(path).ok_or_else(|| MeshError::Unsupported { path: path.to_path_buf() })?;
    // Sized before it is read: a file too big for its triangle limit is never loaded.
    let io = |source| MeshError::Io { path: path.to_path_buf(), source };
    let size = std::fs::metadata(path).map_err(io)?.len();
    let most_bytes = BYTES_PER_TRIANGLE.saturating_mul(limits.triangles as u64).saturating_add(1 << 20);
    if size > most_bytes {
        return Err(MeshError::TooLarge {
            path: path.to_path_buf(),
            what: "bytes",
            count: size,
            limit: most_bytes,
            key: "triangles",
        });
    }
    let bytes = crate::files::read_bytes(path).map_err(io)?;
    parse_mesh(&bytes, path, limits)
}

/// [`load_mesh`] on a file's bytes already read; `path` gives the format (by its extension)
/// and names the file in errors.
pub fn parse_mesh(bytes: &[u8], path: &Path, limits: &MeshLimits) -> Result<MeshData, MeshError> {
    let parse = |e: std::io::Error| MeshError::Parse { path: path.to_path_buf(), message: e.to_string() };
    let format = format_of(path).ok_or_else(|| MeshError::Unsupported { path: path.to_path_buf() })?;
    // A binary STL says how many triangles it holds before any is read.
    if format == "stl" && !bytes.starts_with(b"solid") && bytes.len() >= 84 {
        let count = u32::from_le_bytes([bytes[80], bytes[81], bytes[82], bytes[83]]) as usize;
        if count > limits.triangles {
            return Err(MeshError::too_large(path, "triangles", count, limits.triangles, "triangles"));
        }
    }
    let loader = mesh_loader::Loader::default().merge_meshes(true);
    let (scene, frame) = match format {
        "stl" => (guarded(path, || loader.load_stl_from_slice(bytes, path))?.map_err(parse)?, DocumentFrame::default()),
        "obj" => (guarded(path, || loader.load_obj_from_slice(bytes, path))?.map_err(parse)?, DocumentFrame::default()),
        _ => {
            let text = std::str::from_utf8(bytes)
                .map_err(|e| MeshError::Parse { path: path.to_path_buf(), message: format!("not UTF-8: {e}") })?;
            let (frame, unit_free) =
                collada_frame(text).map_err(|message| MeshError::Parse { path: path.to_path_buf(), message })?;
            (guarded(path, || loader.load_collada_from_slice(unit_free.as_bytes(), path))?.map_err(parse)?, frame)
        }
    };
    let mut mesh = MeshData { vertices: Vec::new(), triangles: Vec::new() };
    for part in &scene.meshes {
        let first = mesh.vertices.len() as u32;
        mesh.vertices.extend(part.vertices.iter().map(|v| frame.to_metres_z_up(v)));
        mesh.triangles.extend(part.faces.iter().map(|f| f.map(|i| first + i)));
    }
    if let Some(index) = mesh.vertices.iter().position(|v| !v.iter().all(|c| c.is_finite())) {
        return Err(MeshError::NonFinite { path: path.to_path_buf(), index });
    }
    let count = mesh.vertices.len() as u32;
    if let Some(t) = mesh.triangles.iter().position(|t| t.iter().any(|&i| i >= count)) {
        let message = format!("triangle {t} names a vertex past the {count} it has");
        return Err(MeshError::Parse { path: path.to_path_buf(), message });
    }
    let vertices = &mesh.vertices;
    mesh.triangles.retain(|&[a, b, c]| {
        let (a, b, c) = (vertices[a as usize], vertices[b as usize], vertices[c as usize]);
        (b - a).cross(&(c - a)).norm_squared() > 0.0
    });
    if mesh.triangles.len() > limits.triangles {
        return Err(MeshError::too_large(path, "triangles", mesh.triangles.len(), limits.triangles, "triangles"));
    }
    if mesh.triangles.is_empty() {
        return Err(MeshError::Empty { path: path.to_path_buf() });
    }
    Ok(mesh)
}

thread_local! {
    /// Whether this thread is inside the mesh reader, whose panics [`guarded`] turns into errors.
    static READING_MESH: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Runs the mesh reader on `path`'s bytes with its panics (mesh-loader asserts on accessor
/// counts, strides and indices of malformed COLLADA files) turned into an error naming the
/// file; the panic's default report is kept off stderr for this thread alone.
fn guarded<T>(path: &Path, read: impl FnOnce() -> T) -> Result<T, MeshError> {
    static QUIET_HOOK: std::sync::Once = std::sync::Once::new();
    QUIET_HOOK.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if !READING_MESH.with(|reading| reading.get()) {
                previous(info);
            }
        }));
    });
    READING_MESH.with(|reading| reading.set(true));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(read));
    READING_MESH.with(|reading| reading.set(false));
    result.map_err(|panic| {
        let what = panic
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| panic.downcast_ref::<&str>().copied())
            .unwrap_or("a malformed file");
        MeshError::Parse { path: path.to_path_buf(), message: format!("the mesh reader failed on it: {what}") }
    })
}

/// A COLLADA document's unit (metres per unit) and up axis.
#[derive(Debug, Clone, Copy)]
struct DocumentFrame {
    metres_per_unit: f64,
    up: char,
}

impl Default for DocumentFrame {
    fn default() -> Self {
        DocumentFrame { metres_per_unit: 1.0, up: 'z' }
    }
}

impl DocumentFrame {
    fn to_metres_z_up(self, v: &[f32; 3]) -> Point3<f64> {
        let [x, y, z] = v.map(|c| f64::from(c) * self.metres_per_unit);
        match self.up {
            'y' => Point3::new(x, -z, y), // a quarter turn about x takes y up to z up
            'x' => Point3::new(-z, y, x), // a quarter turn about y takes x up to z up
            _ => Point3::new(x, y, z),
        }
    }
}

/// Reads `<asset><unit meter>` and `<up_axis>`, and returns the document with its unit set to
/// 1 so that the loader composes node transforms in document units (scaled back afterwards).
fn collada_frame(text: &str) -> Result<(DocumentFrame, String), String> {
    crate::urdf_scan::check_depth(text)?;
    let doc = roxmltree::Document::parse(text).map_err(|e| e.to_string())?;
    let mut frame = DocumentFrame::default();
    let Some(asset) = doc.root_element().children().find(|n| n.has_tag_name("asset")) else {
        return Ok((frame, text.to_string()));
    };
    let mut unit_free = text.to_string();
    if let Some(unit) = asset.children().find(|n| n.has_tag_name("unit"))
        && let Some(meter) = unit.attribute_node("meter")
    {
        frame.metres_per_unit = meter
            .value()
            .trim()
            .parse::<f64>()
            .ok()
            .filter(|m| m.is_finite() && *m > 0.0)
            .ok_or_else(|| format!("<unit meter=\"{}\"> must be a positive number", meter.value()))?;
        unit_free.replace_range(meter.range_value(), "1");
    }
    if let Some(up) = asset.children().find(|n| n.has_tag_name("up_axis")) {
        frame.up = match up.text().unwrap_or("").trim() {
            "X_UP" => 'x',
            "Y_UP" => 'y',
            "Z_UP" => 'z',
            other => return Err(format!("<up_axis> must be X_UP, Y_UP or Z_UP, got '{other}'")),
        };
    }
    Ok((frame, unit_free))
}

/// A mesh made convex for the distance queries, in the frame of the geometry that names it.
pub struct ConvexMesh {
    /// The file it was read from.
    pub source: PathBuf,
    pub scale: Vector3<f64>,
    pub convexity: Convexity,
    /// Vertices of the (scaled) mesh and its convex pieces, for bounds and inspection.
    pub vertex_count: usize,
    /// Triangles of the mesh file (counted against [`MeshLimits::robot_triangles`]).
    pub triangle_count: usize,
    pub pieces: usize,
    /// Radius of the smallest origin-centred sphere holding the mesh (pair culling).
    pub bounding_radius: f64,
    pub shape: SharedShape,
    /// A hull's fast support function (`None` for a decomposition).
    pub support: Option<Arc<HullSupport>>,
}

impl ConvexMesh {
    /// The convex pieces' surfaces as one triangle mesh, in the mesh's frame: what a viewer
    /// draws for a link that has collision geometry but no drawable visual.
    pub fn surface(&self) -> MeshData {
        let mut out = MeshData { vertices: Vec::new(), triangles: Vec::new() };
        let mut add = |pose: Option<&parry3d_f64::math::Pose>, piece: &parry3d_f64::shape::ConvexPolyhedron| {
            let (points, triangles) = piece.to_trimesh();
            let base = out.vertices.len() as u32;
            out.vertices.extend(points.into_iter().map(|p| {
                let p = pose.map_or(p, |pose| pose.transform_point(p));
                Point3::from(crate::collision::from_parry_vector(p))
            }));
            out.triangles.extend(triangles.into_iter().map(|t| t.map(|i| i + base)));
        };
        if let Some(hull) = self.shape.as_convex_polyhedron() {
            add(None, hull);
        } else if let Some(compound) = self.shape.as_compound() {
            for (pose, part) in compound.shapes() {
                if let Some(piece) = part.as_convex_polyhedron() {
                    add(Some(pose), piece);
                }
            }
        }
        out
    }
}

/// A convex hull's support function by hill climbing on its vertex graph: from the vertex
/// farthest along the direction of a cube map's cell the direction falls in, step to a
/// neighbour further along the direction until none is. On a convex polytope a vertex no
/// neighbour improves on is the farthest, so this is exact, and it takes a step or two instead
/// of a scan of every vertex (parry's `ConvexPolyhedron` scans them all: ~3 us a pair at 300
/// vertices).
pub struct HullSupport {
    vertices: Vec<Vector>,
    /// Neighbours of vertex `i`: `neighbours[starts[i]..starts[i + 1]]`.
    starts: Vec<u32>,
    neighbours: Vec<u32>,
    /// The farthest vertex along the centre direction of each cell of a cube map (six faces
    /// of `CELLS` x `CELLS`, [`cube_map_cell`]): a climb starts from the direction's cell.
    landmarks: Vec<u32>,
}

/// Cells along each edge of a face of the landmarks' cube map: 6 x 8 x 8 = 384 directions,
/// near enough any direction that a climb from its cell's landmark is a step or two.
const CELLS: usize = 8;

/// The cube map cell a direction falls in: the face of its largest component (axis and sign),
/// then the other two components over it, cut into `CELLS` each.
fn cube_map_cell(dir: Vector) -> usize {
    let a = [dir.x, dir.y, dir.z];
    let axis = if a[0].abs() >= a[1].abs() && a[0].abs() >= a[2].abs() {
        0
    } else if a[1].abs() >= a[2].abs() {
        1
    } else {
        2
    };
    let largest = a[axis].abs();
    let face = 2 * axis + usize::from(a[axis] < 0.0);
    let cell = |c: f64| {
        let t = if largest > 0.0 { (c / largest + 1.0) * 0.5 } else { 0.5 };
        ((t * CELLS as f64) as usize).min(CELLS - 1)
    };
    let (u, v) = (a[(axis + 1) % 3], a[(axis + 2) % 3]);
    (face * CELLS + cell(u)) * CELLS + cell(v)
}

/// The direction through the centre of cube map cell `index` ([`cube_map_cell`]'s inverse).
fn cube_map_direction(index: usize) -> Vector {
    let (face, u, v) = (index / (CELLS * CELLS), index / CELLS % CELLS, index % CELLS);
    let centre = |i: usize| -1.0 + (2 * i + 1) as f64 / CELLS as f64;
    let axis = face / 2;
    let mut a = [0.0; 3];
    a[axis] = if face % 2 == 0 { 1.0 } else { -1.0 };
    a[(axis + 1) % 3] = centre(u);
    a[(axis + 2) % 3] = centre(v);
    Vector::new(a[0], a[1], a[2])
}

impl HullSupport {
    /// From a convex polyhedron's vertices and edges.
    fn new(vertices: &[Vector], edges: impl Iterator<Item = [u32; 2]>) -> Self {
        let mut adjacent = vec![Vec::new(); vertices.len()];
        for [a, b] in edges {
            adjacent[a as usize].push(b);
            adjacent[b as usize].push(a);
        }
        let mut starts = vec![0u32];
        let mut neighbours = Vec::new();
        for list in &mut adjacent {
            list.sort_unstable();
            list.dedup();
            neighbours.extend_from_slice(list);
            starts.push(neighbours.len() as u32);
        }
        let landmarks = (0..6 * CELLS * CELLS)
            .map(|cell| {
                let dir = cube_map_direction(cell);
                let farthest =
                    (0..vertices.len()).max_by(|&a, &b| vertices[a].dot(dir).total_cmp(&vertices[b].dot(dir)));
                farthest.unwrap_or(0) as u32
            })
            .collect();
        HullSupport { vertices: vertices.to_vec(), starts, neighbours, landmarks }
    }
}

impl SupportMap for HullSupport {
    fn local_support_point(&self, dir: Vector) -> Vector {
        let landmark = self.landmarks[cube_map_cell(dir)] as usize;
        // The start depends on the direction alone, so the answer does too (also among
        // vertices tied along it, and whichever thread asked before): the distance a map
        // reports does not depend on what was queried earlier.
        let (mut at, mut best) = (landmark, self.vertices[landmark].dot(dir));
        loop {
            let (from, to) = (self.starts[at] as usize, self.starts[at + 1] as usize);
            let step = self.neighbours[from..to]
                .iter()
                .map(|&n| (n as usize, self.vertices[n as usize].dot(dir)))
                .filter(|&(_, d)| d > best)
                .max_by(|a, b| a.1.total_cmp(&b.1));
            match step {
                Some((next, d)) => (at, best) = (next, d),
                None => break,
            }
        }
        self.vertices[at]
    }
}

#[cfg(test)]
mod support_tests {
    use super::*;

    #[test]
    fn hill_climbing_finds_the_farthest_vertex_from_anywhere() {
        let points: Vec<Vector> = (0..400)
            .map(|k| {
                let (a, b) = (k as f64 * 2.399963, (k as f64 + 0.5) / 400.0);
                let z = 1.0 - 2.0 * b;
                let r = (1.0 - z * z).sqrt();
                Vector::new(0.3 * r * a.cos(), 0.1 * r * a.sin(), 0.5 * z)
            })
            .collect();
        let shape = SharedShape::convex_hull(&points).unwrap();
        let hull = shape.as_convex_polyhedron().unwrap();
        let support = HullSupport::new(hull.points(), hull.edges().iter().map(|e| e.vertices));
        for k in 0..500 {
            let dir = Vector::new((k as f64 * 0.7).sin(), (k as f64 * 1.3).cos(), (k as f64 * 0.3).sin() - 0.2);
            let scan = hull.points().iter().map(|p| p.dot(dir)).fold(f64::NEG_INFINITY, f64::max);
            assert!((support.local_support_point(dir).dot(dir) - scan).abs() < 1e-12, "{k}");
        }
    }

    #[test]
    fn every_cube_map_cell_holds_its_centre_direction() {
        for cell in 0..6 * CELLS * CELLS {
            let dir = cube_map_direction(cell);
            assert_eq!(cube_map_cell(dir), cell, "{dir:?}");
            // And directions near the cell's corners, scaled, fall in it too.
            for (du, dv) in [(0.9, 0.9), (-0.9, 0.9), (0.9, -0.9), (-0.9, -0.9)] {
                let half = 1.0 / CELLS as f64;
                let axis = cell / (CELLS * CELLS) / 2;
                let mut a = [dir.x, dir.y, dir.z];
                a[(axis + 1) % 3] += du * half;
                a[(axis + 2) % 3] += dv * half;
                let near = Vector::new(a[0], a[1], a[2]) * 3.7;
                assert_eq!(cube_map_cell(near), cell, "{near:?}");
            }
        }
        // The zero direction and NaN land in some cell rather than out of the table.
        assert!(cube_map_cell(Vector::ZERO) < 6 * CELLS * CELLS);
        assert!(cube_map_cell(Vector::new(f64::NAN, 0.0, 1.0)) < 6 * CELLS * CELLS);
    }
}

impl std::fmt::Debug for ConvexMesh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ConvexMesh")
            .field("source", &self.source)
            .field("scale", &self.scale)
            .field("convexity", &self.convexity)
            .field("vertex_count", &self.vertex_count)
            .field("pieces", &self.pieces)
            .finish()
    }
}

impl PartialEq for ConvexMesh {
    fn eq(&self, other: &Self) -> bool {
        (&self.source, self.scale, self.convexity) == (&other.source, other.scale, other.convexity)
    }
}

/// Loaded meshes by file (canonical path), scale bits and what was made of them.
type Cache<K, V> = LazyLock<Mutex<HashMap<K, Arc<V>>>>;

static CONVEX: Cache<(PathBuf, [u64; 3], Convexity, MeshLimits), ConvexMesh> = LazyLock::new(Default::default);
static TRIANGLES: Cache<(PathBuf, [u64; 3], MeshLimits), MeshData> = LazyLock::new(Default::default);

/// The cached value for `key`, or `load`'s, cached. (A poisoned lock still holds whole meshes:
/// a load that panicked inserted nothing.)
fn cached<K: std::hash::Hash + Eq, V>(
    cache: &Cache<K, V>,
    key: K,
    load: impl FnOnce() -> Result<V, MeshError>,
) -> Result<Arc<V>, MeshError> {
    if let Some(value) = cache.lock().unwrap_or_else(|e| e.into_inner()).get(&key) {
        return Ok(value.clone());
    }
    let value = Arc::new(load()?);
    cache.lock().unwrap_or_else(|e| e.into_inner()).insert(key, value.clone());
    Ok(value)
}

fn check_scale(path: &Path, scale: &Vector3<f64>) -> Result<(), MeshError> {
    if scale.iter().all(|s| s.is_finite() && *s != 0.0) {
        Ok(())
    } else {
        Err(MeshError::Scale { path: path.to_path_buf(), scale: (*scale).into() })
    }
}

fn canonical(path: &Path) -> PathBuf {
    path.canonicalize().unwrap_or_else(|_| path.to_path_buf())
}

/// The mesh at `path` read within `limits` and scaled, every vertex within [`MAX_SHAPE_SIZE`]
/// of its origin, as primitives are.
fn load_scaled(path: &Path, scale: &Vector3<f64>, limits: &MeshLimits) -> Result<MeshData, MeshError> {
    let mut mesh = load_mesh(path, limits)?;
    mesh.vertices.iter_mut().for_each(|v| v.coords.component_mul_assign(scale));
    // Every vertex is finite (load_mesh) and the scale too: a norm past f64 is +inf, never NaN.
    if let Some(index) = mesh.vertices.iter().position(|v| v.coords.norm() > MAX_SHAPE_SIZE) {
        return Err(MeshError::TooFar {
            path: path.to_path_buf(),
            index,
            distance: mesh.vertices[index].coords.norm(),
        });
    }
    Ok(mesh)
}

/// The triangles of the mesh at `path` scaled by `scale` (for drawing), loaded once per
/// `(file, scale, limits)`.
pub fn triangle_mesh(path: &Path, scale: Vector3<f64>, limits: &MeshLimits) -> Result<Arc<MeshData>, MeshError> {
    check_scale(path, &scale)?;
    cached(&TRIANGLES, (canonical(path), scale.map(f64::to_bits).into(), *limits), || load_scaled(path, &scale, limits))
}

/// The convex collision shape of the mesh at `path` scaled by `scale`, loaded once per
/// `(file, scale, convexity, limits)` for the whole process.
pub fn convex_mesh(
    path: &Path,
    scale: Vector3<f64>,
    convexity: Convexity,
    limits: &MeshLimits,
) -> Result<Arc<ConvexMesh>, MeshError> {
    check_scale(path, &scale)?;
    let source = canonical(path);
    cached(&CONVEX, (source.clone(), scale.map(f64::to_bits).into(), convexity, *limits), || {
        build_convex(path, source, scale, convexity, limits)
    })
}

fn build_convex(
    path: &Path,
    source: PathBuf,
    scale: Vector3<f64>,
    convexity: Convexity,
    limits: &MeshLimits,
) -> Result<ConvexMesh, MeshError> {
    let data = load_scaled(path, &scale, limits)?;
    let vertices: Vec<_> = data.vertices.iter().map(|v| to_parry_vector(&v.coords)).collect();
    let degenerate = || MeshError::Degenerate { path: path.to_path_buf() };
    let (shape, pieces) = match convexity {
        Convexity::Hull => {
            // Counted without duplicates (an STL repeats each vertex for every triangle).
            let distinct: std::collections::HashSet<[u64; 3]> =
                data.vertices.iter().map(|v| v.coords.map(f64::to_bits).into()).collect();
            if distinct.len() > limits.hull_vertices {
                let (count, limit) = (distinct.len(), limits.hull_vertices);
                return Err(MeshError::too_large(path, "distinct vertices for a hull", count, limit, "hull_vertices"));
            }
            (SharedShape::convex_hull(&vertices).ok_or_else(degenerate)?, 1)
        }
        Convexity::Decomposition => {
            if data.triangles.len() > limits.decomposition_triangles {
                let (count, limit) = (data.triangles.len(), limits.decomposition_triangles);
                let key = "decomposition_triangles";
                return Err(MeshError::too_large(path, "triangles for a decomposition", count, limit, key));
            }
            let params = VHACDParameters { resolution: 32, ..Default::default() };
            let decomposition =
                parry3d_f64::transformation::vhacd::VHACD::decompose(&params, &vertices, &data.triangles, true);
            let parts: Vec<_> = decomposition
                .compute_exact_convex_hulls(&vertices, &data.triangles)
                .into_iter()
                .filter_map(|(points, indices)| SharedShape::convex_mesh(points, &indices))
                .map(|piece| (parry3d_f64::math::Pose::IDENTITY, piece))
                .collect();
            if parts.is_empty() {
                return Err(degenerate());
            }
            let count = parts.len();
            (SharedShape::compound(parts), count)
        }
    };
    let bounding_radius = vertices.iter().map(|v| v.length()).fold(0.0, f64::max);
    let support = shape
        .as_convex_polyhedron()
        .map(|hull| Arc::new(HullSupport::new(hull.points(), hull.edges().iter().map(|e| e.vertices))));
    let (vertex_count, triangle_count) = (vertices.len(), data.triangles.len());
    Ok(ConvexMesh { source, scale, convexity, vertex_count, triangle_count, pieces, bounding_radius, shape, support })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collada_frames_are_read_and_the_unit_is_taken_out() {
        let doc = r#"<COLLADA><asset><unit name="cm" meter="0.01"/><up_axis>Y_UP</up_axis></asset></COLLADA>"#;
        let (frame, unit_free) = collada_frame(doc).unwrap();
        assert_eq!((frame.metres_per_unit, frame.up), (0.01, 'y'));
        assert!(unit_free.contains(r#"meter="1""#), "{unit_free}");
        // Y up: the document's y is our z, its z our -y.
        assert_eq!(frame.to_metres_z_up(&[0.0, 100.0, 0.0]), Point3::new(0.0, 0.0, 1.0));
        assert_eq!(frame.to_metres_z_up(&[0.0, 0.0, 100.0]), Point3::new(0.0, -1.0, 0.0));
        let x_up = DocumentFrame { metres_per_unit: 1.0, up: 'x' };
        assert_eq!(x_up.to_metres_z_up(&[1.0, 0.0, 0.0]), Point3::new(0.0, 0.0, 1.0));
        assert!(collada_frame("<COLLADA><asset><unit meter=\"-2\"/></asset></COLLADA>").is_err());
        assert!(collada_frame("<COLLADA><asset><up_axis>W_UP</up_axis></asset></COLLADA>").is_err());
    }
}
