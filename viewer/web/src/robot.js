// The robot of a run file: its links' visual shapes, placed by forward kinematics of the
// state `x` computed here (q_j = multiplier * x[column] + offset; each joint's child frame is
// parent * origin * motion(q_j)), so a cycle carries only the state.
import * as THREE from "three";
import { poseMatrix, shapeMesh } from "./shapes.js";

export class RobotView {
  constructor(robot, parent) {
    this.robot = robot;
    this.base = poseMatrix(robot.base);
    this.origins = robot.joints.map((j) => poseMatrix(j.origin));
    this.axes = robot.joints.map((j) => new THREE.Vector3(...j.axis).normalize());
    this.links = robot.links.map((link) => {
      const group = new THREE.Group();
      group.name = link.name;
      group.matrixAutoUpdate = false;
      for (const visual of link.visuals) {
        const mesh = shapeMesh(visual, 0xf08a24);
        if (mesh) group.add(mesh);
      }
      parent.add(group);
      return group;
    });
    this.world = robot.links.map(() => new THREE.Matrix4());
    this.motion = new THREE.Matrix4();
  }

  /// Places every link for state `x`.
  setState(x) {
    this.world[this.robot.root].copy(this.base);
    this.robot.joints.forEach((joint, i) => {
      const q = joint.column === undefined ? joint.offset : joint.multiplier * x[joint.column] + joint.offset;
      if (joint.kind === "revolute") this.motion.makeRotationAxis(this.axes[i], q);
      else if (joint.kind === "prismatic") {
        const a = this.axes[i];
        this.motion.makeTranslation(a.x * q, a.y * q, a.z * q);
      } else this.motion.identity();
      this.world[joint.child].multiplyMatrices(this.world[joint.parent], this.origins[i]).multiply(this.motion);
    });
    this.links.forEach((group, i) => {
      group.matrix.copy(this.world[i]);
      group.matrixWorldNeedsUpdate = true;
    });
  }

  /// The world matrix of link `i` after the last `setState`.
  linkMatrix(i) {
    return this.world[i];
  }
}
