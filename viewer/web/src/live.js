// The live page's side of `oxotica serve`: a WebSocket to /ws, the person's input sent to it,
// the streamed cycles shown as they come.
//
// Server -> page: {type: "hello", modes, mode, rate, speed}, {type: "cycle", mode, cycle},
// {type: "reset", mode}, {type: "error", message}.
// Page -> server: {type: "velocity", value: [va, vb]} (keys, gamepad: m/s along the wall's
// axes), {type: "point", value: [a, b]} (dragging on the wall), {type: "mode", name},
// {type: "reset"}.
import * as THREE from "three";

const KEYS = {
  ArrowLeft: [-1, 0],
  KeyA: [-1, 0],
  ArrowRight: [1, 0],
  KeyD: [1, 0],
  ArrowUp: [0, 1],
  KeyW: [0, 1],
  ArrowDown: [0, -1],
  KeyS: [0, -1],
};
const DEAD_ZONE = 0.15;

export class LiveSession {
  constructor(run, stage, on) {
    this.run = run;
    this.stage = stage;
    this.on = on;
    this.speed = 0.3;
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
      this.speed = message.speed;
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
      if (!KEYS[event.code] || event.target.tagName === "SELECT") return;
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

  /// The velocity from the keys and the first gamepad's left stick, m/s.
  velocity() {
    let [a, b] = [0, 0];
    for (const code of this.pressed) {
      a += KEYS[code][0];
      b += KEYS[code][1];
    }
    for (const pad of navigator.getGamepads ? navigator.getGamepads() : []) {
      if (!pad) continue;
      const [x, y] = [pad.axes[0] || 0, pad.axes[1] || 0];
      if (Math.hypot(x, y) > DEAD_ZONE) {
        a += x;
        b -= y;
      }
      break;
    }
    const norm = Math.hypot(a, b);
    return norm > 1 ? [(a / norm) * this.speed, (b / norm) * this.speed] : [a * this.speed, b * this.speed];
  }

  /// Called every frame: sends the velocity when it changes (and twice a second regardless).
  poll(elapsed) {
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
