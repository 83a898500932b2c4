//! The one plugin mechanism every kind shares (task maps here; solvers and input shapers in
//! their crates): a kind's plugin type, its registration through `inventory`, listing and
//! finding plugins by name, and building one from a typed parameter block.
//!
//! A kind is declared once with [`plugin_kind!`]:
//! ```ignore
//! oxotica_core::plugin_kind! {
//!     /// A registered solver plugin.
//!     pub struct SolverPlugin for dyn Solver, kind "solver"
//! }
//! ```
//! and a plugin is one `inventory::submit!` beside its struct, which implements [`FromParams`]:
//! ```ignore
//! inventory::submit! { SolverPlugin::new::<MySolver>("MySolver", "One line.", "max_iterations: 10\n") }
//! ```
//!
//! Parameters are format-neutral: a plugin deserialises its `Params` (serde, with
//! `deny_unknown_fields`) from any `erased_serde::Deserializer`: a YAML config's value, a
//! Python dict, JSON. The YAML side lives in `oxotica-problems`' config module.
//!
//! One registry per kind holds both the link-time plugins (`inventory`) and the ones registered
//! at run time (`register_at_run_time`: a task map written in Python), built through the same
//! deserializer; listing, finding and the finite-difference suite see them alike.

use serde::de::DeserializeOwned;

use crate::error::ParamError;

pub use erased_serde;

/// Something built from a typed parameter block: every plugin of every kind.
pub trait FromParams: Sized {
    /// The parameter block (`#[serde(deny_unknown_fields)]`, so typos are errors).
    type Params: DeserializeOwned;
    fn from_params(params: Self::Params) -> Result<Self, ParamError>;
}

/// A plugin's example parameter block.
#[derive(Clone, Copy)]
pub enum ExampleParams {
    /// Written out (YAML text): for plugins whose parameters have no defaults (frame names).
    Text(&'static str),
    /// The `Params::default()`: the example and the defaults cannot drift apart.
    Defaults(fn() -> Box<dyn erased_serde::Serialize>),
}

/// How a plugin is built from its parameter block: a link-time plugin's typed `from_params`,
/// or a run-time plugin's closure (a Python class called with the block as keyword arguments).
pub enum Builder<O: ?Sized + 'static> {
    Typed(fn(&mut dyn erased_serde::Deserializer<'_>) -> Result<Box<O>, ParamError>),
    RunTime(RunTimeBuilder<O>),
}

/// A run-time plugin's builder (leaked with its registration: a registry entry lives as long
/// as the process, and a plugin type without a destructor can be built in `const`).
pub type RunTimeBuilder<O> =
    &'static (dyn Fn(&mut dyn erased_serde::Deserializer<'_>) -> Result<Box<O>, ParamError> + Send + Sync);

impl<O: ?Sized + 'static> Builder<O> {
    pub fn build(&self, params: &mut dyn erased_serde::Deserializer<'_>) -> Result<Box<O>, ParamError> {
        match self {
            Builder::Typed(build) => build(params),
            Builder::RunTime(build) => build(params),
        }
    }
}

/// Checks a run-time plugin's name: letters, digits and `_`, and not a link-time plugin's.
pub fn check_run_time_name<P: Plugin + inventory::Collect>(name: &str) -> Result<(), String> {
    if inventory::iter::<P>.into_iter().any(|p| p.name() == name || p.aliases().contains(&name)) {
        return Err(format!("'{name}' is a built-in {}; give yours another name", P::KIND));
    }
    if name.is_empty() || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(format!("'{name}': a {} name is letters, digits and _", P::KIND));
    }
    Ok(())
}

/// What every generated plugin type offers; [`all`] and [`find`] work on any kind.
pub trait Plugin: Sync + 'static {
    /// What a plugin builds: `dyn TaskMap`, `dyn Solver`, `dyn InputShaper`.
    type Object: ?Sized;
    /// The kind's name in messages: "task map", "solver", "input shaper".
    const KIND: &'static str;
    fn name(&self) -> &'static str;
    /// Other names a config may give it (an old name kept working), none by default.
    fn aliases(&self) -> &'static [&'static str];
    /// One line: what the plugin is.
    fn doc(&self) -> &'static str;
    fn example(&self) -> ExampleParams;
    /// Builds the plugin from a parameter block in any serde format.
    fn build(&self, params: &mut dyn erased_serde::Deserializer<'_>) -> Result<Box<Self::Object>, ParamError>;
    /// Whether it was registered at run time (not linked in).
    fn is_run_time(&self) -> bool;
    /// The kind's plugins registered at run time, in registration order.
    fn run_time_plugins() -> Vec<&'static Self>
    where
        Self: Sized;
}

/// Every registered plugin of a kind, sorted by name.
pub fn all<P: Plugin + inventory::Collect>() -> Vec<&'static P> {
    let mut plugins: Vec<&'static P> = inventory::iter::<P>.into_iter().chain(P::run_time_plugins()).collect();
    plugins.sort_by_key(|p| p.name());
    plugins
}

/// The plugin of a kind registered under `name`; the error names the kind and lists every
/// registered name.
pub fn find<P: Plugin + inventory::Collect>(name: &str) -> Result<&'static P, ParamError> {
    let plugins = all::<P>();
    if let Some(&plugin) = plugins.iter().find(|p| p.name() == name || p.aliases().contains(&name)) {
        return Ok(plugin);
    }
    let names: Vec<&str> = plugins.iter().map(|p| p.name()).collect();
    let kind = P::KIND;
    Err(ParamError::at("", format!("unknown {kind} '{name}'; registered {kind}s: {}", names.join(", "))))
}

/// Deserialises a parameter block, naming the offending key (`weights[2]`) on error.
pub fn parse_params<P: DeserializeOwned>(params: &mut dyn erased_serde::Deserializer<'_>) -> Result<P, ParamError> {
    serde_path_to_error::deserialize(params).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        ParamError::at(path, e.into_inner().to_string())
    })
}

/// Declares a plugin kind: the plugin struct for `dyn Trait`, its `inventory` collection, its
/// [`Plugin`] impl, and `new` (example as text) / `with_defaults` (example from
/// `Params::default()`) constructors for registrations, plus `all()` and `find(name)`.
#[macro_export]
macro_rules! plugin_kind {
    ($(#[$meta:meta])* $vis:vis struct $plugin:ident for dyn $object:path, kind $kind:literal) => {
        $(#[$meta])*
        $vis struct $plugin {
            pub name: &'static str,
            /// One line: what the plugin is.
            pub doc: &'static str,
            pub example: $crate::plugin::ExampleParams,
            /// Other names it is found by ([`Self::with_aliases`]).
            pub aliases: &'static [&'static str],
            build: $crate::plugin::Builder<dyn $object>,
        }

        impl $plugin {
            /// A registration whose example parameter block is written out (YAML text).
            pub const fn new<T: $crate::plugin::FromParams + $object + 'static>(
                name: &'static str,
                doc: &'static str,
                example_params: &'static str,
            ) -> Self {
                $plugin {
                    name,
                    doc,
                    example: $crate::plugin::ExampleParams::Text(example_params),
                    aliases: &[],
                    build: $crate::plugin::Builder::Typed(Self::build_as::<T>),
                }
            }

            /// A registration whose example is `T::Params::default()`.
            pub const fn with_defaults<T>(name: &'static str, doc: &'static str) -> Self
            where
                T: $crate::plugin::FromParams + $object + 'static,
                T::Params: Default + $crate::plugin::erased_serde::Serialize + 'static,
            {
                $plugin {
                    name,
                    doc,
                    example: $crate::plugin::ExampleParams::Defaults(|| Box::new(T::Params::default())),
                    aliases: &[],
                    build: $crate::plugin::Builder::Typed(Self::build_as::<T>),
                }
            }

            /// The same registration, also found by `aliases` (a renamed plugin's old name).
            pub const fn with_aliases(self, aliases: &'static [&'static str]) -> Self {
                $plugin { aliases, ..self }
            }

            fn build_as<T: $crate::plugin::FromParams + $object + 'static>(
                params: &mut dyn $crate::plugin::erased_serde::Deserializer<'_>,
            ) -> ::std::result::Result<Box<dyn $object>, $crate::ParamError> {
                Ok(Box::new(T::from_params($crate::plugin::parse_params(params)?)?))
            }

            /// Registers (or replaces) a plugin at run time, found by `name` like a link-time
            /// one; its example parameter block is `example` (YAML or JSON text). A link-time
            /// plugin's name, or one that is not letters, digits and `_`, is refused. (A replaced
            /// registration stays allocated: registrations are few.)
            pub fn register_at_run_time(
                name: &str,
                doc: &str,
                example: &str,
                build: $crate::plugin::RunTimeBuilder<dyn $object>,
            ) -> ::std::result::Result<&'static Self, String> {
                $crate::plugin::check_run_time_name::<Self>(name)?;
                let leak = |s: &str| -> &'static str { Box::leak(s.to_owned().into_boxed_str()) };
                let plugin: &'static Self = Box::leak(Box::new($plugin {
                    name: leak(name),
                    doc: leak(doc),
                    example: $crate::plugin::ExampleParams::Text(leak(example)),
                    aliases: &[],
                    build: $crate::plugin::Builder::RunTime(build),
                }));
                let mut registered = Self::run_time().write().unwrap_or_else(|p| p.into_inner());
                registered.retain(|p| p.name != name);
                registered.push(plugin);
                Ok(plugin)
            }

            fn run_time() -> &'static ::std::sync::RwLock<Vec<&'static Self>> {
                static RUN_TIME: ::std::sync::RwLock<Vec<&'static $plugin>> = ::std::sync::RwLock::new(Vec::new());
                &RUN_TIME
            }

            /// Every registered plugin of this kind, sorted by name.
            pub fn all() -> Vec<&'static Self> {
                $crate::plugin::all::<Self>()
            }

            /// The plugin registered under `name`; the error lists the registered names.
            pub fn find(name: &str) -> ::std::result::Result<&'static Self, $crate::ParamError> {
                $crate::plugin::find::<Self>(name)
            }
        }

        impl $crate::plugin::Plugin for $plugin {
            type Object = dyn $object;
            const KIND: &'static str = $kind;
            fn name(&self) -> &'static str {
                self.name
            }
            fn aliases(&self) -> &'static [&'static str] {
                self.aliases
            }
            fn doc(&self) -> &'static str {
                self.doc
            }
            fn example(&self) -> $crate::plugin::ExampleParams {
                self.example
            }
            fn build(
                &self,
                params: &mut dyn $crate::plugin::erased_serde::Deserializer<'_>,
            ) -> ::std::result::Result<Box<dyn $object>, $crate::ParamError> {
                self.build.build(params)
            }
            fn is_run_time(&self) -> bool {
                matches!(self.build, $crate::plugin::Builder::RunTime(_))
            }
            fn run_time_plugins() -> Vec<&'static Self> {
                Self::run_time().read().unwrap_or_else(|p| p.into_inner()).clone()
            }
        }

        $crate::inventory::collect!($plugin);
    };
}
