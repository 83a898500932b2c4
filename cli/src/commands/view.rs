//! `oxotica view` (a run file as a self-contained HTML replay) and `oxotica serve` (the live
//! page).

use std::path::PathBuf;

use oxotica_viewer::page::write_page;

#[derive(clap::Args)]
pub struct ViewArgs {
    /// A run file (`spray --view`, `grasp --view`, `solve --run-file` or `serve` write them).
    pub run: PathBuf,
    /// The HTML file to write (default: the run file's name with `.html`).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn view(args: &ViewArgs) -> anyhow::Result<PathBuf> {
    let out = args.out.clone().unwrap_or_else(|| args.run.with_extension("html"));
    super::check_outputs(&[("run file", &args.run)], &[("--out", &out)])?;
    write_page(&args.run, &out)?;
    Ok(out)
}

#[derive(clap::Args)]
pub struct ServeArgs {
    /// Scenario file: spraying (the default) or grasping.
    #[arg(default_value = "configs/scenarios/spray.yaml", value_parser = crate::bundled::parse)]
    pub scenario: PathBuf,
    /// Address to serve on (loopback by default: anyone who reaches the port drives the robot).
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub bind: std::net::SocketAddr,
    /// Folder for the session's recording (run.json, run.html, each run's input CSV).
    #[arg(long, default_value = "out/serve")]
    pub out: PathBuf,
    /// Mode to start in (default: the scenario's first).
    #[arg(long)]
    pub mode: Option<String>,
    /// End the session after this many seconds (default: at Ctrl-C).
    #[arg(long, value_parser = crate::commands::seconds)]
    pub seconds: Option<f64>,
    /// Another name the page may be opened by (`name` or `name:port`; repeatable). Requests
    /// naming any other Host are refused (DNS rebinding).
    #[arg(long = "allow-host", value_name = "NAME")]
    pub allow_hosts: Vec<String>,
    /// Allow a --bind address other than loopback: anyone who reaches it can open the page
    /// and drive the robot.
    #[arg(long)]
    pub allow_remote: bool,
}

pub fn serve(args: &ServeArgs) -> anyhow::Result<()> {
    use oxotica_viewer::serve::{ServeOptions, serve};
    if !args.bind.ip().is_loopback() {
        if !args.allow_remote {
            anyhow::bail!(
                "--bind {}: not a loopback address; anyone who reaches it could drive the robot (add --allow-remote to mean it)",
                args.bind
            );
        }
        eprintln!("warning: serving on {}: anyone who reaches it can open the page and drive the robot", args.bind);
    }
    let options = ServeOptions {
        scenario: args.scenario.clone(),
        bind: args.bind,
        out: args.out.clone(),
        mode: args.mode.clone(),
        seconds: args.seconds,
        allow_hosts: args.allow_hosts.clone(),
        limits: Default::default(),
    };
    let summary = serve(&options, &mut |address| {
        super::emit(&format!("serving http://{address}/ (open it in a browser; Ctrl-C ends the session)"));
    })?;
    super::emit(&format!(
        "{} runs, {} cycles at {} Hz: cycles started late by median {:.0} us, p99 {:.0} us, max {:.0} us; \
         cycle work median {:.0} us; wrote {} and {} input file(s)",
        summary.runs,
        summary.cycles,
        summary.rate,
        summary.median_lateness_us,
        summary.p99_lateness_us,
        summary.max_lateness_us,
        summary.median_cycle_us,
        summary.run_file.display(),
        summary.inputs.len()
    ));
    Ok(())
}
