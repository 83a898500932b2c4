//! `oxotica serve`: the spraying shared-autonomy loop in real time, driven from a browser.
//!
//! - An HTTP server (axum, loopback by default) serves the live page at `/` and a WebSocket at
//!   `/ws`. Each client gets a `hello` (the modes, the current one, the rate, the input speed),
//!   then every cycle as it happens; its messages (the person's velocity or wall point, a mode
//!   switch, a reset) change what the loop reads next. A bad message gets an `error` reply and
//!   changes nothing; a client that goes away stops nothing else.
//! - The loop runs on its own thread at the scenario's rate: each cycle waits for its slot
//!   (`start + t / rate`), reads the person's input, shapes, solves and streams. Switching mode
//!   or resetting ends the current run and starts the chosen mode from the start state.
//! - Every run is recorded: the session's run file (`run.json`, with its replay page `run.html`) and each
//!   run's input (`<k>_<mode>_input.csv`, `a,b` per cycle: a spraying scenario's `input:`)
//!   are written when the run ends, and so when the session ends (`--seconds`, Ctrl-C).

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use axum::Router;
use axum::extract::State;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::response::{Html, IntoResponse};
use axum::routing::get;
use oxotica_autonomy::{InputSource, TaskSpace};
use oxotica_experiments::run_file::{RunFile, cycle_view};
use oxotica_experiments::spray::{Scenario, Wall, mean_step};
use serde::{Deserialize, Serialize};
use tokio::sync::broadcast;

use crate::page::{PageMode, html};

/// The largest message a client may send, bytes (the page's are under 100).
const MAX_MESSAGE_BYTES: usize = 4096;
/// The longest a single run may last, cycles (an hour at 50 Hz): the recording stays bounded.
const MAX_RUN_CYCLES: usize = 180_000;

pub struct ServeOptions {
    pub scenario: PathBuf,
    pub bind: SocketAddr,
    /// The folder the session's recording goes to.
    pub out: PathBuf,
    /// The mode the session starts in (default: the scenario's first).
    pub mode: Option<String>,
    /// End the session after this long (default: at Ctrl-C).
    pub seconds: Option<f64>,
}

/// What a finished session did.
#[derive(Debug, Serialize)]
pub struct SessionSummary {
    pub runs: usize,
    pub cycles: usize,
    pub rate: f64,
    /// How late cycles started after their slot, microseconds.
    pub median_lateness_us: f64,
    pub p99_lateness_us: f64,
    pub max_lateness_us: f64,
    /// Shaping, goals and solve per cycle, microseconds.
    pub median_cycle_us: f64,
    pub run_file: PathBuf,
    pub inputs: Vec<PathBuf>,
}

/// What the person asks for, read by the loop each cycle.
#[derive(Default)]
struct Control {
    /// m/s along the wall's axes (keys, a gamepad).
    velocity: [f64; 2],
    /// A wall point to jump to (a drag), taken by the next cycle.
    point: Option<[f64; 2]>,
    /// A mode to switch to, or the current one again for a reset.
    restart: Option<String>,
    stop: bool,
}

struct Shared {
    control: Mutex<Control>,
    cycles: broadcast::Sender<String>,
    modes: Vec<String>,
    mode: Mutex<String>,
    rate: f64,
    speed: f64,
    wall_size: [f64; 2],
    page: String,
}

impl Shared {
    fn control(&self) -> MutexGuard<'_, Control> {
        // A panicked holder cannot leave a Control half-written: every field stands alone.
        self.control.lock().unwrap_or_else(|e| e.into_inner())
    }
    fn mode(&self) -> String {
        self.mode.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }
}

/// A message from the page.
#[derive(Debug, Deserialize)]
#[serde(tag = "type", rename_all = "lowercase", deny_unknown_fields)]
enum ClientMessage {
    Velocity { value: [f64; 2] },
    Point { value: [f64; 2] },
    Mode { name: String },
    Reset,
}

/// Applies a client's message; `Err` is the reply (nothing changed).
fn apply(shared: &Shared, text: &str) -> Result<(), String> {
    let message: ClientMessage = serde_json::from_str(text).map_err(|e| format!("bad message: {e}"))?;
    let finite = |v: &[f64; 2]| v.iter().all(|x| x.is_finite());
    let mut control = shared.control();
    match message {
        ClientMessage::Velocity { value } if finite(&value) => {
            // At most the scenario's speed, in any direction.
            let norm = value[0].hypot(value[1]);
            let scale = if norm > shared.speed { shared.speed / norm } else { 1.0 };
            control.velocity = value.map(|v| v * scale);
        }
        ClientMessage::Point { value } if finite(&value) => {
            let [w, h] = shared.wall_size;
            if !(0.0..=w).contains(&value[0]) || !(0.0..=h).contains(&value[1]) {
                return Err(format!("point {value:?} is off the wall (0..{w}, 0..{h})"));
            }
            control.point = Some(value);
        }
        ClientMessage::Velocity { .. } | ClientMessage::Point { .. } => return Err("values must be finite".into()),
        ClientMessage::Mode { name } => {
            if !shared.modes.contains(&name) {
                return Err(format!("no mode '{name}'; modes: {}", shared.modes.join(", ")));
            }
            control.restart = Some(name);
        }
        ClientMessage::Reset => control.restart = Some(shared.mode()),
    }
    Ok(())
}

/// The person at the browser as the loop's input source, paced to real time.
struct BrowserInput<'a> {
    shared: &'a Shared,
    start: Instant,
    dt: f64,
    h: [f64; 2],
    lateness_us: Vec<f64>,
    stop_at: Option<Instant>,
}

impl InputSource for BrowserInput<'_> {
    fn next(&mut self, t: usize, phi: &[f64], _: &mut (), h: &mut [f64]) -> bool {
        if t == 0 {
            self.start = Instant::now(); // the run's clock starts once its problem is composed
        }
        let due = self.start + Duration::from_secs_f64(t as f64 * self.dt);
        wait_until(due);
        self.lateness_us.push(Instant::now().duration_since(due).as_secs_f64() * 1e6);
        if self.stop_at.is_some_and(|end| Instant::now() >= end) {
            self.shared.control().stop = true;
        }
        let mut control = self.shared.control();
        if control.stop || control.restart.is_some() {
            return false;
        }
        if t == 0 {
            self.h = [phi[0], phi[1]]; // the person starts where the nozzle points
        }
        match control.point.take() {
            Some(p) => self.h = p,
            None => {
                for k in 0..2 {
                    self.h[k] = (self.h[k] + control.velocity[k] * self.dt).clamp(0.0, self.shared.wall_size[k]);
                }
            }
        }
        h.copy_from_slice(&self.h);
        true
    }
}

/// Sleeps until shortly before `due`, then spins: a sleep alone wakes 50-150 us late (timer
/// slack, the scheduler), the last half millisecond of spinning costs 2.5 % of a core at 50 Hz.
fn wait_until(due: Instant) {
    const SPIN: Duration = Duration::from_micros(500);
    if let Some(wait) = due.checked_duration_since(Instant::now()).and_then(|w| w.checked_sub(SPIN)) {
        std::thread::sleep(wait);
    }
    while Instant::now() < due {
        std::hint::spin_loop();
    }
}

#[derive(Serialize)]
#[serde(tag = "type", rename_all = "lowercase")]
enum ServerMessage<'a> {
    Hello { modes: &'a [String], mode: &'a str, rate: f64, speed: f64 },
    Reset { mode: &'a str },
    Cycle { mode: &'a str, cycle: oxotica_experiments::run_file::CycleView },
    Error { message: &'a str },
}

fn to_json(message: &ServerMessage<'_>) -> String {
    serde_json::to_string(message).expect("server messages serialise")
}

/// Runs the session until `--seconds` or Ctrl-C; `ready` gets the bound address once the page
/// is served.
pub fn serve(options: &ServeOptions, ready: &mut dyn FnMut(SocketAddr)) -> Result<SessionSummary> {
    let scenario = Scenario::load(&options.scenario)?;
    let modes: Vec<String> = scenario.config.modes.iter().map(|m| m.name.clone()).collect();
    let first = match &options.mode {
        Some(mode) => scenario.mode(mode)?.name.clone(),
        None => modes.first().cloned().context("the scenario has no modes")?,
    };
    let header = scenario.run_file_header("live")?;
    let shared = Arc::new(Shared {
        control: Mutex::new(Control::default()),
        cycles: broadcast::channel(1024).0,
        modes,
        mode: Mutex::new(first),
        rate: scenario.config.rate,
        // The bundled path's own pace: how fast the scenario's person moves.
        speed: mean_step(&scenario.input) * scenario.config.rate,
        wall_size: scenario.config.wall.size,
        page: html(&header, PageMode::Live)?,
    });
    std::fs::create_dir_all(&options.out).with_context(|| format!("cannot create '{}'", options.out.display()))?;

    let runtime = tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .context("cannot start the server's runtime")?;
    let listener = runtime
        .block_on(tokio::net::TcpListener::bind(options.bind))
        .with_context(|| format!("--bind {}: cannot listen", options.bind))?;
    let address = listener.local_addr()?;
    let app = Router::new().route("/", get(page)).route("/ws", get(socket)).with_state(shared.clone());
    runtime.spawn(async move { axum::serve(listener, app).await });
    {
        let shared = shared.clone();
        runtime.spawn(async move {
            if tokio::signal::ctrl_c().await.is_ok() {
                shared.control().stop = true;
            }
        });
    }
    ready(address);
    let stop_at = options.seconds.map(|s| Instant::now() + Duration::from_secs_f64(s));
    // The loop runs here; the server's tasks run on the runtime's worker.
    let summary = run_session(&scenario, &shared, header, &options.out, stop_at);
    runtime.shutdown_timeout(Duration::from_millis(200));
    summary
}

fn run_session(
    scenario: &Scenario,
    shared: &Shared,
    mut recording: RunFile,
    out: &Path,
    stop_at: Option<Instant>,
) -> Result<SessionSummary> {
    let wall = Wall::new(&scenario.config.wall, &scenario.config.nozzle_frame)?;
    let dt = 1.0 / scenario.config.rate;
    let (mut lateness, mut cycle_us, mut inputs) = (Vec::new(), Vec::new(), Vec::new());
    let run_file = out.join("run.json");
    loop {
        let mode = shared.mode();
        let _ = shared.cycles.send(to_json(&ServerMessage::Reset { mode: &mode }));
        let mut input =
            BrowserInput { shared, start: Instant::now(), dt, h: [0.0; 2], lateness_us: Vec::new(), stop_at };
        let mut stream = |c: &oxotica_autonomy::Cycle| {
            let cycle = cycle_view(c, &|p| wall.task_to_world(p));
            // No receiver (no page open) is fine: the loop runs regardless.
            let _ = shared.cycles.send(to_json(&ServerMessage::Cycle { mode: &mode, cycle }));
        };
        let run = scenario.run_mode_live(&mode, &mut input, MAX_RUN_CYCLES, &mut stream)?;
        lateness.extend(input.lateness_us);
        cycle_us.extend(run.cycles.iter().map(|c| (c.setup_time + c.solve_time) * 1e6));
        if !run.cycles.is_empty() {
            let k = recording.runs.len();
            let csv = out.join(format!("{k}_{mode}_input.csv"));
            let mut text = String::from("a,b\n");
            for c in &run.cycles {
                text += &format!("{:.6},{:.6}\n", c.h[0], c.h[1]);
            }
            std::fs::write(&csv, text).with_context(|| format!("cannot write '{}'", csv.display()))?;
            inputs.push(csv);
            let mut view = scenario.run_view(&run)?;
            view.name = format!("{k}: {mode}");
            recording.runs.push(view);
            write_recording(&recording, &run_file)?;
        }
        let mut control = shared.control();
        if control.stop {
            break;
        }
        if let Some(next) = control.restart.take() {
            *shared.mode.lock().unwrap_or_else(|e| e.into_inner()) = next;
        }
        control.point = None;
    }
    let stats = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let at = |q: f64| v.get(((v.len() as f64 - 1.0) * q).round() as usize).copied().unwrap_or(f64::NAN);
        (at(0.5), at(0.99), at(1.0))
    };
    let cycles = cycle_us.len();
    let (median_lateness_us, p99_lateness_us, max_lateness_us) = stats(lateness);
    Ok(SessionSummary {
        runs: recording.runs.len(),
        cycles,
        rate: scenario.config.rate,
        median_lateness_us,
        p99_lateness_us,
        max_lateness_us,
        median_cycle_us: stats(cycle_us).0,
        run_file,
        inputs,
    })
}

/// The run file and its replay page, each written whole to a temporary name and renamed, so a
/// crash mid-write never leaves a broken recording.
fn write_recording(run: &RunFile, path: &Path) -> Result<()> {
    let write = |path: &Path, text: String| -> Result<()> {
        let partial = path.with_extension("partial");
        std::fs::write(&partial, text).with_context(|| format!("cannot write '{}'", partial.display()))?;
        std::fs::rename(&partial, path).with_context(|| format!("cannot write '{}'", path.display()))
    };
    write(path, serde_json::to_string(run)?)?;
    write(&path.with_extension("html"), html(run, PageMode::Replay)?)
}

async fn page(State(shared): State<Arc<Shared>>) -> Html<String> {
    Html(shared.page.clone())
}

async fn socket(upgrade: WebSocketUpgrade, State(shared): State<Arc<Shared>>) -> impl IntoResponse {
    upgrade.max_message_size(MAX_MESSAGE_BYTES).on_upgrade(move |socket| client(socket, shared))
}

/// One page's connection: the hello, then cycles out and the person's messages in, until
/// either side goes away.
async fn client(mut socket: WebSocket, shared: Arc<Shared>) {
    let mut cycles = shared.cycles.subscribe();
    let mode = shared.mode();
    let hello = ServerMessage::Hello { modes: &shared.modes, mode: &mode, rate: shared.rate, speed: shared.speed };
    if socket.send(Message::Text(to_json(&hello).into())).await.is_err() {
        return;
    }
    loop {
        tokio::select! {
            incoming = socket.recv() => {
                let reply = match incoming {
                    Some(Ok(Message::Text(text))) => apply(&shared, &text).err(),
                    Some(Ok(Message::Binary(_))) => Some("binary messages are not understood; send JSON text".to_string()),
                    Some(Ok(_)) => None, // ping, pong: axum answers pings itself
                    Some(Err(_)) | None => return, // gone (or sent something the protocol forbids)
                };
                if let Some(message) = reply {
                    let error = to_json(&ServerMessage::Error { message: &message });
                    if socket.send(Message::Text(error.into())).await.is_err() {
                        return;
                    }
                }
            }
            outgoing = cycles.recv() => match outgoing {
                Ok(text) => {
                    if socket.send(Message::Text(text.into())).await.is_err() {
                        return;
                    }
                }
                // A slow page skips cycles rather than holding the loop back.
                Err(broadcast::error::RecvError::Lagged(_)) => {}
                Err(broadcast::error::RecvError::Closed) => return,
            },
        }
    }
}
