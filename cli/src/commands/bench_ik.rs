//! `oxotica bench ik`: the IK benchmark of `oxotica_experiments::ik` with its flags.

use oxotica_experiments::ik::IkBenchSettings;

#[derive(Debug, clap::Args)]
pub struct IkBenchArgs {
    /// The pose-reaching config whose `reach` task gets each target.
    #[arg(long, default_value = "configs/problems/lwr_reach.yaml", value_parser = crate::bundled::parse)]
    pub config: std::path::PathBuf,
    /// Random reachable targets per run.
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 100_000>)]
    pub targets: usize,
    #[arg(long, default_value_t = 3)]
    pub seed: u64,
    /// AvoidLookAtSphere row counts for the SQP runs.
    #[arg(long, value_delimiter = ',', default_value = "0,50,200,469", value_parser = crate::commands::count::<0, 100_000>)]
    pub rows: Vec<usize>,
    /// Random restarts the SQP may take after a local minimum ...
    #[arg(long, default_value_t = 5, value_parser = crate::commands::count::<0, 1000>)]
    pub sqp_restarts: usize,
    /// ... within this budget per solve, seconds.
    #[arg(long, default_value_t = 0.05, value_parser = crate::commands::seconds)]
    pub sqp_budget: f64,
    /// A further Sqp setting for every SQP run, `KEY=VALUE` (repeatable), e.g.
    /// `--sqp-set qp_solver=clarabel --sqp-set hessian=constraints`.
    #[arg(long = "sqp-set", value_parser = sqp_setting)]
    pub sqp_settings: Vec<(String, serde_yaml_ng::Value)>,
    /// Solve each target from a random state (seeded) instead of the config's start.
    #[arg(long)]
    pub random_starts: bool,
}

/// `KEY=VALUE` with the value read as YAML, checked against Sqp's settings.
fn sqp_setting(text: &str) -> Result<(String, serde_yaml_ng::Value), String> {
    let (key, value) = text.split_once('=').ok_or_else(|| format!("'{text}': expected KEY=VALUE"))?;
    let value: serde_yaml_ng::Value = serde_yaml_ng::from_str(value).map_err(|e| format!("'{text}': {e}"))?;
    let mut probe = serde_yaml_ng::Mapping::new();
    probe.insert(key.into(), value.clone());
    serde_yaml_ng::from_value::<oxotica::solvers::sqp::SqpSettings>(probe.into())
        .map_err(|e| format!("'{text}': {e}"))?;
    Ok((key.to_string(), value))
}

impl IkBenchArgs {
    pub fn settings(&self) -> IkBenchSettings {
        IkBenchSettings {
            config: self.config.clone(),
            targets: self.targets,
            seed: self.seed,
            rows: self.rows.clone(),
            sqp_restarts: self.sqp_restarts,
            sqp_budget: self.sqp_budget,
            sqp_settings: self.sqp_settings.clone(),
            random_starts: self.random_starts,
        }
    }
}
