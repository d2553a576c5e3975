// Inspectors (docs/live.md): click a memory on the graph for its whole value (a matrix as
// a heat map, a vector as bars, a struct as a table, a number with its history) and its
// history over the last frames; click a codelet for its parameters (bound ones live), its
// run and proc counts, time per run and activation. A number, vector or matrix memory and a
// bound parameter can be edited (POST /api/memory, applied between two cycles).
// Breakpoints (GET/POST /api/breakpoints) are listed, added and removed here too.
"use strict";
window.MG = window.MG || {};
MG.Inspector = class {
  constructor(panel, api, mode) {
    this.panel = panel;
    this.api = api;
    this.mode = mode;
    this.target = null;  // "m:name" / "c:name"
    this.busy = false;
    this.last = 0;
    this.body = panel.querySelector("#inspector-body");
    this.title = panel.querySelector("#inspector-title");
    panel.querySelector("#inspector-close").onclick = () => this.close();
  }
  open(id) {
    this.target = id;
    this.panel.hidden = false;
    this.title.textContent = (id.startsWith("c:") ? "codelet " : "memory ") + id.slice(2);
    this.body.textContent = "loading...";
    this.body.dataset.loaded = "";
    this.last = 0;
    this.refresh(null, true);
  }
  close() { this.target = null; this.panel.hidden = true; }
  /// Called with each frame; asks the server again at most 4 times a second.
  refresh(frame, now = false) {
    if (!this.target) return;
    if (this.mode !== "live") { if (frame) this.showRecorded(frame); return; }
    const t = performance.now();
    if (this.busy || (!now && t - this.last < 250)) return;
    // Inputs being typed in are not replaced under the user's fingers.
    if (!now && this.panel.contains(document.activeElement) && document.activeElement.tagName === "INPUT") return;
    this.busy = true;
    this.last = t;
    const id = this.target;
    const path = id.startsWith("c:") ? "/api/codelet?name=" : "/api/memory?name=";
    this.api(path + encodeURIComponent(id.slice(2)))
      .then((text) => { if (this.target === id) this.render(JSON.parse(text)); })
      .catch((e) => { if (this.target === id) this.body.textContent = e.message; })
      .finally(() => { this.busy = false; });
  }
  // view mode: only what the run folder recorded (the frame's values).
  showRecorded(frame) {
    const name = this.target.slice(2);
    const v = frame.memories ? frame.memories[name] : undefined;
    this.body.innerHTML = "";
    this.body.append(MG.el("p", {}, v === undefined ? "not recorded in this run folder (run with --record " + name + ")" : "recorded value at this step: " + MG.fmt(v)));
    this.body.dataset.loaded = "1";
  }
  render(j) {
    const b = this.body;
    b.innerHTML = "";
    b.dataset.loaded = "1";
    b.dataset.kind = j.kind || "codelet";
    if (this.target.startsWith("c:")) return this.renderCodelet(j);
    b.append(MG.el("p", { class: "meta" }, `${j.type} · ${j.kind}${j.shape && j.shape.length ? " " + j.shape.join(" x ") : ""} · cycle ${j.cycle} · version ${j.version}`));
    if (j.note) b.append(MG.el("p", { class: "meta" }, j.note));
    if (j.kind === "matrix") b.append(MG.heatmap(j.value));
    else if (j.kind === "vector") b.append(MG.bars(j.value));
    else if (j.kind === "scalar" || j.kind === "string") b.append(MG.el("div", { class: "big", "data-value": "" }, MG.fmt(j.value)));
    else if (j.value && typeof j.value === "object") b.append(MG.table(j.value));
    else b.append(MG.el("p", {}, j.value === null ? "(no readable form: the type registers none)" : String(j.value)));
    if (j.history && j.history.values.length) {
      const h = j.history;
      b.append(MG.el("p", { class: "meta" }, `history: last ${h.values.length} of ${h.frames} frames`));
      if (j.kind === "scalar") b.append(MG.lines([h.values], h.cycles));
      else if (j.kind === "vector") b.append(MG.lines(h.values[0].map((_, k) => h.values.map((v) => v[k])), h.cycles));
      else if (j.kind === "matrix") b.append(MG.lines([h.values.map((v) => v.reduce((a, x) => a + Math.abs(x), 0))], h.cycles, "sum of |w|"));
    }
    if (["scalar", "vector", "matrix"].includes(j.kind)) this.editor(j);
  }
  editor(j) {
    const form = MG.el("form", { class: "edit" });
    const index = MG.el("input", { id: "edit-index", size: 6, placeholder: j.kind === "matrix" ? "row,col" : "index" });
    const value = MG.el("input", { id: "edit-value", size: 18, placeholder: j.kind === "scalar" ? "value" : "v0, v1, ... or one number for all" });
    form.append(MG.el("span", {}, "set "));
    if (j.kind !== "scalar") form.append(index, MG.el("span", {}, " "));
    form.append(value, MG.el("button", { id: "edit-apply", type: "submit" }, "Set"));
    form.onsubmit = (ev) => {
      ev.preventDefault();
      const body = { name: j.name };
      const text = value.value.trim();
      const num = (s) => (s === "true" ? true : s === "false" ? false : Number(s));
      if (j.kind === "scalar") body.value = typeof j.value === "boolean" ? text === "true" : num(text);
      else if (index.value.trim()) {
        const k = index.value.split(",").map((s) => Number(s.trim()));
        body.index = j.kind === "matrix" ? k : k[0];
        body.value = num(text);
      } else if (!text.includes(",") && j.kind === "matrix") {
        body.value = j.value.map((row) => row.map(() => num(text)));  // one number: every element
      } else if (!text.includes(",")) {
        body.value = j.value.map(() => num(text));
      } else body.value = text.split(",").map((s) => num(s.trim()));
      this.post(body);
    };
    this.body.append(form);
  }
  post(body) {
    return this.api("/api/memory", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) })
      .then((t) => { const r = JSON.parse(t); MG.say(`set ${r.memory}${r.param ? " (" + r.codelet + "." + r.param + ")" : ""} after cycle ${r.cycle}: ${JSON.stringify(r.old).slice(0, 40)} -> ${JSON.stringify(r.new).slice(0, 40)}`); this.refresh(null, true); })
      .catch((e) => MG.say(e.message));
  }
  renderCodelet(j) {
    const b = this.body;
    const per = j.procs > 0 && j.proc_time_ns > 0 ? j.proc_time_ns / j.procs : null;
    b.append(MG.table({
      type: j.type, groups: (j.groups || []).join(", "), runs: j.runs, procs: j.procs,
      "time per run": per === null ? "(measured from now on)" : MG.fmt(per) + " ns",
      activation: j.activation, threshold: j.threshold, enabled: j.enabled,
    }));
    b.append(MG.el("p", { class: "meta" }, "parameters (as built; bound ones live)"));
    const params = {};
    for (const k in j.params) {
      const p = j.params[k];
      params[k] = p && typeof p === "object" && !Array.isArray(p) && "memory" in p ? `${MG.fmt(p.value)} (memory ${p.memory})` : Array.isArray(p) ? "[" + p.join(", ") + "]" : p;
    }
    b.append(MG.table(params));
    for (const bound of j.bound || []) {
      const form = MG.el("form", { class: "edit" });
      const value = MG.el("input", { size: 12, placeholder: "value", class: "param-value" });
      form.append(MG.el("span", {}, `set ${bound.param} `), value, MG.el("button", { type: "submit" }, "Set"));
      form.onsubmit = (ev) => { ev.preventDefault(); this.post({ codelet: j.name, param: bound.param, value: Number(value.value) }); };
      b.append(form);
    }
  }
};

MG.Breakpoints = class {
  constructor(box, api) {
    this.box = box;
    this.api = api;
    this.list = box.querySelector("#break-list");
    box.querySelector("#break-form").onsubmit = (ev) => {
      ev.preventDefault();
      const input = box.querySelector("#break-expr");
      this.send({ add: input.value }).then((ok) => { if (ok) input.value = ""; });
    };
    this.load();
  }
  load() { return this.api("/api/breakpoints").then((t) => this.show(JSON.parse(t).breakpoints)).catch((e) => MG.say(e.message)); }
  send(body) {
    return this.api("/api/breakpoints", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) })
      .then((t) => { this.show(JSON.parse(t).breakpoints); return true; })
      .catch((e) => { MG.say(e.message); return false; });
  }
  show(list) {
    this.list.innerHTML = "";
    for (const b of list) {
      const li = MG.el("li", { "data-id": b.id }, `${b.id}. ${b.expr} (${b.hits} hit${b.hits === 1 ? "" : "s"}) `);
      const x = MG.el("button", { title: "remove" }, "x");
      x.onclick = () => this.send({ remove: b.id });
      li.append(x);
      this.list.append(li);
    }
  }
  /// A frame: says which breakpoint held the mind, refreshes the hit counts when one fired.
  update(frame) {
    const b = frame.breakpoint;
    if (!b || b.hits === this.seen) return;
    this.seen = b.hits;
    MG.say(`breakpoint ${b.id} (${b.expr}) fired at cycle ${b.cycle}`);
    this.load();
  }
};

// --- small DOM and canvas helpers ----------------------------------------------------------
MG.el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
};
MG.say = (text) => { const m = document.getElementById("message"); if (m) m.textContent = text || ""; };
MG.table = (obj) => {
  const t = MG.el("table", { class: "kv" });
  for (const k in obj) {
    const tr = MG.el("tr");
    const v = obj[k];
    tr.append(MG.el("th", {}, k), MG.el("td", {}, v !== null && typeof v === "object" ? JSON.stringify(v) : typeof v === "number" ? MG.fmt(v) : String(v)));
    t.append(tr);
  }
  return t;
};
MG.canvas = (w, h) => { const c = MG.el("canvas", { width: w, height: h }); c.style.width = "100%"; return c; };
/// A matrix as a heat map: blue negative, red positive, scaled to the largest |value|.
MG.heatmap = (rows) => {
  const R = rows.length, C = R ? rows[0].length : 0;
  const cell = Math.max(2, Math.min(24, Math.floor(560 / Math.max(C, 1))));
  const c = MG.canvas(C * cell + 1, R * cell + 24);
  c.className = "heatmap";
  const g = c.getContext("2d");
  let max = 0;
  for (const r of rows) for (const v of r) if (Number.isFinite(v)) max = Math.max(max, Math.abs(v));
  for (let i = 0; i < R; i++)
    for (let k = 0; k < C; k++) {
      const v = rows[i][k], a = max > 0 && Number.isFinite(v) ? Math.abs(v) / max : 0;
      g.fillStyle = v >= 0 ? `rgba(198, 40, 40, ${a})` : `rgba(21, 101, 192, ${a})`;
      g.fillRect(k * cell, i * cell, cell, cell);
    }
  g.fillStyle = "#444"; g.font = "12px sans-serif";
  g.fillText(`${R} x ${C}, |max| ${MG.fmt(max)} (red +, blue -)`, 2, R * cell + 16);
  return c;
};
/// A vector as bars around zero, each labelled with its index and value.
MG.bars = (v) => {
  const n = v.length, W = 560, H = 160, c = MG.canvas(W, H);
  c.className = "bars";
  const g = c.getContext("2d");
  let lo = 0, hi = 0;
  for (const x of v) if (Number.isFinite(x)) { lo = Math.min(lo, x); hi = Math.max(hi, x); }
  if (hi - lo < 1e-12) hi = lo + 1;
  const bw = W / Math.max(n, 1), zero = 10 + hi / (hi - lo) * (H - 40);
  g.font = "11px sans-serif"; g.textAlign = "center";
  v.forEach((x, i) => {
    const y = Number.isFinite(x) ? 10 + (hi - x) / (hi - lo) * (H - 40) : zero;
    g.fillStyle = x >= 0 ? "#c62828" : "#1565c0";
    g.fillRect(i * bw + 1, Math.min(y, zero), Math.max(1, bw - 2), Math.abs(zero - y));
    g.fillStyle = "#333";
    if (n <= 40) { g.fillText(String(i), i * bw + bw / 2, H - 18); g.fillText(MG.fmt(x), i * bw + bw / 2, H - 4); }
  });
  g.strokeStyle = "#999"; g.beginPath(); g.moveTo(0, zero); g.lineTo(W, zero); g.stroke();
  return c;
};
/// Series over the frames' cycles (a memory's history).
MG.lines = (series, cycles, label) => {
  const W = 560, H = 150, c = MG.canvas(W, H);
  c.className = "history";
  const g = c.getContext("2d");
  let lo = Infinity, hi = -Infinity;
  for (const s of series) for (const y of s) if (Number.isFinite(y)) { lo = Math.min(lo, y); hi = Math.max(hi, y); }
  if (!Number.isFinite(lo)) return c;
  if (hi - lo < 1e-12) { hi += 0.5; lo -= 0.5; }
  const x0 = cycles[0], x1 = cycles[cycles.length - 1] === x0 ? x0 + 1 : cycles[cycles.length - 1];
  const L = 56, B = 30, px = (x) => L + (x - x0) / (x1 - x0) * (W - L - 6), py = (y) => 6 + (hi - y) / (hi - lo) * (H - 6 - B);
  g.font = "11px sans-serif"; g.fillStyle = "#555"; g.strokeStyle = "#ddd";
  g.textAlign = "right"; g.textBaseline = "middle";
  for (const t of MG.ticks(lo, hi, 3)) { g.beginPath(); g.moveTo(L, py(t)); g.lineTo(W, py(t)); g.stroke(); g.fillText(MG.fmt(t), L - 4, py(t)); }
  g.textAlign = "center"; g.textBaseline = "top";
  for (const t of MG.ticks(x0, x1, 4)) g.fillText(MG.fmt(t), px(t), H - B + 4);
  g.fillText(label ? "cycle (" + label + ")" : "cycle", L + (W - L) / 2, H - 13);
  const colours = ["#1565c0", "#c62828", "#2e7d32", "#e69f00", "#6a1b9a", "#00838f", "#5d4037", "#ad1457"];
  series.slice(0, 8).forEach((s, k) => {
    g.strokeStyle = colours[k % colours.length]; g.lineWidth = 1.5; g.beginPath();
    s.forEach((y, i) => { if (i === 0) g.moveTo(px(cycles[i]), py(y)); else g.lineTo(px(cycles[i]), py(y)); });
    g.stroke();
  });
  return c;
};
