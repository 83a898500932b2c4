// Browser tests of the viewer in headless Chromium: the replay pages `spray --view` and
// `grasp --view` write, and the live page of `oxotica serve` driven with the keyboard.
//
// Needs the release binary (`cargo build --release`; or $OXOTICA_BIN) and Chromium
// (/usr/bin/chromium or $CHROMIUM). With $OXOTICA_SCREENSHOTS set to a folder, the pages'
// screenshots for the README are written there. Measurements (frame times, live cycle
// lateness, run file sizes) are printed as `measured: {...}` lines.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync, spawn } from "node:child_process";
import { createServer } from "node:http";
import { mkdtempSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve } from "node:path";
import pngjs from "pngjs";
import { launch, openPage } from "./browser.mjs";

const root = resolve(import.meta.dirname, "../..");
const bin = process.env.OXOTICA_BIN || join(root, "target/release/oxotica");
const shots = process.env.OXOTICA_SCREENSHOTS;
const work = mkdtempSync(join(tmpdir(), "oxotica-viewer-test-"));
let browser;

function oxotica(...args) {
  return execFileSync(bin, args, { cwd: root, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] });
}

function measured(what) {
  console.log(`measured: ${JSON.stringify(what)}`);
}

/// Share of pixels that differ (any channel by more than 24) between two PNG screenshots.
function difference(a, b) {
  const [x, y] = [pngjs.PNG.sync.read(a), pngjs.PNG.sync.read(b)];
  assert.equal(x.width, y.width);
  let differing = 0;
  for (let i = 0; i < x.data.length; i += 4) {
    if (Math.max(...[0, 1, 2].map((k) => Math.abs(x.data[i + k] - y.data[i + k]))) > 24) differing++;
  }
  return differing / (x.width * x.height);
}

/// A screenshot; with a `name`, also written to $OXOTICA_SCREENSHOTS for the README.
async function screenshot(page, name) {
  const image = await page.screenshot();
  if (shots && name) writeFileSync(join(shots, name), image);
  return image;
}

/// `oxotica serve SCENARIO` on a free loopback port for a minute at most.
function startServer(scenario, out) {
  const server = spawn(bin, ["serve", scenario, "--bind", "127.0.0.1:0", "--seconds", "60", "--out", out], { cwd: root });
  let log = "";
  server.stdout.on("data", (d) => (log += d));
  server.stderr.on("data", (d) => (log += d));
  const exited = new Promise((done) => server.on("exit", done));
  const url = new Promise((done, fail) => {
    const timer = setInterval(() => {
      const m = log.match(/serving (http:\/\/\S+)/);
      if (m) {
        clearInterval(timer);
        done(m[1]);
      }
    }, 50);
    server.on("exit", () => {
      clearInterval(timer);
      fail(new Error(`serve exited: ${log}`));
    });
  });
  return { server, url, log: () => log, exited };
}

before(async () => {
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

test("the spraying replay shows the arm, moves it along the timeline and paints the wall", async () => {
  const out = join(work, "spray");
  oxotica("spray", "--view", "--out", out);
  const run = JSON.parse(readFileSync(join(out, "run.json"), "utf8"));
  const metrics = JSON.parse(readFileSync(join(out, "metrics.json"), "utf8"));
  assert.deepEqual(run.runs.map((r) => r.name), metrics.map((m) => m.mode));
  const cycles = run.runs.reduce((n, r) => n + r.cycles.length, 0);
  measured({ spray_run_file_bytes: statSync(join(out, "run.json")).size, cycles, bytes_per_cycle: statSync(join(out, "run.json")).size / cycles });

  const page = await openPage(browser, `file://${join(out, "run.html")}`);
  await page.waitForFunction(() => window.oxotica?.state.cycle >= 0);
  // Playing at 1x for 4 s: the frame times while it plays.
  await page.waitForTimeout(4000);
  const frames = await page.evaluate(() => window.oxotica.frameStats());
  measured({ replay_frame_ms: frames, viewport: "1200x800", renderer: "SwiftShader (software GL, no GPU)" });
  assert.ok(frames.frames > 10, "frames are drawn");
  // Software GL is fill-bound: the same replay in a smaller window.
  await page.setViewportSize({ width: 640, height: 400 });
  await page.evaluate(() => {
    window.oxotica.selectRun(0);
    window.oxotica.state.playing = true;
    window.oxotica.state.frameTimes.length = 0;
    window.oxotica.state.workTimes.length = 0;
  });
  await page.waitForTimeout(3000);
  measured({ replay_frame_ms: await page.evaluate(() => window.oxotica.frameStats()), viewport: "640x400", renderer: "SwiftShader (software GL, no GPU)" });
  await page.setViewportSize({ width: 1200, height: 800 });

  await page.evaluate(() => {
    window.oxotica.state.playing = false;
    window.oxotica.show(0);
  });
  const start = await screenshot(page);
  await page.evaluate(() => window.oxotica.stage.robot.links.forEach((l) => (l.visible = false)));
  const noArm = await screenshot(page);
  await page.evaluate(() => window.oxotica.stage.robot.links.forEach((l) => (l.visible = true)));
  const armShare = difference(start, noArm);
  assert.ok(armShare > 0.02, `the arm covers ${(100 * armShare).toFixed(2)} % of the view`);

  // Scrubbing: the timeline's input event moves the arm and paints up to that cycle.
  const slider = page.locator("#timeline");
  await slider.fill("300");
  const later = await screenshot(page, "replay_spray.png");
  assert.ok(difference(start, later) > 0.01, "stepping the timeline moves the arm and the paint");
  const at300 = await page.evaluate(() => window.oxotica.paintCoverage());
  await slider.fill("100");
  const at100 = await page.evaluate(() => window.oxotica.paintCoverage());
  assert.ok(at300.coverage > at100.coverage + 0.1, `the paint grows: ${at100.coverage} -> ${at300.coverage}`);

  // The page's own forward kinematics agree with oxotica's: the nozzle's +z axis, placed by
  // the page at a cycle's state, meets the wall where the run file says it sprayed.
  const kinematicsError = await page.evaluate(() => {
    const { run, stage, show } = window.oxotica;
    const wall = run.wall;
    let worst = 0;
    for (const k of [0, 57, 123, 250, 400]) {
      show(k);
      const m = stage.robot.linkMatrix(wall.nozzle_link).elements;
      const [o, z] = [[m[12], m[13], m[14]], [m[8], m[9], m[10]]];
      const n = [wall.u[1] * wall.v[2] - wall.u[2] * wall.v[1], wall.u[2] * wall.v[0] - wall.u[0] * wall.v[2], wall.u[0] * wall.v[1] - wall.u[1] * wall.v[0]];
      const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      const s = dot([0, 1, 2].map((i) => wall.origin[i] - o[i]), n) / dot(z, n);
      const hit = [0, 1, 2].map((i) => o[i] + s * z[i]);
      const reached = run.runs[0].cycles[k].reached;
      worst = Math.max(worst, Math.hypot(...hit.map((v, i) => v - reached[i])));
    }
    return worst;
  });
  assert.ok(kinematicsError < 1e-4, `the page's kinematics are off by ${kinematicsError} m`);

  // Every mode to its end: the page's deposition is the heat maps' (same coverage, overlap).
  for (let r = 0; r < run.runs.length; r++) {
    const end = await page.evaluate((r) => {
      window.oxotica.selectRun(r);
      window.oxotica.show(1e9);
      return window.oxotica.paintCoverage();
    }, r);
    assert.ok(Math.abs(end.coverage - metrics[r].coverage) < 1e-3, `${metrics[r].mode}: coverage ${end.coverage} vs ${metrics[r].coverage}`);
    assert.ok(Math.abs(end.overlap - metrics[r].overlap) < 1e-3, `${metrics[r].mode}: overlap ${end.overlap} vs ${metrics[r].overlap}`);
  }
  await screenshot(page, "replay_spray_end.png");

  // Side by side: every mode's paint at the same time, each ending at its metrics.
  await page.locator("#compare-runs input").check();
  const sideBySide = await page.evaluate(() => {
    window.oxotica.show(1e9);
    return window.oxotica.compare.coverages();
  });
  sideBySide.forEach((c, r) => {
    assert.ok(Math.abs(c.coverage - metrics[r].coverage) < 1e-3 && Math.abs(c.overlap - metrics[r].overlap) < 1e-3, `${metrics[r].mode} side by side: ${JSON.stringify(c)}`);
  });
  await page.evaluate(() => window.oxotica.show(299));
  const midway = await page.evaluate(() => window.oxotica.compare.coverages());
  assert.ok(midway.every((c, r) => c.coverage < sideBySide[r].coverage), "scrubbing back repaints every run");
  await screenshot(page, "replay_spray_compare.png");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the grasping replay moves the objects it carries", async () => {
  const out = join(work, "grasp");
  oxotica("grasp", "--view", "--trials", "1", "--out", out);
  const run = JSON.parse(readFileSync(join(out, "run.json"), "utf8"));
  const cycles = run.runs.reduce((n, r) => n + r.cycles.length, 0);
  measured({ grasp_run_file_bytes: statSync(join(out, "run.json")).size, cycles });
  const firstMove = run.runs[0].cycles.findIndex((c) => c.moved);
  assert.ok(firstMove > 0, "a grasping run moves objects");
  assert.ok(run.runs[0].cycles.some((c) => c.events?.some((e) => e.startsWith("attach"))));

  const page = await openPage(browser, `file://${join(out, "run.html")}`);
  await page.waitForFunction(() => window.oxotica?.state.cycle >= 0);
  const [index] = run.runs[0].cycles[firstMove].moved[0];
  const position = (k) =>
    page.evaluate(
      ([k, index]) => {
        window.oxotica.state.playing = false;
        window.oxotica.show(k);
        const m = window.oxotica.stage.objects[index].matrix.elements;
        return [m[12], m[13], m[14]];
      },
      [k, index],
    );
  const before = await position(firstMove - 1);
  const carried = await position(firstMove + 100);
  assert.ok(Math.hypot(...carried.map((v, i) => v - before[i])) > 0.01, `the held object moves: ${before} -> ${carried}`);
  await screenshot(page, "replay_grasp.png");
  assert.deepEqual(page.problems, []);
  await page.close();
});

test("the live page drives the spraying loop with the keyboard; garbage gets an error", async () => {
  const out = join(work, "serve");
  const { server, url: served, log, exited } = startServer("configs/scenarios/spray.yaml", out);
  try {
    const url = await served;
    const page = await openPage(browser, url);
    await page.waitForFunction(() => window.oxotica.live.received > 10, null, { timeout: 10000 });
    const read = () =>
      page.evaluate(() => {
        const c = window.oxotica.run.runs[0].cycles.at(-1);
        return { human: c.human, x: c.x, paint: window.oxotica.paintCoverage(), cycles: window.oxotica.run.runs[0].cycles.length };
      });
    const before = await read();
    await page.keyboard.down("ArrowRight");
    await page.waitForTimeout(1500);
    await page.keyboard.up("ArrowRight");
    await page.keyboard.down("ArrowUp");
    await page.waitForTimeout(800);
    await page.keyboard.up("ArrowUp");
    await page.waitForTimeout(300);
    const after = await read();
    assert.ok(after.human[1] - before.human[1] > 0.2, `the key moves the person's point along the wall: ${before.human} -> ${after.human}`);
    assert.ok(after.human[2] - before.human[2] > 0.05, `up moves it up: ${before.human} -> ${after.human}`);
    assert.ok(Math.max(...after.x.map((v, i) => Math.abs(v - before.x[i]))) > 0.05, "the streamed joint state changes");
    assert.ok(after.paint.coverage > before.paint.coverage + 0.02, `the wall is sprayed: ${before.paint.coverage} -> ${after.paint.coverage}`);
    await screenshot(page, "live_spray.png");

    // Dragging on the wall puts the person's point where the pointer is.
    const spot = await page.evaluate(() => {
      const { stage } = window.oxotica;
      const wall = window.oxotica.run.wall;
      const world = [0, 1, 2].map((i) => wall.origin[i] + 0.3 * wall.u[i] + 0.6 * wall.v[i]);
      const p = new stage.camera.position.constructor(...world).project(stage.camera);
      const box = stage.renderer.domElement.getBoundingClientRect();
      return { world, x: box.left + ((p.x + 1) / 2) * box.width, y: box.top + ((1 - p.y) / 2) * box.height };
    });
    await page.mouse.move(spot.x, spot.y);
    await page.mouse.down();
    await page.waitForTimeout(300);
    await page.mouse.up();
    const dragged = (await read()).human;
    assert.ok(Math.hypot(...dragged.map((v, i) => v - spot.world[i])) < 0.01, `dragging puts the point there: ${dragged} vs ${spot.world}`);

    // A gamepad's left stick (the Gamepad API, here a stand-in pad pushed down) moves it too.
    await page.evaluate(() => {
      navigator.getGamepads = () => [{ axes: [0, 1, 0, 0], buttons: [], connected: true }];
    });
    await page.waitForTimeout(800);
    await page.evaluate(() => (navigator.getGamepads = () => []));
    await page.waitForTimeout(200);
    const padded = (await read()).human;
    assert.ok(dragged[2] - padded[2] > 0.05, `the stick pushed down moves the point down: ${dragged} -> ${padded}`);

    // Hostile messages: each answered with an error, none changes the session.
    const replies = await page.evaluate(async () => {
      const live = window.oxotica.live;
      const sent = ["garbage{", '{"type":"mode","name":"nope"}', '{"type":"point","value":[1e300,0]}', '{"type":"velocity","value":[1]}', '{"type":"launch"}'];
      for (const text of sent) live.socket.send(text);
      await new Promise((r) => setTimeout(r, 500));
      return { errors: live.errors, open: live.socket.readyState === WebSocket.OPEN };
    });
    assert.equal(replies.errors.length, 5, JSON.stringify(replies.errors));
    assert.ok(replies.open, "the socket stays open");
    const still = await read();
    assert.ok(still.cycles > after.cycles, "the loop goes on");

    // A second page that goes away stops nothing.
    const other = await openPage(browser, url);
    await other.waitForFunction(() => window.oxotica.live.received > 5, null, { timeout: 10000 });
    await other.close();
    const n = (await read()).cycles;
    await page.waitForTimeout(500);
    assert.ok((await read()).cycles > n + 10, "the loop goes on after a client leaves");

    // Switching mode starts a new run of that mode.
    await page.selectOption("#live-mode", "modulation_kernel");
    await page.waitForFunction(() => window.oxotica.run.runs[0].name === "modulation_kernel" && window.oxotica.run.runs[0].cycles.length > 5);
    assert.deepEqual(page.problems, []);
    await page.close();
  } finally {
    server.kill("SIGINT");
  }
  assert.equal(await exited, 0, log());
  const summary = log().match(/(\d+) runs, (\d+) cycles at .* median (\d+) us, p99 (\d+) us, max (\d+) us; cycle work median (\d+) us/);
  assert.ok(summary, log());
  measured({ live_runs: +summary[1], live_cycles: +summary[2], lateness_median_us: +summary[3], lateness_p99_us: +summary[4], lateness_max_us: +summary[5], cycle_work_median_us: +summary[6] });
  // Ctrl-C ended it and the recording is whole: both runs, replayable input.
  const recording = JSON.parse(readFileSync(join(out, "run.json"), "utf8"));
  assert.equal(recording.runs.length, 2);
  const input = readFileSync(join(out, "0_direct_input.csv"), "utf8").trim().split("\n");
  assert.equal(input[0], "a,b");
  assert.equal(input.length - 1, recording.runs[0].cycles.length);
  oxotica("view", join(out, "run.json"), "--out", join(out, "again.html"));

  // The recorded input replays through the experiment (a scenario's `input:`) to the same run.
  const scenario = readFileSync(join(root, "configs/scenarios/spray.yaml"), "utf8")
    .replace("problem: ../problems/spray_tracking.yaml", `problem: ${join(root, "configs/problems/spray_tracking.yaml")}`)
    .replace("input: ../inputs/spray_path.csv", "input: 0_direct_input.csv");
  writeFileSync(join(out, "replay.yaml"), scenario);
  oxotica("spray", join(out, "replay.yaml"), "--view", "--out", join(out, "replayed"));
  const replayed = JSON.parse(readFileSync(join(out, "replayed", "run.json"), "utf8")).runs.find((r) => r.name === "direct");
  const live = recording.runs[0].cycles;
  assert.equal(replayed.cycles.length, live.length);
  const worst = Math.max(...live.map((c, k) => Math.max(...c.x.map((v, i) => Math.abs(v - replayed.cycles[k].x[i])))));
  assert.ok(worst < 1e-4, `the replayed run's states differ from the live run's by ${worst} rad`);
});

test("the live grasping page moves and turns the gripper with the keyboard", async () => {
  const out = join(work, "serve-grasp");
  const { server, url: served, log, exited } = startServer("configs/scenarios/grasp.yaml", out);
  try {
    const page = await openPage(browser, await served);
    await page.waitForFunction(() => window.oxotica.live.received > 10, null, { timeout: 10000 });
    const read = () => page.evaluate(() => window.oxotica.run.runs[0].cycles.at(-1));
    const hold = async (key, ms) => {
      await page.keyboard.down(key);
      await page.waitForTimeout(ms);
      await page.keyboard.up(key);
      await page.waitForTimeout(200);
    };
    const start = await read();
    await hold("ArrowUp", 800);
    const forward = await read();
    assert.ok(forward.reached[0] - start.reached[0] > 0.05, `up moves the gripper away from the robot (+x): ${start.reached} -> ${forward.reached}`);
    await hold("KeyW", 600);
    const raised = await read();
    assert.ok(raised.reached[2] - forward.reached[2] > 0.04, `W raises it: ${forward.reached} -> ${raised.reached}`);
    await hold("KeyA", 800);
    const turned = await read();
    assert.ok(Math.abs(turned.x[6] - raised.x[6]) > 0.1, `A turns the gripper (the last joint): ${raised.x[6]} -> ${turned.x[6]}`);
    await screenshot(page, "live_grasp.png");
    const errors = await page.evaluate(async () => {
      const live = window.oxotica.live;
      live.socket.send('{"type":"point","value":[0.1,0.1]}');
      live.socket.send('{"type":"velocity","value":[0.1,0.1]}');
      await new Promise((r) => setTimeout(r, 300));
      return live.errors;
    });
    assert.deepEqual(errors, ["point: this scenario has no wall; send velocities", "velocity: 2 values; this scenario takes 4"]);
    assert.deepEqual(page.problems, []);
    await page.close();
  } finally {
    server.kill("SIGINT");
  }
  assert.equal(await exited, 0, log());
  const recording = JSON.parse(readFileSync(join(out, "run.json"), "utf8"));
  assert.equal(recording.runs.length, 1);
  const input = readFileSync(join(out, "0_direct_input.csv"), "utf8").trim().split("\n");
  assert.equal(input[0], "vx,vy,vz,yaw");
  assert.equal(input.length - 1, recording.runs[0].cycles.length);
});

test("a foreign page cannot drive the live session, and a foreign name gets no page", async () => {
  const out = join(work, "serve-foreign");
  const { server, url: served, log, exited } = startServer("configs/scenarios/spray.yaml", out);
  // Another site on this machine: a page of its own that tries the session's socket.
  const foreign = createServer((_, res) => {
    res.setHeader("content-type", "text/html");
    res.end("<!doctype html><title>foreign</title>");
  });
  await new Promise((done) => foreign.listen(0, "127.0.0.1", done));
  try {
    const url = new URL(await served);
    // The person has the session open ...
    const own = await openPage(browser, url.href);
    await own.waitForFunction(() => window.oxotica.live.received > 5, null, { timeout: 10000 });
    // ... and opens another site: on another port of 127.0.0.1 (the same site for cookies, so
    // the session's cookie goes along and the Origin check must refuse it) and under a
    // foreign name (no cookie, a foreign Origin).
    const port = foreign.address().port;
    for (const site of [`http://127.0.0.1:${port}/`, `http://evil.example:${port}/`]) {
      const evil = await openPage(browser, site);
      const attempt = await evil.evaluate(
        (ws) =>
          new Promise((done) => {
            const socket = new WebSocket(ws);
            let messages = 0;
            socket.onmessage = () => messages++;
            socket.onopen = () => socket.send('{"type":"velocity","value":[1,1]}');
            setTimeout(() => done({ state: socket.readyState, messages }), 2000);
          }),
        `ws://${url.host}/ws`,
      );
      assert.equal(attempt.messages, 0, `${site} received the session's messages`);
      assert.ok(attempt.state === 3, `${site}'s socket is closed (readyState ${attempt.state})`);
      await evil.close();
    }
    // DNS rebinding: the server's own port under a foreign name gets no page.
    const rebound = await browser.newPage();
    const response = await rebound.goto(`http://evil.example:${url.port}/`);
    assert.equal(response.status(), 403);
    await rebound.close();
    // The person's page is still driving.
    const before = await own.evaluate(() => window.oxotica.live.received);
    await own.waitForFunction((n) => window.oxotica.live.received > n + 10, before, { timeout: 10000 });
    assert.deepEqual(own.problems, []);
    await own.close();
  } finally {
    foreign.close();
    server.kill("SIGINT");
  }
  assert.equal(await exited, 0, log());
});
