//! Property tests: problem configs built from the registered task maps' and solvers' example
//! parameters with their values turned bad (NaN, infinities, zero, negatives, huge and tiny
//! numbers, unknown names, wrong types, missing keys, deep nesting) either fail to compose with
//! a `ConfigError` naming the file, or compose to a problem whose start evaluates (or reports
//! an error) and whose solve ends in a finite state inside the joint limits. Never a panic.

use std::path::Path;
use std::time::Duration;

use oxotica_core::{Plugin, TaskMapPlugin};
use oxotica_problems::TaskProblem;
use oxotica_problems::config::example_value;
use oxotica_problems::{Config, compose};
use oxotica_solvers::{Problem, SolverPlugin};
use proptest::prelude::*;
use serde_yaml_ng::{Mapping, Value};

/// What becomes of one leaf (or one key) of a parameter block.
#[derive(Debug, Clone)]
enum Mutation {
    Keep,
    Number(f64),
    Text(&'static str),
    Drop,
    EmptyList,
    Nested(usize),
}

fn bad_number() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(0.0),
        Just(-1.0),
        Just(1e308),
        Just(-1e308),
        Just(1e-300),
        Just(1e6),
        any::<f64>(),
    ]
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        60 => Just(Mutation::Keep),
        4 => bad_number().prop_map(Mutation::Number),
        1 => prop::sample::select(vec!["", "lwr_no_such_link", "nan", "[", "lwr_link_3", "true"]).prop_map(Mutation::Text),
        1 => Just(Mutation::Drop),
        1 => Just(Mutation::EmptyList),
        1 => prop_oneof![1usize..40, 100usize..200].prop_map(Mutation::Nested),
    ]
}

fn replacement(mutation: &Mutation) -> Option<Value> {
    Some(match mutation {
        Mutation::Keep | Mutation::Drop => return None,
        Mutation::Number(v) => Value::from(*v),
        Mutation::Text(t) => Value::from(*t),
        Mutation::EmptyList => Value::Sequence(Vec::new()),
        Mutation::Nested(depth) => (0..*depth).fold(Value::from(1.0), |inner, _| Value::Sequence(vec![inner])),
    })
}

/// Applies `mutations` to the leaves and keys of `value` in document order, cycling.
fn mutate(value: &mut Value, mutations: &[Mutation], next: &mut usize) {
    let take = |next: &mut usize| {
        let m = mutations[*next % mutations.len()].clone();
        *next += 1;
        m
    };
    match value {
        Value::Mapping(map) => {
            let keys: Vec<Value> = map.keys().cloned().collect();
            for key in keys {
                match take(next) {
                    Mutation::Drop => {
                        map.remove(&key);
                    }
                    Mutation::Keep => mutate(map.get_mut(&key).unwrap(), mutations, next),
                    other => {
                        if let Some(new) = replacement(&other) {
                            map.insert(key, new);
                        }
                    }
                }
            }
        }
        Value::Sequence(items) => {
            for item in items {
                mutate(item, mutations, next);
            }
        }
        leaf => {
            if let Some(new) = replacement(&take(next)) {
                *leaf = new;
            }
        }
    }
}

fn mapping(entries: Vec<(&str, Value)>) -> Value {
    Value::Mapping(entries.into_iter().map(|(k, v)| (Value::from(k), v)).collect::<Mapping>())
}

/// A problem config for the LWR with the given tasks (`(map index, kind, mutations)`), the
/// given solver with mutated parameters, and a start state.
fn config(tasks: &[(usize, usize, Vec<Mutation>)], solver: usize, solver_mutations: &[Mutation]) -> Value {
    let maps = TaskMapPlugin::all();
    let mut blocks = [Vec::new(), Vec::new(), Vec::new()];
    for (k, (map, kind, mutations)) in tasks.iter().enumerate() {
        let plugin = maps[map % maps.len()];
        let mut params = example_value(plugin).expect("examples are YAML");
        mutate(&mut params, mutations, &mut 0);
        blocks[kind % 3].push(mapping(vec![
            ("map", Value::from(plugin.name())),
            ("name", Value::from(format!("task{k}"))),
            ("params", params),
        ]));
    }
    // LM takes no constraints: half of the constrained problems get the SQP.
    let solvers = SolverPlugin::all();
    let constrained = !(blocks[1].is_empty() && blocks[2].is_empty());
    let solver = if constrained && solver.is_multiple_of(2) {
        SolverPlugin::find("Sqp").expect("registered")
    } else {
        solvers[solver % solvers.len()]
    };
    let mut solver_params = example_value(solver).expect("examples are YAML");
    mutate(&mut solver_params, solver_mutations, &mut 0);
    // Whatever the mutations, a solve in this test stays short.
    if let Value::Mapping(map) = &mut solver_params {
        map.insert("time_budget".into(), 0.05.into());
        map.insert("max_iterations".into(), 30.into());
    }
    let [cost, equality, inequality] = blocks;
    let kind = if equality.is_empty() && inequality.is_empty() { "BoundedEndPose" } else { "EndPose" };
    mapping(vec![
        (
            "robot",
            mapping(vec![
                ("urdf", Value::from("../../configs/robots/kuka_lwr.urdf")),
                ("start", Value::Sequence([0.1, 0.3, -0.2, -1.2, 0.1, 0.6, 0.0].map(Value::from).to_vec())),
            ]),
        ),
        (
            "problem",
            mapping(vec![
                ("type", Value::from(kind)),
                ("cost", Value::Sequence(cost)),
                ("equality", Value::Sequence(equality)),
                ("inequality", Value::Sequence(inequality)),
            ]),
        ),
        ("solver", mapping(vec![("type", Value::from(solver.name())), ("params", solver_params)])),
    ])
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn mutated_configs_are_errors_or_solve_to_finite_states(
        tasks in prop::collection::vec((0usize..64, 0usize..3, prop::collection::vec(mutation(), 1..6)), 1..4),
        solver in 0usize..8,
        solver_mutations in prop::collection::vec(mutation(), 1..6),
    ) {
        let file = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/generated.yaml"));
        let text = serde_yaml_ng::to_string(&config(&tasks, solver, &solver_mutations)).unwrap();
        let parsed = Config::from_str(&text, file);
        let composed = match parsed {
            Err(e) => {
                prop_assert_eq!(&e.file, file);
                return Ok(());
            }
            Ok(config) => compose(config, file).and_then(oxotica_problems::Composed::end_pose),
        };
        let mut composed = match composed {
            Err(e) => {
                prop_assert_eq!(&e.file, file);
                prop_assert!(!e.message.is_empty());
                return Ok(());
            }
            Ok(composed) => composed,
        };
        let start = composed.problem.start().to_vec();
        let _ = composed.problem.evaluate(&start, true);
        let result = composed.solver.solve(&mut composed.problem, &start);
        prop_assert!(result.x.iter().all(|v| v.is_finite()), "{:?}", result);
        let (lower, upper) = composed.problem.bounds();
        for ((x, lo), hi) in result.x.iter().zip(lower).zip(upper) {
            prop_assert!(*lo - 1e-9 <= *x && *x <= *hi + 1e-9, "{x} outside [{lo}, {hi}]");
        }
        prop_assert!(result.solve_time < Duration::from_secs(5));
    }
}
