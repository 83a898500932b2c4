//! Writes the test meshes of `tests/data/meshes/` and the vendor-style package of
//! `tests/data/vendor/`: a box and a cylinder as binary STL, ASCII STL, OBJ and COLLADA (one
//! DAE in centimetres with Y up and a node offset, to exercise unit and up-axis handling).
//!
//! `cargo run -p oxotica-core --example make_test_meshes` from the repository root; the files
//! are committed, so the tests do not need to run it.

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::Path;

type Triangle = [[f64; 3]; 3];

/// A box of full size `(x, y, z)` centred at the origin, outward-facing triangles.
fn cuboid(size: [f64; 3]) -> Vec<Triangle> {
    let h = size.map(|s| s / 2.0);
    let corner = |i: usize| {
        [
            if i & 1 == 0 { -h[0] } else { h[0] },
            if i & 2 == 0 { -h[1] } else { h[1] },
            if i & 4 == 0 { -h[2] } else { h[2] },
        ]
    };
    // Faces as corner indices, counter-clockwise seen from outside.
    let faces = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
    faces
        .iter()
        .flat_map(|f| [[corner(f[0]), corner(f[1]), corner(f[2])], [corner(f[0]), corner(f[2]), corner(f[3])]])
        .collect()
}

/// A capsule of `radius` and segment `length` along z: a `n`-sided tube with hemispherical
/// caps of `rings` rings each.
fn capsule(radius: f64, length: f64, n: usize, rings: usize) -> Vec<Triangle> {
    // Rings from the bottom pole to the top pole; each ring is n points.
    let mut rings_z: Vec<(f64, f64)> = Vec::new(); // (ring radius, z)
    for k in 1..=rings {
        let a = -PI / 2.0 + PI / 2.0 * k as f64 / rings as f64;
        rings_z.push((radius * a.cos(), -length / 2.0 + radius * a.sin()));
    }
    for k in 0..rings {
        let a = PI / 2.0 * k as f64 / rings as f64;
        rings_z.push((radius * a.cos(), length / 2.0 + radius * a.sin()));
    }
    let point = |(r, z): (f64, f64), k: usize| {
        let a = 2.0 * PI * k as f64 / n as f64;
        [r * a.cos(), r * a.sin(), z]
    };
    let (bottom, top) = ([0.0, 0.0, -length / 2.0 - radius], [0.0, 0.0, length / 2.0 + radius]);
    let mut triangles = Vec::new();
    for k in 0..n {
        let j = (k + 1) % n;
        triangles.push([bottom, point(rings_z[0], j), point(rings_z[0], k)]);
        triangles.push([top, point(rings_z[rings_z.len() - 1], k), point(rings_z[rings_z.len() - 1], j)]);
        for w in rings_z.windows(2) {
            triangles.push([point(w[0], k), point(w[0], j), point(w[1], j)]);
            triangles.push([point(w[0], k), point(w[1], j), point(w[1], k)]);
        }
    }
    triangles
}

/// A cylinder of `radius` and `length` along z, centred at the origin, with `n` sides.
fn cylinder(radius: f64, length: f64, n: usize) -> Vec<Triangle> {
    let rim = |k: usize, z: f64| {
        let a = 2.0 * PI * k as f64 / n as f64;
        [radius * a.cos(), radius * a.sin(), z]
    };
    let (top, bottom) = (length / 2.0, -length / 2.0);
    let mut triangles = Vec::new();
    for k in 0..n {
        let j = (k + 1) % n;
        triangles.push([rim(k, bottom), rim(j, bottom), rim(j, top)]);
        triangles.push([rim(k, bottom), rim(j, top), rim(k, top)]);
        triangles.push([[0.0, 0.0, top], rim(k, top), rim(j, top)]);
        triangles.push([[0.0, 0.0, bottom], rim(j, bottom), rim(k, bottom)]);
    }
    triangles
}

fn normal(t: &Triangle) -> [f32; 3] {
    let (a, b, c) = (t[0], t[1], t[2]);
    let (u, v) = ([b[0] - a[0], b[1] - a[1], b[2] - a[2]], [c[0] - a[0], c[1] - a[1], c[2] - a[2]]);
    let n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt().max(1e-30);
    n.map(|c| (c / l) as f32)
}

fn stl_binary(triangles: &[Triangle]) -> Vec<u8> {
    let mut out = vec![0u8; 80];
    out.extend_from_slice(&(triangles.len() as u32).to_le_bytes());
    for t in triangles {
        for c in normal(t) {
            out.extend_from_slice(&c.to_le_bytes());
        }
        for v in t {
            for c in v {
                out.extend_from_slice(&(*c as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0, 0]);
    }
    out
}

fn stl_ascii(name: &str, triangles: &[Triangle]) -> String {
    let mut out = format!("solid {name}\n");
    for t in triangles {
        let n = normal(t);
        let _ = writeln!(out, "  facet normal {} {} {}\n    outer loop", n[0], n[1], n[2]);
        for v in t {
            let _ = writeln!(out, "      vertex {} {} {}", v[0], v[1], v[2]);
        }
        out += "    endloop\n  endfacet\n";
    }
    out + &format!("endsolid {name}\n")
}

fn obj(triangles: &[Triangle]) -> String {
    let mut out = String::from("# written by make_test_meshes\n");
    for t in triangles {
        for v in t {
            let _ = writeln!(out, "v {} {} {}", v[0], v[1], v[2]);
        }
    }
    for i in 0..triangles.len() {
        let _ = writeln!(out, "f {} {} {}", 3 * i + 1, 3 * i + 2, 3 * i + 3);
    }
    out
}

/// COLLADA 1.4.1 with the vertices given in `unit` metres and `up` as up axis; the node is
/// translated by `offset` (in the document's units).
fn dae(triangles: &[Triangle], unit: f64, up: &str, offset: [f64; 3]) -> String {
    // Our vertices are metres, z up; write them in the document's frame and units.
    let to_doc = |v: [f64; 3]| {
        let v = match up {
            "Y_UP" => [v[0], v[2], -v[1]], // z up -> y up
            _ => v,
        };
        v.map(|c| c / unit)
    };
    let positions: Vec<String> = triangles
        .iter()
        .flat_map(|t| t.iter().map(|&v| to_doc(v)))
        .map(|v| format!("{} {} {}", v[0], v[1], v[2]))
        .collect();
    let count = 3 * triangles.len();
    let indices: Vec<String> = (0..count).map(|i| i.to_string()).collect();
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset>
    <unit name="unit" meter="{unit}"/>
    <up_axis>{up}</up_axis>
  </asset>
  <library_geometries>
    <geometry id="shape" name="shape">
      <mesh>
        <source id="shape-positions">
          <float_array id="shape-positions-array" count="{floats}">{positions}</float_array>
          <technique_common>
            <accessor source="#shape-positions-array" count="{count}" stride="3">
              <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
            </accessor>
          </technique_common>
        </source>
        <vertices id="shape-vertices"><input semantic="POSITION" source="#shape-positions"/></vertices>
        <triangles count="{triangles}">
          <input semantic="VERTEX" source="#shape-vertices" offset="0"/>
          <p>{indices}</p>
        </triangles>
      </mesh>
    </geometry>
  </library_geometries>
  <library_visual_scenes>
    <visual_scene id="scene" name="scene">
      <node id="node" name="node">
        <translate>{ox} {oy} {oz}</translate>
        <instance_geometry url="#shape"/>
      </node>
    </visual_scene>
  </library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"##,
        floats = 3 * count,
        positions = positions.join(" "),
        triangles = triangles.len(),
        indices = indices.join(" "),
        ox = offset[0],
        oy = offset[1],
        oz = offset[2],
    )
}

fn write(path: &Path, bytes: impl AsRef<[u8]>) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, bytes).unwrap();
    println!("wrote {}", path.display());
}

fn main() {
    let meshes = Path::new("tests/data/meshes");
    let cube = cuboid([0.2, 0.1, 0.3]);
    let can = cylinder(0.05, 0.2, 48);
    write(&meshes.join("box.stl"), stl_binary(&cube));
    write(&meshes.join("box_ascii.stl"), stl_ascii("box", &cube));
    write(&meshes.join("box.obj"), obj(&cube));
    write(&meshes.join("box.dae"), dae(&cube, 1.0, "Z_UP", [0.0; 3]));
    // Centimetres, Y up, the node 1 cm along the document's x: the same box 1 cm along x.
    write(&meshes.join("box_cm_y_up.dae"), dae(&cube, 0.01, "Y_UP", [1.0, 0.0, 0.0]));
    write(&meshes.join("cylinder.stl"), stl_binary(&can));
    write(&meshes.join("cylinder.obj"), obj(&can));
    write(&meshes.join("cylinder.dae"), dae(&can, 1.0, "Z_UP", [0.0; 3]));
    // Concave: an L of two bars (its hull fills the inner corner).
    let mut l_shape = cuboid([0.3, 0.1, 0.1]);
    l_shape.extend(cuboid([0.1, 0.3, 0.1]).into_iter().map(|t| t.map(|v| [v[0] - 0.1, v[1] + 0.1, v[2]])));
    write(&meshes.join("l_shape.obj"), obj(&l_shape));
    // Broken files for the error paths.
    write(&meshes.join("truncated.stl"), &stl_binary(&cube)[..200]);
    write(&meshes.join("empty.obj"), "# no vertices\n");
    write(&meshes.join("nan.obj"), "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
    write(&meshes.join("box.ply"), "ply\nformat ascii 1.0\nend_header\n");
    write(&meshes.join("flat.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
    write(&meshes.join("point.obj"), "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n");
    write(&meshes.join("bad_index.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");

    // A vendor-style package: a 4-link arm whose links are meshes, with an SRDF.
    let package = Path::new("tests/data/vendor/toy_arm_description");
    write(
        &package.join("package.xml"),
        "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>toy_arm_description</name>\n  <version>0.1.0</version>\n  <description>A toy arm with mesh links, for oxotica's tests.</description>\n  <maintainer email=\"dev@oxotica.invalid\">oxotica</maintainer>\n  <license>MIT</license>\n</package>\n",
    );
    let link = cylinder(0.04, 0.3, 24);
    write(&package.join("meshes/link.stl"), stl_binary(&link));
    write(&package.join("meshes/link.dae"), dae(&link, 0.001, "Z_UP", [0.0; 3]));
    write(&package.join("meshes/base.obj"), obj(&cuboid([0.2, 0.2, 0.1])));

    // The bundled LWR with every collision primitive as a mesh (capsules of ~300 vertices):
    // a vendor-style package for the collision benchmarks.
    let package = Path::new("configs/robots/lwr_meshes_description");
    write(
        &package.join("package.xml"),
        "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  <name>lwr_meshes_description</name>\n  <version>0.1.0</version>\n  <description>The bundled KUKA LWR 4 with mesh collision geometry, written by core/examples/make_test_meshes.rs.</description>\n  <maintainer email=\"dev@oxotica.invalid\">oxotica</maintainer>\n  <license>MIT</license>\n</package>\n",
    );
    let mut urdf = std::fs::read_to_string("configs/robots/kuka_lwr.urdf").unwrap();
    let mut meshes = 0;
    while let Some(start) = urdf.find("<collision>") {
        let end = start + urdf[start..].find("</collision>").unwrap() + "</collision>".len();
        let block = urdf[start..end].to_string();
        let number = |key: &str| -> f64 {
            let at = block.find(&format!("{key}=\"")).unwrap() + key.len() + 2;
            block[at..at + block[at..].find('"').unwrap()].parse().unwrap()
        };
        let (name, triangles) = if block.contains("<capsule") {
            (format!("capsule_{meshes}.stl"), capsule(number("radius"), number("length"), 24, 6))
        } else if block.contains("<cylinder") {
            (format!("cylinder_{meshes}.stl"), cylinder(number("radius"), number("length"), 32))
        } else {
            let at = block.find("size=\"").unwrap() + 6;
            let size: Vec<f64> =
                block[at..at + block[at..].find('"').unwrap()].split(' ').map(|v| v.parse().unwrap()).collect();
            (format!("box_{meshes}.stl"), cuboid([size[0], size[1], size[2]]))
        };
        write(&package.join("meshes").join(&name), stl_binary(&triangles));
        let geometry_start = block.find("<geometry>").unwrap();
        let geometry_end = block.find("</geometry>").unwrap() + "</geometry>".len();
        let replaced = format!(
            "<collision mesh=\"yes\">{}<geometry><mesh filename=\"package://lwr_meshes_description/meshes/{name}\"/></geometry>{}",
            &block["<collision>".len()..geometry_start],
            &block[geometry_end..]
        );
        urdf.replace_range(start..end, &replaced);
        meshes += 1;
    }
    let urdf = urdf
        .replace("<collision mesh=\"yes\">", "<collision>")
        .replace("name=\"kuka_lwr\"", "name=\"kuka_lwr_meshes\"");
    write(&package.join("urdf/kuka_lwr_meshes.urdf"), urdf);
}
