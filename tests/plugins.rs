//! The plugin registry of every kind, through the facade a user depends on: each expected
//! plugin is registered exactly once, and every registered plugin builds from its own example
//! parameters (for solvers: their defaults, so the example and the defaults cannot drift).

use oxotica::problems::config::{build_example, example_value};

fn assert_once(kind: &str, names: &[&str], expected: &[&str]) {
    for name in expected {
        assert_eq!(names.iter().filter(|&n| n == name).count(), 1, "{kind} {name} in {names:?}");
    }
}

#[test]
fn every_kind_holds_its_expected_plugins_once() {
    // The task maps' own list is checked beside them (task-maps/tests/registry.rs); here, that
    // the facade sees them, each once.
    let maps: Vec<&str> = oxotica::task_map_plugins().iter().map(|p| p.name).collect();
    assert_once("task map", &maps, &maps);
    assert!(maps.len() >= 14 && maps.contains(&"AvoidLookAtSphere"), "{maps:?}");
    let solvers: Vec<&str> = oxotica::solver_plugins().iter().map(|p| p.name).collect();
    assert_once("solver", &solvers, &["Sqp", "LevenbergMarquardt"]);
    let shapers: Vec<&str> = oxotica::input_shaper_plugins().iter().map(|p| p.name).collect();
    assert_once("input shaper", &shapers, &["Direct", "Modulation"]);
}

#[test]
fn every_registered_plugin_builds_from_its_own_example() {
    for plugin in oxotica::task_map_plugins() {
        build_example(plugin).unwrap_or_else(|e| panic!("task map {}: {e}", plugin.name));
    }
    for plugin in oxotica::solver_plugins() {
        let solver = build_example(plugin).unwrap_or_else(|e| panic!("solver {}: {e}", plugin.name));
        assert_eq!(solver.name(), plugin.name);
    }
    for plugin in oxotica::input_shaper_plugins() {
        build_example(plugin).unwrap_or_else(|e| panic!("input shaper {}: {e}", plugin.name));
    }
}

#[test]
fn a_solvers_example_is_its_defaults() {
    let lm = oxotica::SolverPlugin::find("LevenbergMarquardt").unwrap();
    let example = example_value(lm).unwrap();
    let defaults = oxotica::solvers::levenberg_marquardt::LevenbergMarquardtSettings::default();
    assert_eq!(example["max_iterations"].as_u64(), Some(defaults.max_iterations as u64));
    assert_eq!(example["initial_damping"].as_f64(), Some(defaults.initial_damping));
    let sqp = example_value(oxotica::SolverPlugin::find("Sqp").unwrap()).unwrap();
    assert_eq!(sqp["relaxed_start"].as_bool(), Some(false));
}

#[test]
fn an_unknown_plugin_names_its_kind_and_the_registered_ones() {
    let e = oxotica::InputShaperPlugin::find("Telepathy").err().unwrap().to_string();
    assert!(e.contains("unknown input shaper 'Telepathy'") && e.contains("Direct, Modulation"), "{e}");
    let e = oxotica::SolverPlugin::find("Ipopt").err().unwrap().to_string();
    assert!(e.contains("solver") && e.contains("Sqp"), "{e}");
}

#[test]
fn the_sqps_old_name_finds_it_and_is_listed_once_as_an_alias() {
    // Configs written before the rename say `ClarabelSqp`; it is the same plugin, not a second one.
    let old = oxotica::SolverPlugin::find("ClarabelSqp").unwrap();
    assert_eq!(old.name, "Sqp");
    assert!(std::ptr::eq(old, oxotica::SolverPlugin::find("Sqp").unwrap()));
    assert!(oxotica::solver_plugins().iter().all(|p| p.name != "ClarabelSqp"));
    assert_eq!(old.aliases, ["ClarabelSqp"]);
}
