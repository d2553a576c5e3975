// What the browser tests of the live page share: their arguments and the browser, a check
// counter, and starting, stopping and calling a `mindgraph ... --live` process.
//
//   const h = require("./harness")("live_page.test.js");
//   const run = await h.start(["run", FILE, "--live", "0"]);   // {proc, url, port, token}
//   h.check(ok, "what");  ...  h.finish();                     // exit 1 on any failed check
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const http = require("http");

module.exports = function harness(script) {
  const [binary, sourceDir, outDir] = process.argv.slice(2);
  if (!binary || !sourceDir || !outDir) {
    console.error(`usage: node ${script} MINDGRAPH_BINARY SOURCE_DIR OUT_DIR`);
    process.exit(2);
  }
  const chromium = process.env.CHROMIUM || "/usr/bin/chromium";
  if (!fs.existsSync(chromium)) {
    // In CI a missing browser is a failure, never a skip (.ci/install-deps.sh installs it).
    console.error(`FAIL: no chromium at ${chromium} (apt-get install chromium)`);
    process.exit(1);
  }
  fs.mkdirSync(outDir, { recursive: true });

  let failures = 0;
  const check = (ok, what) => {
    console.log(`${ok ? "ok" : "FAIL"}: ${what}`);
    if (!ok) failures++;
  };
  const finish = () => {
    console.log(failures ? `${failures} check(s) failed` : "all checks passed");
    process.exit(failures ? 1 : 0);
  };
  const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

  /// Starts `mindgraph ARGS`, resolves with {proc, url, port, token} once it prints its URL.
  function start(args) {
    return new Promise((resolve, reject) => {
      const proc = spawn(binary, args, { cwd: sourceDir, stdio: ["ignore", "ignore", "pipe"] });
      let err = "";
      const timer = setTimeout(() => reject(new Error("no URL printed in 60 s: " + err)), 60000);
      proc.stderr.on("data", (d) => {
        err += d.toString();
        const m = /live: (http:\/\/127\.0\.0\.1:(\d+)\/\?token=([0-9a-f]+))/.exec(err);
        if (m) {
          clearTimeout(timer);
          resolve({ proc, url: m[1], port: Number(m[2]), token: m[3] });
        }
      });
      proc.on("exit", (code) => reject(new Error(`mindgraph exited (${code}) before serving: ${err}`)));
    });
  }
  function stop(run) {
    return new Promise((resolve) => {
      if (run.proc.exitCode !== null) return resolve();
      run.proc.removeAllListeners("exit");
      run.proc.on("exit", () => resolve());
      run.proc.kill("SIGKILL");
    });
  }
  /// Waits for fn to hold in the page; a timeout is a failed check named `what`.
  async function waitFor(page, fn, what, timeout = 15000, ...args) {
    try {
      await page.waitForFunction(fn, { timeout, polling: 50 }, ...args);
      return true;
    } catch (e) {
      check(false, what + " (timed out)");
      return false;
    }
  }
  /// GET PATH with the token; resolves with the parsed JSON.
  function getJson(port, token, pathName) {
    return new Promise((resolve, reject) => {
      http.get({ host: "127.0.0.1", port, path: pathName, headers: { Authorization: "Bearer " + token } }, (res) => {
        let t = ""; res.on("data", (d) => { t += d; }); res.on("end", () => resolve(JSON.parse(t)));
      }).on("error", reject);
    });
  }

  return { binary, sourceDir, outDir, chromium, puppeteer: require("puppeteer-core"),
           check, finish, sleep, start, stop, waitFor, getJson };
};
