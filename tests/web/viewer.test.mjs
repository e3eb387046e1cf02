// Browser tests of the web viewer: the built app (KGP_WEB_DIR) served locally and driven in
// headless Chromium through window.kgp, the mouse and the keyboard.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import zlib from 'node:zlib';
import { SOURCE, decodePng, launch, openApp, useApp } from './harness.mjs';

const SHOTS = process.env.KGP_SCREENSHOT_DIR || null;  // keep screenshots here when set
const app = useApp();
/** The experiment the page opens on: the Start-here lesson's. */
const START_HERE = 'assets/lessons/01-start-here.json';

// The command-line kgp: the native binary when built, else the WebAssembly one.
function kgp(args) {
  const native = process.env.KGP_NATIVE_KGP;
  if (native && existsSync(native)) execFileSync(native, args, { cwd: SOURCE });
  else execFileSync('node', ['--no-experimental-fetch', process.env.KGP_WASM_KGP, ...args], { cwd: SOURCE });
}

// `kgp run` on an experiment file into a new folder (the caller removes it).
function kgpRun(experimentFile, generations) {
  const out = mkdtempSync(join(tmpdir(), 'kgp-run-'));
  kgp(['run', experimentFile, '--generations', String(generations), '--out', join(out, 'run'), '--quiet']);
  return out;
}

function kgpRunCsv(experimentFile, generations) {
  const out = kgpRun(experimentFile, generations);
  try {
    return readFileSync(join(out, 'run/stats.csv'), 'utf8');
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
}

async function shot(page, name) {
  const png = await page.screenshot();
  if (SHOTS) writeFileSync(join(SHOTS, name), png);
  return decodePng(png);
}

const near = (a, b, tol = 8) => a.every((v, i) => Math.abs(v - b[i]) <= tol);

test('the page loads without console errors and draws the world', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  await page.waitForTimeout(500);
  assert.deepEqual(errors, []);
  const state = await page.evaluate(() => window.kgp.state());
  assert.equal(state.generation, 0);
  assert.equal(state.method, 'tree');
  assert.ok(state.robots.length >= 1);
  assert.equal(await page.title(), 'KheperaGP — watch a robot learn');
  // Pixel probes: the arena floor beside its bottom-left corner, and the first brick's centre.
  const img = await shot(page, 'web-load.png');
  const corner = await page.evaluate(() => window.kgp.worldToClient(12, 12));
  assert.ok(corner.visible);
  assert.ok(near(img.pixel(corner.x, corner.y), [236, 232, 222]), `floor: ${img.pixel(corner.x, corner.y)}`);
  const brick = state.objects.find((o) => o.type === 'brick');
  const at = await page.evaluate(([x, y]) => window.kgp.worldToClient(x, y), [brick.x, brick.y]);
  assert.ok(near(img.pixel(at.x, at.y), [178, 74, 52]), `brick: ${img.pixel(at.x, at.y)}`);
  // The mirror for screen readers carries the key numbers.
  await page.waitForFunction(() => document.getElementById('mirror').textContent.includes('generation 0'));
  await page.close();
});

test('statsCsv() equals kgp run, byte for byte, for the same experiment and seed', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const generations = 3;
  await page.evaluate((n) => window.kgp.runGenerations(n), generations);
  const csv = await page.evaluate(() => window.kgp.statsCsv());
  assert.equal(csv.trim().split('\n').length, generations + 1);
  assert.equal(csv, kgpRunCsv(START_HERE, generations));

  // Another method and seed, given as a whole experiment: the resolved JSON the app exports.
  const dir = mkdtempSync(join(tmpdir(), 'kgp-exp-'));
  try {
    const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
    exp.seed = 7;
    exp.method = { name: 'linear' };
    exp.evolution.population = 30;
    const result = await page.evaluate((e) => window.kgp.loadExperiment(e), exp);
    assert.ok(result.ok, JSON.stringify(result.errors));
    await page.evaluate(() => window.kgp.runGenerations(4));
    writeFileSync(join(dir, 'exp.json'), JSON.stringify(exp));
    assert.equal(await page.evaluate(() => window.kgp.statsCsv()), kgpRunCsv(join(dir, 'exp.json'), 4));
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
  await page.close();
});

test('a share link round-trips the edited experiment, seed included', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  exp.seed = 42;
  exp.world.objects.push({ type: 'cork', pos: [111, 222] });
  assert.ok((await page.evaluate((e) => window.kgp.loadExperiment(e), exp)).ok);
  assert.ok((await page.evaluate(() => window.kgp.setFitness('param alpha = 3;\nalpha * (m1 + m2)'))).ok);
  const link = await page.evaluate(() => window.kgp.shareLink());
  assert.match(link, /#v1\.[A-Za-z0-9_-]+$/);
  const sent = await page.evaluate(() => window.kgp.experimentJson());

  const other = await openApp(app.browser.context, link);
  assert.equal(await other.page.evaluate(() => window.kgp.experimentJson()), sent);
  const state = await other.page.evaluate(() => window.kgp.state());
  assert.ok(state.objects.some((o) => o.type === 'cork' && o.x === 111 && o.y === 222));
  assert.deepEqual(other.errors, []);
  await other.page.close();

  // A link made elsewhere: standard deflate-raw, an unknown field (ignored), missing fields
  // (defaulted: the seed is 1 and the method tree).
  const minimal = { kgp: 'experiment/1', name: 'minimal', world: exp.world, task: { source: exp.task.source },
                    from_the_future: true };
  const packed = zlib.deflateRawSync(Buffer.from(JSON.stringify(minimal))).toString('base64url');
  const third = await openApp(app.browser.context, app.server.url + '#v1.' + packed);
  const loaded = JSON.parse(await third.page.evaluate(() => window.kgp.experimentJson()));
  assert.equal(loaded.name, 'minimal');
  assert.equal(loaded.seed, 1);
  assert.equal(loaded.method.name, 'tree');
  await third.page.close();
  await page.close();
});

test('an edited fitness script takes effect in the running evolution', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  await page.evaluate(() => window.kgp.runGenerations(1));
  const bad = await page.evaluate(() => window.kgp.setFitness('1 +'));
  assert.equal(bad.ok, false);
  assert.ok(bad.errors.length > 0);
  assert.ok((await page.evaluate(() => window.kgp.setFitness('42'))).ok);
  await page.evaluate(() => window.kgp.runGenerations(1));
  const rows = (await page.evaluate(() => window.kgp.statsCsv())).trim().split('\n');
  assert.equal(rows.length, 3);
  assert.notEqual(rows[1].split(',')[1], '42');
  assert.equal(rows[2].split(',')[1], '42');  // best_fitness
  assert.equal(rows[2].split(',')[2], '42');  // avg_fitness
  assert.match(await page.evaluate(() => window.kgp.experimentJson()), /"source": "42"/);
  await page.close();
});

test('a brick dragged with the mouse moves in state()', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const before = await page.evaluate(() => window.kgp.state());
  const index = before.objects.findIndex((o) => o.type === 'brick');
  const brick = before.objects[index];
  const from = await page.evaluate(([x, y]) => window.kgp.worldToClient(x, y), [brick.x, brick.y]);
  const to = await page.evaluate(([x, y]) => window.kgp.worldToClient(x, y), [brick.x + 150, brick.y - 100]);
  await page.mouse.move(from.x, from.y);
  await page.waitForTimeout(100);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) {
    await page.mouse.move(from.x + (to.x - from.x) * i / 10, from.y + (to.y - from.y) * i / 10);
    await page.waitForTimeout(60);
  }
  await page.mouse.up();
  await page.waitForTimeout(200);
  const moved = (await page.evaluate(() => window.kgp.state())).objects[index];
  assert.ok(Math.abs(moved.x - (brick.x + 150)) < 10, `x ${brick.x} -> ${moved.x}`);
  assert.ok(Math.abs(moved.y - (brick.y - 100)) < 10, `y ${brick.y} -> ${moved.y}`);
  // The edit is part of the experiment the app exports (and shares).
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  assert.ok(Math.abs(exp.world.objects[index].pos[0] - moved.x) < 1e-9);
  await page.close();
});

test('keyboard shortcuts: space plays and pauses, "." steps, "r" resets', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  await page.mouse.click(5, 890);  // focus the canvas outside any window
  await page.keyboard.press('Space');
  await page.waitForFunction(() => window.kgp.state().running);
  await page.keyboard.press('Space');
  await page.waitForFunction(() => !window.kgp.state().running);
  const x0 = (await page.evaluate(() => window.kgp.state())).robots[0].x;
  await page.keyboard.press('r');
  await page.waitForTimeout(100);
  await page.keyboard.press('.');
  await page.waitForTimeout(100);
  const s = await page.evaluate(() => window.kgp.state());
  assert.equal(s.running, false);
  assert.equal(s.generation, 0);
  assert.ok(typeof x0 === 'number');
  await page.close();
});

// The page's frame rate over `ms` (the app's own is per second).
function pageFps(page, ms) {
  return page.evaluate((ms) => new Promise((resolve) => {
    let frames = 0;
    const t0 = performance.now();
    const tick = () => {
      frames++;
      if (performance.now() - t0 < ms) requestAnimationFrame(tick);
      else resolve(frames / ((performance.now() - t0) / 1000));
    };
    requestAnimationFrame(tick);
  }), ms);
}

// Turbo must not starve the display: it keeps 30 fps, or where the browser draws slower than
// that even with nothing running (software rendering), at least 3/4 of that idle rate.
test('turbo keeps the display responsive at full evolution speed', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  // Turbo can finish the preset's 100 generations within a second or two: give it room.
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  exp.evolution.generations = 100000;
  assert.ok((await page.evaluate((e) => window.kgp.loadExperiment(e), exp)).ok);
  await page.waitForTimeout(500);
  const idle = await pageFps(page, 2000);
  await page.evaluate(() => { window.kgp.setSpeed(4); window.kgp.start(); });
  await page.waitForTimeout(1500);
  const g0 = (await page.evaluate(() => window.kgp.state())).generation;
  const fps = await pageFps(page, 4000);
  const s = await page.evaluate(() => window.kgp.state());
  const perSecond = (s.generation - g0) / 4;
  console.log(`turbo: ${fps.toFixed(1)} fps (idle ${idle.toFixed(1)}, app ${s.fps.toFixed(1)}), ` +
              `${s.stepsPerSecond.toFixed(0)} control steps/s, ${perSecond.toFixed(2)} generations/s`);
  await shot(page, 'web-turbo.png');
  assert.ok(fps > Math.min(30, 0.75 * idle), `fps ${fps} (idle ${idle})`);
  assert.ok(s.generation > g0, 'evolution did not advance');
  await page.close();
});

test('compare mode runs every method on the same task and seed', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  await page.evaluate(() => window.kgp.compare(true));
  await page.evaluate(() => window.kgp.runGenerations(2));
  const runs = await page.evaluate(() => window.kgp.compareState());
  assert.ok(runs.length >= 2, `methods: ${runs.map((r) => r.method)}`);
  for (const r of runs) assert.equal(r.generation, 2, r.method);
  const tree = runs.find((r) => r.method === 'tree');
  assert.equal(tree.statsCsv, kgpRunCsv(START_HERE, 2));
  await page.waitForTimeout(300);
  await shot(page, 'web-compare.png');
  await page.evaluate(() => window.kgp.compare(false));
  await page.evaluate(() => window.kgp.runGenerations(1));
  await page.evaluate(() => window.kgp.watchBest());
  await page.waitForTimeout(1500);
  await shot(page, 'web-watch.png');
  assert.deepEqual(errors, []);
  await page.close();
});

test('high-DPI: the canvas has device pixels and the world lands where worldToClient says', async () => {
  const hidpi = await launch({ width: 1280, height: 800, scale: 2 });
  try {
    const { page, errors } = await openApp(hidpi.context, app.server.url);
    await page.waitForTimeout(300);
    const size = await page.evaluate(() => {
      const c = document.getElementById('canvas');
      return { w: c.width, h: c.height, cssW: c.getBoundingClientRect().width, cssH: c.getBoundingClientRect().height };
    });
    assert.equal(size.cssW, 1280);
    assert.equal(size.cssH, 800);
    assert.equal(size.w, 2560);
    assert.equal(size.h, 1600);
    const img = await shot(page, 'web-hidpi.png');
    assert.equal(img.width, 2560);
    const corner = await page.evaluate(() => window.kgp.worldToClient(12, 12));
    assert.ok(near(img.pixel(corner.x * 2, corner.y * 2), [236, 232, 222]), `floor: ${img.pixel(corner.x * 2, corner.y * 2)}`);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    await hidpi.close();
  }
});

test('touch: dragging a brick with a finger moves it', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const cdp = await app.browser.context.newCDPSession(page);
  await cdp.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
  const before = await page.evaluate(() => window.kgp.state());
  const index = before.objects.findIndex((o) => o.type === 'brick');
  const brick = before.objects[index];
  const from = await page.evaluate(([x, y]) => window.kgp.worldToClient(x, y), [brick.x, brick.y]);
  const to = await page.evaluate(([x, y]) => window.kgp.worldToClient(x, y), [brick.x - 100, brick.y + 80]);
  const touch = (type, p) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: p ? [{ x: p.x, y: p.y }] : [] });
  await touch('touchStart', from);
  await page.waitForTimeout(100);
  for (let i = 1; i <= 10; i++) {
    await touch('touchMove', { x: from.x + (to.x - from.x) * i / 10, y: from.y + (to.y - from.y) * i / 10 });
    await page.waitForTimeout(60);
  }
  await touch('touchEnd');
  await page.waitForTimeout(200);
  const moved = (await page.evaluate(() => window.kgp.state())).objects[index];
  assert.ok(Math.abs(moved.x - (brick.x - 100)) < 10, `x ${brick.x} -> ${moved.x}`);
  assert.ok(Math.abs(moved.y - (brick.y + 80)) < 10, `y ${brick.y} -> ${moved.y}`);
  await page.close();
});

test('a link over 2000 characters warns and offers the experiment as a file', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  let seed = 12345;
  const next = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648;
  for (let i = 0; i < 300; i++) exp.world.objects.push({ type: 'cork', pos: [20 + 960 * next(), 20 + 960 * next()] });
  assert.ok((await page.evaluate((e) => window.kgp.loadExperiment(e), exp)).ok);
  await page.evaluate(() => window.kgpShell.shareLink(window.kgp.experimentJson()));  // the Share link button
  await page.waitForSelector('#share', { state: 'visible' });
  const link = await page.inputValue('#share-link');
  assert.ok(link.length > 2000, `length ${link.length}`);
  assert.equal(await page.isVisible('#share-warn'), true);
  assert.equal(await page.isVisible('#share-file'), true);
  // The page's own text field keeps its keys (GLFW would swallow Backspace and Tab).
  await page.evaluate(() => { const i = document.getElementById('share-link'); i.readOnly = false; i.value = 'abc'; i.focus(); });
  await page.keyboard.press('End');
  await page.keyboard.press('Backspace');
  assert.equal(await page.inputValue('#share-link'), 'ab');
  await page.click('#share-close');
  assert.equal(await page.isVisible('#share'), false);
  await page.close();
});

test("a run's stats.csv and a report's summary.json open in the Results window", async () => {
  const out = kgpRun('assets/experiments/wall_arl.json', 3);
  try {
    kgp(['report', join(out, 'run'), '-o', join(out, 'report.html')]);
    const { page, errors } = await openApp(app.browser.context, app.server.url);
    const before = await page.evaluate(() => window.kgp.state());
    // Through the page's file input, as the Open... button does.
    await page.setInputFiles('#open-file', join(out, 'summary.json'));
    await page.waitForFunction(() => window.kgp.results().kind === 'summary');
    const summary = await page.evaluate(() => window.kgp.results());
    assert.deepEqual(summary.tasks, ['wall']);
    assert.deepEqual(summary.methods, ['arl']);
    assert.equal(summary.runs, 1);
    assert.deepEqual(summary.table[0].paper, ['excellent', 'excellent', 'excellent']);
    await new Promise((r) => setTimeout(r, 300));
    await shot(page, 'results-summary.png');

    await page.setInputFiles('#open-file', join(out, 'run/stats.csv'));
    await page.waitForFunction(() => window.kgp.results().kind === 'stats');
    const stats = await page.evaluate(() => window.kgp.results());
    assert.equal(stats.generations, 3);
    assert.ok(stats.columns.includes('function_set') && stats.columns.includes('avg_ec'), stats.columns.join());

    // A damaged file is refused with its name and place, and the Results window keeps the last one.
    const bad = await page.evaluate(() => window.kgp.openFile('bad/summary.json', '{"kgp": "report/1", "groups": 3}'));
    assert.equal(bad.ok, false);
    assert.match(bad.errors[0], /^bad\/summary\.json: \/missing_runs: expected a whole number/);
    assert.equal((await page.evaluate(() => window.kgp.results())).kind, 'stats');
    // The run behind it is untouched.
    assert.equal((await page.evaluate(() => window.kgp.state())).experiment, before.experiment);
    assert.deepEqual(errors, []);
    await page.close();
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
});
