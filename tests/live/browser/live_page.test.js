// The live page in a real browser (Debian's chromium, driven by puppeteer-core): a run of
// M2 with --live; the page shows the agent moving and the counters advancing; Pause stops
// them, Step advances the cycle by exactly one, Resume runs again; the page also works for
// two_drives.yaml, an emotion architecture (m2_mood.yaml) and `mindgraph view`.
// Screenshots go to OUT_DIR (test artefacts). Also: a request without the token and a
// WebSocket with a foreign Origin are refused. Issue 30: at 1400 px nothing overflows
// sideways; inspectors open (a matrix's heat map, a vector's bars, a codelet's parameters);
// the speed menu follows a speed set through the API; a breakpoint on death set in the page
// pauses the mind at the dying step; an edit made in the inspector changes the next cycle;
// `view` scrubs a test episode with its timeline and steps back.
//
//   node live_page.test.js MINDGRAPH_BINARY SOURCE_DIR OUT_DIR
"use strict";
const { execFileSync } = require("child_process");
const fs = require("fs");
const net = require("net");
const path = require("path");
const http = require("http");

const { binary, sourceDir, outDir, chromium, puppeteer, check, finish, sleep, start, stop, waitFor, getJson } =
  require("./harness")("live_page.test.js");

/// Resolves with the raw status line of a request.
function rawRequest(port, text) {
  return new Promise((resolve, reject) => {
    const s = net.connect(port, "127.0.0.1", () => s.write(text));
    let got = "";
    s.on("data", (d) => { got += d.toString(); if (got.includes("\r\n")) { s.destroy(); resolve(got.split("\r\n")[0]); } });
    s.on("error", reject);
    setTimeout(() => { s.destroy(); resolve(got.split("\r\n")[0] || "(no answer)"); }, 5000);
  });
}
const upgrade = (port, token, origin) =>
  rawRequest(port, `GET /api/stream?token=${token} HTTP/1.1\r\nHost: 127.0.0.1:${port}\r\n` +
    "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n" +
    `Sec-WebSocket-Version: 13\r\n${origin ? "Origin: " + origin + "\r\n" : ""}\r\n`);
/// POST PATH BODY with the token; resolves with {status, json}.
function post(port, token, pathName, body) {
  return new Promise((resolve, reject) => {
    const data = JSON.stringify(body);
    const r = http.request({ host: "127.0.0.1", port, path: pathName, method: "POST",
      headers: { Authorization: "Bearer " + token, "Content-Type": "application/json", "Content-Length": Buffer.byteLength(data) } },
    (res) => { let t = ""; res.on("data", (d) => { t += d; }); res.on("end", () => resolve({ status: res.statusCode, json: JSON.parse(t) })); });
    r.on("error", reject);
    r.end(data);
  });
}
async function noSidewaysOverflow(page) {
  return page.evaluate(() => document.documentElement.scrollWidth <= window.innerWidth + 1 && document.body.scrollWidth <= window.innerWidth + 1);
}
function status(url) {
  return new Promise((resolve) => http.get(url, (r) => { r.resume(); resolve(r.statusCode); }).on("error", () => resolve(0)));
}

async function counter(page, id) {
  return Number(await page.$eval("#" + id, (e) => e.textContent));
}

async function main() {
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: "new",
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  const run = await start(["run", "architectures/m2.yaml", "--episodes", "1000000", "--quiet",
    "--checkpoint-every", "0", "--out", path.join(outDir, "m2_run"), "--live", "0"]);
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1100 });
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(run.url);
    await waitFor(page, () => Number(document.getElementById("cycle").textContent) > 0, "the cycle counter starts");
    const agent0 = await page.$eval("#world", (e) => e.dataset.agent);
    const cycle0 = await counter(page, "cycle");
    // The agent may rest in a cell between two looks (at a station, or a frame a loaded
    // machine drew late): look again, up to 5 s, until it has moved.
    let agent1 = agent0;
    for (let i = 0; i < 25 && agent1 === agent0; ++i) {
      await sleep(200);
      agent1 = await page.$eval("#world", (e) => e.dataset.agent);
    }
    const cycle1 = await counter(page, "cycle");
    check(cycle1 > cycle0, `the cycle counter advances (${cycle0} -> ${cycle1})`);
    check(agent0 !== undefined && agent0 !== agent1, `the agent moves (${agent0} -> ${agent1})`);
    check(await page.$$eval("#graph [data-node]", (n) => n.length) > 10, "the architecture graph is drawn");

    await page.click("#pause");
    await waitFor(page, () => document.getElementById("status").textContent === "paused", "Pause: the page says paused");
    const paused = await counter(page, "cycle");
    await sleep(1000);
    check(await counter(page, "cycle") === paused, `Pause: the counters stop (${paused})`);

    await page.click("#step-cycle");
    const stepped = await waitFor(page, (c) => Number(document.getElementById("cycle").textContent) === c + 1,
      "Step: the cycle counter goes to +1", 10000, paused);
    await sleep(600);
    const after = await counter(page, "cycle");
    check(stepped && after === paused + 1, `Step: exactly one cycle (${paused} -> ${after})`);

    await page.click("#resume");
    await waitFor(page, (c) => Number(document.getElementById("cycle").textContent) > c + 100,
      "Resume: the counters run again", 15000, after);
    check(true, "Resume: the counters run again");
    await sleep(500);
    await page.screenshot({ path: path.join(outDir, "live_m2.png"), fullPage: true });

    // Layout: nothing overflows sideways at 1400 px (nor at 1280).
    check(await noSidewaysOverflow(page), "1400 px: no horizontal overflow");
    await page.setViewport({ width: 1280, height: 1000 });
    await sleep(300);
    check(await noSidewaysOverflow(page), "1280 px: no horizontal overflow");
    await page.setViewport({ width: 1400, height: 1100 });

    // The speed menu follows a speed set through the API.
    await post(run.port, run.token, "/api/control", { command: "speed", cycles_per_second: 200 });
    await waitFor(page, () => document.getElementById("speed").value === "200", "the speed menu follows the API's speed (200)");
    await post(run.port, run.token, "/api/control", { command: "speed", cycles_per_second: 0 });
    await waitFor(page, () => document.getElementById("speed").value === "0", "the speed menu follows the API's speed (full)");

    // Inspectors: the weights as a heat map, q_values as bars, a codelet's parameters.
    await page.click('[data-node="m:weights"]');
    check(await waitFor(page, () => !!document.querySelector("#inspector-body canvas.heatmap"), "the weights' inspector shows a heat map"),
      "inspector: the weights as a heat map");
    check(/5 x 50/.test(await page.$eval("#inspector-body", (e) => e.textContent)), "inspector: the weights' shape 5 x 50");
    await page.click('[data-node="m:q_values"]');
    check(await waitFor(page, () => !!document.querySelector("#inspector-body canvas.bars"), "the q_values inspector shows bars"),
      "inspector: q_values as bars");
    const q = await getJson(run.port, run.token, "/api/state");
    check(Array.isArray(q.memories.q_values) && q.memories.q_values.length === 5, `q_values has its 5 values in a frame (${JSON.stringify(q.memories.q_values)})`);
    await page.click('[data-node="m:percept"]');
    check(await waitFor(page, () => /inside/.test(document.getElementById("inspector-body").textContent) && !!document.querySelector("#inspector-body table.kv"),
      "the percept's inspector shows a table"), "inspector: a struct as a table");
    await page.click('[data-node="c:learner"]');
    await waitFor(page, () => /alpha/.test(document.getElementById("inspector-body").textContent), "the learner's inspector lists alpha");
    check(/time per run/.test(await page.$eval("#inspector-body", (e) => e.textContent)), "inspector: a codelet's time per run");
    await page.screenshot({ path: path.join(outDir, "live_m2_inspector.png"), fullPage: true });

    // A breakpoint on death, set in the page: the mind pauses at the dying step.
    await page.type("#break-expr", "death");
    await page.click("#break-add");
    await waitFor(page, () => /death/.test(document.getElementById("break-list").textContent), "the breakpoint is listed");
    await waitFor(page, () => document.getElementById("status").textContent === "paused", "the breakpoint on death pauses the mind", 30000);
    const dead = await getJson(run.port, run.token, "/api/state");
    check(dead.paused && dead.world.dead && dead.breakpoint && dead.breakpoint.expr === "death",
      `breakpoint: paused with the agent dead (paused ${dead.paused}, dead ${dead.world.dead})`);
    check(dead.last_episode && dead.step === dead.last_episode.steps && dead.last_episode.died,
      `breakpoint: at the dying step (${dead.step} of ${dead.last_episode && dead.last_episode.steps})`);
    await sleep(500);
    check((await getJson(run.port, run.token, "/api/state")).cycle === dead.cycle, "breakpoint: the mind stays paused");
    check(/breakpoint 1 \(death\) fired/.test(await page.$eval("#message", (e) => e.textContent)), "the page says which breakpoint fired");
    await page.screenshot({ path: path.join(outDir, "live_m2_breakpoint.png"), fullPage: true });
    // Removed in the page.
    await page.click("#break-list li button");
    await waitFor(page, () => document.querySelectorAll("#break-list li").length === 0, "the breakpoint is removed");

    // An edit in the inspector changes the next cycle: all weights 0, the next Q-values are 0.
    await page.click('[data-node="m:weights"]');
    await waitFor(page, () => !!document.querySelector("#edit-value"), "the weights' editor");
    await page.type("#edit-value", "0");
    await page.click("#edit-apply");
    await waitFor(page, () => /set weights after cycle/.test(document.getElementById("message").textContent), "the page confirms the edit");
    const before = await getJson(run.port, run.token, "/api/state");
    check(before.cycle === dead.cycle, "the edit is applied between cycles (no cycle ran)");
    check(before.memories.q_values.some((v) => v !== 0), "before the next cycle, Q-values are not all 0");
    await page.click("#step-cycle");
    await waitFor(page, (c) => Number(document.getElementById("cycle").textContent) === c + 1, "Step after the edit", 10000, dead.cycle);
    const edited = await getJson(run.port, run.token, "/api/state");
    check(edited.memories.q_values.every((v) => v === 0), `the edit changed the next cycle: Q-values ${JSON.stringify(edited.memories.q_values)}`);
    const edits = fs.readFileSync(path.join(outDir, "m2_run", "live_edits.jsonl"), "utf8").trim().split("\n").map(JSON.parse);
    check(edits.length === 1 && edits[0].memory === "weights" && edits[0].cycle === dead.cycle, "the edit is logged in the run folder (live_edits.jsonl)");
    await page.click("#resume");
    check(errors.length === 0, "no script error on the page" + (errors.length ? ": " + errors.join("; ") : ""));

    // Refusals.
    check(await status(`http://127.0.0.1:${run.port}/api/state`) === 401, "a request without the token is refused (401)");
    check(await status(`http://127.0.0.1:${run.port}/api/state?token=wrong`) === 401, "a wrong token is refused (401)");
    const foreign = await upgrade(run.port, run.token, "http://evil.example");
    check(/ 403 /.test(foreign), `a WebSocket with a foreign Origin is refused (${foreign})`);
    const own = await upgrade(run.port, run.token, `http://127.0.0.1:${run.port}`);
    check(/ 101 /.test(own), `a WebSocket from the page's own Origin is accepted (${own})`);
    await page.close();
  } finally {
    await stop(run);
  }

  // Other architectures: several needs, an emotion.
  for (const [file, shot] of [["architectures/extensions/two_drives.yaml", "live_two_drives.png"],
                              ["architectures/extensions/m2_mood.yaml", "live_m2_mood.png"]]) {
    const r = await start(["run", file, "--episodes", "1000000", "--quiet", "--checkpoint-every", "0",
      "--out", path.join(outDir, path.basename(file, ".yaml") + "_run"), "--live", "0"]);
    try {
      const page = await browser.newPage();
      await page.setViewport({ width: 1400, height: 1100 });
      const errors = [];
      page.on("pageerror", (e) => errors.push(e.message));
      await page.goto(r.url);
      await waitFor(page, () => Number(document.getElementById("cycle").textContent) > 1000, `${file}: the counters advance`);
      await sleep(700);
      check(await page.$$eval("#graph [data-node]", (n) => n.length) > 10, `${file}: the graph is drawn`);
      await page.screenshot({ path: path.join(outDir, shot), fullPage: true });
      check(errors.length === 0, `${file}: no script error` + (errors.length ? ": " + errors.join("; ") : ""));
      await page.close();
    } finally {
      await stop(r);
    }
  }

  // mindgraph view over a finished run: the page replays its test traces.
  const folder = path.join(outDir, "view_run");
  execFileSync(binary, ["run", "architectures/extensions/m2_mood.yaml", "--episodes", "30", "--test-episodes", "3",
    "--quiet", "--checkpoint-every", "0", "--out", folder], { cwd: sourceDir, stdio: "ignore" });
  const v = await start(["view", folder, "--port", "0"]);
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1100 });
    await page.goto(v.url);
    await waitFor(page, () => Number(document.getElementById("cycle").textContent) > 5, "view: the replay advances");
    await page.click("#pause");
    await sleep(200);
    const c = await counter(page, "cycle");
    await page.click("#step-cycle");
    await sleep(200);
    check(await counter(page, "cycle") === c + 1, "view: Step advances the replay by one");
    check(await page.$$eval(".chart", (n) => n.length) > 4, "view: the training curves and series are drawn");
    // The timeline: scrub to a step, the step and the agent follow; Step back goes one back.
    const rows = fs.readFileSync(path.join(folder, "test_trace.csv"), "utf8").trim().split("\n").slice(1).map((l) => l.split(",").map(Number));
    const test0 = Number(await page.$eval("#replay-test", (e) => e.value));
    const episode = rows.filter((r) => r[0] === test0);
    const k = Math.min(10, episode.length - 1);
    await page.$eval("#timeline", (e, v) => { e.value = String(v); e.dispatchEvent(new Event("input")); }, k);
    await sleep(200);
    check(await counter(page, "step") === episode[k][1], `view: the timeline seeks step ${episode[k][1]}`);
    check(await page.$eval("#world", (e) => e.dataset.agent) === `${episode[k][2]},${episode[k][3]}`, "view: the agent is where the trace says at that step");
    await page.click("#step-back");
    await sleep(200);
    check(await counter(page, "step") === episode[k - 1][1], "view: Step back goes one step back");
    check(await page.$eval('.chart[data-series="epsilon"] .title span:last-child', (e) => e.textContent) === "0", "view: epsilon in the test phase (greedy: 0)");
    check(await noSidewaysOverflow(page), "view at 1400 px: no horizontal overflow");
    await page.screenshot({ path: path.join(outDir, "view_m2_mood.png"), fullPage: true });
    await page.close();
  } finally {
    await stop(v);
  }
  await browser.close();
  finish();
}

main().catch((e) => {
  console.error("FAIL:", e);
  process.exit(1);
});
