// The live page on the arena (issue 28, item 5), in a real browser (Debian's chromium driven
// by puppeteer-core): `mindgraph run ARENA --live` draws the arena from
// /api/architecture's world.picture (walls, obstacles, patches) and each frame's robot
// (x, y, heading), rays and patch fill; `mindgraph view` replays an arena run folder from
// its test_world.csv. Checks the frames the page received against the API, and that the
// robot and its rays are drawn (the canvas differs where they are from the same picture
// drawn without them). Screenshots go to OUT_DIR (live_arena.png is docs/arena/'s).
//
//   node arena_page.test.js MINDGRAPH_BINARY SOURCE_DIR OUT_DIR
"use strict";
const { execFileSync } = require("child_process");
const fs = require("fs");
const path = require("path");
const http = require("http");

const { binary, sourceDir, outDir, chromium, puppeteer, check, finish, sleep, start, stop, waitFor } =
  require("./harness")("arena_page.test.js");

function request(port, token, method, pathName, body) {
  return new Promise((resolve, reject) => {
    const data = body === undefined ? "" : JSON.stringify(body);
    const r = http.request({ host: "127.0.0.1", port, path: pathName, method,
      headers: { Authorization: "Bearer " + token, "Content-Type": "application/json", "Content-Length": Buffer.byteLength(data) } },
    (res) => { let t = ""; res.on("data", (d) => { t += d; }); res.on("end", () => resolve({ status: res.statusCode, text: t })); });
    r.on("error", reject);
    r.end(data);
  });
}
const getJson = async (port, token, p) => JSON.parse((await request(port, token, "GET", p)).text);
const control = (port, token, body) => request(port, token, "POST", "/api/control", body);
const fixed = (w) => [w.x, w.y, w.heading].map((v) => Number(v).toFixed(4)).join(",");

/// In the page: draws the arena as it is, then without the robot, then without robot and
/// rays, and counts the pixels that differ in a window round the robot and round each
/// ray's midpoint. The rays are told apart from the robot by drawing the robot alone.
function drawnDifferences() {
  const a = MG.arena, c = a.canvas, g = c.getContext("2d");
  const read = () => g.getImageData(0, 0, c.width, c.height).data;
  a.draw(false, false);
  const full = read();
  const robot = a.robot;
  a.robot = null;
  a.draw(false, false);
  const none = read();
  a.robot = robot;
  const p = a.picture, pad = 6;
  const s = Math.min((c.width - 2 * pad) / p.width, (c.height - 2 * pad) / p.height);
  const X = (x) => pad + x * s, Y = (y) => pad + (p.height - y) * s;
  const differs = (cx, cy, r) => {
    let n = 0;
    for (let y = Math.round(cy) - r; y <= Math.round(cy) + r; y++)
      for (let x = Math.round(cx) - r; x <= Math.round(cx) + r; x++) {
        if (x < 0 || y < 0 || x >= c.width || y >= c.height) continue;
        const i = 4 * (y * c.width + x);
        if (Math.abs(full[i] - none[i]) + Math.abs(full[i + 1] - none[i + 1]) + Math.abs(full[i + 2] - none[i + 2]) > 30) n++;
      }
    return n;
  };
  const rx = X(robot.x), ry = Y(robot.y);
  // Behind the centre (the heading's white line runs forwards from it): the robot's red.
  const back = Math.max(2, 0.5 * Math.max(5, p.robot.radius * s));
  const i = 4 * (Math.round(ry + Math.sin(robot.heading) * back) * c.width + Math.round(rx - Math.cos(robot.heading) * back));
  const rays = p.rays.angles.map((ang, k) => {
    const d = robot.rays[k];
    // Beyond the robot's disc (at least 8 px out), halfway to the ray's end.
    const m = Math.max(8 + 0.5 * (d * s - 8), 8);
    return d * s > 10 ? differs(rx + Math.cos(robot.heading + ang) * m, ry - Math.sin(robot.heading + ang) * m, 2) : -1;
  });
  return { robot: differs(rx, ry, 3), centre: [full[i], full[i + 1], full[i + 2]], rays,
           count: p.rays.count, width: c.width };
}

async function main() {
  const browser = await puppeteer.launch({
    executablePath: chromium, headless: "new",
    args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  });
  // --- live: scenario II (an obstacle in the middle, food and water) -----------------------
  const run = await start(["run", "architectures/arena/m1_scenario_ii.yaml", "--episodes", "1000000",
    "--quiet", "--checkpoint-every", "0", "--out", path.join(outDir, "arena_run"), "--live", "0",
    "--live-paused"]);
  try {
    const arch = await getJson(run.port, run.token, "/api/architecture");
    const pic = arch.world && arch.world.picture;
    check(pic && pic.kind === "arena" && pic.obstacles.length === 1 && pic.patches.length > 1 &&
          pic.rays.angles.length === pic.rays.count, "/api/architecture: the arena's picture (kind, obstacle, patches, rays)");
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1100 });
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    // The frames the page received, as it received them.
    await page.evaluateOnNewDocument(() => {
      window.__frames = [];
      const WS = window.WebSocket;
      window.WebSocket = function (...a) {
        const ws = new WS(...a);
        ws.addEventListener("message", (ev) => window.__frames.push(JSON.parse(ev.data)));
        return ws;
      };
    });
    await page.goto(run.url);
    await waitFor(page, () => document.getElementById("world").dataset.world === "arena" && document.getElementById("world").dataset.robot,
      "the page draws the arena (canvas marked arena, robot placed)");
    await waitFor(page, () => document.getElementById("status").textContent === "paused", "the run starts paused");
    let state = await getJson(run.port, run.token, "/api/state");
    const w = state.world;
    check(typeof w.x === "number" && typeof w.heading === "number" && w.rays.length === pic.rays.count &&
          w.fill.length === pic.patches.length, "a frame's world: x, y, heading, a reading per ray, a fill per patch");
    await waitFor(page, (want) => document.getElementById("world").dataset.robot === want,
      "the page's robot is the frame's pose (paused)", 5000, fixed(w));
    const received = await page.evaluate(() => window.__frames.filter((f) => f.world && Array.isArray(f.world.rays)).length);
    check(received > 0, `the page received frames with the robot's rays over the WebSocket (${received})`);
    let d = await page.evaluate(drawnDifferences);
    check(d.robot > 10, `the robot is drawn at its position (${d.robot} pixels differ without it)`);
    check(d.centre[0] > 150 && d.centre[1] < 90 && d.centre[2] < 90, `the robot's body is its red (${d.centre})`);
    const drawnRays = d.rays.filter((n) => n > 0).length, long = d.rays.filter((n) => n >= 0).length;
    check(long > 0 && drawnRays === long, `every ray is drawn (${drawnRays} of ${long} long enough to see; ${d.count} rays)`);
    // Step: one cycle; the drawing follows the new frame.
    const step0 = state.step;
    await control(run.port, run.token, { command: "step" });
    await waitFor(page, (s) => Number(document.getElementById("step").textContent) === s + 1 || Number(document.getElementById("step").textContent) === 1,
      "Step: the page shows the next step", 5000, step0);
    state = await getJson(run.port, run.token, "/api/state");
    await waitFor(page, (want) => document.getElementById("world").dataset.robot === want,
      "after Step the page's robot is the new frame's pose", 5000, fixed(state.world));
    // Run a while, watched at 50 cycles/s (within the first episode: a need starts at 0.3 or
    // more and loses 0.002 a step), so that the trail grows; then pause for the picture.
    await control(run.port, run.token, { command: "speed", cycles_per_second: 50 });
    await control(run.port, run.token, { command: "resume" });
    await sleep(2500);
    await control(run.port, run.token, { command: "pause" });
    await waitFor(page, () => document.getElementById("status").textContent === "paused", "paused again");
    await sleep(300);
    const trail = await page.evaluate(() => MG.arena.trail.filter((p) => p).length);
    check(trail > 20, `the trail follows the robot (${trail} points)`);
    d = await page.evaluate(drawnDifferences);
    check(d.robot > 10, "the robot is still drawn after running");
    check(errors.length === 0, "no page errors" + (errors.length ? ": " + errors.join("; ") : ""));
    await page.screenshot({ path: path.join(outDir, "live_arena.png"), fullPage: false });
    const canvas = await page.$("#world-panel");
    await canvas.screenshot({ path: path.join(outDir, "live_arena_world.png") });
    await page.close();
  } finally {
    await stop(run);
  }

  // --- view: a finished arena run folder ---------------------------------------------------
  const folder = path.join(outDir, "arena_view_run");
  fs.rmSync(folder, { recursive: true, force: true });
  execFileSync(binary, ["run", "architectures/arena/m1_one_need.yaml", "--episodes", "30", "--test-episodes", "3",
    "--quiet", "--checkpoint-every", "0", "--out", folder], { cwd: sourceDir, stdio: "ignore" });
  const v = await start(["view", folder, "--port", "0"]);
  try {
    const served = await request(v.port, v.token, "GET", "/api/files/test_world.csv");
    check(served.status === 200 && served.text === fs.readFileSync(path.join(folder, "test_world.csv"), "utf8"),
      "view serves test_world.csv as written");
    const trainServed = await request(v.port, v.token, "GET", "/api/files/train_world.csv");
    check(trainServed.status === 200 && trainServed.text.startsWith("episode,step,x,y,heading,rays_0"),
      "view serves train_world.csv");
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1100 });
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(v.url);
    await waitFor(page, () => Number(document.getElementById("cycle").textContent) > 5, "view: the arena replay advances");
    await page.click("#pause");
    await sleep(200);
    check(await page.$eval("#world", (e) => e.dataset.world) === "arena", "view: the arena is drawn");
    const graphText = await page.$eval("#graph", (e) => e.textContent);
    check(!graphText.includes("could not be rebuilt") && await page.$$eval("#graph svg", (n) => n.length) > 0,
      "view: the architecture is rebuilt and drawn" + (graphText.includes("could not") ? ": " + graphText.slice(0, 200) : ""));
    const parse = (f) => fs.readFileSync(path.join(folder, f), "utf8").trim().split("\n").slice(1).map((l) => l.split(",").map(Number));
    const trace = parse("test_trace.csv"), poses = parse("test_world.csv");
    const test0 = Number(await page.$eval("#replay-test", (e) => e.value));
    const episode = trace.filter((r) => r[0] === test0);
    const k = Math.min(10, episode.length - 1);
    await page.$eval("#timeline", (e, val) => { e.value = String(val); e.dispatchEvent(new Event("input")); }, k);
    await sleep(200);
    const pose = poses.find((r) => r[0] === test0 && r[1] === episode[k][1]);
    check(Number(await page.$eval("#step", (e) => e.textContent)) === episode[k][1], `view: the timeline seeks step ${episode[k][1]}`);
    check(await page.$eval("#world", (e) => e.dataset.robot) === fixed({ x: pose[2], y: pose[3], heading: pose[4] }),
      "view: the robot is where test_world.csv says at that step");
    const trail = await page.evaluate(() => MG.arena.trail.length);
    check(trail === k + 2, `view: the trail is the episode from its start to the step (${trail} points, want ${k + 2})`);
    const d = await page.evaluate(drawnDifferences);
    check(d.robot > 10 && d.rays.filter((n) => n > 0).length === d.rays.filter((n) => n >= 0).length,
      "view: the robot and its rays are drawn");
    check(await page.$$eval(".chart", (n) => n.length) > 4, "view: the training curves and the test series are drawn");
    check(errors.length === 0, "view: no page errors" + (errors.length ? ": " + errors.join("; ") : ""));
    await page.screenshot({ path: path.join(outDir, "view_arena.png"), fullPage: false });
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
