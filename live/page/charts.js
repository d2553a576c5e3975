// Small line charts on canvas: a ring of the last `capacity` points, y range fitted to them,
// with both axes ticked and labelled (x: the cycle, or the episode for per-episode series).
"use strict";
window.MG = window.MG || {};
MG.Chart = class {
  constructor(parent, title, capacity = 600, xLabel = "cycle") {
    this.capacity = capacity;
    this.xLabel = xLabel;
    this.xs = [];
    this.ys = [];
    this.box = document.createElement("div");
    this.box.className = "chart";
    this.box.dataset.series = title;
    this.head = document.createElement("div");
    this.head.className = "title";
    this.name = document.createElement("span");
    this.name.textContent = title;
    this.last = document.createElement("span");
    this.head.append(this.name, this.last);
    this.canvas = document.createElement("canvas");
    this.canvas.width = 600;
    this.canvas.height = 260;
    this.box.append(this.head, this.canvas);
    parent.append(this.box);
    this.dirty = true;
    this.marker = null;  // an x drawn as a vertical line (view: the replayed step)
  }
  push(x, y) {
    if (y === null || y === undefined || Number.isNaN(y)) return;
    if (this.xs.length && x <= this.xs[this.xs.length - 1]) {
      if (x < this.xs[this.xs.length - 1]) { this.xs = []; this.ys = []; }  // went back: new run
      else { this.ys[this.ys.length - 1] = y; this.dirty = true; return; }
    }
    this.xs.push(x);
    this.ys.push(y);
    if (this.xs.length > this.capacity) { this.xs.shift(); this.ys.shift(); }
    this.dirty = true;
  }
  set(xs, ys) { this.xs = xs; this.ys = ys; this.dirty = true; }
  clear() { this.xs = []; this.ys = []; this.dirty = true; }
  setMarker(x) { if (x !== this.marker) { this.marker = x; this.dirty = true; } }
  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    const c = this.canvas.getContext("2d"), w = this.canvas.width, h = this.canvas.height;
    c.clearRect(0, 0, w, h);
    const n = this.ys.length;
    this.last.textContent = n ? MG.fmt(this.ys[n - 1]) : "";
    if (n === 0) return;
    let lo = Infinity, hi = -Infinity;
    for (const y of this.ys) if (Number.isFinite(y)) { lo = Math.min(lo, y); hi = Math.max(hi, y); }
    if (!Number.isFinite(lo)) return;
    if (hi - lo < 1e-12) { hi += 0.5; lo -= 0.5; }
    const x0 = this.xs[0], x1 = this.xs[n - 1] === x0 ? x0 + 1 : this.xs[n - 1];
    // Plot area: left margin for the y labels, bottom margin for the x labels and the name.
    const L = 70, R = 10, T = 8, B = 46;
    const px = (x) => L + (x - x0) / (x1 - x0) * (w - L - R);
    const py = (y) => T + (hi - y) / (hi - lo) * (h - T - B);
    c.font = "18px sans-serif";
    c.strokeStyle = "#e3e3e3"; c.fillStyle = "#555"; c.lineWidth = 1;
    c.textAlign = "right"; c.textBaseline = "middle";
    for (const t of MG.ticks(lo, hi, 4)) {
      const y = py(t);
      c.beginPath(); c.moveTo(L, y); c.lineTo(w - R, y); c.stroke();
      c.fillText(MG.fmt(t), L - 6, y);
    }
    c.textAlign = "center"; c.textBaseline = "top";
    for (const t of MG.ticks(x0, x1, 5)) {
      const x = px(t);
      c.beginPath(); c.moveTo(x, h - B); c.lineTo(x, h - B + 5); c.stroke();
      c.fillText(MG.fmt(t), x, h - B + 7);
    }
    c.fillStyle = "#888"; c.fillText(this.xLabel, L + (w - L - R) / 2, h - 20);
    c.strokeStyle = "#999";
    c.beginPath(); c.moveTo(L, T); c.lineTo(L, h - B); c.lineTo(w - R, h - B); c.stroke();
    if (this.marker !== null && this.marker >= x0 && this.marker <= x1) {
      c.strokeStyle = "#d55e00"; c.beginPath(); c.moveTo(px(this.marker), T); c.lineTo(px(this.marker), h - B); c.stroke();
    }
    c.strokeStyle = "#1565c0"; c.lineWidth = 2; c.beginPath();
    for (let i = 0; i < n; i++) {
      const X = px(this.xs[i]), Y = py(this.ys[i]);
      if (i === 0) c.moveTo(X, Y); else c.lineTo(X, Y);
    }
    c.stroke();
  }
};
/// About `count` round values between lo and hi.
MG.ticks = (lo, hi, count) => {
  const span = hi - lo;
  if (!(span > 0) || !Number.isFinite(span)) return [lo];
  const raw = span / count, mag = Math.pow(10, Math.floor(Math.log10(raw)));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= raw) || 10 * mag;
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  return out;
};
MG.fmt = (v) => {
  if (v === null || v === undefined) return "-";
  if (typeof v === "boolean") return v ? "true" : "false";
  if (!Number.isFinite(v)) return String(v);
  if (Number.isInteger(v) && Math.abs(v) < 1e9) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : v.toFixed(a < 10 ? 3 : 1);
};
