// The page: live mode (a running experiment: frames from the WebSocket /api/stream,
// controls by POST /api/control) or view mode (a finished run folder: the page replays its
// test traces itself and draws its training curves). The API is docs/live.md's.
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const params = new URLSearchParams(location.search);
  // The token comes in the URL once; the page keeps it for this tab (and the server set a
  // cookie) so it can leave the address bar.
  let token = params.get("token") || sessionStorage.getItem("mindgraph_token") || "";
  if (params.get("token")) sessionStorage.setItem("mindgraph_token", token);

  const api = async (path, options = {}) => {
    options.headers = Object.assign({ Authorization: "Bearer " + token }, options.headers || {});
    const r = await fetch(path, options);
    const text = await r.text();
    if (!r.ok) {
      let msg = text;
      try { msg = JSON.parse(text).error; } catch (e) { /* not JSON */ }
      throw new Error(`${path}: ${r.status} ${msg}`);
    }
    return text;
  };
  const message = (text) => { $("message").textContent = text || ""; };

  let arch = null, world = null, graph = null, mode = "live", inspector = null, breakpoints = null;
  const charts = {};
  const chartOf = (name, xLabel) => charts[name] || (charts[name] = new MG.Chart($("charts"), name, 600, xLabel || "cycle"));
  let lastEpisodes = -1;

  // --- drawing a frame (both modes) ---------------------------------------------------------
  function series(frame) {
    // energy, drive, reward, epsilon, then every recorded value.
    const out = {};
    const b = (arch && arch.bindings) || {};
    const mem = frame.memories || {};
    if (frame.world) out.energy = frame.world.energy;
    for (const role of ["drive", "reward", "epsilon"]) {
      const name = b[role] || role;
      if (typeof mem[name] === "number") out[role] = mem[name];
    }
    for (const col of (arch && arch.recorded) || []) {
      if (typeof mem[col] === "number") { out[col] = mem[col]; continue; }
      const m = /^(.*)_(\d+)$/.exec(col);
      if (m && Array.isArray(mem[m[1]])) out[col] = mem[m[1]][Number(m[2])];
    }
    return out;
  }
  function show(frame) {
    $("phase").textContent = frame.phase;
    $("episode").textContent = frame.episode;
    $("episodes-planned").textContent = frame.episodes_planned;
    $("step").textContent = frame.step;
    $("cycle").textContent = frame.cycle;
    $("rate").textContent = MG.fmt(Math.round(frame.cycles_per_second || 0));
    const status = frame.done && mode === "live" ? "done" : frame.paused ? "paused" : "running";
    $("status").textContent = status;
    $("status").className = "status " + status;
    if (world) world.update(frame);
    if (graph) graph.update(frame);
    if (inspector) inspector.refresh(frame);
    if (breakpoints) breakpoints.update(frame);
    // The speed menu follows the mind's speed, however it was set (the page, the API).
    if (mode === "live" && document.activeElement !== $("speed") && typeof frame.speed === "number") {
      const v = String(frame.speed);
      if (![...$("speed").options].some((o) => o.value === v)) $("speed").append(new Option(v + " /s", v));
      $("speed").value = v;
    }
    if (mode === "live") {
      const s = series(frame);
      for (const k in s) chartOf(k).push(frame.cycle, s[k]);
    }
    if (frame.last_episode && frame.episodes_ended !== lastEpisodes) {
      lastEpisodes = frame.episodes_ended;
      chartOf("episode reward", "episode").push(frame.episodes_ended, frame.last_episode.reward);
      chartOf("episode steps", "episode").push(frame.episodes_ended, frame.last_episode.steps);
    }
  }
  function draw() {
    if (world) world.draw($("show-heat").checked, $("show-trail").checked);
    for (const k in charts) charts[k].draw();
    requestAnimationFrame(draw);
  }

  // --- live mode ----------------------------------------------------------------------------
  const live = {
    control: async (body) => {
      try {
        await api("/api/control", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
        message("");
      } catch (e) { message(e.message); }
    },
    start() {
      $("pause").onclick = () => live.control({ command: "pause" });
      $("resume").onclick = () => live.control({ command: "resume" });
      $("step-cycle").onclick = () => live.control({ command: "step" });
      $("step-episode").onclick = () => live.control({ command: "step_episode" });
      $("speed").onchange = () => live.control({ command: "speed", cycles_per_second: Number($("speed").value) });
      const connect = () => {
        const ws = new WebSocket(`ws://${location.host}/api/stream?token=${encodeURIComponent(token)}`);
        ws.onmessage = (ev) => show(JSON.parse(ev.data));
        ws.onclose = () => {
          api("/api/state").then((t) => { const f = JSON.parse(t); show(f); if (!f.done) setTimeout(connect, 1000); })
            .catch(() => { $("status").textContent = "disconnected"; $("status").className = "status"; });
        };
      };
      api("/api/state").then((t) => show(JSON.parse(t))).catch((e) => message(e.message));
      connect();
    },
  };

  // --- view mode: replay of a run folder ----------------------------------------------------
  const parseCsv = (text) => {
    const lines = text.trim().split("\n");
    const head = lines.shift().split(",");
    return { head, rows: lines.map((l) => l.split(",").map(Number)) };
  };
  const view = {
    tests: [],        // per test: rows of test_trace.csv
    record: null,     // test_record.csv by "test:step"
    test: 0, index: 0, paused: true, stepsToRun: 0, toEpisodeEnd: false, speed: 50, cycle: 0, timer: null,
    async start(state) {
      const files = state.files || [];
      const get = (f) => files.includes(f) ? api("/api/files/" + f) : Promise.resolve(null);
      const [train, visits, trace, record, worldTrace] = await Promise.all([
        get("train.csv"), get("train_visits.csv"), get("test_trace.csv"), get("test_record.csv"),
        get("test_world.csv")]);
      if (train) {
        const t = parseCsv(train);
        const every = Math.max(1, Math.floor(t.rows.length / 1000));
        for (const col of ["reward", "steps", "epsilon"]) {
          const c = t.head.indexOf(col);
          if (c < 0) continue;
          const xs = [], ys = [];
          for (let i = 0; i < t.rows.length; i += every) { xs.push(t.rows[i][0]); ys.push(t.rows[i][c]); }
          chartOf("training " + col + " per episode", "episode").set(xs, ys);
        }
      }
      if (visits && world && arch.world.stations) {
        const v = parseCsv(visits), arr = new Array(arch.world.width * arch.world.height).fill(0);
        for (const [x, y, n] of v.rows) arr[x * arch.world.height + y] = n;
        view.trainVisits = arr;
      }
      if (record) {
        const r = parseCsv(record);
        view.recordHead = r.head;
        view.record = new Map(r.rows.map((row) => [row[0] + ":" + row[1], row]));
      }
      if (trace) {
        const t = parseCsv(trace);
        // The columns by name: the grid's (x, y, action, energy, drive, reward) or any
        // world's (action, reward, one per need, place).
        const at = (name) => t.head.indexOf(name);
        const needs = (arch.world && arch.world.needs) || [];
        view.cols = { action: at("action"), reward: at("reward"), drive: at("drive"), x: at("x"), y: at("y"),
                      energy: at("energy") >= 0 ? at("energy") : needs.length ? at(needs[0].name) : -1 };
        for (const row of t.rows) (view.tests[row[0]] = view.tests[row[0]] || []).push(row);
      }
      if (worldTrace) {
        // The world's own state per test step (the arena: x, y, heading, rays_i, fill_i).
        const t = parseCsv(worldTrace);
        const pick = (prefix) => t.head.map((h, i) => (h.startsWith(prefix + "_") ? i : -1)).filter((i) => i >= 0);
        view.worldCols = { x: t.head.indexOf("x"), y: t.head.indexOf("y"), heading: t.head.indexOf("heading"),
                           rays: pick("rays"), fill: pick("fill") };
        view.worldRows = new Map(t.rows.map((row) => [row[0] + ":" + row[1], row]));
      }
      const sel = $("replay-test");
      sel.hidden = false;
      view.tests.forEach((rows, i) => { if (rows) sel.append(new Option(`test ${i} (${rows.length} steps)`, i)); });
      sel.onchange = () => view.load(Number(sel.value));
      $("pause").onclick = () => { view.paused = true; view.render(); };
      $("resume").onclick = () => { view.paused = false; view.stepsToRun = 0; view.toEpisodeEnd = false; };
      $("step-cycle").onclick = () => { view.paused = true; view.advance(); view.render(); };
      $("step-episode").onclick = () => { view.paused = false; view.toEpisodeEnd = true; };
      $("speed").onchange = () => { view.speed = Number($("speed").value) || 1000; };
      $("speed").value = "50";
      $("timeline-box").hidden = false;
      $("step-back").onclick = () => { view.paused = true; view.seek(view.index - 1); };
      $("timeline").oninput = () => { view.paused = true; view.seek(Number($("timeline").value)); };
      if (world instanceof MG.Arena && !worldTrace)
        message("this arena run folder has no test_world.csv (written since the arena's live page): the robot is not replayed");
      if (!view.tests.length) { message("this run folder has no test_trace.csv to replay"); show(Object.assign({}, state, { episode: 0, episodes_planned: 0, step: 0, cycle: 0 })); return; }
      view.load(view.tests.findIndex((r) => r));
      view.paused = false;
      setInterval(() => view.tick(), 20);
    },
    load(test) {
      view.test = test; view.index = 0;
      if (world) { world.localVisits.fill(0); world.trail = []; }
      const rows = view.tests[test];
      $("timeline").max = String(rows.length - 1);
      // The episode's series, step by step: the charts show them up to the replayed step.
      const b = arch.bindings || {};
      view.series = { energy: [], drive: [], reward: [], epsilon: [] };
      view.steps = rows.map((r) => r[1]);
      for (const r of rows) {
        view.series.energy.push(view.v(r, "energy")); view.series.drive.push(view.v(r, "drive"));
        view.series.reward.push(view.v(r, "reward"));
        view.series.epsilon.push(0);  // the test phase is greedy (docs/model.md): epsilon 0
      }
      if (view.recordHead)
        view.recordHead.slice(2).forEach((col, i) => {
          view.series[col] = rows.map((r) => { const rec = view.record.get(r[0] + ":" + r[1]); return rec ? rec[i + 2] : NaN; });
        });
      delete view.series[b.world];
      view.render();
    },
    /// To step `index` of the episode (the timeline, Step back): trail and values follow.
    seek(index) {
      const rows = view.tests[view.test];
      index = Math.max(0, Math.min(rows.length - 1, index));
      view.cycle += index - view.index;
      view.index = index;
      view.render();
    },
    advance() {
      const rows = view.tests[view.test];
      if (view.index + 1 < rows.length) { view.index++; view.cycle++; return true; }
      const next = view.tests.findIndex((r, i) => r && i > view.test);
      if (view.toEpisodeEnd || next < 0) { view.paused = true; view.toEpisodeEnd = false; return false; }
      view.cycle++;
      view.load(next);
      $("replay-test").value = String(next);
      return true;
    },
    tick() {
      if (view.paused) return;
      const now = performance.now();
      view.budget = (view.budget || 0) + view.speed * Math.min(0.2, (now - (view.last || now)) / 1000);
      view.last = now;
      let n = Math.floor(view.budget);
      view.budget -= n;
      while (n-- > 0 && !view.paused) {
        const rows = view.tests[view.test];
        if (view.toEpisodeEnd && view.index + 1 >= rows.length) { view.paused = true; view.toEpisodeEnd = false; break; }
        if (!view.advance()) break;
      }
      view.render();
    },
    /// A trace row's value by column name (NaN when the trace has no such column).
    v(row, name) { const c = view.cols[name]; return c >= 0 ? row[c] : NaN; },
    /// The world's own state at a trace row (test_world.csv; null without one).
    worldAt(row) {
      const w = view.worldRows && view.worldRows.get(row[0] + ":" + row[1]);
      if (!w) return null;
      const c = view.worldCols;
      return { x: w[c.x], y: w[c.y], heading: w[c.heading], rays: c.rays.map((i) => w[i]), fill: c.fill.map((i) => w[i]) };
    },
    render() {
      const rows = view.tests[view.test];
      const row = rows[view.index];  // the grid's test,step,x,y,action,energy,drive,reward; any world's test,step,action,reward,needs...,place
      $("timeline").value = String(view.index);
      $("timeline-pos").textContent = `step ${row[1]} (${view.index + 1}/${rows.length})`;
      for (const k in view.series) {
        const ys = view.series[k].slice(0, view.index + 1);
        if (ys.every((y) => !Number.isFinite(y))) continue;
        const chart = chartOf(k, "step");
        chart.xLabel = "step of the test episode";
        chart.set(view.steps.slice(0, view.index + 1), ys);
      }
      // The trail of the episode up to this step (the world's own drawing of it).
      const arena = view.worldRows && world instanceof MG.Arena;
      if (arena) {
        // From the start (step 0) to this step.
        const start = view.worldAt([row[0], 0]);
        const pts = rows.slice(0, view.index + 1).map((r) => view.worldAt(r)).filter((p) => p).map((p) => [p.x, p.y]);
        world.setTrail((start ? [[start.x, start.y]] : []).concat(pts));
      } else if (world && !(world instanceof MG.Arena)) world.setTrail(rows.slice(0, view.index + 1).map((r) => [view.v(r, "x"), view.v(r, "y")]));
      const b = arch.bindings || {};
      const memories = {};
      if (view.cols.drive >= 0) memories[b.drive || "drive"] = view.v(row, "drive");
      memories[b.reward || "reward"] = view.v(row, "reward");
      memories[b.action || "action"] = view.v(row, "action");
      memories[b.epsilon || "epsilon"] = 0;
      const rec = view.record && view.record.get(row[0] + ":" + row[1]);
      if (rec) view.recordHead.slice(2).forEach((col, i) => { memories[col] = rec[i + 2]; });
      show({
        mode: "view", phase: "test", episode: row[0], episodes_planned: view.tests.length, step: row[1],
        cycle: view.cycle, paused: view.paused, done: false, cycles_per_second: view.paused ? 0 : view.speed, memories,
        world: arena ? Object.assign({ energy: view.v(row, "energy"), step: row[1], dead: view.v(row, "energy") <= 0 }, view.worldAt(row))
          : { x: view.v(row, "x"), y: view.v(row, "y"), energy: view.v(row, "energy"), step: row[1], dead: view.v(row, "energy") <= 0,
              open: arch.world && arch.world.stations ? view.openAt(row[1]) : [] },
        visits: view.trainVisits || null,  // the heat map: the run's training visits
      });
    },
    // grid::is_open for each station at the trace's step (1-based: the step with index s-1).
    openAt(step) {
      const k = step - 1;
      return arch.world.stations.map((st) => !(st.closed || []).some((w) => {
        if (k < w.from) return false;
        const since = k - w.from, offset = w.period > 0 ? since % w.period : since;
        return offset < w.to - w.from;
      }));
    },
  };

  // --- start ----------------------------------------------------------------------------------
  (async () => {
    try {
      const info = JSON.parse(await api("/api/info"));
      mode = info.mode;
      arch = JSON.parse(await api("/api/architecture"));
      $("arch-name").textContent = arch.name + (arch.model ? " (" + arch.model + ")" : "");
      $("mode").textContent = mode === "live" ? "live" : "view of a finished run";
      document.title = "mindgraph " + mode + ": " + arch.name;
      if (arch.world) {
        // The grid is drawn as a map; any other world (protocol episodic) shows its needs.
        if (arch.world.stations) world = new MG.World($("world"), arch.world);
        else if (arch.world.picture && arch.world.picture.kind === "arena") {
          // The arena is drawn as its geometry, robot and rays (arena.js).
          world = new MG.Arena($("world"), arch.world);
          MG.arena = world;  // for scripts and tests: the drawing's state (tests/live/browser)
          $("show-heat-box").hidden = true;
          $("station-keys").textContent = (arch.world.picture.kinds || []).join(", ") + " patches (paler as they deplete); rays red where they touch";
        }
        $("needs").textContent = (arch.world.needs || []).map((n) => n.name).join(", ");
      }
      inspector = new MG.Inspector($("inspector"), api, mode);
      if (arch.codelets && arch.codelets.length) graph = new MG.Graph($("graph"), arch, (id) => inspector.open(id));
      else if (arch.error) $("graph").textContent = arch.error;
      for (const k of ["energy", "drive", "reward", "epsilon"]) chartOf(k);
      for (const col of arch.recorded || []) chartOf(col);
      requestAnimationFrame(draw);
      if (mode === "live") {
        $("breakpoints").hidden = false;
        breakpoints = new MG.Breakpoints($("breakpoints"), api);
        live.start();
      }
      else await view.start(JSON.parse(await api("/api/state")));
    } catch (e) {
      message(e.message);
      $("status").textContent = "error";
    }
  })();
})();
