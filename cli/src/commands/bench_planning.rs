//! `oxotica bench planning`: a family of planning problems in one scene — the config's start to
//! random valid goal states (rejection-sampled, seeded), each planned with its own planner
//! seed and every solved path re-checked at a tenth of the resolution — and the spread: the
//! share solved, median and p95 planning + simplification time, path lengths, checks.

use std::path::PathBuf;

use anyhow::Result;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::Serialize;

use oxotica::problems::Composed;
use oxotica::solvers::StateSpace;
use oxotica::solvers::planning::{PlanStatus, motion_valid};
use oxotica_experiments::stats::{median, quantile};

#[derive(Debug, clap::Args)]
pub struct PlanningBenchArgs {
    /// A Sampling problem (default: the LWR among the grasping scene's posts and table).
    #[arg(default_value = "configs/problems/lwr_posts_plan.yaml", value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// Goal states drawn (each one problem).
    #[arg(long, default_value_t = 100, value_parser = crate::commands::count::<1, 100_000>)]
    pub problems: usize,
    /// The seed of the goal states (the planner's seed is the problem's index).
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
}

#[derive(Debug, Serialize)]
pub struct PlanningBenchReport {
    pub config: String,
    pub planner: String,
    pub problems: usize,
    /// Problems whose straight motion from the start is already valid (no search needed).
    pub direct: usize,
    pub solved: usize,
    /// Solved paths that failed the re-check at a tenth of the resolution.
    pub recheck_failures: usize,
    pub median_ms: f64,
    pub p95_ms: f64,
    pub max_ms: f64,
    /// Of the planning alone, and of the simplification alone.
    pub median_planning_ms: f64,
    pub median_simplification_ms: f64,
    pub median_length: f64,
    pub median_raw_length: f64,
    pub median_checks: f64,
}

pub fn planning(args: &PlanningBenchArgs) -> Result<PlanningBenchReport> {
    let config = oxotica::problems::Config::from_file(&args.config)?;
    let Composed::Sampling(composed) = oxotica::problems::compose(config.clone(), &args.config)? else {
        anyhow::bail!("{}: problem.type must be Sampling", args.config.display());
    };
    let mut problem = composed.problem;
    let start = problem.start().to_vec();
    if let Some(why) = problem.why_invalid(&start) {
        anyhow::bail!("{}: robot.start is invalid: {why}", args.config.display());
    }
    let (lower, upper) = {
        let (l, u) = problem.bounds();
        (l.to_vec(), u.to_vec())
    };
    // The goals: valid states drawn uniformly within the limits.
    let mut rng = StdRng::seed_from_u64(args.seed);
    let mut goals = Vec::with_capacity(args.problems);
    let mut drawn = 0usize;
    while goals.len() < args.problems {
        drawn += 1;
        if drawn > 1000 * args.problems {
            anyhow::bail!("{}: fewer than one state in 1000 is valid; no goals to draw", args.config.display());
        }
        let x: Vec<f64> = lower.iter().zip(&upper).map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo)).collect();
        if problem.is_valid(&x) {
            goals.push(x);
        }
    }
    let mut scratch = Vec::new();
    let (mut direct, mut solved, mut recheck_failures) = (0, 0, 0);
    let (mut total, mut planning, mut simplification, mut lengths, mut raw_lengths, mut checks) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut planner_name = String::new();
    for (k, goal) in goals.iter().enumerate() {
        if motion_valid(&mut problem, &start, goal, &mut scratch) {
            direct += 1;
        }
        // Each problem its own planner seed.
        let mut seeded = config.clone();
        seeded.solver.set_param("seed", k as u64);
        let (plugin, mut planner) = seeded
            .solver
            .build::<oxotica::solvers::PlannerPlugin>()
            .map_err(|e| anyhow::anyhow!("solver.{}: {}", e.path, e.message))?;
        planner_name = plugin.name.to_string();
        let plan = planner.plan(&mut problem, &start, std::slice::from_ref(goal));
        if plan.status != PlanStatus::Solved {
            continue;
        }
        solved += 1;
        if !super::plan::recheck(&mut problem, &plan.path) {
            recheck_failures += 1;
        }
        let (p, s) = (plan.planning_time.as_secs_f64() * 1e3, plan.simplification_time.as_secs_f64() * 1e3);
        total.push(p + s);
        planning.push(p);
        simplification.push(s);
        lengths.push(plan.length());
        raw_lengths.push(oxotica::solvers::planning::path_length(&plan.raw_path));
        checks.push(plan.checks as f64);
    }
    Ok(PlanningBenchReport {
        config: args.config.display().to_string(),
        planner: planner_name,
        problems: goals.len(),
        direct,
        solved,
        recheck_failures,
        median_ms: median(&mut total.clone()),
        p95_ms: quantile(&mut total.clone(), 0.95),
        max_ms: quantile(&mut total, 1.0),
        median_planning_ms: median(&mut planning),
        median_simplification_ms: median(&mut simplification),
        median_length: median(&mut lengths),
        median_raw_length: median(&mut raw_lengths),
        median_checks: median(&mut checks),
    })
}

pub fn text(r: &PlanningBenchReport) -> String {
    format!(
        "{} with {}: {} random valid goals ({} reachable by a straight motion)\n\
         solved {} ({:.1}%), {} failed the re-check at a tenth of the resolution\n\
         planning + simplification: median {:.2} ms, p95 {:.2} ms, max {:.2} ms (planning {:.2}, simplification {:.2})\n\
         path length median {:.3} (as found {:.3}); validity checks median {:.0}",
        r.config,
        r.planner,
        r.problems,
        r.direct,
        r.solved,
        100.0 * r.solved as f64 / r.problems.max(1) as f64,
        r.recheck_failures,
        r.median_ms,
        r.p95_ms,
        r.max_ms,
        r.median_planning_ms,
        r.median_simplification_ms,
        r.median_length,
        r.median_raw_length,
        r.median_checks
    )
}
