// The 3-D stage of a run file: renderer, z-up orbit camera, lights, floor; the robot, the scene
// objects, the wall's paint layer, the human's and the shaped points with their trails, and
// the spray cone. `show(cycles, k)` puts everything where cycle k of a run left it.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { PaintLayer } from "./paint.js";
import { RobotView } from "./robot.js";
import { poseMatrix, shapeMesh } from "./shapes.js";

const TRAIL_CAPACITY = 200000;

class Trail {
  constructor(colour, parent) {
    this.positions = new Float32Array(3 * TRAIL_CAPACITY);
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute("position", new THREE.BufferAttribute(this.positions, 3));
    this.geometry.setDrawRange(0, 0);
    this.line = new THREE.Line(this.geometry, new THREE.LineBasicMaterial({ color: colour }));
    this.line.frustumCulled = false;
    this.marker = new THREE.Mesh(new THREE.SphereGeometry(0.012, 16, 12), new THREE.MeshBasicMaterial({ color: colour }));
    this.marker.visible = false;
    this.length = 0;
    parent.add(this.line, this.marker);
  }

  /// Shows the first `count` points of `points(i)` (the last one as the marker), each moved
  /// by `offset` (off the wall, so the paint does not hide them).
  show(count, points, offset) {
    let n = 0;
    for (let i = 0; i < count && n < TRAIL_CAPACITY; i++) {
      const p = points(i);
      if (!p) continue; // a cycle without this point (a plain solve)
      this.positions[3 * n] = p[0] + offset.x;
      this.positions[3 * n + 1] = p[1] + offset.y;
      this.positions[3 * n + 2] = p[2] + offset.z;
      n++;
    }
    this.geometry.attributes.position.needsUpdate = true;
    this.geometry.setDrawRange(0, n);
    this.marker.visible = n > 0;
    if (n > 0) this.marker.position.fromArray(this.positions, 3 * (n - 1));
  }
}

export class Stage {
  constructor(run, container) {
    this.run = run;
    this.renderer = new THREE.WebGLRenderer({ antialias: false });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setSize(container.clientWidth, container.clientHeight);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.camera = new THREE.PerspectiveCamera(45, container.clientWidth / container.clientHeight, 0.01, 100);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(-1, -2, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(3, 15, 0x99a3ad, 0xbfc7cf);
    grid.rotateX(Math.PI / 2);
    this.scene.add(grid);

    this.robot = new RobotView(run.robot, this.scene);
    this.objects = run.scene.map((shape) => {
      // A spraying run's wall plane is drawn by its paint layer.
      if (run.wall && shape.geometry.plane) return null;
      const mesh = shapeMesh(shape, 0x8c96a0);
      if (mesh) this.scene.add(mesh);
      return mesh;
    });
    this.paint = run.wall ? new PaintLayer(run.wall, this.scene) : null;
    this.human = new Trail(0x1f5fd6, this.scene);
    this.target = new Trail(0xe0701b, this.scene);
    if (run.wall) {
      const material = new THREE.MeshBasicMaterial({ color: 0x49a8ff, transparent: true, opacity: 0.18, depthWrite: false });
      this.cone = new THREE.Mesh(new THREE.ConeGeometry(1, 1, 32, 1, true), material);
      this.cone.visible = false;
      this.scene.add(this.cone);
    }
    this.frame(run);
    // Points on the wall are drawn 4 mm in front of it.
    this.trailOffset = this.paint ? this.paint.normal.clone().multiplyScalar(-0.004) : new THREE.Vector3();
    window.addEventListener("resize", () => this.resize(container));
  }

  /// Points the camera at what the run shows: the robot at its first state, the drawn scene
  /// objects and the wall, seen from behind the robot's left shoulder.
  frame(run) {
    const first = run.runs.find((r) => r.cycles.length)?.cycles[0];
    this.robot.setState(first ? first.x : run.robot.state.map(() => 0));
    this.scene.updateMatrixWorld(true);
    const box = new THREE.Box3();
    for (const object of [...this.robot.links, ...this.objects, this.paint?.board]) if (object) box.expandByObject(object);
    if (box.isEmpty()) box.set(new THREE.Vector3(-0.5, -0.5, 0), new THREE.Vector3(0.5, 0.5, 1));
    const centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.3);
    this.controls.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(new THREE.Vector3(-0.55, -0.7, 0.45).normalize(), 1.25 * size);
    this.controls.update();
  }

  resize(container) {
    this.camera.aspect = container.clientWidth / container.clientHeight;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(container.clientWidth, container.clientHeight);
  }

  /// Everything as cycle `k` of `cycles` left it (k = -1: the start).
  show(cycles, k) {
    const count = k + 1;
    if (count > 0) this.robot.setState(cycles[k].x);
    this.human.show(count, (i) => cycles[i].human, this.trailOffset);
    this.target.show(count, (i) => cycles[i].target, this.trailOffset);
    this.placeObjects(cycles, count);
    if (this.paint) {
      this.paint.paintUpTo(cycles, count);
      this.placeCone(count > 0 ? cycles[k] : null);
    }
  }

  placeObjects(cycles, count) {
    this.run.scene.forEach((shape, i) => this.objects[i]?.matrix.copy(poseMatrix(shape.pose)));
    for (let i = 0; i < count; i++) {
      for (const [index, pose] of cycles[i].moved || []) this.objects[index]?.matrix.copy(poseMatrix(pose));
    }
  }

  /// The spray cone from the nozzle's origin to where its axis meets the wall.
  placeCone(cycle) {
    if (!cycle || !cycle.reached) {
      this.cone.visible = false;
      return;
    }
    const nozzle = new THREE.Vector3().setFromMatrixPosition(this.robot.linkMatrix(this.run.wall.nozzle_link));
    const hit = new THREE.Vector3(...cycle.reached);
    const axis = hit.clone().sub(nozzle);
    const length = axis.length();
    const radius = length * Math.tan(this.run.wall.cone_half_angle);
    // three's cone points along +y with its apex at +length/2.
    this.cone.scale.set(radius, length, radius);
    this.cone.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), axis.normalize());
    this.cone.position.copy(nozzle).lerp(hit, 0.5);
    this.cone.visible = true;
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }
}
