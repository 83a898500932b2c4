//! `oxotica bench collision`: the collision maps' phi and J (kinematics included) on the
//! LWR with primitive capsules and with mesh hulls (`configs/robots/lwr_meshes_description`,
//! ~300 vertices a capsule), self-collision over every checked pair and seven links against ten
//! mesh obstacles; and how long a vendor-style robot's meshes take to load, cold and cached.

use std::hint::black_box;
use std::path::Path;
use std::time::Instant;

use anyhow::Result;
use oxotica::problems::config::Config;
use oxotica::solvers::Problem;
use oxotica::{MeshOptions, Robot};
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::Serialize;

use super::bench::{Timing, time_per_call};
use oxotica::problems::TaskProblem;

#[derive(Debug, clap::Args)]
pub struct CollisionBenchArgs {
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 10_000>)]
    pub samples: usize,
    #[arg(long, default_value_t = 100, value_parser = crate::commands::count::<1, 100_000>)]
    pub batch: usize,
}

#[derive(Debug, Serialize)]
pub struct CollisionCase {
    pub case: &'static str,
    /// Inequality rows: one per pair.
    pub rows: usize,
    /// One evaluation: FK, Jacobians, phi and J of the map.
    pub evaluation: Timing,
}

#[derive(Debug, Serialize)]
pub struct CollisionBenchReport {
    pub benchmark: &'static str,
    /// Reading the mesh LWR's URDF and its 12 meshes and building their hulls, first time.
    pub mesh_load_cold_ms: f64,
    /// The same again: the meshes come from the cache.
    pub mesh_load_cached_ms: f64,
    pub cases: Vec<CollisionCase>,
}

const MESH_ROBOT: &str = "robot:\n  urdf: package://lwr_meshes_description/urdf/kuka_lwr_meshes.urdf\n  package_paths: [../robots]\n  srdf: ../robots/kuka_lwr.srdf\n";
const CAPSULE_ROBOT: &str = "robot:\n  urdf: ../robots/kuka_lwr.urdf\n  srdf: ../robots/kuka_lwr.srdf\n";
const SELF: &str = "    - {map: SelfCollision, params: {margin: 0.01}}\n";
/// The same rows; the case's states are those where no pair overlaps (what a solver that
/// keeps the constraint visits).
const SELF_FREE: &str = "    - {map: SelfCollision, params: {margin: 0.0}}\n";
const SELF_HINGE: &str = "    - {map: SelfCollision, params: {margin: 0.05, hinge: true}}\n";
const AGAINST_OBSTACLES: &str = "    - {map: CollisionDistance, params: {links: [lwr_link_1, lwr_link_2, lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7], margin: 0.02}}\n";

/// Ten mesh posts on a ring of 0.6 m around the base.
fn obstacles() -> String {
    let mut scene = String::from("scene:\n");
    for k in 0..10 {
        let a = 2.0 * std::f64::consts::PI * k as f64 / 10.0;
        scene += &format!(
            "  - {{name: post_{k}, shape: {{mesh: {{file: ../robots/lwr_meshes_description/meshes/cylinder_0.stl, scale: [1, 1, 6]}}}}, pose: {{position: [{:.3}, {:.3}, 0.4]}}}}\n",
            0.6 * a.cos(),
            0.6 * a.sin()
        );
    }
    scene
}

pub fn collision(args: &CollisionBenchArgs) -> Result<CollisionBenchReport> {
    let urdf = crate::bundled::resolve(Path::new("configs/robots/lwr_meshes_description/urdf/kuka_lwr_meshes.urdf"))?;
    let urdf = urdf.as_path();
    let folder = &crate::bundled::resolve(Path::new("configs/problems/lwr_collision_reach.yaml"))?;
    let folder = folder.parent().expect("a file in a folder");
    let load = || -> Result<f64> {
        let start = Instant::now();
        black_box(Robot::from_urdf_file_with_meshes(urdf, &MeshOptions::default())?);
        Ok(start.elapsed().as_secs_f64() * 1e3)
    };
    let (mesh_load_cold_ms, mesh_load_cached_ms) = (load()?, load()?);
    let cases = [
        ("SelfCollision, LWR capsules", CAPSULE_ROBOT, String::new(), SELF),
        ("SelfCollision, LWR mesh hulls", MESH_ROBOT, String::new(), SELF),
        ("SelfCollision, LWR mesh hulls, self-collision-free states", MESH_ROBOT, String::new(), SELF_FREE),
        ("SelfCollision hinge 5 cm (culled), LWR capsules", CAPSULE_ROBOT, String::new(), SELF_HINGE),
        ("SelfCollision hinge 5 cm (culled), LWR mesh hulls", MESH_ROBOT, String::new(), SELF_HINGE),
        ("CollisionDistance, 7 capsule links vs 10 mesh posts", CAPSULE_ROBOT, obstacles(), AGAINST_OBSTACLES),
        ("CollisionDistance, 7 mesh links vs 10 mesh posts", MESH_ROBOT, obstacles(), AGAINST_OBSTACLES),
    ];
    let file = folder.join("bench-collision.yaml");
    let mut report = Vec::new();
    for (case, robot, scene, task) in cases {
        let text = format!(
            "{robot}{scene}problem:\n  type: EndPose\n  cost:\n    - {{map: JointPose, params: {{nominal: [0, 0, 0, 0, 0, 0, 0]}}}}\n  inequality:\n{task}solver:\n  type: Sqp\n"
        );
        let mut problem = oxotica::problems::compose(Config::from_str(&text, &file)?, &file)
            .and_then(oxotica::problems::Composed::end_pose)?
            .problem;
        let robot = problem.kinematics().robot().clone();
        let mut rng = StdRng::seed_from_u64(13);
        let mut states = Vec::new();
        while states.len() < 256 {
            let x = oxotica::testing::random_state(&robot, &mut rng);
            problem.evaluate(&x, false)?;
            if task != SELF_FREE || problem.inequality().iter().all(|&phi| phi < 0.0) {
                states.push(x);
            }
        }
        problem.evaluate(&states[0], true)?;
        let rows = problem.inequality().len();
        let evaluation = time_per_call(args.samples, args.batch, |i| {
            problem.evaluate(black_box(&states[i % states.len()]), true).expect("valid states");
            black_box(problem.inequality_jacobian());
        });
        report.push(CollisionCase { case, rows, evaluation });
    }
    Ok(CollisionBenchReport { benchmark: "collision", mesh_load_cold_ms, mesh_load_cached_ms, cases: report })
}

pub fn text(report: &CollisionBenchReport) -> String {
    let mut out = format!(
        "mesh LWR (12 meshes): load {:.1} ms cold, {:.2} ms cached\n",
        report.mesh_load_cold_ms, report.mesh_load_cached_ms
    );
    for c in &report.cases {
        let t = &c.evaluation;
        out += &format!(
            "{:<52} {:>4} rows: median {:.2} us (p10 {:.2}, p90 {:.2})\n",
            c.case,
            c.rows,
            t.median_ns / 1e3,
            t.p10_ns / 1e3,
            t.p90_ns / 1e3
        );
    }
    out.trim_end().to_string()
}
