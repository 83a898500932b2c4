//! Mesh geometry: every format of the same box and cylinder gives the distances of the
//! primitive, COLLADA's unit and up axis are honoured, the URDF's scale too, concave meshes
//! decompose, every broken file is an error naming it, and `package://` names resolve the way
//! vendor layouts need.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{Isometry3, Vector3};
use oxotica_core::collision::{PlacedShape, placed_shape, separation};
use oxotica_core::mesh::{Convexity, MeshError, MeshLimits, convex_mesh, load_mesh};
use oxotica_core::package::resolve;
use oxotica_core::{Geometry, MeshOptions, ModelError, Robot};

fn data(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data").join(path)
}

fn mesh_shape(file: &str, scale: [f64; 3], convexity: Convexity) -> PlacedShape {
    let mesh = convex_mesh(&data(file), Vector3::from(scale), convexity, &MeshLimits::default()).unwrap();
    placed_shape(&Geometry::Convex(mesh), &Isometry3::identity()).unwrap()
}

fn primitive(geometry: Geometry) -> PlacedShape {
    placed_shape(&geometry, &Isometry3::identity()).unwrap()
}

/// Signed distance from a small ball at `p` to `shape` at the origin.
fn distance_to(shape: &PlacedShape, p: [f64; 3]) -> f64 {
    let probe = primitive(Geometry::Sphere { radius: 0.01 });
    separation(shape, &Isometry3::identity(), &probe, &Isometry3::translation(p[0], p[1], p[2])).unwrap().distance
}

const PROBES: [[f64; 3]; 6] =
    [[0.3, 0.0, 0.0], [0.0, -0.25, 0.05], [0.05, 0.02, 0.4], [0.2, 0.2, 0.2], [-0.15, 0.0, -0.2], [0.0, 0.0, 0.1]];

#[test]
fn every_format_of_the_box_has_the_primitive_box_distances() {
    let reference = primitive(Geometry::Box { size: Vector3::new(0.2, 0.1, 0.3) });
    for file in ["meshes/box.stl", "meshes/box_ascii.stl", "meshes/box.obj", "meshes/box.dae"] {
        let shape = mesh_shape(file, [1.0; 3], Convexity::Hull);
        for p in PROBES {
            let (d, expected) = (distance_to(&shape, p), distance_to(&reference, p));
            // The files store f32 vertices: 0.1 is 0.1 + 1.5e-9.
            assert!((d - expected).abs() < 1e-6, "{file} at {p:?}: {d} vs {expected}");
        }
    }
}

#[test]
fn the_cylinder_mesh_matches_the_primitive_where_its_vertices_are() {
    let reference = primitive(Geometry::Cylinder { radius: 0.05, length: 0.2 });
    for file in ["meshes/cylinder.stl", "meshes/cylinder.obj", "meshes/cylinder.dae"] {
        let shape = mesh_shape(file, [1.0; 3], Convexity::Hull);
        // Along +x (a vertex of the 48-gon) and above the cap: the same surface.
        for p in [[0.2, 0.0, 0.0], [0.0, 0.0, 0.3], [0.01, 0.01, -0.25]] {
            assert!((distance_to(&shape, p) - distance_to(&reference, p)).abs() < 1e-6, "{file} at {p:?}");
        }
        // Midway between two vertices the polygon lies inside the circle by r (1 - cos(pi/48)).
        let half_step = std::f64::consts::PI / 48.0;
        let between = [0.2 * half_step.cos(), 0.2 * half_step.sin(), 0.0];
        let gap = distance_to(&shape, between) - distance_to(&reference, between);
        assert!((gap - 0.05 * (1.0 - half_step.cos())).abs() < 1e-6, "{file}: {gap}");
    }
}

#[test]
fn collada_units_up_axis_and_node_offsets_are_honoured() {
    // The same box in centimetres with y up, its node 1 cm along the document's x.
    let mesh = load_mesh(&data("meshes/box_cm_y_up.dae"), &MeshLimits::default()).unwrap();
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for v in &mesh.vertices {
        for k in 0..3 {
            lo[k] = lo[k].min(v[k]);
            hi[k] = hi[k].max(v[k]);
        }
    }
    let expected_lo = [-0.09, -0.05, -0.15];
    let expected_hi = [0.11, 0.05, 0.15];
    for k in 0..3 {
        assert!((lo[k] - expected_lo[k]).abs() < 1e-6 && (hi[k] - expected_hi[k]).abs() < 1e-6, "{lo:?} {hi:?}");
    }
}

#[test]
fn the_urdf_scale_is_applied_and_a_zero_scale_refused() {
    let doubled = mesh_shape("meshes/box.stl", [2.0, 1.0, 1.0], Convexity::Hull);
    // The box now spans x in [-0.2, 0.2]: a probe at x = 0.3 is 0.1 - 0.01 away.
    assert!((distance_to(&doubled, [0.3, 0.0, 0.0]) - 0.09).abs() < 1e-6);
    let e = convex_mesh(&data("meshes/box.stl"), Vector3::new(1.0, 0.0, 1.0), Convexity::Hull, &MeshLimits::default())
        .unwrap_err();
    assert!(matches!(e, MeshError::Scale { .. }) && e.to_string().contains("box.stl"), "{e}");
}

#[test]
fn a_concave_mesh_decomposes_and_its_hull_fills_the_corner() {
    // The L's inner corner region: outside both bars, inside their hull.
    let corner = [0.02, 0.12, 0.0];
    let hull = mesh_shape("meshes/l_shape.obj", [1.0; 3], Convexity::Hull);
    let pieces = mesh_shape("meshes/l_shape.obj", [1.0; 3], Convexity::Decomposition);
    assert!(distance_to(&hull, corner) < 0.0, "inside the hull");
    let d = distance_to(&pieces, corner);
    assert!(d > 0.0 && d < 0.1, "outside the bars: {d}");
    // Away from the corner both agree with the bars.
    assert!((distance_to(&hull, [0.4, 0.0, 0.0]) - distance_to(&pieces, [0.4, 0.0, 0.0])).abs() < 0.02);
}

#[test]
fn a_mesh_is_loaded_once() {
    let a = convex_mesh(&data("meshes/cylinder.obj"), Vector3::repeat(1.0), Convexity::Hull, &MeshLimits::default())
        .unwrap();
    let b = convex_mesh(
        &data("meshes/../meshes/cylinder.obj"),
        Vector3::repeat(1.0),
        Convexity::Hull,
        &MeshLimits::default(),
    )
    .unwrap();
    assert!(Arc::ptr_eq(&a, &b));
    let c = convex_mesh(&data("meshes/cylinder.obj"), Vector3::repeat(2.0), Convexity::Hull, &MeshLimits::default())
        .unwrap();
    assert!(!Arc::ptr_eq(&a, &c), "another scale is another shape");
}

#[test]
fn every_broken_mesh_is_an_error_naming_the_file() {
    type Expected = fn(&MeshError) -> bool;
    let cases: [(&str, Expected); 8] = [
        ("meshes/truncated.stl", |e| matches!(e, MeshError::Parse { .. })),
        ("meshes/empty.obj", |e| matches!(e, MeshError::Empty { .. })),
        ("meshes/nan.obj", |e| matches!(e, MeshError::NonFinite { index: 2, .. })),
        ("meshes/box.ply", |e| matches!(e, MeshError::Unsupported { .. })),
        ("meshes/missing.stl", |e| matches!(e, MeshError::Io { .. })),
        // COLLADA that mesh-loader panics on (an index past its source, an accessor longer
        // than its array, a zero stride): an error naming the file, no panic.
        ("meshes/dae_bad_index.dae", |e| matches!(e, MeshError::Parse { .. })),
        ("meshes/dae_bad_count.dae", |e| matches!(e, MeshError::Parse { .. })),
        ("meshes/dae_zero_stride.dae", |e| matches!(e, MeshError::Parse { .. })),
    ];
    for (file, expected) in cases {
        let e = load_mesh(&data(file), &MeshLimits::default()).unwrap_err();
        assert!(expected(&e), "{file}: {e:?}");
        let name = Path::new(file).file_name().unwrap().to_str().unwrap();
        assert!(e.to_string().contains(name), "{file}: {e}");
    }
}

#[test]
fn package_names_resolve_through_search_paths_and_the_folders_above_the_urdf() {
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let name = "package://toy_arm_description/meshes/link.stl";
    let expected = data("vendor/toy_arm_description/meshes/link.stl").canonicalize().unwrap();
    // The URDF's own package, found above it by its package.xml.
    assert_eq!(resolve(name, &urdf, &[]).unwrap().canonicalize().unwrap(), expected);
    // A search path holding the package, for a URDF elsewhere.
    let elsewhere = std::env::temp_dir().join("oxotica-elsewhere.urdf");
    assert_eq!(resolve(name, &elsewhere, &[data("vendor")]).unwrap().canonicalize().unwrap(), expected);
    // Relative and file:// names.
    assert!(resolve("../meshes/base.obj", &urdf, &[]).is_ok());
    let absolute = format!("file://{}", expected.display());
    assert_eq!(resolve(&absolute, &urdf, &[]).unwrap(), expected);
    // A package nobody has: every place tried is listed.
    let e = resolve("package://no_such_description/meshes/x.stl", &urdf, &[data("vendor")]).unwrap_err();
    assert!(e.searched.len() > 3 && e.to_string().contains("vendor/no_such_description/meshes/x.stl"), "{e}");
    // A name that would leave its package is refused before any search, naming it: `..`
    // segments (to a file that exists), an absolute path after the name, a package named `..`,
    // `.` or nothing, a name with no file.
    for escaping in [
        "package://toy_arm_description/../toy_arm_description/meshes/link.stl",
        "package://toy_arm_description/meshes/../../toy_arm_description/meshes/link.stl",
        "package://toy_arm_description//etc/passwd",
        "package://../vendor/toy_arm_description/meshes/link.stl",
        "package://./meshes/link.stl",
        "package:///etc/passwd",
        "package://toy_arm_description",
    ] {
        let e = resolve(escaping, &urdf, &[data("vendor")]).unwrap_err();
        assert!(e.refused.is_some() && e.searched.is_empty(), "{escaping}: {e}");
        assert!(e.to_string().contains(escaping) && e.to_string().contains("refused"), "{e}");
    }
}

#[test]
fn a_vendor_urdf_loads_with_its_meshes_and_errors_name_the_link() {
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let robot = Robot::from_urdf_file_with_meshes(&urdf, &MeshOptions::default()).unwrap();
    let model = robot.model();
    let convex =
        model.links().iter().flat_map(|l| l.collisions()).filter(|c| matches!(c.geometry, Geometry::Convex(_)));
    assert_eq!(convex.count(), 5, "every link's mesh is loaded");
    // The millimetre DAE is the same 0.3 m link as the STL.
    let link = |name: &str| &model.links()[model.link_index(name).unwrap()].collisions()[0].geometry;
    let (Geometry::Convex(stl), Geometry::Convex(dae)) = (link("link_1"), link("link_2")) else { panic!() };
    assert!((stl.bounding_radius - dae.bounding_radius).abs() < 1e-6, "{stl:?} {dae:?}");
    // Kinematics alone never opens a mesh.
    assert!(Robot::from_urdf_file(data("panda_with_meshes.urdf")).is_ok());
    let e = Robot::from_urdf_file_with_meshes(data("panda_with_meshes.urdf"), &MeshOptions::default()).err().unwrap();
    let ModelError::Mesh { link, .. } = &e else { panic!("{e}") };
    assert!(
        !link.is_empty() && e.to_string().contains("panda_with_meshes.urdf") && e.to_string().contains("searched"),
        "{e}"
    );
}

#[test]
fn links_passing_through_each_other_report_their_penetration() {
    // The toy arm folded until link_4 passes through link_1 (beyond its joint limits): the
    // hulls of the two 0.04 m cylinders cross through each other's axes, signed distance
    // -0.08 m. Without the re-examination parry's GJK reports them touching at some of these
    // poses (a jump of 8 cm within 1e-6 rad).
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let robot = Arc::new(Robot::from_urdf_file_with_meshes(&urdf, &MeshOptions::default()).unwrap());
    let mut kinematics = oxotica_core::Kinematics::new(robot.clone());
    let model = robot.model();
    let body = |name: &str| {
        let c = &model.links()[model.link_index(name).unwrap()].collisions()[0];
        placed_shape(&c.geometry, &c.origin).unwrap()
    };
    let (link_1, link_4) = (body("link_1"), body("link_4"));
    let frame_1 = kinematics.add_frame(oxotica_core::FrameRequest::link("link_1")).unwrap();
    let frame_4 = kinematics.add_frame(oxotica_core::FrameRequest::link("link_4")).unwrap();
    let folded = [-0.3765349999937051, 1.9788368786265385, 2.743907384866367, 2.409691942548816];
    for k in -3..=3 {
        let mut x = folded;
        x[3] += 1e-6 * k as f64;
        kinematics.update(&x).unwrap();
        let s = separation(&link_1, kinematics.pose(frame_1), &link_4, kinematics.pose(frame_4)).unwrap();
        assert!((s.distance + 0.08).abs() < 1e-6, "{k}: {s:?}");
    }
}

#[test]
fn degenerate_meshes_are_errors_not_panics() {
    for file in ["meshes/point.obj", "meshes/bad_index.obj"] {
        for convexity in [Convexity::Hull, Convexity::Decomposition] {
            let result = convex_mesh(&data(file), Vector3::repeat(1.0), convexity, &MeshLimits::default());
            let e = result.err().unwrap_or_else(|| panic!("{file} {convexity:?} has no volume"));
            assert!(e.to_string().contains(Path::new(file).file_name().unwrap().to_str().unwrap()), "{e}");
        }
    }
    // A flat plate is a valid convex polygon: its hull measures distances.
    let plate = mesh_shape("meshes/flat.obj", [1.0; 3], Convexity::Hull);
    assert!((distance_to(&plate, [0.5, 0.5, 0.2]) - 0.19).abs() < 1e-9);
    let _ =
        convex_mesh(&data("meshes/flat.obj"), Vector3::repeat(1.0), Convexity::Decomposition, &MeshLimits::default()); // no panic
}

#[test]
fn visual_shapes_keep_their_colour_and_load_their_meshes_when_asked() {
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let visual = |robot: &Robot, link: &str| {
        let model = robot.model();
        model.links()[model.link_index(link).unwrap()].visuals()[0].clone()
    };
    let collision_only = Robot::from_urdf_file_with_meshes(&urdf, &MeshOptions::default()).unwrap();
    let base = visual(&collision_only, "base");
    assert_eq!(base.rgba, Some([0.6, 0.6, 0.65, 1.0]), "the robot's named material");
    assert!(base.mesh.is_none() && matches!(base.geometry, Geometry::Mesh { .. }), "not loaded by default");
    let drawn = Robot::from_urdf_file_with_meshes(&urdf, &MeshOptions { visuals: true, ..Default::default() }).unwrap();
    let link_2 = visual(&drawn, "link_2");
    assert_eq!(link_2.rgba, Some([1.0, 0.5, 0.0, 1.0]), "the visual's own material");
    let mesh = link_2.mesh.expect("loaded");
    // The 24-sided link cylinder: 4 triangles a side, in metres (the DAE is in millimetres).
    assert_eq!(mesh.triangles.len(), 96);
    let top = mesh.vertices.iter().map(|v| v.z).fold(f64::MIN, f64::max);
    assert!((top - 0.15).abs() < 1e-6, "{top}");
    // The LWR's visuals are primitives with their colours.
    let lwr = Robot::from_urdf_file(data("../../configs/robots/kuka_lwr.urdf")).unwrap();
    assert_eq!(visual(&lwr, "lwr_link_1").rgba, Some([1.0, 0.45, 0.0, 1.0]));
}

#[test]
fn xml_nested_thousands_deep_is_an_error_not_a_stack_overflow() {
    let dir = std::env::temp_dir().join(format!("oxotica-deep-xml-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let deep = |root: &str| format!("<{root}>{}{}</{root}>", "<a>".repeat(100_000), "</a>".repeat(100_000));
    // A COLLADA mesh.
    let dae = dir.join("deep.dae");
    std::fs::write(&dae, deep("COLLADA")).unwrap();
    let e = oxotica_core::mesh::load_mesh(&dae, &MeshLimits::default()).unwrap_err().to_string();
    assert!(e.contains("deep.dae") && e.contains("nest deeper than"), "{e}");
    // An SRDF.
    let srdf = dir.join("deep.srdf");
    std::fs::write(&srdf, deep("robot")).unwrap();
    let robot = oxotica_core::RobotModel::from_urdf_file(data("vendor/toy_arm_description/urdf/toy_arm.urdf")).unwrap();
    let e = robot.with_srdf(&srdf).expect_err("refused").to_string();
    assert!(e.contains("deep.srdf") && e.contains("nest deeper than"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A mesh file written to the temporary folder for one test.
fn temporary_mesh(name: &str, text: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("oxotica-{}-{name}", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn meshes_past_their_limits_are_errors_naming_the_limit_and_its_key() {
    let cylinder = data("meshes/cylinder.stl");
    let mesh = load_mesh(&cylinder, &MeshLimits::default()).unwrap();
    let (triangles, limits) = (mesh.triangles.len(), MeshLimits::default());
    let too_large = |e: MeshError, key: &str| {
        let text = e.to_string();
        assert!(matches!(e, MeshError::TooLarge { .. }), "{text}");
        assert!(text.contains("cylinder.stl") && text.contains(&format!("robot.mesh_limits.{key}")), "{text}");
    };
    // The binary STL's own count refuses it before its triangles are read.
    too_large(load_mesh(&cylinder, &MeshLimits { triangles: triangles - 1, ..limits }).unwrap_err(), "triangles");
    assert!(load_mesh(&cylinder, &MeshLimits { triangles, ..limits }).is_ok());
    let hull = MeshLimits { hull_vertices: 10, ..limits };
    too_large(convex_mesh(&cylinder, Vector3::repeat(1.0), Convexity::Hull, &hull).unwrap_err(), "hull_vertices");
    let decomposition = MeshLimits { decomposition_triangles: 10, ..limits };
    let e = convex_mesh(&cylinder, Vector3::repeat(1.0), Convexity::Decomposition, &decomposition).unwrap_err();
    too_large(e, "decomposition_triangles");
    // A file larger than its triangle limit allows is refused before it is read.
    let big = temporary_mesh("big.obj", &"# padding\n".repeat(200_000));
    let e = load_mesh(&big, &MeshLimits { triangles: 100, ..limits }).unwrap_err();
    assert!(matches!(e, MeshError::TooLarge { what: "bytes", .. }), "{e}");
    std::fs::remove_file(&big).unwrap();
    // All of a robot's meshes together.
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let options = MeshOptions { limits: MeshLimits { robot_triangles: 20, ..limits }, ..Default::default() };
    let e = Robot::from_urdf_file_with_meshes(&urdf, &options).err().unwrap().to_string();
    assert!(e.contains("robot.mesh_limits.robot_triangles") && e.contains("toy_arm.urdf"), "{e}");
}

#[test]
fn every_format_follows_one_rule_for_degenerate_triangles_and_far_vertices() {
    // A triangle naming a vertex the file lacks: the file is broken (was silently dropped).
    let e = load_mesh(&data("meshes/bad_index.obj"), &MeshLimits::default()).unwrap_err();
    assert!(matches!(e, MeshError::Parse { .. }) && e.to_string().contains("bad_index.obj"), "{e}");
    // A zero-area triangle is dropped, in OBJ as in STL; a mesh of nothing else is empty.
    let obj = temporary_mesh("sliver.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 2 0 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
    assert_eq!(load_mesh(&obj, &MeshLimits::default()).unwrap().triangles.len(), 2);
    let stl = temporary_mesh(
        "sliver.stl",
        "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 2 0 0\nendloop\nendfacet\nendsolid s\n",
    );
    assert!(matches!(load_mesh(&stl, &MeshLimits::default()).unwrap_err(), MeshError::Empty { .. }));
    // Vertices as far as primitives may reach (1000 m), scaled or not.
    let far = temporary_mesh("far.obj", "v 0 0 0\nv 5000 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n");
    let e = convex_mesh(&far, Vector3::repeat(1.0), Convexity::Hull, &MeshLimits::default()).unwrap_err();
    assert!(matches!(e, MeshError::TooFar { index: 1, .. }) && e.to_string().contains("at most 1000 m"), "{e}");
    let small = temporary_mesh("small.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 3 4\n");
    assert!(convex_mesh(&small, Vector3::repeat(400.0), Convexity::Hull, &MeshLimits::default()).is_ok());
    let e = convex_mesh(&small, Vector3::repeat(999.0), Convexity::Hull, &MeshLimits::default());
    assert!(matches!(e, Err(MeshError::TooFar { index: 1, .. })), "{e:?}");
    for path in [obj, stl, far, small] {
        std::fs::remove_file(path).unwrap();
    }
}
