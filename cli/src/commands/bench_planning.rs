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
use oxotica::solvers::planning::{Plan, PlanStatus, motion_valid, path_length};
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
    /// Problems whose straight motion from the start is already valid (no search needed).
    pub direct: usize,
    #[serde(flatten)]
    pub summary: Summary,
}

/// The figures of a set of problems.
#[derive(Debug, Default, Serialize)]
pub struct Summary {
    pub problems: usize,
    /// Start and goal valid.
    pub valid: usize,
    pub solved: usize,
    /// Solved paths that failed the re-check at a tenth of the resolution.
    pub recheck_failures: usize,
    pub median_ms: f64,
    pub p95_ms: f64,
    pub max_ms: f64,
    pub median_planning_ms: f64,
    pub median_simplification_ms: f64,
    pub median_length: f64,
    pub median_raw_length: f64,
    pub median_checks: f64,
}

/// Collects plans into a [`Summary`].
#[derive(Debug, Default)]
pub struct Tally {
    pub problems: usize,
    pub valid: usize,
    pub recheck_failures: usize,
    total: Vec<f64>,
    planning: Vec<f64>,
    simplification: Vec<f64>,
    lengths: Vec<f64>,
    raw_lengths: Vec<f64>,
    checks: Vec<f64>,
}

impl Tally {
    /// A solved plan, and whether it passed the re-check.
    pub fn solved(&mut self, plan: &Plan, rechecked: bool) {
        if !rechecked {
            self.recheck_failures += 1;
        }
        let (p, s) = (plan.planning_time.as_secs_f64() * 1e3, plan.simplification_time.as_secs_f64() * 1e3);
        self.total.push(p + s);
        self.planning.push(p);
        self.simplification.push(s);
        self.lengths.push(plan.length());
        self.raw_lengths.push(path_length(&plan.raw_path));
        self.checks.push(plan.checks as f64);
    }

    pub fn summary(&self) -> Summary {
        let (mut total, mut planning, mut simplification) =
            (self.total.clone(), self.planning.clone(), self.simplification.clone());
        Summary {
            problems: self.problems,
            valid: self.valid,
            solved: self.total.len(),
            recheck_failures: self.recheck_failures,
            median_ms: median(&mut total),
            p95_ms: quantile(&mut total, 0.95),
            max_ms: quantile(&mut total, 1.0),
            median_planning_ms: median(&mut planning),
            median_simplification_ms: median(&mut simplification),
            median_length: median(&mut self.lengths.clone()),
            median_raw_length: median(&mut self.raw_lengths.clone()),
            median_checks: median(&mut self.checks.clone()),
        }
    }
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
    let mut scratch = oxotica::solvers::planning::MotionScratch::default();
    let mut direct = 0;
    let mut tally = Tally { problems: goals.len(), valid: goals.len(), ..Tally::default() };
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
        if plan.status == PlanStatus::Solved {
            let rechecked = super::plan::recheck(&mut problem, &plan.path);
            tally.solved(&plan, rechecked);
        }
    }
    Ok(PlanningBenchReport {
        config: args.config.display().to_string(),
        planner: planner_name,
        direct,
        summary: tally.summary(),
    })
}

pub fn text(r: &PlanningBenchReport) -> String {
    let s = &r.summary;
    format!(
        "{} with {}: {} random valid goals ({} reachable by a straight motion)\n\
         solved {} ({:.1}%), {} failed the re-check at a tenth of the resolution\n\
         planning + simplification: median {:.2} ms, p95 {:.2} ms, max {:.2} ms (planning {:.2}, simplification {:.2})\n\
         path length median {:.3} (as found {:.3}); validity checks median {:.0}",
        r.config,
        r.planner,
        s.problems,
        r.direct,
        s.solved,
        100.0 * s.solved as f64 / s.problems.max(1) as f64,
        s.recheck_failures,
        s.median_ms,
        s.p95_ms,
        s.max_ms,
        s.median_planning_ms,
        s.median_simplification_ms,
        s.median_length,
        s.median_raw_length,
        s.median_checks
    )
}
