//! `oxotica plugins`: every registered plugin with its doc and example parameters.

use serde::Serialize;

#[derive(Debug, clap::Args)]
pub struct PluginsArgs {
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, Serialize)]
pub struct PluginInfo {
    pub kind: &'static str,
    pub name: &'static str,
    pub doc: &'static str,
    /// YAML text of a parameter block that builds it on the bundled LWR.
    pub example_params: &'static str,
}

pub fn list() -> Vec<PluginInfo> {
    let maps = crate::task_map_plugins().into_iter().map(|p| PluginInfo {
        kind: "task_map",
        name: p.name,
        doc: p.doc,
        example_params: p.example_params,
    });
    let solvers = crate::solver_plugins().into_iter().map(|p| PluginInfo {
        kind: "solver",
        name: p.name,
        doc: p.doc,
        example_params: p.example_params,
    });
    let shapers = crate::input_shaper_plugins().into_iter().map(|p| PluginInfo {
        kind: "input_shaper",
        name: p.name,
        doc: p.doc,
        example_params: p.example_params,
    });
    maps.chain(solvers).chain(shapers).collect()
}

pub fn text(plugins: &[PluginInfo]) -> String {
    let mut out = String::new();
    for p in plugins {
        out += &format!("{} ({})\n    {}\n    example params:\n", p.name, p.kind, p.doc);
        for line in p.example_params.lines() {
            out += &format!("      {line}\n");
        }
    }
    out.trim_end().to_string()
}
