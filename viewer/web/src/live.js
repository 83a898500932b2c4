// The live page's side of `oxotica serve`: a WebSocket to /ws, the person's input sent to it,
// the streamed cycles shown as they come.
//
// Server -> page: {type: "hello", kind, modes, mode, rate, speeds}, {type: "cycle", mode,
// cycle}, {type: "reset", mode}, {type: "error", message}.
// Page -> server: {type: "velocity", value: [...]} (one value per axis of `speeds`: for
// spraying [va, vb] along the wall's axes, m/s; for grasping [vx, vy, vz, yaw rate] in world
// axes), {type: "point", value: [a, b]} (spraying: dragging on the wall), {type: "mode", name},
// {type: "reset"}.
import * as THREE from "three";

// Each key adds a unit along an axis of the velocity command.
const KEYS = {
  spray: {
    ArrowLeft: [0, -1], KeyA: [0, -1], ArrowRight: [0, 1], KeyD: [0, 1],
    ArrowUp: [1, 1], KeyW: [1, 1], ArrowDown: [1, -1], KeyS: [1, -1],
  },
  // Arrows: horizontal (up = away from the robot, +x; left = +y); W/S: up and down; A/D: turn.
  grasp: {
    ArrowUp: [0, 1], ArrowDown: [0, -1], ArrowLeft: [1, 1], ArrowRight: [1, -1],
    KeyW: [2, 1], KeyS: [2, -1], KeyA: [3, 1], KeyD: [3, -1],
  },
};
const HELP = {
  spray: "drive: arrow keys / WASD, a gamepad's left stick, or drag on the wall.",
  grasp: "drive: arrows move the gripper over the table, W/S up and down, A/D turn it; a gamepad's left stick, right stick (up/down) and shoulder buttons (turn). Objects attach and release by themselves.",
};
const DEAD_ZONE = 0.15;

export class LiveSession {
  constructor(run, stage, on) {
    this.run = run;
    this.stage = stage;
    this.on = on;
    this.kind = "spray";
    this.speeds = [0.3, 0.3];
    // No velocity goes out before the hello says how many axes the scenario takes.
    this.greeted = false;
    this.pressed = new Set();
    this.sent = "";
    this.sinceSend = 0;
    this.errors = [];
    this.received = 0;
    this.connect();
    this.listen();
  }

  connect() {
    const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`;
    this.socket = new WebSocket(url);
    this.socket.onopen = () => this.on.status("connected");
    this.socket.onclose = () => this.on.status("disconnected (reload to reconnect)");
    this.socket.onmessage = (event) => this.receive(JSON.parse(event.data));
  }

  receive(message) {
    if (message.type === "hello") {
      this.kind = message.kind;
      this.speeds = message.speeds;
      this.greeted = true;
      document.getElementById("live-help").textContent = HELP[this.kind];
      const select = document.getElementById("live-mode");
      select.replaceChildren(...message.modes.map((m) => new Option(m, m)));
      select.value = message.mode;
      this.on.reset(message.mode);
    } else if (message.type === "reset") {
      document.getElementById("live-mode").value = message.mode;
      this.on.reset(message.mode);
    } else if (message.type === "cycle") {
      this.received++;
      this.run.runs[0].cycles.push(message.cycle);
      this.on.cycle();
    } else if (message.type === "error") {
      this.errors.push(message.message);
      this.on.status(`server: ${message.message}`);
    }
  }

  send(message) {
    if (this.socket.readyState === WebSocket.OPEN) this.socket.send(JSON.stringify(message));
  }

  listen() {
    const held = (event, down) => {
      if (!KEYS[this.kind][event.code] || event.target.tagName === "SELECT") return;
      event.preventDefault();
      if (down) this.pressed.add(event.code);
      else this.pressed.delete(event.code);
    };
    window.addEventListener("keydown", (e) => held(e, true));
    window.addEventListener("keyup", (e) => held(e, false));
    window.addEventListener("blur", () => this.pressed.clear());
    document.getElementById("live-mode").addEventListener("change", (e) => this.send({ type: "mode", name: e.target.value }));
    document.getElementById("live-reset").addEventListener("click", () => this.send({ type: "reset" }));

    // Dragging on the wall sets the human's point; elsewhere the drag orbits the camera.
    const canvas = this.stage.renderer.domElement;
    const ray = new THREE.Raycaster();
    const wallPoint = (event) => {
      if (!this.stage.paint) return null;
      const box = canvas.getBoundingClientRect();
      const ndc = new THREE.Vector2(((event.clientX - box.left) / box.width) * 2 - 1, -((event.clientY - box.top) / box.height) * 2 + 1);
      ray.setFromCamera(ndc, this.stage.camera);
      const hit = ray.intersectObject(this.stage.paint.board)[0];
      return hit ? this.stage.paint.toWall(hit.point.toArray()) : null;
    };
    this.dragging = false;
    canvas.addEventListener("pointerdown", (event) => {
      const p = wallPoint(event);
      if (!p) return;
      this.dragging = true;
      this.stage.controls.enabled = false;
      this.send({ type: "point", value: p });
    });
    canvas.addEventListener("pointermove", (event) => {
      const p = this.dragging && wallPoint(event);
      if (p) this.send({ type: "point", value: p });
    });
    window.addEventListener("pointerup", () => {
      this.dragging = false;
      this.stage.controls.enabled = true;
    });
  }

  /// The velocity command from the keys and the first gamepad, each axis at most its speed.
  velocity() {
    const axes = this.speeds.map(() => 0);
    for (const code of this.pressed) {
      const [axis, sign] = KEYS[this.kind][code];
      axes[axis] += sign;
    }
    const pad = (navigator.getGamepads ? [...navigator.getGamepads()] : []).find((p) => p);
    if (pad) {
      const stick = (i) => (Math.abs(pad.axes[i] || 0) > DEAD_ZONE ? pad.axes[i] : 0);
      const pressed = (i) => (pad.buttons[i]?.pressed ? 1 : 0);
      if (this.kind === "spray") {
        axes[0] += stick(0);
        axes[1] -= stick(1);
      } else {
        // The standard mapping: left stick, right stick vertical, shoulder buttons 4 and 5.
        axes[0] -= stick(1);
        axes[1] -= stick(0);
        axes[2] -= stick(3);
        axes[3] += pressed(4) - pressed(5);
      }
    }
    return axes.map((v, i) => Math.max(-1, Math.min(1, v)) * this.speeds[i]);
  }

  /// Called every frame: sends the velocity when it changes (and twice a second regardless).
  poll(elapsed) {
    if (!this.greeted) return;
    const v = this.velocity();
    const text = JSON.stringify(v);
    this.sinceSend += elapsed;
    if (text !== this.sent || this.sinceSend > 0.5) {
      this.send({ type: "velocity", value: v });
      this.sent = text;
      this.sinceSend = 0;
    }
  }
}
