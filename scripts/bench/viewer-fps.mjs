// Measures the web viewer's frame rate in headless Chromium (software WebGL through SwiftShader,
// as the browser tests run it) at 1280×800: a bare WebGL2 page that only clears its canvas each
// animation frame (what the browser itself manages), then the viewer paused with no input,
// evolving at × 10 and in turbo. For each: animation frames per second counted in the page,
// the viewer's own fps (state().fps: frames it ran) and, where the build reports it
// (kgp.framesDrawn), the frames it drew. Also the page's load time (navigation start to
// window.kgp.ready, least of a few loads), and on the lesson the page opens on (Start here, at
// its own speed): the time from Play to the first generation finished (and plotted) and the
// generations finished in the first 30 s. Prints a table; see scripts/bench/viewer-fps.
//   node scripts/bench/viewer-fps.mjs SECONDS WEB_APP_DIR...   (several: one table each, same run)
import { resolve } from 'node:path';
import { launch, serve } from '../../tests/web/harness.mjs';

const [secondsArg, ...appDirs] = process.argv.slice(2);
if (!appDirs.length || !(Number(secondsArg) > 0)) {
  console.error('usage: node scripts/bench/viewer-fps.mjs SECONDS WEB_APP_DIR...');
  process.exit(2);
}
const SECONDS = Number(secondsArg);
const LOADS = 3;

const BARE_PAGE = `<!doctype html><canvas id="c" width="1280" height="800"></canvas><script>
  const gl = document.getElementById('c').getContext('webgl2');
  let t = 0;
  (function frame() { t += 0.01; gl.clearColor(t % 1, 0.2, 0.3, 1); gl.clear(gl.COLOR_BUFFER_BIT); requestAnimationFrame(frame); })();
</script>`;

/** Animation frames per second in `page` over `seconds`, and the frames kgp drew meanwhile. */
function measure(page, seconds) {
  return page.evaluate((ms) => new Promise((done) => {
    const drawn = () => (window.kgp && window.kgp.framesDrawn ? window.kgp.framesDrawn() : NaN);
    const d0 = drawn();
    let frames = 0;
    const t0 = performance.now();
    const tick = () => {
      frames++;
      const elapsed = performance.now() - t0;
      if (elapsed < ms) requestAnimationFrame(tick);
      else done({ raf: frames / (elapsed / 1000), drawn: (drawn() - d0) / (elapsed / 1000) });
    };
    requestAnimationFrame(tick);
  }), seconds * 1000);
}

/** Opens the viewer; resolves to {page, loadMs} (navigation start to window.kgp.ready). */
async function openViewer(context, url) {
  const page = await context.newPage();
  await page.addInitScript(() => {
    const poll = setInterval(() => {
      if (!window.kgp) return;
      clearInterval(poll);
      window.kgp.ready.then(() => { window.kgpReadyAt = performance.now(); });
    }, 1);
  });
  await page.goto(url);
  await page.waitForFunction(() => window.kgpReadyAt !== undefined, null, { timeout: 120000 });
  return { page, loadMs: await page.evaluate(() => window.kgpReadyAt) };
}

/** The viewer in one mode: {raf, drawn, app} after it has settled. */
async function viewerRow(page, setup) {
  await page.evaluate(setup);
  await page.waitForTimeout(1500);
  const m = await measure(page, SECONDS);
  return { ...m, app: (await page.evaluate(() => window.kgp.state())).fps };
}

/** The bare page's row: what the browser manages with nothing but a clear each frame. */
async function bareRow(context) {
  const bare = await context.newPage();
  await bare.setContent(BARE_PAGE);
  await bare.waitForTimeout(1000);
  const row = { ...(await measure(bare, SECONDS)), drawn: NaN, app: NaN };
  await bare.close();
  return row;
}

const LESSON_SECONDS = 30;

/** On the page's first lesson as it opens: seconds from Play to the first generation, and the
 * generations finished LESSON_SECONDS after Play. */
async function firstLesson(page) {
  return page.evaluate((seconds) => new Promise((done) => {
    const t0 = performance.now();
    let first = NaN;
    window.kgp.start();
    const poll = setInterval(() => {
      const s = window.kgp.state(), t = (performance.now() - t0) / 1000;
      if (s.generation >= 1 && !Number.isFinite(first)) first = t;
      if (t < seconds) return;
      clearInterval(poll);
      window.kgp.pause();
      done({ lesson: s.lesson, first, generations: s.generation });
    }, 20);
  }), LESSON_SECONDS);
}

/** The viewer built in `appDir`: its rows, load times and the generation it reached. */
async function measureViewer(context, appDir) {
  const server = await serve(resolve(appDir));
  const loads = [];
  let page = null;
  for (let i = 0; i < LOADS; i++) {
    if (page) await page.close();
    const opened = await openViewer(context, server.url);
    page = opened.page;
    loads.push(opened.loadMs);
  }
  const lesson = await firstLesson(page);
  // Long enough that no mode reaches the preset's last generation during the measurement.
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  exp.evolution.generations = 100000;
  await page.evaluate((e) => window.kgp.loadExperiment(e), exp);
  const rows = [];
  rows.push(['viewer paused, no input', await viewerRow(page, () => window.kgp.pause())]);
  rows.push(['viewer x 10', await viewerRow(page, () => { window.kgp.setSpeed(1); window.kgp.start(); })]);
  rows.push(['viewer turbo', await viewerRow(page, () => { window.kgp.setSpeed(4); window.kgp.start(); })]);
  await page.close();
  await server.close();
  return { rows, loads, lesson };
}

const browser = await launch({ width: 1280, height: 800 });
const cell = (v) => (Number.isFinite(v) ? v.toFixed(1) : '—').padStart(12);
const line = (name, r) => console.log(`${name.padEnd(26)}${cell(r.raf)}${cell(r.app)}${cell(r.drawn)}`);
console.log(`headless Chromium, SwiftShader WebGL2, 1280x800, ${SECONDS} s a row (frames per second):`);
console.log(`${''.padEnd(26)}${'rAF'.padStart(12)}${'app fps'.padStart(12)}${'drawn'.padStart(12)}`);
line('bare WebGL2 page', await bareRow(browser.context));
for (const dir of appDirs) {
  const { rows, loads, lesson } = await measureViewer(browser.context, dir);
  console.log(`${dir}:`);
  for (const [name, r] of rows) line(`  ${name}`, r);
  console.log(`  load (navigation start to kgp.ready): least ${Math.min(...loads).toFixed(0)} ms of ${loads.map((ms) => ms.toFixed(0)).join(', ')}`);
  console.log(`  lesson "${lesson.lesson || '(none)'}": first generation ${lesson.first.toFixed(2)} s after Play, ` +
              `${lesson.generations} generations in the first ${LESSON_SECONDS} s`);
}
await browser.close();
