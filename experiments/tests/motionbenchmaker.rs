//! MotionBenchMaker's bundled problems: every archive reads, and on each scene family's first
//! problems the planner's fast validity (spheres, bounds, GJK stopped at a proof of the gap)
//! answers what every pair's exact distance answers.

use std::path::{Path, PathBuf};

use oxotica_experiments::motionbenchmaker;
use oxotica_problems::config::Config;
use oxotica_problems::{Composed, SamplingProblem, compose};
use oxotica_solvers::StateSpace;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

fn robot_dir(robot: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../benchmarks/motionbenchmaker").join(robot)
}

fn space(config: Config, file: &Path) -> SamplingProblem {
    compose(config, file).and_then(Composed::sampling).expect("a problem's config composes").problem
}

#[test]
fn the_archives_hold_seven_families_of_a_hundred_problems() {
    for robot in ["ur5", "fetch"] {
        let dir = robot_dir(robot);
        let base = space(Config::from_file(&dir.join("plan.yaml")).unwrap(), &dir.join("plan.yaml"));
        let model = base.kinematics().robot().model();
        let root = model.links()[model.root_link()].name().to_string();
        let problems = motionbenchmaker::read(&dir.join("problems.tar.bz2"), &root).unwrap();
        let families: std::collections::BTreeSet<&str> = problems.iter().map(|p| p.family.as_str()).collect();
        assert_eq!((problems.len(), families.len()), (700, 7), "{robot}: {families:?}");
        assert!(problems.iter().all(|p| !p.objects.is_empty() && !p.goal.is_empty()));
    }
}

#[test]
fn fast_validity_is_validity_by_every_exact_distance() {
    for robot in ["ur5", "fetch"] {
        let dir = robot_dir(robot);
        let file = dir.join("plan.yaml");
        let base_config = Config::from_file(&file).unwrap();
        let base = space(base_config.clone(), &file);
        let model = base.kinematics().robot().model();
        let root = model.links()[model.root_link()].name().to_string();
        let problems = motionbenchmaker::read(&dir.join("problems.tar.bz2"), &root).unwrap();
        let mut rng = StdRng::seed_from_u64(3);
        let (mut valid, mut invalid) = (0, 0);
        for problem in problems.iter().filter(|p| p.index <= 2) {
            let config = motionbenchmaker::config(&base_config, problem, &base).unwrap();
            let mut space = space(config, &file);
            let (lower, upper) = {
                let (l, u) = space.bounds();
                (l.to_vec(), u.to_vec())
            };
            // Random states, and states near the start (close to the scene's objects).
            let start = space.start().to_vec();
            for k in 0..60 {
                let x: Vec<f64> = (0..lower.len())
                    .map(|j| {
                        let v = if k % 2 == 0 {
                            lower[j] + rng.random::<f64>() * (upper[j] - lower[j])
                        } else {
                            start[j] + 0.3 * (rng.random::<f64>() - 0.5)
                        };
                        v.clamp(lower[j], upper[j])
                    })
                    .collect();
                let expected = space.exact_contact(&x).is_none();
                assert_eq!(space.is_valid(&x), expected, "{robot} {} {}: {x:?}", problem.family, problem.index);
                if expected { valid += 1 } else { invalid += 1 }
            }
        }
        assert!(valid > 100 && invalid > 100, "{robot}: {valid} valid, {invalid} invalid");
    }
}
