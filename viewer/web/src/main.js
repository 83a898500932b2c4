// The oxotica viewer page. The page carries its run file in <script id="oxotica-run"> and its
// mode in <body data-mode>: `replay` (a timeline over the recorded runs) or `live` (a
// WebSocket to `oxotica serve`, the person's input from the keyboard, a gamepad or the wall).
// `window.oxotica` exposes the state the browser tests read (frame times, cycle, paint).
import { Stage } from "./stage.js";
import { LiveSession } from "./live.js";
import { ComparePanel } from "./compare.js";

const run = JSON.parse(document.getElementById("oxotica-run").textContent);
const mode = document.body.dataset.mode || "replay";
const $ = (id) => document.getElementById(id);

const stage = new Stage(run, $("view"));
// The legend names what this run draws.
const hasPoints = mode === "live" || run.runs.some((r) => r.cycles.some((c) => c.human));
document.querySelector("#legend .points").hidden = !hasPoints;
document.querySelector("#legend .paint").hidden = !run.wall;
$("legend").hidden = !hasPoints && !run.wall;
// Spraying runs side by side, painted to the same time (replays of several runs).
const compare = mode === "replay" && run.wall && run.runs.length > 1 ? new ComparePanel(run, $("view")) : null;
const state = { run: 0, cycle: -1, playing: mode === "replay", speed: 1, clock: 0, frameTimes: [], workTimes: [] };

function cycles() {
  return run.runs[state.run]?.cycles || [];
}

function describe(cycle) {
  const metrics = run.runs[state.run]?.metrics || {};
  const lines = [];
  if (metrics.coverage !== undefined) {
    lines.push(`final coverage ${(100 * metrics.coverage).toFixed(1)} %, overlap ${(100 * metrics.overlap).toFixed(1)} %`);
  }
  if (metrics.completion_time !== undefined) {
    lines.push(`placed ${metrics.placed} in ${metrics.completion_time.toFixed(1)} s, ${metrics.collision_cycles} collision cycles`);
  }
  if (stage.paint && stage.paint.painted.count > 0) {
    const now = stage.paint.coverage();
    lines.push(`now: coverage ${(100 * now.coverage).toFixed(1)} %, overlap ${(100 * now.overlap).toFixed(1)} %`);
  }
  if (cycle) lines.push(`cycle ${cycle.t}: ${cycle.cycle_us.toFixed(0)} us ${cycle.events?.join(", ") || ""}`);
  return lines.join("\n");
}

function show(k) {
  const list = cycles();
  state.cycle = Math.max(-1, Math.min(k, list.length - 1));
  stage.show(list, state.cycle);
  $("timeline").max = String(Math.max(list.length - 1, 0));
  $("timeline").value = String(Math.max(state.cycle, 0));
  $("clock").textContent = `${((state.cycle + 1) / run.rate).toFixed(2)} s / ${(list.length / run.rate).toFixed(2)} s`;
  $("info").textContent = describe(list[state.cycle]);
  compare?.show(state.cycle + 1);
}

function selectRun(index) {
  state.run = index;
  if (mode === "replay") $("run").value = String(index);
  state.clock = 0;
  show(-1);
}

function setUpReplay() {
  const select = $("run");
  run.runs.forEach((r, i) => select.add(new Option(r.name, String(i))));
  select.addEventListener("change", () => selectRun(Number(select.value)));
  $("play").addEventListener("click", () => {
    if (state.cycle >= cycles().length - 1) show(-1);
    state.playing = !state.playing;
    state.clock = state.cycle + 1;
  });
  $("speed").addEventListener("change", () => (state.speed = Number($("speed").value)));
  $("compare-runs").hidden = !compare;
  $("compare-runs").querySelector("input").addEventListener("change", (event) => {
    compare.visible = event.target.checked;
    show(state.cycle);
  });
  $("timeline").addEventListener("input", () => {
    state.playing = false;
    show(Number($("timeline").value));
  });
}

let last = performance.now();
function frame(now) {
  const began = performance.now();
  const elapsed = (now - last) / 1000;
  last = now;
  state.frameTimes.push(elapsed * 1000);
  if (state.frameTimes.length > 600) state.frameTimes.shift();
  if (mode === "replay" && state.playing) {
    state.clock += elapsed * state.speed * run.rate;
    const k = Math.floor(state.clock) - 1;
    if (k !== state.cycle) show(k);
    if (state.cycle >= cycles().length - 1) state.playing = false;
  }
  $("play").textContent = state.playing ? "pause" : "play";
  live?.poll(elapsed);
  stage.render();
  state.workTimes.push(performance.now() - began);
  if (state.workTimes.length > 600) state.workTimes.shift();
  requestAnimationFrame(frame);
}

let live = null;
if (mode === "live") {
  live = new LiveSession(run, stage, {
    status: (text) => ($("status").textContent = text),
    cycle: () => show(cycles().length - 1),
    reset: (name) => {
      run.runs = [{ name, cycles: [] }];
      selectRun(0);
    },
  });
  run.runs = [{ name: "live", cycles: [] }];
  document.body.classList.add("live");
} else {
  setUpReplay();
}
selectRun(0);
requestAnimationFrame(frame);

window.oxotica = {
  state,
  run,
  stage,
  live,
  show,
  selectRun,
  /// The last frames' intervals (`median`, `p95`) and the page's own work in each (`work_*`:
  /// the cycle's update and the render call), ms.
  frameStats() {
    const quantile = (values, q) => {
      const sorted = [...values].sort((a, b) => a - b);
      return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))];
    };
    const [f, w] = [state.frameTimes, state.workTimes];
    return { frames: f.length, median: quantile(f, 0.5), p95: quantile(f, 0.95), work_median: quantile(w, 0.5), work_p95: quantile(w, 0.95) };
  },
  paintCoverage: () => stage.paint?.coverage(),
  compare,
};
