// The architecture graph (SVG): one column per role (codelets' first group) in the order
// their first codelet runs; codelets numbered in run order, each followed by the memories
// it alone writes; memories written from outside (the world) or by several codelets in a
// first column. Edges carry the codelet's port; dashed: previous-cycle read; dotted:
// broadcast. Values are written on the nodes as frames arrive.
"use strict";
window.MG = window.MG || {};
MG.Graph = class {
  constructor(parent, arch, onSelect) {
    this.arch = arch;
    this.onSelect = onSelect;
    this.nodes = {};   // "c:name" / "m:name" -> {x, y, w, h, value: <text>}
    const NS = "http://www.w3.org/2000/svg";
    const el = (tag, attrs, text) => {
      const e = document.createElementNS(NS, tag);
      for (const k in attrs) e.setAttribute(k, attrs[k]);
      if (text !== undefined) e.textContent = text;
      return e;
    };
    if (arch.layout && arch.layout.nodes) { this.drawLayout(parent, arch, el); return; }
    const colW = 190, boxW = 160, boxH = 34, gap = 14;
    const writerCount = {};
    for (const m of arch.memories) writerCount[m.name] = m.writers.length;
    const columns = [{ role: "world / shared", items: [] }];
    for (const m of arch.memories) if (writerCount[m.name] !== 1) columns[0].items.push("m:" + m.name);
    const byName = {};
    for (const c of arch.codelets) byName[c.name] = c;
    for (const r of arch.roles) {
      const col = { role: r.role || "(no group)", items: [] };
      for (const name of r.codelets) {
        col.items.push("c:" + name);
        for (const o of byName[name].outputs) if (writerCount[o.memory] === 1) col.items.push("m:" + o.memory);
      }
      columns.push(col);
    }
    if (!columns[0].items.length) columns.shift();
    let height = 0;
    const svg = el("svg", {});
    const edgeLayer = el("g", {}), nodeLayer = el("g", {});
    svg.append(edgeLayer, nodeLayer);
    columns.forEach((col, i) => {
      const x = 10 + i * colW;
      nodeLayer.append(el("text", { x, y: 14, "font-weight": "bold" }, col.role));
      let y = 26;
      for (const id of col.items) {
        if (this.nodes[id]) continue;
        const isCodelet = id.startsWith("c:");
        const name = id.slice(2);
        const g = el("g", { "data-node": id, class: "node" });
        g.addEventListener("click", () => { if (this.onSelect) this.onSelect(id); });
        g.append(el("title", {}, isCodelet ? "click: inspect the codelet" : "click: inspect the memory"));
        if (isCodelet) {
          const c = byName[name];
          g.append(el("rect", { x, y, width: boxW, height: boxH, rx: 5, fill: "#e8f1fa", stroke: "#5b8fc7" }));
          g.append(el("text", { x: x + 5, y: y + 13 }, `${c.order + 1}. ${name}`));
        } else {
          const m = arch.memories.find((mm) => mm.name === name);
          g.append(el("rect", { x, y, width: boxW, height: boxH, rx: 16, fill: m && m.container ? "#fff4e0" : "#fff", stroke: "#777" }));
          g.append(el("text", { x: x + 8, y: y + 13 }, `${name} : ${m ? m.type : "?"}`));
        }
        const value = el("text", { x: x + (isCodelet ? 5 : 8), y: y + 27, fill: "#1565c0" }, "");
        g.append(value);
        nodeLayer.append(g);
        this.nodes[id] = { x, y, w: boxW, h: boxH, value };
        y += boxH + gap;
      }
      height = Math.max(height, y);
    });
    for (const e of arch.edges) {
      const a = this.nodes[(e.kind === "write" ? "c:" : "m:") + e.from];
      const b = this.nodes[(e.kind === "write" ? "m:" : "c:") + e.to];
      if (!a || !b) continue;
      const x1 = a.x + a.w, y1 = a.y + a.h / 2;
      const x2 = b.x, y2 = b.y + b.h / 2;
      const sameColumn = Math.abs(a.x - b.x) < 1;
      const d = sameColumn
        ? `M${a.x + a.w / 2},${a.y + a.h} C${a.x + a.w / 2 + 30},${(a.y + b.y) / 2 + a.h / 2} ${b.x + b.w / 2 + 30},${(a.y + b.y) / 2 + a.h / 2} ${b.x + b.w / 2},${b.y}`
        : `M${x1},${y1} C${x1 + 40},${y1} ${x2 - 40},${y2} ${x2},${y2}`;
      const style = e.kind === "previous" ? { "stroke-dasharray": "5,3", stroke: "#d55e00" }
        : e.kind === "broadcast" ? { "stroke-dasharray": "1,3", stroke: "#888" }
        : e.kind === "param" ? { stroke: "#8e24aa" } : { stroke: "#999" };
      edgeLayer.append(el("path", Object.assign({ d, fill: "none", "stroke-width": 1 }, style)));
      const lx = sameColumn ? a.x + a.w / 2 + 24 : (x1 + x2) / 2, ly = sameColumn ? (a.y + b.y) / 2 + a.h / 2 : (y1 + y2) / 2;
      edgeLayer.append(el("text", { x: lx, y: ly - 2, fill: "#666", "font-size": 9 }, e.label));
    }
    svg.setAttribute("width", 20 + columns.length * colW);
    svg.setAttribute("height", height + 10);
    parent.innerHTML = "";
    if (arch.error) parent.append(Object.assign(document.createElement("p"), { className: "error", textContent: arch.error }));
    parent.append(svg);
  }
  // `mindgraph graph`'s picture as Graphviz's dot laid it out (arch.layout, from the
  // server): clusters per group, codelets numbered in run order, memories with their only
  // writer, no label over another.
  drawLayout(parent, arch, el) {
    const L = arch.layout, pad = 6;
    const svg = el("svg", { viewBox: `${-pad} ${-pad} ${L.width + 2 * pad} ${L.height + 2 * pad}`, width: L.width + 2 * pad, height: L.height + 2 * pad, class: "laid-out" });
    const defs = el("defs", {});
    for (const [id, colour] of [["arrow", "#555"], ["arrow-prev", "#d55e00"], ["arrow-param", "#8e24aa"]]) {
      const m = el("marker", { id, viewBox: "0 0 10 10", refX: 9, refY: 5, markerWidth: 6, markerHeight: 6, orient: "auto-start-reverse" });
      m.append(el("path", { d: "M0,0 L10,5 L0,10 z", fill: colour }));
      defs.append(m);
    }
    svg.append(defs);
    const clusterLayer = el("g", {}), edgeLayer = el("g", {}), nodeLayer = el("g", {}), labelLayer = el("g", {});
    svg.append(clusterLayer, edgeLayer, nodeLayer, labelLayer);
    for (const c of L.clusters || []) {
      clusterLayer.append(el("rect", { x: c.x, y: c.y, width: c.w, height: c.h, rx: 8, fill: "#f4f8fc", stroke: "#9db7d5" }));
      clusterLayer.append(el("text", { x: c.x + 6, y: c.y + 12, "font-weight": "bold", fill: "#46627f" }, c.label));
    }
    const kindOf = {};
    for (const e of arch.edges) {
      const from = (e.kind === "write" ? "c:" : "m:") + e.from, to = (e.kind === "write" ? "m:" : "c:") + e.to;
      kindOf[from + ">" + to] = e.kind;
    }
    for (const e of L.edges) {
      const kind = kindOf[e.from + ">" + e.to] || "read";
      const style = kind === "previous" ? { "stroke-dasharray": "5,3", stroke: "#d55e00", "marker-end": "url(#arrow-prev)" }
        : kind === "broadcast" ? { "stroke-dasharray": "1,3", stroke: "#888", "marker-end": "url(#arrow)" }
        : kind === "param" ? { stroke: "#8e24aa", "stroke-width": 1.6, "marker-end": "url(#arrow-param)" }
        : { stroke: "#777", "marker-end": "url(#arrow)" };
      edgeLayer.append(el("path", Object.assign({ d: e.path, fill: "none", "stroke-width": 1, "data-edge": e.from + ">" + e.to, "data-kind": kind }, style)));
      if (e.label && e.lx !== undefined)
        labelLayer.append(el("text", { x: e.lx, y: e.ly + 3, "text-anchor": "middle", fill: kind === "previous" ? "#d55e00" : kind === "param" ? "#8e24aa" : "#666", "font-size": 8, class: "edge-label" }, e.label));
    }
    const byName = {};
    for (const c of arch.codelets) byName[c.name] = c;
    const memByName = {};
    for (const m of arch.memories) memByName[m.name] = m;
    for (const id in L.nodes) {
      const n = L.nodes[id], isCodelet = id.startsWith("c:"), name = id.slice(2);
      const g = el("g", { "data-node": id, class: "node" });
      g.addEventListener("click", () => { if (this.onSelect) this.onSelect(id); });
      const m = memByName[name];
      g.append(el("title", {}, isCodelet ? `${byName[name] ? byName[name].type : ""} (click: inspect)` : `${m ? m.type : ""} (click: inspect)`));
      if (isCodelet) g.append(el("rect", { x: n.x, y: n.y, width: n.w, height: n.h, rx: 5, fill: "#e8f1fa", stroke: "#5b8fc7" }));
      else g.append(el("ellipse", { cx: n.x + n.w / 2, cy: n.y + n.h / 2, rx: n.w / 2, ry: n.h / 2, fill: m && m.container ? "#fff4e0" : "#fff", stroke: "#777" }));
      // Three lines, as dot sized the node: the name, the type, the live value.
      const head = isCodelet && byName[name] ? `${byName[name].order + 1}. ${name}` : name;
      const cx = n.x + n.w / 2, cy = n.y + n.h / 2;
      g.append(el("text", { x: cx, y: cy - 8, "text-anchor": "middle" }, head));
      g.append(el("text", { x: cx, y: cy + 3, "text-anchor": "middle", fill: "#777", "font-size": 9 }, isCodelet ? (byName[name] ? byName[name].type : "") : (m ? m.type : "?")));
      const value = el("text", { x: cx, y: cy + 15, "text-anchor": "middle", fill: "#1565c0" }, "");
      g.append(value);
      nodeLayer.append(g);
      this.nodes[id] = { x: n.x, y: n.y, w: n.w, h: n.h, value };
    }
    parent.innerHTML = "";
    parent.append(svg);
    // Fit the panel's width, down to 80% (below that the panel scrolls inside itself).
    const fit = () => {
      const k = Math.max(0.8, Math.min(1, (parent.clientWidth - 4) / (L.width + 2 * pad)));
      svg.setAttribute("width", (L.width + 2 * pad) * k);
      svg.setAttribute("height", (L.height + 2 * pad) * k);
    };
    fit();
    window.addEventListener("resize", fit);
  }
  update(frame) {
    if (frame.memories)
      for (const name in frame.memories) {
        const n = this.nodes["m:" + name];
        if (!n) continue;
        const v = frame.memories[name];
        n.value.textContent = Array.isArray(v)
          ? "[" + v.slice(0, 4).map(MG.fmt).join(", ") + (v.length > 4 ? ", ..." : "") + "]"
          : MG.fmt(v);
      }
    if (frame.codelets)
      for (const c of frame.codelets) {
        const n = this.nodes["c:" + c.name];
        // Activation against threshold: proc() runs when activation >= threshold (the grid's
        // codelets keep CST's default 0 >= 0, so they run every cycle).
        if (n) n.value.textContent = `runs ${c.runs} · act ${MG.fmt(c.activation)}/${MG.fmt(c.threshold === undefined ? 0 : c.threshold)}`;
      }
    if (frame.world) {
      const n = this.nodes["m:" + (this.arch.bindings && this.arch.bindings.world || "world")];
      if (n) n.value.textContent = `(${frame.world.x}, ${frame.world.y}) E ${MG.fmt(frame.world.energy)}`;
    }
  }
};
