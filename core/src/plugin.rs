//! What every plugin registry shares: listing its plugins by name and finding one by name with
//! an error that lists the others.

use crate::error::ParamError;

/// A registered plugin with a name.
pub trait Named: Sync + 'static {
    fn plugin_name(&self) -> &'static str;
}

/// The plugins, sorted by name.
pub fn sorted<P: Named>(plugins: impl IntoIterator<Item = &'static P>) -> Vec<&'static P> {
    let mut plugins: Vec<_> = plugins.into_iter().collect();
    plugins.sort_by_key(|p| p.plugin_name());
    plugins
}

/// The plugin called `name`; the error names the `kind` ("task map", "solver") and lists
/// every registered name.
pub fn find<P: Named>(plugins: Vec<&'static P>, name: &str, kind: &str) -> Result<&'static P, ParamError> {
    if let Some(&plugin) = plugins.iter().find(|p| p.plugin_name() == name) {
        return Ok(plugin);
    }
    let names: Vec<&str> = plugins.iter().map(|p| p.plugin_name()).collect();
    Err(ParamError::at("", format!("unknown {kind} '{name}'; registered {kind}s: {}", names.join(", "))))
}
