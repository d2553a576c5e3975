// docs/arena/live.png: the live page on a trained arena M1 (scenario II), taken with
// puppeteer-core and Debian's chromium. Not a test: a picture for the docs.
//
//   build/bin/mindgraph run architectures/arena/m1_scenario_ii.yaml --out /tmp/ii --quiet
//   node tests/live/browser/arena_screenshot.js build/bin/mindgraph . /tmp/ii/weights_last.csv \
//       docs/arena/live.png
//
// `mindgraph evaluate ... --live --live-paused` tests the weights; the script watches it at
// 100 cycles/s for 3 s, pauses and takes the page (1400 x 1000).
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const http = require("http");
const os = require("os");
const path = require("path");
const puppeteer = require("puppeteer-core");

const [binary, sourceDir, weights, out] = process.argv.slice(2);
if (!out) {
  console.error("usage: node arena_screenshot.js MINDGRAPH_BINARY SOURCE_DIR WEIGHTS_CSV OUT_PNG");
  process.exit(2);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const folder = fs.mkdtempSync(path.join(os.tmpdir(), "arena_screenshot_"));
const proc = spawn(binary, ["evaluate", "architectures/arena/m1_scenario_ii.yaml", "--weights", path.resolve(weights),
  "--out", path.join(folder, "eval"), "--live", "0", "--live-paused"], { cwd: sourceDir, stdio: ["ignore", "ignore", "pipe"] });
const post = (port, token, body) => new Promise((resolve, reject) => {
  const d = JSON.stringify(body);
  const r = http.request({ host: "127.0.0.1", port, path: "/api/control", method: "POST",
    headers: { Authorization: "Bearer " + token, "Content-Length": Buffer.byteLength(d) } },
  (res) => { res.resume(); res.on("end", resolve); });
  r.on("error", reject);
  r.end(d);
});
let err = "", started = false;
proc.stderr.on("data", async (d) => {
  err += d;
  const m = /live: (http:\/\/127\.0\.0\.1:(\d+)\/\?token=([0-9a-f]+))/.exec(err);
  if (!m || started) return;
  started = true;
  try {
    const browser = await puppeteer.launch({ executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
      headless: "new", args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"] });
    const page = await browser.newPage();
    await page.setViewport({ width: 1400, height: 1000 });
    await page.goto(m[1]);
    await sleep(1500);
    await post(m[2], m[3], { command: "speed", cycles_per_second: 100 });
    await post(m[2], m[3], { command: "resume" });
    await sleep(3000);
    await post(m[2], m[3], { command: "pause" });
    await sleep(500);
    await page.screenshot({ path: out });
    await browser.close();
    console.log(out);
  } finally {
    proc.kill("SIGKILL");
    fs.rmSync(folder, { recursive: true, force: true });
  }
});
proc.on("exit", (code) => { if (!started) { console.error(`mindgraph exited (${code}): ${err}`); process.exit(1); } });
