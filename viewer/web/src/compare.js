// Every run's paint side by side (the paper's Fig. 6, as the replay goes): one small picture
// per run of a spraying file, each painted up to the same time as the 3-D view, with its
// coverage and overlap so far.
import { PaintGrid } from "./paint.js";

export class ComparePanel {
  constructor(run, container) {
    this.run = run;
    this.element = document.createElement("div");
    this.element.id = "compare";
    this.element.hidden = true;
    this.panels = run.runs.map((r) => {
      const grid = new PaintGrid(run.wall);
      const figure = document.createElement("figure");
      const caption = document.createElement("figcaption");
      figure.append(grid.canvas, caption);
      this.element.append(figure);
      return { grid, caption, name: r.name };
    });
    container.append(this.element);
  }

  set visible(on) {
    this.element.hidden = !on;
  }

  get visible() {
    return !this.element.hidden;
  }

  /// Each run painted up to `count` cycles (or its end).
  show(count) {
    if (!this.visible) return;
    this.run.runs.forEach((r, i) => {
      const { grid, caption, name } = this.panels[i];
      grid.paintUpTo(r.cycles, Math.min(count, r.cycles.length));
      const now = grid.coverage();
      caption.textContent = `${name}: coverage ${(100 * now.coverage).toFixed(1)} %, overlap ${(100 * now.overlap).toFixed(1)} %`;
    });
  }

  /// Coverage and overlap of every run's picture as shown.
  coverages() {
    return this.panels.map((p) => p.grid.coverage());
  }
}
