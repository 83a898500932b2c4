//! Task maps registered at run time, beside the link-time registry (`inventory`): the Python
//! package's maps written in Python. Composition looks a YAML `map:` name up in the link-time
//! registry first, then here.

use std::sync::{Arc, RwLock};

use oxotica_core::{ParamError, TaskMap, TaskMapPlugin};

/// Builds a map from its YAML parameter block.
pub type TaskMapFactory = Arc<dyn Fn(&serde_yaml_ng::Value) -> Result<Box<dyn TaskMap>, ParamError> + Send + Sync>;

struct Entry {
    name: String,
    factory: TaskMapFactory,
}

static MAPS: RwLock<Vec<Entry>> = RwLock::new(Vec::new());

/// Registers (or replaces) the run-time map `name`; a built-in map's name is refused.
pub fn register(name: &str, factory: TaskMapFactory) -> Result<(), String> {
    if TaskMapPlugin::find(name).is_ok() {
        return Err(format!("'{name}' is a built-in task map; give yours another name"));
    }
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(format!("'{name}': a task map name is letters, digits and _"));
    }
    let mut maps = MAPS.write().unwrap_or_else(|p| p.into_inner());
    maps.retain(|e| e.name != name);
    maps.push(Entry { name: name.to_string(), factory });
    Ok(())
}

/// The factory of run-time map `name`.
pub fn find(name: &str) -> Option<TaskMapFactory> {
    let maps = MAPS.read().unwrap_or_else(|p| p.into_inner());
    maps.iter().find(|e| e.name == name).map(|e| e.factory.clone())
}

/// The names of the run-time maps, in registration order.
pub fn names() -> Vec<String> {
    MAPS.read().unwrap_or_else(|p| p.into_inner()).iter().map(|e| e.name.clone()).collect()
}
