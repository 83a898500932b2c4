//! `oxotica serve`: a shared-autonomy scenario (spraying or grasping) in real time, driven
//! from a browser.
//!
//! - An HTTP server (axum, loopback by default) serves the live page at `/` and a WebSocket at
//!   `/ws`. Each client gets a `hello` (the scenario kind, the modes, the current one, the rate,
//!   the input's size and speed), then every cycle as it happens; its messages (the person's
//!   velocity, a wall point for spraying, a mode switch, a reset) change what the loop reads
//!   next. A bad message gets an `error` reply and
//!   changes nothing; a client that goes away stops nothing else.
//! - The loop runs on its own thread at the scenario's rate: each cycle waits for its slot
//!   (`start + t / rate`), reads the person's input, shapes, solves and streams. Switching mode
//!   or resetting ends the current run and starts the chosen mode from the start state (so
//!   does a grasping trial that clears the table or runs out of time).
//! - Every run is recorded: the session's run file (`run.json`, with its replay page
//!   `run.html`) and each run's input (`<k>_<mode>_input.csv`: `a,b` per cycle for spraying,
//!   `vx,vy,vz,yaw` for grasping, what a mode's or scenario's `input:` key replays) are written
//!   when the run ends, and so when the session ends (`--seconds`, Ctrl-C, SIGTERM).

use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use axum::Router;
use axum::extract::State;
use axum::extract::ws::{Message, WebSocket, WebSocketUpgrade};
use axum::http::{HeaderMap, StatusCode, header};
use axum::response::{Html, IntoResponse, Response};
use axum::routing::get;
use oxotica_experiments::run_file::{CycleView, RunFile, RunView};
use oxotica_experiments::stats::quantile;
use serde::{Deserialize, Serialize};
use tokio::sync::broadcast;

use crate::connection::{BoundedListener, MessageBudget, ServeLimits};
use crate::guard::{Guard, Refusal};
use crate::live::{LiveScenario, load_scenario};
use crate::page::{PageMode, html};

/// The largest message a client may send, bytes (the page's are under 100).
const MAX_MESSAGE_BYTES: usize = 4096;

pub struct ServeOptions {
    pub scenario: PathBuf,
    pub bind: SocketAddr,
    /// The folder the session's recording goes to.
    pub out: PathBuf,
    /// The mode the session starts in (default: the scenario's first).
    pub mode: Option<String>,
    /// End the session after this long (default: at Ctrl-C).
    pub seconds: Option<f64>,
    /// Names besides the loopback ones and the bound address that requests may give as their
    /// `Host` (`name` or `name:port`), for a page opened from another machine.
    pub allow_hosts: Vec<String>,
    /// Connections, timeouts and message rates ([`ServeLimits::default`] unless a test
    /// shortens them).
    pub limits: ServeLimits,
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
pub(crate) struct Control {
    /// The person's velocity command, one value per axis of [`LiveScenario::speeds`].
    pub velocity: Vec<f64>,
    /// A wall point to jump to (a drag while spraying), taken by the next cycle.
    pub point: Option<[f64; 2]>,
    /// A mode to switch to, or the current one again for a reset.
    pub restart: Option<String>,
    pub stop: bool,
}

pub(crate) struct Shared {
    control: Mutex<Control>,
    cycles: broadcast::Sender<String>,
    kind: &'static str,
    modes: Vec<String>,
    mode: Mutex<String>,
    rate: f64,
    /// Top speed of each velocity axis.
    speeds: Vec<f64>,
    /// The wall's size where the page may send wall points (spraying).
    wall_size: Option<[f64; 2]>,
    page: String,
    /// Who may reach the page and the socket.
    guard: Guard,
    limits: ServeLimits,
}

impl Shared {
    pub(crate) fn control(&self) -> MutexGuard<'_, Control> {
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
    Velocity { value: Vec<f64> },
    Point { value: [f64; 2] },
    Mode { name: String },
    Reset,
}

/// What a page's message asks for, once checked ([`check_message`]).
#[derive(Debug, Clone, PartialEq)]
pub enum Request {
    /// One value per velocity axis, each within its top speed.
    Velocity(Vec<f64>),
    /// A point on the wall, within its size.
    Point([f64; 2]),
    /// One of the session's modes.
    Mode(String),
    Reset,
}

/// What a session takes from a page.
pub struct Accepts<'a> {
    /// The top speed of each velocity axis.
    pub speeds: &'a [f64],
    /// The wall's size (spraying), where points may go.
    pub wall_size: Option<[f64; 2]>,
    pub modes: &'a [String],
}

/// Reads and checks a page's message: `Err` is the reply (nothing changes). Velocities are
/// clamped to their axes' top speeds; everything else out of range is refused.
pub fn check_message(text: &str, accepts: &Accepts<'_>) -> Result<Request, String> {
    let message: ClientMessage = serde_json::from_str(text).map_err(|e| format!("bad message: {e}"))?;
    Ok(match message {
        ClientMessage::Velocity { value } => {
            if value.len() != accepts.speeds.len() {
                return Err(format!("velocity: {} values; this scenario takes {}", value.len(), accepts.speeds.len()));
            }
            if !value.iter().all(|v| v.is_finite()) {
                return Err("velocity: values must be finite".into());
            }
            Request::Velocity(value.iter().zip(accepts.speeds).map(|(v, top)| v.clamp(-top, *top)).collect())
        }
        ClientMessage::Point { value } => {
            let Some([w, h]) = accepts.wall_size else {
                return Err("point: this scenario has no wall; send velocities".into());
            };
            if !value.iter().all(|v| v.is_finite()) {
                return Err("point: values must be finite".into());
            }
            if !(0.0..=w).contains(&value[0]) || !(0.0..=h).contains(&value[1]) {
                return Err(format!("point {value:?} is off the wall (0..{w}, 0..{h})"));
            }
            Request::Point(value)
        }
        ClientMessage::Mode { name } => {
            if !accepts.modes.contains(&name) {
                return Err(format!("no mode '{name}'; modes: {}", accepts.modes.join(", ")));
            }
            Request::Mode(name)
        }
        ClientMessage::Reset => Request::Reset,
    })
}

/// Applies a client's message; `Err` is the reply (nothing changed).
fn apply(shared: &Shared, text: &str) -> Result<(), String> {
    let accepts = Accepts { speeds: &shared.speeds, wall_size: shared.wall_size, modes: &shared.modes };
    let request = check_message(text, &accepts)?;
    let mut control = shared.control();
    match request {
        Request::Velocity(value) => control.velocity = value,
        Request::Point(value) => control.point = Some(value),
        Request::Mode(name) => control.restart = Some(name),
        Request::Reset => control.restart = Some(shared.mode()),
    }
    Ok(())
}

/// Paces a run to real time and hands the loop what the person asks for.
pub(crate) struct Pacer<'a> {
    shared: &'a Shared,
    start: Instant,
    dt: f64,
    lateness_us: Vec<f64>,
    stop_at: Option<Instant>,
}

impl<'a> Pacer<'a> {
    /// Waits for cycle `t`'s slot and returns the person's command, or `None` when the run
    /// should end (a mode switch, a reset, the session's end).
    pub(crate) fn next(&mut self, t: usize) -> Option<MutexGuard<'a, Control>> {
        if t == 0 {
            self.start = Instant::now(); // the run's clock starts once its problem is composed
        }
        let due = self.start + Duration::from_secs_f64(t as f64 * self.dt);
        wait_until(due);
        self.lateness_us.push(Instant::now().duration_since(due).as_secs_f64() * 1e6);
        let shared: &'a Shared = self.shared;
        let mut control = shared.control();
        if self.stop_at.is_some_and(|end| Instant::now() >= end) {
            control.stop = true;
        }
        if control.stop || control.restart.is_some() {
            return None;
        }
        Some(control)
    }

    pub(crate) fn dt(&self) -> f64 {
        self.dt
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
    Hello { kind: &'a str, modes: &'a [String], mode: &'a str, rate: f64, speeds: &'a [f64] },
    Reset { mode: &'a str },
    Cycle { mode: &'a str, cycle: &'a CycleView },
    Error { message: &'a str },
}

fn to_json(message: &ServerMessage<'_>) -> String {
    serde_json::to_string(message).expect("server messages serialise")
}

/// A finished run: its view for the recording and its input as CSV text.
pub(crate) struct FinishedRun {
    pub view: RunView,
    pub input_csv: String,
    pub cycle_us: Vec<f64>,
}

/// Runs the session until `--seconds` or Ctrl-C; `ready` gets the bound address once the page
/// is served.
pub fn serve(options: &ServeOptions, ready: &mut dyn FnMut(SocketAddr)) -> Result<SessionSummary> {
    let scenario = load_scenario(&options.scenario)?;
    let modes = scenario.modes();
    let first = match &options.mode {
        Some(mode) if modes.contains(mode) => mode.clone(),
        Some(mode) => bail!("{}: no mode named '{mode}'; modes: {}", options.scenario.display(), modes.join(", ")),
        None => modes.first().cloned().context("the scenario has no modes")?,
    };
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
    let header = scenario.header()?;
    let shared = Arc::new(Shared {
        control: Mutex::new(Control { velocity: vec![0.0; scenario.speeds().len()], ..Control::default() }),
        cycles: broadcast::channel(1024).0,
        kind: scenario.kind(),
        modes,
        mode: Mutex::new(first),
        rate: header.rate,
        speeds: scenario.speeds(),
        wall_size: header.wall.as_ref().map(|w| w.size),
        page: html(&header, PageMode::Live)?,
        guard: Guard::new(address, &options.allow_hosts),
        limits: options.limits.clone(),
    });
    let app = Router::new().route("/", get(page)).route("/ws", get(socket)).with_state(shared.clone());
    let listener = BoundedListener::new(listener, options.limits.clone());
    runtime.spawn(async move { axum::serve(listener, app).await });
    {
        let shared = shared.clone();
        // Ctrl-C or a SIGTERM ends the session the same way: the current run is recorded.
        runtime.spawn(async move {
            let interrupt = async {
                if tokio::signal::ctrl_c().await.is_err() {
                    std::future::pending::<()>().await;
                }
            };
            #[cfg(unix)]
            let terminate = async {
                match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
                    Ok(mut signal) => {
                        signal.recv().await;
                    }
                    Err(_) => std::future::pending::<()>().await,
                }
            };
            #[cfg(not(unix))]
            let terminate = std::future::pending::<()>();
            tokio::select! {
                _ = interrupt => {}
                _ = terminate => {}
            }
            shared.control().stop = true;
        });
    }
    ready(address);
    let stop_at = options.seconds.map(|s| Instant::now() + Duration::from_secs_f64(s));
    // The loop runs here; the server's tasks run on the runtime's worker.
    let summary = run_session(scenario.as_ref(), &shared, header, &options.out, stop_at);
    runtime.shutdown_timeout(Duration::from_millis(200));
    summary
}

fn run_session(
    scenario: &dyn LiveScenario,
    shared: &Shared,
    mut recording: RunFile,
    out: &Path,
    stop_at: Option<Instant>,
) -> Result<SessionSummary> {
    let (mut lateness, mut cycle_us, mut inputs) = (Vec::new(), Vec::new(), Vec::new());
    let run_file = out.join("run.json");
    loop {
        let mode = shared.mode();
        let _ = shared.cycles.send(to_json(&ServerMessage::Reset { mode: &mode }));
        shared.control().velocity.iter_mut().for_each(|v| *v = 0.0);
        let mut pacer =
            Pacer { shared, start: Instant::now(), dt: 1.0 / shared.rate, lateness_us: Vec::new(), stop_at };
        let mut stream = |cycle: &CycleView| {
            // No receiver (no page open) is fine: the loop runs regardless.
            let _ = shared.cycles.send(to_json(&ServerMessage::Cycle { mode: &mode, cycle }));
        };
        let finished = scenario.run(&mode, &mut pacer, &mut stream)?;
        lateness.extend(pacer.lateness_us);
        if let Some(mut run) = finished {
            let k = recording.runs.len();
            let csv = out.join(format!("{k}_{mode}_input.csv"));
            oxotica_core::files::write_atomically(&csv, run.input_csv.as_bytes())
                .with_context(|| format!("cannot write '{}'", csv.display()))?;
            inputs.push(csv);
            cycle_us.extend(run.cycle_us);
            run.view.name = format!("{k}: {}", run.view.name);
            recording.runs.push(run.view);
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
    let stats = |mut v: Vec<f64>| (quantile(&mut v, 0.5), quantile(&mut v, 0.99), quantile(&mut v, 1.0));
    let cycles = cycle_us.len();
    let (median_lateness_us, p99_lateness_us, max_lateness_us) = stats(lateness);
    Ok(SessionSummary {
        runs: recording.runs.len(),
        cycles,
        rate: shared.rate,
        median_lateness_us,
        p99_lateness_us,
        max_lateness_us,
        median_cycle_us: stats(cycle_us).0,
        run_file,
        inputs,
    })
}

/// The run file and its replay page, each written whole or not at all, so a crash mid-write
/// never leaves a broken recording.
fn write_recording(run: &RunFile, path: &Path) -> Result<()> {
    let write = |path: &Path, text: String| -> Result<()> {
        oxotica_core::files::write_atomically(path, text.as_bytes())
            .with_context(|| format!("cannot write '{}'", path.display()))
    };
    write(path, serde_json::to_string(run)?)?;
    write(&path.with_extension("html"), html(run, PageMode::Replay)?)
}

/// A header's value as text (absent, or not text: `None`).
fn header_text(headers: &HeaderMap, name: header::HeaderName) -> Option<&str> {
    headers.get(name).and_then(|v| v.to_str().ok())
}

fn refused(refusal: Refusal) -> Response {
    let status = StatusCode::from_u16(refusal.status).unwrap_or(StatusCode::FORBIDDEN);
    (status, refusal.why).into_response()
}

/// The live page, to a request that names this server; with the session's cookie.
async fn page(State(shared): State<Arc<Shared>>, headers: HeaderMap) -> Response {
    match shared.guard.check_host(header_text(&headers, header::HOST)) {
        Ok(()) => ([(header::SET_COOKIE, shared.guard.cookie())], Html(shared.page.clone())).into_response(),
        Err(refusal) => refused(refusal),
    }
}

/// The socket, to the page this server served ([`Guard::admit`]).
async fn socket(upgrade: WebSocketUpgrade, State(shared): State<Arc<Shared>>, headers: HeaderMap) -> Response {
    let (host, origin) = (header_text(&headers, header::HOST), header_text(&headers, header::ORIGIN));
    match shared.guard.admit(host, origin, header_text(&headers, header::COOKIE)) {
        Ok(slot) => upgrade.max_message_size(MAX_MESSAGE_BYTES).on_upgrade(move |socket| async move {
            client(socket, shared).await;
            drop(slot);
        }),
        Err(refusal) => refused(refusal),
    }
}

/// One page's connection: the hello, then cycles out and the person's messages in, until
/// either side goes away.
async fn client(mut socket: WebSocket, shared: Arc<Shared>) {
    let mut cycles = shared.cycles.subscribe();
    let mut budget = MessageBudget::new(shared.limits.messages_per_second);
    // Pings keep an open page from looking idle (the browser answers them by itself).
    let mut ping = tokio::time::interval(shared.limits.idle / 3);
    ping.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    let mode = shared.mode();
    let hello = ServerMessage::Hello {
        kind: shared.kind,
        modes: &shared.modes,
        mode: &mode,
        rate: shared.rate,
        speeds: &shared.speeds,
    };
    if socket.send(Message::Text(to_json(&hello).into())).await.is_err() {
        return;
    }
    loop {
        tokio::select! {
            incoming = socket.recv() => {
                if !budget.take(Instant::now()) {
                    let message = format!(
                        "more than {} messages a second: closing this connection",
                        shared.limits.messages_per_second
                    );
                    let _ = socket.send(Message::Text(to_json(&ServerMessage::Error { message: &message }).into())).await;
                    return;
                }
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
            _ = ping.tick() => {
                if socket.send(Message::Ping(Vec::new().into())).await.is_err() {
                    return;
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
