//! The fuzz targets' bodies, one function per target (`fuzz_targets/<name>.rs` calls
//! `oxotica_fuzz::<name>`): each takes any bytes and must not panic, hang or run away; where a
//! result is accepted it is checked further (indices in range, values finite, what is written
//! reads back). `cargo fuzz run <name>` explores them with coverage (`fuzz/run.sh`); the tests
//! below replay every committed seed and a few thousand deterministic mutations of each, so
//! `.ci/run` catches a regression without a fuzzing toolchain.

use std::cell::RefCell;
use std::path::Path;
use std::sync::Arc;

use oxotica_core::mesh::{MeshLimits, parse_mesh};
use oxotica_core::{FrameRequest, Kinematics, Robot, RobotModel};
use oxotica_experiments::run_file::RunFile;
use oxotica_problems::{Composed, Config, EndPoseProblem, TaskProblem, compose, load};
use oxotica_solvers::Problem;
use oxotica_solvers::dense_qp::{DenseQp, DenseQpStatus};

/// The repository's folder (the bundled robots and configs the targets use).
fn repo(path: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// Every target, by name: what `fuzz/run.sh` and the replay run.
pub const TARGETS: &[(&str, fn(&[u8]))] = &[
    ("urdf", urdf),
    ("problem_yaml", problem_yaml),
    ("scenario_yaml", scenario_yaml),
    ("goals_json", goals_json),
    ("input_csv", input_csv),
    ("run_file", run_file),
    ("dense_qp", dense_qp),
    ("mesh", mesh),
    ("srdf", srdf),
    ("server", server),
    ("motionbenchmaker", motionbenchmaker),
];

/// The URDF loader on any text: an error or a model, and a model's kinematics at a state made
/// from the input's bytes stays finite or is an error; never a panic or a stack overflow.
pub fn urdf(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(robot) = Robot::from_urdf_str(text) else { return };
    let robot = Arc::new(robot);
    let links: Vec<String> = robot.model().links().iter().map(|l| l.name().to_string()).collect();
    let mut kinematics = Kinematics::new(robot.clone());
    for link in links.iter().take(4) {
        kinematics.add_frame(FrameRequest::link(link)).expect("every link is a frame");
    }
    // A state from the input's bytes: values in the unit cube mapped into the limits.
    let unit: Vec<f64> = (0..robot.dof()).map(|i| f64::from(data.get(i).copied().unwrap_or(0)) / 255.0).collect();
    let state = robot.state_from_unit_cube(&unit);
    if kinematics.update(&state).is_ok() {
        kinematics.update_jacobians();
    }
    // The dynamics of its inertials: refused naming a link or joint, or evaluated (an error or
    // numbers) at that state, at rest and moving.
    if let Ok(mut dynamics) = oxotica_core::Dynamics::new(robot.clone()) {
        let moving = vec![0.5; robot.dof()];
        let _ = dynamics.rnea(&state, &moving, &moving);
        let _ = dynamics.aba_derivatives(&state, &moving, &moving);
        let _ = dynamics.mass_matrix(&state);
    }
}

/// Problem YAML composition on any text, as if it were a file in `configs/problems/` (so its
/// relative robot paths resolve): a `ConfigError` or a problem, which then evaluates its start
/// state (an error or finite values), or for a Sampling problem checks its start and goals;
/// never a panic.
pub fn problem_yaml(data: &[u8]) {
    use oxotica_solvers::StateSpace;
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = repo("configs/problems/fuzzed.yaml");
    let Ok(config) = Config::from_str(text, &file) else { return };
    match compose(config, &file) {
        Ok(Composed::EndPose(mut composed)) => {
            let start = composed.problem.start().to_vec();
            let _ = composed.problem.evaluate(&start, true);
        }
        Ok(Composed::Sampling(mut composed)) => {
            let start = composed.problem.start().to_vec();
            let _ = composed.problem.why_invalid(&start);
            for goal in composed.problem.goals().to_vec() {
                let _ = composed.problem.why_invalid(&goal);
            }
        }
        Ok(Composed::Shooting(mut composed)) => {
            // The first node and the terminal one at the start, under gravity compensation.
            use oxotica_solvers::ShootingProblem;
            use oxotica_solvers::ddp::NodeDerivatives;
            let problem = &mut composed.problem;
            let (nx, nu) = (problem.state_dim(), problem.control_dim());
            let x0 = problem.initial_state().to_vec();
            let u = problem.gravity_controls().unwrap_or_else(|_| vec![0.0; nu]);
            let mut d = NodeDerivatives::new(nx, nu);
            let _ = problem.running_derivatives(0, &x0, &u, &mut d);
            let _ = problem.terminal_derivatives(&x0, &mut d);
        }
        Ok(Composed::TimeIndexed(_)) | Err(_) => {}
    }
}

/// The spraying and grasping scenario files on any text (the first byte picks which): an error
/// naming the key, or a checked config; never a panic.
pub fn scenario_yaml(data: &[u8]) {
    use oxotica_experiments::grasp::GraspConfig;
    use oxotica_experiments::scenario::ScenarioConfig;
    use oxotica_experiments::spray::SprayConfig;
    let Some((&which, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let file = Path::new("fuzzed.yaml");
    if which % 2 == 0 {
        let _ = SprayConfig::from_str(text, file);
    } else {
        let _ = GraspConfig::from_str(text, file);
    }
}

thread_local! {
    static REACH: RefCell<EndPoseProblem> = RefCell::new(
        load(&repo("configs/problems/lwr_collision_reach.yaml"))
            .and_then(Composed::end_pose)
            .expect("the bundled config composes")
            .problem,
    );
}

/// Goal-set JSON (`oxotica solve --goals`) on any text, applied to the bundled LWR reaching
/// problem and evaluated: an error naming the set and task, or goals the problem evaluates;
/// never a panic.
pub fn goals_json(data: &[u8]) {
    use oxotica_problems::goals::{apply_goal_set, parse_goal_sets};
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = Path::new("goals.json");
    let Ok(sets) = parse_goal_sets(text, file) else { return };
    REACH.with_borrow_mut(|problem| {
        let start = problem.start().to_vec();
        for (i, set) in sets.iter().enumerate() {
            if apply_goal_set(problem, set, file, i).is_ok() {
                let _ = problem.evaluate(&start, true);
            }
        }
    });
}

/// The experiments' input files on any text: the spraying input as CSV and as JSON, and the
/// grasping commands CSV; an error naming the file and line, or finite rows; never a panic.
pub fn input_csv(data: &[u8]) {
    use oxotica_experiments::files::parse_csv_rows;
    use oxotica_experiments::spray::parse_input;
    let Ok(text) = std::str::from_utf8(data) else { return };
    for file in ["input.csv", "input.json"] {
        if let Ok(points) = parse_input(text, Path::new(file)) {
            assert!(!points.is_empty() && points.iter().all(|p| p.len() == 2 && p.iter().all(|v| v.is_finite())));
        }
    }
    if let Ok(rows) = parse_csv_rows(text, Path::new("commands.csv"), 4, "vx,vy,vz,yaw") {
        assert!(rows.iter().all(|r| r.len() == 4 && r.iter().all(|v| v.is_finite())));
    }
}

/// Run files (`oxotica view`) on any text: an error naming the key, or a file whose every
/// index the viewer follows is in range (checked here again by walking them) and that writes
/// back to a file that reads the same; never a panic.
pub fn run_file(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(run) = RunFile::from_json(text) else { return };
    let links = run.robot.links.len();
    assert!(run.robot.root < links);
    let mut placed = vec![false; links];
    placed[run.robot.root] = true;
    for joint in &run.robot.joints {
        assert!(joint.parent < links && joint.child < links);
        assert!(placed[joint.parent] && !placed[joint.child], "joints come parents first");
        placed[joint.child] = true;
        assert!(joint.column.is_none_or(|c| c < run.robot.state.len()));
    }
    assert!(!run.runs.is_empty());
    for cycle in run.runs.iter().flat_map(|r| &r.cycles) {
        assert_eq!(cycle.x.len(), run.robot.state.len());
        assert!(cycle.moved.iter().all(|(i, _)| *i < run.scene.len()));
    }
    // What `oxotica view` embeds in its page.
    let json = serde_json::to_string(&run).expect("a read run file serialises");
    RunFile::from_json(&json).expect("and reads back");
}

/// Numbers from bytes: mostly moderate values, with NaN, infinities, zero and extremes.
struct Numbers<'a>(std::slice::Iter<'a, u8>);

impl Numbers<'_> {
    fn byte(&mut self) -> u8 {
        self.0.next().copied().unwrap_or(0)
    }
    fn value(&mut self) -> f64 {
        match self.byte() {
            250 => f64::NAN,
            251 => f64::INFINITY,
            252 => f64::NEG_INFINITY,
            253 => 1e300,
            254 => -1e-300,
            255 => 0.0,
            b => (b as f64 - 125.0) / 25.0 * if self.byte() % 2 == 0 { 1.0 } else { 1e3 },
        }
    }
}

/// The SQP's dense QP solver on any numbers: sizes, Hessian, gradient, rows and bounds decoded
/// from the bytes (NaN, infinities, huge and zero values among them). It ends Solved,
/// Infeasible or Failed, never panics; a Solved answer from finite data is finite and meets the
/// bounds. Solved again right after (warm-started from its own active set), still no panic.
pub fn dense_qp(data: &[u8]) {
    let mut numbers = Numbers(data.iter());
    let n = 1 + (numbers.byte() % 10) as usize;
    let equalities = (numbers.byte() % 4) as usize;
    let inequalities = (numbers.byte() % 24) as usize;
    let mut qp = DenseQp::new(n);
    qp.resize(n, equalities, inequalities);
    let mut finite = true;
    let take = |numbers: &mut Numbers, finite: &mut bool| {
        let v = numbers.value();
        *finite &= v.is_finite();
        v
    };
    for r in 0..n {
        for c in 0..n {
            qp.hessian[(r, c)] = take(&mut numbers, &mut finite);
        }
    }
    for i in 0..n {
        qp.gradient[i] = take(&mut numbers, &mut finite);
        let (a, b) = (numbers.value(), numbers.value());
        qp.lower[i] = a.min(b);
        qp.upper[i] = a.max(b);
        finite &= !(a.is_nan() || b.is_nan());
    }
    for i in 0..equalities + inequalities {
        let row: Vec<f64> = (0..n).map(|_| take(&mut numbers, &mut finite)).collect();
        let b = take(&mut numbers, &mut finite);
        qp.set_row(i, &row, b);
    }
    let status = qp.solve();
    if status == DenseQpStatus::Solved && finite {
        for i in 0..n {
            let d = qp.solution[i];
            assert!(d.is_finite(), "solution {:?}", qp.solution);
            let slack = 1e-6 * (1.0 + d.abs());
            assert!(
                d >= qp.lower[i] - slack && d <= qp.upper[i] + slack,
                "bound {i}: {d} outside [{}, {}]",
                qp.lower[i],
                qp.upper[i]
            );
        }
    }
    let _ = qp.solve();
}

/// Mesh files on any bytes, the first byte picking the format (STL, OBJ or COLLADA): an error
/// naming the file, or a mesh within the limits whose every triangle names one of its finite
/// vertices; never a panic (mesh-loader's own are caught) or a stack overflow.
pub fn mesh(data: &[u8]) {
    let Some((&which, bytes)) = data.split_first() else { return };
    let file = Path::new(["fuzzed.stl", "fuzzed.obj", "fuzzed.dae"][which as usize % 3]);
    let limits = MeshLimits { triangles: 100_000, ..MeshLimits::default() };
    let Ok(mesh) = parse_mesh(bytes, file, &limits) else { return };
    assert!(!mesh.triangles.is_empty() && mesh.triangles.len() <= limits.triangles);
    assert!(mesh.vertices.iter().all(|v| v.iter().all(|c| c.is_finite())));
    assert!(mesh.triangles.iter().flatten().all(|&i| (i as usize) < mesh.vertices.len()));
}

thread_local! {
    static LWR: RobotModel = RobotModel::from_urdf_file(repo("configs/robots/kuka_lwr.urdf")).expect("the LWR");
}

/// SRDF files on any text, for the bundled LWR: an error naming the file, or the model with
/// pairs disabled between its own links only; never a panic or a stack overflow.
pub fn srdf(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let model = LWR.with(Clone::clone);
    let links = model.links().len();
    let Ok(model) = model.with_srdf_text(text, Path::new("fuzzed.srdf")) else { return };
    assert_eq!(model.links().len(), links);
}

/// `oxotica serve`'s handshake checks and message reader on any bytes (split at NUL bytes
/// into Host, Origin, Cookie and a message): no guessed cookie is admitted, a Host is accepted
/// only when it is one of the server's names, and a message is refused or checked (finite
/// velocities within their top speeds, points on the wall, known modes); never a panic.
pub fn server(data: &[u8]) {
    use oxotica_viewer::guard::Guard;
    use oxotica_viewer::serve::{Accepts, Request, check_message};
    let mut parts = data.split(|&b| b == 0).map(|p| std::str::from_utf8(p).ok());
    let (host, origin, cookie) = (parts.next().flatten(), parts.next().flatten(), parts.next().flatten());
    let message = parts.next().flatten().unwrap_or("");
    let guard = Guard::new("127.0.0.1:8765".parse().expect("an address"), &["robot.local".to_string()]);
    let names = ["127.0.0.1:8765", "localhost:8765", "[::1]:8765", "robot.local:8765"];
    if guard.check_host(host).is_ok() {
        let host = host.expect("an accepted Host is given");
        assert!(names.iter().any(|n| n.eq_ignore_ascii_case(host)), "accepted Host {host:?}");
    }
    // The token is random per session: no input can know it.
    assert!(guard.admit(host, origin, cookie).is_err(), "admitted without the session's token");
    let (speeds, modes) = ([0.5, 0.25], ["direct".to_string(), "shaped".to_string()]);
    let accepts = Accepts { speeds: &speeds, wall_size: Some([1.0, 0.8]), modes: &modes };
    match check_message(message, &accepts) {
        Ok(Request::Velocity(v)) => {
            assert!(v.len() == 2 && v.iter().zip(&speeds).all(|(v, top)| v.is_finite() && v.abs() <= *top));
        }
        Ok(Request::Point([a, b])) => assert!((0.0..=1.0).contains(&a) && (0.0..=0.8).contains(&b)),
        Ok(Request::Mode(name)) => assert!(modes.contains(&name)),
        Ok(Request::Reset) | Err(_) => {}
    }
}

/// A MotionBenchMaker scene and request (split at the first NUL byte): an error naming the
/// file, or a problem whose objects have a shape, finite poses and positive sizes and whose
/// joint values are finite; never a panic.
pub fn motionbenchmaker(data: &[u8]) {
    use oxotica_problems::config::ShapeConfig;
    let Ok(text) = std::str::from_utf8(data) else { return };
    let (scene, request) = text.split_once('\0').unwrap_or((text, ""));
    let Ok(problem) =
        oxotica_experiments::motionbenchmaker::parse(scene, "scene.yaml", request, "request.yaml", "base_link")
    else {
        return;
    };
    for object in &problem.objects {
        let pose = object.pose.to_isometry().expect("an accepted pose is a pose");
        assert!(pose.translation.vector.iter().all(|v| v.is_finite()));
        let sizes: Vec<f64> = match object.shape.as_ref().expect("every object has a shape") {
            ShapeConfig::Box { size } => size.to_vec(),
            ShapeConfig::Sphere { radius } => vec![*radius],
            ShapeConfig::Cylinder { radius, length } => vec![*radius, *length],
            other => panic!("a shape MoveIt's primitives do not make: {other:?}"),
        };
        assert!(sizes.iter().all(|s| s.is_finite() && *s > 0.0), "{sizes:?}");
    }
    assert!(problem.start.values().chain(problem.goal.values()).all(|v| v.is_finite()));
}

#[cfg(test)]
mod replay {
    use super::TARGETS;

    /// A deterministic byte mutator (xorshift): flips, inserts, deletes, truncates, repeats
    /// a chunk, or splices in a token the formats care about.
    struct Mutator(u64);

    impl Mutator {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
        fn below(&mut self, n: usize) -> usize {
            (self.next() % n.max(1) as u64) as usize
        }
        fn mutate(&mut self, seed: &[u8]) -> Vec<u8> {
            const TOKENS: &[&[u8]] = &[
                b"0",
                b"-1",
                b"1e308",
                b"NaN",
                b"null",
                b"[]",
                b"{}",
                b"\"",
                b"<",
                b"</",
                b"/>",
                b"\0",
                b"..",
                b"999999999",
                b"<link name=\"x\"/>",
                b"\"kind\":\"spray\"",
                b"{\"type\":\"velocity\",\"value\":[1e9,0]}",
            ];
            let mut data = seed.to_vec();
            for _ in 0..1 + self.below(4) {
                let at = self.below(data.len() + 1);
                match self.below(6) {
                    0 if !data.is_empty() => {
                        let i = self.below(data.len());
                        data[i] ^= 1 << self.below(8);
                    }
                    1 => data.insert(at, self.next() as u8),
                    2 if at < data.len() => {
                        let end = (at + 1 + self.below(16)).min(data.len());
                        data.drain(at..end);
                    }
                    3 => data.truncate(at),
                    4 if at < data.len() => {
                        let end = (at + 1 + self.below(64)).min(data.len());
                        let chunk = data[at..end].to_vec();
                        data.splice(at..at, chunk);
                    }
                    _ => {
                        let token = TOKENS[self.below(TOKENS.len())];
                        data.splice(at..at, token.iter().copied());
                    }
                }
            }
            data
        }
    }

    /// Every committed seed of every target, and `MUTATIONS` mutations of each.
    #[test]
    fn every_seed_and_its_mutations_run_clean() {
        const MUTATIONS: usize = 1000;
        let seeds = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("seeds");
        let mut runs = 0;
        for (name, body) in TARGETS {
            let folder = seeds.join(name);
            let mut files: Vec<_> = std::fs::read_dir(&folder)
                .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
                .map(|e| e.unwrap().path())
                .collect();
            files.sort();
            assert!(!files.is_empty(), "target {name} has no seeds");
            let mut mutator = Mutator(0x9e37_79b9_7f4a_7c15 ^ name.len() as u64);
            for file in files {
                let seed = std::fs::read(&file).unwrap();
                body(&seed);
                for _ in 0..MUTATIONS {
                    let input = mutator.mutate(&seed);
                    // A failure names the input to add to the seeds.
                    let outcome = std::panic::catch_unwind(|| body(&input));
                    assert!(
                        outcome.is_ok(),
                        "{name}: a mutation of {} panicked; input: {:?}",
                        file.display(),
                        String::from_utf8_lossy(&input)
                    );
                    runs += 1;
                }
            }
        }
        println!("{runs} mutated inputs run");
    }
}
