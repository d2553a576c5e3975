// The arena world (docs/arena.md): walls, obstacles (rectangles and circles), the resource
// patches by kind (paler as they deplete), the robot with its heading and its proximity
// rays, and its trail. The picture is /api/architecture's world.picture (sent once); a
// frame's world carries x, y, heading, rays (free distances) and fill (each patch's amount
// over its capacity). y grows upwards, as in the arena's coordinates.
"use strict";
window.MG = window.MG || {};
MG.ARENA_KINDS = { food: "#e69f00", water: "#0072b2" };
MG.ARENA_OTHER = ["#009e73", "#cc79a7", "#56b4e9", "#f0e442", "#d55e00"];
MG.Arena = class {
  constructor(canvas, world) {
    this.canvas = canvas;
    this.world = world;                 // /api/architecture's world (its picture)
    this.picture = world.picture;
    this.trail = [];
    this.localVisits = [];              // the grid's heat map has no arena counterpart
    this.robot = null;
    this.episodeKey = null;
    const kinds = this.picture.kinds || [];
    this.colours = {};
    let other = 0;
    for (const k of kinds) this.colours[k] = MG.ARENA_KINDS[k] || MG.ARENA_OTHER[other++ % MG.ARENA_OTHER.length];
    canvas.dataset.world = "arena";
  }
  colour(kind) { return this.colours[kind] || "#009e73"; }
  update(frame) {
    const w = frame.world;
    if (!w || !Number.isFinite(w.x)) return;  // a frame without the pose (an older run folder)
    const key = frame.phase + ":" + frame.episode;
    const following = frame.paused || frame.speed > 0 || frame.mode === "view";
    if (key !== this.episodeKey && following && !this.fixedTrail) this.trail = [];
    this.episodeKey = key;
    if (!this.fixedTrail && (!this.robot || this.robot.x !== w.x || this.robot.y !== w.y || this.robot.step !== w.step)) {
      // Frames far apart break the trail. A few steps apart (slowed down beyond the frame
      // rate) stay joined: the robot moves at most a few wheel steps between them.
      const gap = this.robot && key === this.robotKey ? w.step - this.robot.step : 0;
      const consecutive = gap >= 1 && gap <= 5;
      if (!consecutive && this.trail.length) this.trail.push(null);
      this.trail.push([w.x, w.y]);
      while (this.trail.length > 600 || this.trail[0] === null) this.trail.shift();
    }
    this.robot = { x: w.x, y: w.y, heading: w.heading, rays: w.rays || [], fill: w.fill || [],
                   step: w.step, dead: w.dead };
    this.robotKey = key;
    this.canvas.dataset.robot = [w.x, w.y, w.heading].map((v) => Number(v).toFixed(4)).join(",");
    this.dirty = true;
  }
  setVisits() {}
  /// The trail as given (view: the replayed episode up to its step).
  setTrail(points) { this.fixedTrail = true; this.trail = points.slice(-2000); this.dirty = true; }
  draw(_showHeat, showTrail) {
    const p = this.picture, c = this.canvas.getContext("2d");
    const W = this.canvas.width, H = this.canvas.height, pad = 6;
    const s = Math.min((W - 2 * pad) / p.width, (H - 2 * pad) / p.height);
    const X = (x) => pad + x * s, Y = (y) => pad + (p.height - y) * s;
    c.clearRect(0, 0, W, H);
    c.fillStyle = "#fafafa"; c.fillRect(X(0), Y(p.height), p.width * s, p.height * s);
    // Patches: a disc of its kind's colour, paler as it depletes; its name.
    p.patches.forEach((r, i) => {
      const fill = this.robot && this.robot.fill.length > i ? this.robot.fill[i] : 1;
      c.globalAlpha = 0.12 + 0.6 * Math.max(0, Math.min(1, fill));
      c.fillStyle = this.colour(r.kind);
      c.beginPath(); c.arc(X(r.at[0]), Y(r.at[1]), r.radius * s, 0, 2 * Math.PI); c.fill();
      c.globalAlpha = 1; c.strokeStyle = this.colour(r.kind); c.lineWidth = 1.5; c.stroke(); c.lineWidth = 1;
      c.fillStyle = "#222"; c.font = "11px sans-serif";
      c.fillText(r.name + (r.capacity !== null && r.capacity !== undefined ? ` ${Math.round(100 * fill)}%` : ""),
                 X(r.at[0]) - r.radius * s, Y(r.at[1]) - r.radius * s - 3);
    });
    // Obstacles.
    c.fillStyle = "#757575";
    for (const o of p.obstacles) {
      c.beginPath();
      if (o.shape === "circle") c.arc(X(o.center[0]), Y(o.center[1]), o.radius * s, 0, 2 * Math.PI);
      else c.rect(X(o.min[0]), Y(o.max[1]), (o.max[0] - o.min[0]) * s, (o.max[1] - o.min[1]) * s);
      c.fill();
    }
    // Walls.
    c.strokeStyle = "#111"; c.lineWidth = 3; c.strokeRect(X(0), Y(p.height), p.width * s, p.height * s); c.lineWidth = 1;
    if (showTrail && this.trail.length > 1) {
      c.strokeStyle = c.fillStyle = "rgba(213, 94, 0, 0.7)"; c.lineWidth = 2; c.beginPath();
      let pen = false;
      for (const q of this.trail) {
        if (q === null) { pen = false; continue; }
        if (!pen) { c.moveTo(X(q[0]), Y(q[1])); c.fillRect(X(q[0]) - 1.5, Y(q[1]) - 1.5, 3, 3); } else c.lineTo(X(q[0]), Y(q[1]));
        pen = true;
      }
      c.stroke(); c.lineWidth = 1;
    }
    const r = this.robot;
    if (!r) return;
    const rx = X(r.x), ry = Y(r.y), h = r.heading || 0;
    // Rays: to the free distance; red where they touch something within range.
    const angles = (p.rays && p.rays.angles) || [];
    angles.forEach((a, i) => {
      const d = r.rays.length > i ? r.rays[i] : p.rays.range;
      const hit = d < p.rays.range - 1e-9;
      const ex = rx + Math.cos(h + a) * d * s, ey = ry - Math.sin(h + a) * d * s;
      c.strokeStyle = hit ? "rgba(211, 47, 47, 0.9)" : "rgba(120, 144, 156, 0.6)";
      c.beginPath(); c.moveTo(rx, ry); c.lineTo(ex, ey); c.stroke();
      if (hit) { c.fillStyle = "#d32f2f"; c.fillRect(ex - 2, ey - 2, 4, 4); }
    });
    // The robot: a disc (black once dead) and its heading.
    const rad = Math.max(5, p.robot.radius * s);
    c.fillStyle = r.dead ? "#000" : "#c62828";
    c.beginPath(); c.arc(rx, ry, rad, 0, 2 * Math.PI); c.fill();
    c.strokeStyle = "#fff"; c.lineWidth = 2;
    c.beginPath(); c.moveTo(rx, ry); c.lineTo(rx + Math.cos(h) * rad, ry - Math.sin(h) * rad); c.stroke();
    c.lineWidth = 1;
    this.canvas.dataset.robotPx = Math.round(rx) + "," + Math.round(ry);
  }
};
