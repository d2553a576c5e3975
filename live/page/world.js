// The grid world: stations (closed ones greyed and struck through), the visit heat map, the
// agent's trail and the agent. y grows upwards (action Up is y+1), as in docs/model.md.
"use strict";
window.MG = window.MG || {};
MG.World = class {
  constructor(canvas, world) {
    this.canvas = canvas;
    this.world = world;            // /api/architecture's world (null: no grid)
    this.trail = [];
    this.localVisits = null;       // counted from frames when the run sends none (test)
    this.visits = null;
    this.agent = null;
    this.open = [];
    this.episodeKey = null;
    if (world) this.localVisits = new Array(world.width * world.height).fill(0);
  }
  update(frame) {
    if (!this.world || !frame.world) return;
    const w = frame.world;
    const key = frame.phase + ":" + frame.episode;
    // A new episode starts a new trail when the frames follow every cycle (paused or slowed
    // down); at full speed the frames are samples and the trail spans episodes.
    const following = frame.paused || frame.speed > 0 || frame.mode === "view";
    if (key !== this.episodeKey && following && !this.fixedTrail) this.trail = [];
    this.episodeKey = key;
    if (!this.agent || this.agent.x !== w.x || this.agent.y !== w.y || this.agent.step !== w.step) {
      // Frames that do not follow each other (sampled at full speed, another episode, a
      // jump of the replay) break the trail: no line across the steps that were not seen.
      // (A replay sets its trail itself: setTrail.)
      const consecutive = this.agent && key === this.agentKey && w.step === this.agent.step + 1;
      if (!this.fixedTrail) {
        if (!consecutive && this.trail.length) this.trail.push(null);
        this.trail.push([w.x, w.y]);
        while (this.trail.length > 300 || this.trail[0] === null) this.trail.shift();
      }
      if (!frame.visits) this.localVisits[w.x * this.world.height + w.y]++;
    }
    this.agent = { x: w.x, y: w.y, step: w.step, energy: w.energy, dead: w.dead };
    this.agentKey = key;
    this.open = w.open || [];
    this.visits = frame.visits || this.localVisits;
    this.canvas.dataset.agent = w.x + "," + w.y;
    this.dirty = true;
  }
  setVisits(v) { this.visits = v; this.dirty = true; }
  /// The trail as given (view: the replayed episode up to its step).
  setTrail(points) { this.fixedTrail = true; this.trail = points.slice(-300); this.dirty = true; }
  draw(showHeat, showTrail) {
    const g = this.world, c = this.canvas.getContext("2d");
    c.clearRect(0, 0, this.canvas.width, this.canvas.height);
    if (!g) { c.fillText("no grid world", 10, 20); return; }
    const s = Math.floor(Math.min(this.canvas.width / g.width, this.canvas.height / g.height));
    const X = (x) => x * s, Y = (y) => (g.height - 1 - y) * s;
    c.strokeStyle = "#eee";
    for (let x = 0; x <= g.width; x++) { c.beginPath(); c.moveTo(x * s, 0); c.lineTo(x * s, g.height * s); c.stroke(); }
    for (let y = 0; y <= g.height; y++) { c.beginPath(); c.moveTo(0, y * s); c.lineTo(g.width * s, y * s); c.stroke(); }
    if (showHeat && this.visits) {
      let max = 0;
      for (const v of this.visits) max = Math.max(max, v);
      if (max > 0)
        for (let x = 0; x < g.width; x++)
          for (let y = 0; y < g.height; y++) {
            const v = this.visits[x * g.height + y];
            if (!v) continue;
            c.fillStyle = `rgba(33, 102, 172, ${0.05 + 0.75 * Math.sqrt(v / max)})`;
            c.fillRect(X(x), Y(y), s, s);
          }
    }
    g.stations.forEach((st, i) => {
      const open = this.open.length ? this.open[i] : true;
      c.fillStyle = open ? "rgba(67, 160, 71, 0.45)" : "rgba(120, 120, 120, 0.55)";
      const x = X(st.x0), y = Y(st.y0 + st.height - 1);
      c.fillRect(x, y, st.width * s, st.height * s);
      c.strokeStyle = open ? "#2e7d32" : "#424242";
      c.lineWidth = 2; c.strokeRect(x, y, st.width * s, st.height * s); c.lineWidth = 1;
      if (!open) { c.beginPath(); c.moveTo(x, y); c.lineTo(x + st.width * s, y + st.height * s); c.stroke(); }
      c.fillStyle = "#111"; c.font = "bold 12px sans-serif";
      c.fillText(st.name + (open ? "" : " closed"), x + 2, y + 13);
    });
    if (showTrail && this.trail.length > 1) {
      c.strokeStyle = "rgba(213, 94, 0, 0.7)"; c.fillStyle = "rgba(213, 94, 0, 0.7)"; c.lineWidth = 2; c.beginPath();
      let pen = false;
      for (const p of this.trail) {
        if (p === null) { pen = false; continue; }
        const px = X(p[0]) + s / 2, py = Y(p[1]) + s / 2;
        if (!pen) { c.moveTo(px, py); c.fillRect(px - 1.5, py - 1.5, 3, 3); } else c.lineTo(px, py);
        pen = true;
      }
      c.stroke(); c.lineWidth = 1;
    }
    if (this.agent) {
      c.fillStyle = this.agent.dead ? "#000" : "#d32f2f";
      c.beginPath(); c.arc(X(this.agent.x) + s / 2, Y(this.agent.y) + s / 2, s * 0.38, 0, 2 * Math.PI); c.fill();
    }
  }
};
