// The paint layer on the wall: the same deposition as the heat maps (experiments'
// spray/deposition.rs): each sprayed point (a, b) adds a Gaussian of standard deviation sigma,
// normalised to one unit, on a grid of `cell`-sized squares, cut at four sigmas. Cells are
// coloured in nominal layers T0: thin below 0.5 T0, covered up to 1.5 T0, overlap beyond.
import * as THREE from "three";

/// The deposition grid of one run and its picture (a canvas, one pixel a cell).
export class PaintGrid {
  constructor(wall) {
    this.wall = wall;
    this.columns = Math.ceil(wall.size[0] / wall.cell);
    this.rows = Math.ceil(wall.size[1] / wall.cell);
    this.thickness = new Float64Array(this.columns * this.rows);
    this.deposits = 0;
    this.canvas = document.createElement("canvas");
    this.canvas.width = this.columns;
    this.canvas.height = this.rows;
    this.context = this.canvas.getContext("2d");
    this.image = this.context.createImageData(this.columns, this.rows);
    this.u = wall.u;
    this.v = wall.v;
    this.painted = { cycles: null, count: 0 };
  }

  /// Wall coordinates (a, b) of a world point.
  toWall(p) {
    const d = [0, 1, 2].map((i) => p[i] - this.wall.origin[i]);
    const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    return [dot(d, this.u), dot(d, this.v)];
  }

  /// The paint after the first `count` cycles: deposits forward from what is painted, or
  /// again from the start when going back; `true` when it changed.
  paintUpTo(cycles, count) {
    if (this.painted.cycles !== cycles || count < this.painted.count) {
      this.clear();
      this.painted = { cycles, count: 0 };
    }
    if (count === this.painted.count) return false;
    for (let i = this.painted.count; i < count; i++) if (cycles[i].reached) this.deposit(cycles[i].reached);
    this.painted.count = count;
    this.draw();
    return true;
  }

  clear() {
    this.thickness.fill(0);
    this.deposits = 0;
  }

  /// Deposits one unit at the world point `p`.
  deposit(p) {
    const [a, b] = this.toWall(p);
    const { cell, sigma } = this.wall;
    const reach = Math.ceil((4 * sigma) / cell);
    const ci = Math.floor(a / cell);
    const ri = Math.floor(b / cell);
    const norm = 1 / (2 * Math.PI * sigma * sigma);
    for (let r = Math.max(ri - reach, 0); r <= Math.min(ri + reach, this.rows - 1); r++) {
      for (let c = Math.max(ci - reach, 0); c <= Math.min(ci + reach, this.columns - 1); c++) {
        const x = (c + 0.5) * cell - a;
        const y = (r + 0.5) * cell - b;
        this.thickness[r * this.columns + c] += norm * Math.exp(-(x * x + y * y) / (2 * sigma * sigma));
      }
    }
    this.deposits++;
  }

  /// Redraws the picture from the thickness grid.
  draw() {
    const data = this.image.data;
    const layer = this.wall.nominal_layer;
    for (let r = 0; r < this.rows; r++) {
      // Canvas rows run top-down; wall rows bottom-up.
      const y = this.rows - 1 - r;
      for (let c = 0; c < this.columns; c++) {
        const t = this.thickness[r * this.columns + c] / layer;
        const k = 4 * (y * this.columns + c);
        let rgba;
        if (t < 0.02) rgba = [0, 0, 0, 0];
        else if (t < 0.5) rgba = [120, 170, 230, Math.round(60 + 300 * t)];
        else if (t <= 1.5) rgba = [40, 150, 70, 230];
        else rgba = [Math.min(255, 150 + 40 * t), 40, 40, 240];
        data.set(rgba, k);
      }
    }
    this.context.putImageData(this.image, 0, 0);
  }

  /// Share of target-area cells covered (>= 0.5 T0) and overlapped (> 1.5 T0).
  coverage() {
    const [min, max] = this.wall.target_area;
    let cells = 0;
    let covered = 0;
    let overlapped = 0;
    for (let r = 0; r < this.rows; r++) {
      for (let c = 0; c < this.columns; c++) {
        const x = (c + 0.5) * this.wall.cell;
        const y = (r + 0.5) * this.wall.cell;
        if (x < min[0] || x > max[0] || y < min[1] || y > max[1]) continue;
        const t = this.thickness[r * this.columns + c] / this.wall.nominal_layer;
        cells++;
        if (t >= 0.5) covered++;
        if (t > 1.5) overlapped++;
      }
    }
    return { coverage: covered / Math.max(cells, 1), overlap: overlapped / Math.max(cells, 1) };
  }
}

/// The paint layer on the wall in the 3-D view: a grid whose picture is the wall's texture.
export class PaintLayer extends PaintGrid {
  constructor(wall, parent) {
    super(wall);
    this.texture = new THREE.CanvasTexture(this.canvas);
    this.texture.magFilter = THREE.NearestFilter;
    this.texture.colorSpace = THREE.SRGBColorSpace;
    const u = new THREE.Vector3(...wall.u);
    const v = new THREE.Vector3(...wall.v);
    this.normal = new THREE.Vector3().crossVectors(u, v);
    const frame = new THREE.Matrix4().makeBasis(u, v, this.normal);
    const origin = new THREE.Vector3(...wall.origin);
    // The wall's frame, a millimetre in front of the wall plane (facing the robot).
    this.group = new THREE.Group();
    this.group.matrixAutoUpdate = false;
    this.group.matrix.copy(frame).setPosition(origin.clone().addScaledVector(this.normal, -0.001));
    parent.add(this.group);

    const [w, h] = wall.size;
    const board = new THREE.Mesh(
      new THREE.PlaneGeometry(w, h),
      new THREE.MeshBasicMaterial({ color: 0xf4f1ea, side: THREE.DoubleSide }),
    );
    board.position.set(w / 2, h / 2, 0.0005);
    this.group.add(board);
    const paint = new THREE.Mesh(
      new THREE.PlaneGeometry(w, h),
      new THREE.MeshBasicMaterial({ map: this.texture, transparent: true, side: THREE.DoubleSide }),
    );
    paint.position.set(w / 2, h / 2, -0.0005);
    paint.name = "paint";
    this.group.add(paint);
    this.board = board;

    const [min, max] = wall.target_area;
    const outline = new THREE.BufferGeometry().setFromPoints(
      [
        [min[0], min[1]],
        [max[0], min[1]],
        [max[0], max[1]],
        [min[0], max[1]],
      ].map(([a, b]) => new THREE.Vector3(a, b, -0.001)),
    );
    this.group.add(new THREE.LineLoop(outline, new THREE.LineBasicMaterial({ color: 0x555555 })));
  }


  draw() {
    super.draw();
    this.texture.needsUpdate = true;
  }
}
