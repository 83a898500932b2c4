// Run-file shapes as three.js meshes. URDF conventions: cylinders and capsules along z (three's
// are along y), boxes by full size, poses as [x, y, z, qx, qy, qz, qw].
import * as THREE from "three";

export function poseMatrix(p) {
  return new THREE.Matrix4().compose(
    new THREE.Vector3(p[0], p[1], p[2]),
    new THREE.Quaternion(p[3], p[4], p[5], p[6]),
    new THREE.Vector3(1, 1, 1),
  );
}

function geometryOf(g) {
  const alongZ = (geometry) => geometry.rotateX(Math.PI / 2);
  if (g.box) return new THREE.BoxGeometry(...g.box.size);
  if (g.sphere) return new THREE.SphereGeometry(g.sphere.radius, 24, 16);
  if (g.cylinder) return alongZ(new THREE.CylinderGeometry(g.cylinder.radius, g.cylinder.radius, g.cylinder.length, 32));
  if (g.capsule) return alongZ(new THREE.CapsuleGeometry(g.capsule.radius, g.capsule.length, 8, 24));
  if (g.plane) {
    const plane = new THREE.PlaneGeometry(2, 2);
    const normal = new THREE.Vector3(...g.plane.normal).normalize();
    plane.applyQuaternion(new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 0, 1), normal));
    return plane;
  }
  if (g.mesh) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute("position", new THREE.Float32BufferAttribute(g.mesh.vertices, 3));
    geometry.setIndex(g.mesh.triangles);
    geometry.computeVertexNormals();
    return geometry;
  }
  return null;
}

/// A mesh for a run file's shape view (`null` for a geometry this viewer does not know).
export function shapeMesh(shape, fallbackColour) {
  const geometry = geometryOf(shape.geometry);
  if (!geometry) return null;
  const rgba = shape.rgba;
  const plane = !!shape.geometry.plane;
  const colour = rgba ? new THREE.Color(rgba[0], rgba[1], rgba[2]) : new THREE.Color(fallbackColour);
  // Lambert shading: a fraction of the standard material's cost per pixel, which is what
  // counts under software WebGL; planes unlit and faint.
  const material = plane
    ? new THREE.MeshBasicMaterial({ color: colour, opacity: 0.12, transparent: true, side: THREE.DoubleSide, depthWrite: false })
    : new THREE.MeshLambertMaterial({ color: colour, opacity: rgba ? rgba[3] : 1, transparent: !!rgba && rgba[3] < 1 });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.name = shape.name || "";
  mesh.matrixAutoUpdate = false;
  mesh.matrix.copy(poseMatrix(shape.pose));
  return mesh;
}
