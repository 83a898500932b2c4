//! `oxotica plugins`: every registered plugin with its doc and example parameters.

use oxotica::Plugin;
use oxotica::problems::config::example_text;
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
    /// Other names configs may give it (a renamed plugin's old name).
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    pub aliases: &'static [&'static str],
    /// YAML text of a parameter block that builds it on the bundled LWR (a solver's: its
    /// defaults).
    pub example_params: String,
}

fn info<P: Plugin>(kind: &'static str, plugin: &P) -> PluginInfo {
    let (name, doc, aliases) = (plugin.name(), plugin.doc(), plugin.aliases());
    PluginInfo { kind, name, doc, aliases, example_params: example_text(plugin) }
}

pub fn list() -> Vec<PluginInfo> {
    let maps = oxotica::task_map_plugins().into_iter().map(|p| info("task_map", p));
    let solvers = oxotica::solver_plugins().into_iter().map(|p| info("solver", p));
    let shapers = oxotica::input_shaper_plugins().into_iter().map(|p| info("input_shaper", p));
    maps.chain(solvers).chain(shapers).collect()
}

pub fn text(plugins: &[PluginInfo]) -> String {
    let mut out = String::new();
    for p in plugins {
        out += &format!("{} ({})\n    {}\n", p.name, p.kind, p.doc);
        if !p.aliases.is_empty() {
            out += &format!("    also named: {}\n", p.aliases.join(", "));
        }
        out += "    example params:\n";
        for line in p.example_params.lines() {
            out += &format!("      {line}\n");
        }
    }
    out.trim_end().to_string()
}
