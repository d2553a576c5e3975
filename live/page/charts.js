// Small line charts on canvas: a ring of the last `capacity` points, y range fitted to them.
"use strict";
window.MG = window.MG || {};
MG.Chart = class {
  constructor(parent, title, capacity = 600) {
    this.capacity = capacity;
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
    this.canvas.height = 220;
    this.box.append(this.head, this.canvas);
    parent.append(this.box);
    this.dirty = true;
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
    const pad = 28;
    c.strokeStyle = "#ccc"; c.beginPath(); c.moveTo(pad, 4); c.lineTo(pad, h - 14); c.lineTo(w, h - 14); c.stroke();
    c.fillStyle = "#666"; c.font = "18px sans-serif";
    c.fillText(MG.fmt(hi), 2, 18); c.fillText(MG.fmt(lo), 2, h - 18);
    c.strokeStyle = "#1565c0"; c.lineWidth = 2; c.beginPath();
    for (let i = 0; i < n; i++) {
      const px = pad + (this.xs[i] - x0) / (x1 - x0) * (w - pad - 2);
      const py = 4 + (hi - this.ys[i]) / (hi - lo) * (h - 22);
      if (i === 0) c.moveTo(px, py); else c.lineTo(px, py);
    }
    c.stroke();
  }
};
MG.fmt = (v) => {
  if (v === null || v === undefined) return "-";
  if (typeof v === "boolean") return v ? "true" : "false";
  if (!Number.isFinite(v)) return String(v);
  if (Number.isInteger(v) && Math.abs(v) < 1e9) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : v.toFixed(a < 10 ? 3 : 1);
};
