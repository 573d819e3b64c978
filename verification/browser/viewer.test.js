// End-to-end test of the live viewer (ctest browser.viewer, label `browser`): starts
// `particula serve` on a free loopback port, opens the page in headless Chromium through
// playwright-core, works the controls the way a user would and reads the effect back from the
// server with its {"type":"query"} message.
//
//   node viewer.test.js --particula BIN [--case CASE.toml] [--out DIR] [--threads 2]
//
// Writes DIR/viewer-start.png, viewer-mid.png, viewer-after.png (the page), report.json and
// serve.log. Exits 0 when every check passed, 1 otherwise. CHROMIUM overrides the browser
// (default /usr/bin/chromium). Needs `scripts/setup` (Debian's chromium, npm ci here).
'use strict';
const fs = require('fs');
const path = require('path');
const { decodePng, pixelStats } = require('./png');
const { startServer, sleep } = require('./serve');

const HERE = __dirname;
const BACKGROUND = '#0b0e12';  // the canvas background (app.js)
const WALL = '#5c6672';
const BODY = ['#f08a4b', '#e05fa8'];  // the first two body colours
const DEADLINE_MS = 200000;           // below ctest's TIMEOUT, so that the cleanup always runs

function options() {
  const o = { case: path.join(HERE, '..', 'cases', 'falling_rectangle.toml'), out: path.join(HERE, 'out'), threads: 2 };
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) {
    const k = argv[i].replace(/^--/, ''), v = argv[i + 1];
    if (!['particula', 'case', 'out', 'threads'].includes(k) || v === undefined) {
      console.error(`usage: node viewer.test.js --particula BIN [--case CASE.toml] [--out DIR] [--threads N] (got ${argv[i]})`);
      process.exit(1);
    }
    o[k] = v;
  }
  return o;
}

// Missing prerequisites fail the test with what to do: scripts/setup installs every one of them.
function prerequisites(o) {
  const problems = [];
  let playwright = null;
  try {
    playwright = require('playwright-core');
  } catch (e) {
    problems.push(`playwright-core is not installed in ${path.join(HERE, 'node_modules')} (scripts/setup runs npm ci there)`);
  }
  const chromium = process.env.CHROMIUM || '/usr/bin/chromium';
  if (!fs.existsSync(chromium)) problems.push(`no Chromium at ${chromium} (scripts/setup installs Debian's chromium package)`);
  if (!o.particula || !fs.existsSync(o.particula)) problems.push(`no particula binary at '${o.particula || ''}' (--particula)`);
  if (!fs.existsSync(o.case)) problems.push(`no case file ${o.case}`);
  if (problems.length) {
    for (const p of problems) console.error(`browser test: ${p}`);
    console.error('browser test: FAILED before it started: run scripts/setup');
    process.exit(1);
  }
  return { chromium: playwright.chromium, executable: chromium };
}

const checks = [];
function check(name, ok, detail) {
  checks.push({ name, ok: !!ok, detail });
  const d = detail === undefined ? '' : `: ${typeof detail === 'string' ? detail : JSON.stringify(detail)}`;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${d}`);
  return !!ok;
}

async function main() {
  const o = options();
  const { chromium, executable } = prerequisites(o);
  fs.mkdirSync(o.out, { recursive: true });
  for (const f of fs.readdirSync(o.out)) if (/\.(png|json)$/.test(f)) fs.rmSync(path.join(o.out, f));
  const t0 = Date.now();
  let server = null, browser = null;
  const deadline = setTimeout(async () => {
    console.log(`FAIL the test ran past ${DEADLINE_MS / 1000} s`);
    if (browser) await browser.close().catch(() => {});
    if (server) await server.stop();
    process.exit(1);
  }, DEADLINE_MS);
  const stopAll = async () => {
    if (browser) await browser.close().catch(() => {});
    if (server) await server.stop();
  };
  for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, async () => { await stopAll(); process.exit(1); });

  try {
    server = await startServer({ particula: o.particula, caseFile: o.case, out: o.out, threads: o.threads, lifetimeSeconds: 260 });
    console.log(`browser test: ${o.case} served at ${server.url}`);
    browser = await chromium.launch({ executablePath: executable, args: ['--no-sandbox', '--disable-dev-shm-usage'] });
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
    page.on('response', (r) => { if (r.status() >= 400) pageErrors.push(`${r.status()} ${r.url()}`); });
    await page.goto(server.url);
    await runChecks(page, o, server);
    check('the page raised no script errors and no request failed', pageErrors.length === 0, pageErrors.slice(0, 5));
  } catch (e) {
    check('the test ran to its end', false, e.stack || String(e));
  } finally {
    clearTimeout(deadline);
    await stopAll();
  }
  const gone = server ? server.exited() : null;
  if (server) check('the server stopped', gone !== null, gone);
  const failed = checks.filter((c) => !c.ok);
  fs.writeFileSync(path.join(o.out, 'report.json'), JSON.stringify({ checks, seconds: (Date.now() - t0) / 1000 }, null, 2));
  console.log(`browser test: ${checks.length - failed.length}/${checks.length} checks passed in ${((Date.now() - t0) / 1000).toFixed(1)} s ` +
    `(${process.uptime().toFixed(1)} s with Node's start); ` +
    `screenshots and server log in ${o.out}`);
  process.exit(failed.length ? 1 : 0);
}

// ---------------------------------------------------------------------------------------------

async function runChecks(page, o, server) {
  const waitFor = async (fn, arg, ms = 15000) => {
    try { return await (await page.waitForFunction(fn, arg, { timeout: ms, polling: 100 })).jsonValue(); } catch (e) { return null; }
  };
  const shot = async (name) => {
    await page.waitForTimeout(300);  // the plots redraw at most five times a second
    await page.screenshot({ path: path.join(o.out, name) });
    return pixelStats(decodePng(await page.locator('#scene').screenshot()),
      { background: BACKGROUND, probe: { wall: WALL, body0: BODY[0], body1: BODY[1] } });
  };

  // A second WebSocket of the page's origin: the test's own line to the server. It keeps the
  // replies meant for it (status, error); ask() waits for the first reply of the expected type
  // after its message (a query is the only source of status replies).
  const openProbe = () => page.evaluate(() => new Promise((resolve, reject) => {
    const ws = new WebSocket(`ws://${location.host}/ws`);
    window.probe = { ws, replies: [] };
    ws.binaryType = 'arraybuffer';
    ws.onmessage = (ev) => {
      if (typeof ev.data !== 'string') return;
      const m = JSON.parse(ev.data);
      if (m.type === 'status' || m.type === 'error') window.probe.replies.push(m);
    };
    ws.onopen = () => resolve(true);
    ws.onerror = () => reject(new Error('the probe WebSocket did not open'));
  }));
  const ask = (text, type = 'error') => page.evaluate(async ([t, want]) => {
    const p = window.probe, n = p.replies.length;
    if (p.ws.readyState !== WebSocket.OPEN) return { type: 'closed' };
    p.ws.send(t);
    for (const t0 = performance.now(); performance.now() - t0 < 10000;) {
      const r = p.replies.slice(n).find((m) => m.type === want);
      if (r) return r;
      await new Promise((res) => setTimeout(res, 20));
    }
    return null;
  }, [text, type]);
  const status = () => ask('{"type":"query"}', 'status');
  const until = async (pred, ms = 15000) => {
    for (const t0 = Date.now(); Date.now() - t0 < ms; await sleep(150)) {
      const s = await status();
      if (s && s.type === 'status' && pred(s)) return s;
    }
    return null;
  };

  // 1. the page connects and draws the paused run at t = 0
  const ready = await waitFor(() => window.viewer && viewer.connected && viewer.spec && viewer.framesDrawn >= 1, null, 30000);
  check('the page connects and draws a frame', ready);
  await openProbe();
  const s0 = await status();
  check('the server answers a query with its status', s0 && s0.type === 'status' && s0.particles.fluid > 0 && !s0.running,
    s0 && { step: s0.step, running: s0.running, particles: s0.particles });
  const start = await shot('viewer-start.png');
  check('the start screenshot shows particles (share of non-background pixels, distinct colours over 0.05 % each)',
    start.nonBackground > 0.1 && start.coloursOverShare >= 4 && start.near.wall > 1000 && start.near.body0 > 100, start);

  // 2. run, and look again mid-run
  await page.click('#btn-run');
  const running = await until((s) => s.running && s.step > s0.step);
  check('Run starts the step counter', running, running && { before: s0.step, after: running.step });
  await page.waitForTimeout(4000);
  const s1 = await status();
  check('the run advances', s1.step > s0.step && s1.time > s0.time, { step: [s0.step, s1.step], time: [s0.time, s1.time] });
  const mid = await shot('viewer-mid.png');
  check('the mid-run screenshot shows particles', mid.nonBackground > 0.1 && mid.coloursOverShare >= 4, mid);
  const rate = await page.locator('#st-rate').textContent();
  console.log(`     the page shows ${rate} sim s per wall s (server: ${s1.sim_rate}), ${s1.particles.fluid} fluid particles`);

  // 3. pause, step, resume
  await page.click('#btn-pause');
  const paused = await until((s) => !s.running);
  await page.waitForTimeout(1000);
  const p1 = await status();
  check('pause stops the step counter', paused && p1.step === paused.step && !p1.running, { paused: paused && paused.step, later: p1.step });
  check('the page shows the run as paused', await waitFor(() => document.getElementById('run-status').textContent === 'paused'));
  await page.fill('#step-count', '5');
  await page.click('#btn-step');
  const stepped = await until((s) => s.step >= p1.step + 5, 10000);
  await page.waitForTimeout(300);
  const p2 = await status();
  check('Step advances by the given count', stepped && p2.step === p1.step + 5, { before: p1.step, after: p2.step });
  await page.click('#btn-run');
  const resumed = await until((s) => s.running && s.step > p2.step + 5);
  check('Run resumes the step counter', resumed, resumed && { before: p2.step, after: resumed.step });

  // 4. the viscosity slider: the value the page shows is the value the solver uses
  const mu0 = s0.solver['fluid.mu'];
  const row = page.locator('#params .param', { hasText: '(fluid.mu)' });
  const slider = row.locator('input[type=range]');
  const box = await slider.boundingBox();
  await slider.click({ position: { x: 0.5 * box.width, y: box.height / 2 } });  // the log slider's middle
  const shown = await waitFor((m0) => {
    const r = [...document.querySelectorAll('#params .param')].find((e) => e.textContent.includes('(fluid.mu)'));
    return viewer.server.params['fluid.mu'] !== m0 && Number(r.querySelector('input[type=number]').value);
  }, mu0);
  const muNow = await until((s) => s.solver['fluid.mu'] !== mu0, 10000);
  const mu1 = muNow && muNow.solver['fluid.mu'];
  check('the slider changes the viscosity the solver uses', mu1 && Math.abs(mu1 - shown) <= 1e-3 * mu1 && mu1 > 2 * mu0,
    { before: mu0, page: shown, solver: mu1 });
  check('the page logs the change', await waitFor(() => document.getElementById('log').textContent.includes('fluid.mu = ')));

  // 5. drop a body with the mouse, to the left of the middle and above the water
  const nb0 = muNow ? muNow.bodies : s0.bodies;
  await page.check('input[name=mode][value=drop]');
  await page.selectOption('#drop-shape', 'rectangle');
  await page.fill('#drop-width', '0.2');
  await page.fill('#drop-height', '0.12');
  await page.fill('#drop-density', '500');
  const at = await page.evaluate(() => {
    const v = viewer.server.view;
    return viewer.worldToClient(v.lo[0] + 0.3 * (v.hi[0] - v.lo[0]), v.lo[1] + 0.78 * (v.hi[1] - v.lo[1]));
  });
  await page.mouse.click(at.x, at.y);
  const grown = await until((s) => s.bodies === nb0 + 1);
  check('a dropped body joins the run', grown, { before: nb0, after: grown && grown.bodies });
  check('the page draws it', await waitFor((n) => viewer.frame && viewer.frame.nb === n, nb0 + 1));
  await page.waitForTimeout(1500);
  const after = await shot('viewer-after.png');
  check('the screenshot after the changes shows the dropped body', after.nonBackground > 0.1 && after.near.body1 > 100, after);

  // 6. drag the dropped body up and let go
  await page.check('input[name=mode][value=drag]');
  const k = nb0;
  const b = await page.evaluate((i) => viewer.frame.bodies[i], k);
  const from = await page.evaluate(([x, y]) => viewer.worldToClient(x, y), [b.x, b.y]);
  const to = await page.evaluate(([x, y]) => viewer.worldToClient(x, y), [b.x + 0.1, b.y + 0.15]);
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 5 });
  const pulled = await waitFor((i) => viewer.frame.bodies[i] && Math.hypot(viewer.frame.bodies[i].fx, viewer.frame.bodies[i].fy) > 0, k);
  await page.mouse.up();
  const released = await waitFor((i) => viewer.frame.bodies[i] && viewer.frame.bodies[i].fx === 0 && viewer.frame.bodies[i].fy === 0, k);
  check('dragging pulls the body, releasing lets go', pulled && released, { pulled: !!pulled, released: !!released });

  // 7. malformed and out-of-range messages: an error reply each, nothing reaches the solver
  const broken = await ask('{"type":"set","key":"fluid.mu","value":');
  check('truncated JSON gets an error reply', broken && broken.type === 'error' && broken.message.length > 0, broken);
  const unknown = await ask('{"type":"explode"}');
  check('an unknown message type gets an error reply naming it', unknown && unknown.type === 'error' && unknown.field === 'type' && unknown.message.includes('explode'), unknown);
  const range = await ask('{"type":"set","key":"fluid.mu","value":99}');
  check('an out-of-range viscosity is refused with its range', range && range.type === 'error' && range.message.includes('[0, 10]'), range);
  const s2 = await status();
  const s3 = await until((s) => s.step > s2.step);
  check('the server still answers afterwards, the run goes on and the viscosity is unchanged',
    s2 && s3 && s3.solver['fluid.mu'] === mu1, s3 && { step: [s2.step, s3.step], mu: s3.solver['fluid.mu'] });
  const seen = await page.evaluate(() => viewer.framesReceived);
  check('the page is still connected and receiving frames', await waitFor((n) => viewer.connected && viewer.framesReceived > n + 5, seen));

  // 8. the export holds the changes; the pressure colouring
  const exported = await page.evaluate(() => fetch('/api/case.toml').then((r) => r.text()));
  fs.writeFileSync(path.join(o.out, 'exported.toml'), exported);
  check('the exported case holds the new viscosity and the dropped body',
    exported.includes("--set 'fluid.mu=") && exported.includes('dropped1'));
  await page.selectOption('#field', 'pressure');
  check('the fluid can be coloured by pressure',
    await waitFor(() => viewer.frame.field === 'pressure' && document.getElementById('legend-title').textContent.includes('[Pa]')));
  const last = await status();
  console.log(`     at the end: t = ${last.time} s, step ${last.step}, ${last.sim_rate} sim s per wall s`);
}

main();
