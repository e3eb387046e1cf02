// Browser tests of the viewer as a lesson: the page opens on Start here, every lesson opens
// from a link (and the address follows the lesson open), the first generation is plotted
// soon after Play, runs go on past their limit with Continue, edits of the Experiment panel
// wait until applied, compare mode exports what its runs hold, and the layout switches to one
// window at a time on a phone and with large text.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { SOURCE, openApp, useApp } from './harness.mjs';

const app = useApp({ width: 1280, height: 800 });
const state = (page) => page.evaluate(() => window.kgp.state());
/** The lesson ids of assets/lessons (NN-id.md), in menu order. */
const LESSONS = readdirSync(join(SOURCE, 'assets/lessons')).filter((f) => f.endsWith('.md')).sort()
  .map((f) => f.replace(/^\d+-/, '').replace(/\.md$/, ''));

test('the page opens on Start here, and the address names the lesson', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  const s = await state(page);
  assert.equal(s.lesson, 'start-here');
  assert.equal(s.method, 'tree');
  assert.equal(s.running, false);
  await page.waitForFunction(() => window.location.hash === '#lesson=start-here', null, { timeout: 5000 });
  assert.deepEqual(await page.evaluate(() => window.kgp.lessons()), LESSONS);
  assert.deepEqual(errors, []);
  await page.close();
});

test('every lesson opens from its link and runs', async () => {
  assert.ok(LESSONS.length >= 5, `lessons: ${LESSONS}`);
  for (const id of LESSONS) {
    const { page, errors } = await openApp(app.browser.context, `${app.server.url}#lesson=${id}`);
    const s = await state(page);
    assert.equal(s.lesson, id);
    assert.equal(s.message.error, false, `${id}: ${s.message.text}`);
    await page.evaluate(() => window.kgp.step(20));
    const compared = await page.evaluate(() => window.kgp.compareState());
    if (compared.length > 0) {  // a lesson in compare mode: the methods' runs drive
      assert.equal(compared.length, 5, id);
    } else {
      const after = await state(page);
      assert.notDeepEqual(after.robots[0], s.robots[0], `${id}: the robot did not move`);
    }
    assert.deepEqual(errors, [], id);
    await page.close();
  }
});

test('a link to no lesson says which lessons there are; the menu opens another', async () => {
  const { page, errors } = await openApp(app.browser.context, `${app.server.url}#lesson=no-such-thing`);
  const s = await state(page);
  assert.equal(s.message.error, true);
  assert.match(s.message.text, /names no lesson "no-such-thing". The lessons are: start-here, /);
  assert.equal(s.lesson, 'start-here');
  assert.equal(await page.evaluate(() => window.kgp.openLesson('walls')), true);
  await page.waitForFunction(() => window.location.hash === '#lesson=walls', null, { timeout: 5000 });
  assert.equal((await state(page)).lesson, 'walls');
  assert.deepEqual(errors, []);
  await page.close();
});

test('after Play on Start here the first generation is plotted and the robot drives', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  const x0 = (await state(page)).robots[0];
  await page.evaluate(() => window.kgp.start());
  await page.waitForFunction(() => window.kgp.state().generation >= 1, null, { timeout: 60000, polling: 100 });
  const s = await state(page);
  assert.equal(s.running, true);
  assert.notDeepEqual(s.robots[0], x0);
  assert.ok(Number.isFinite(s.bestFitness) && s.bestFitness !== 0, `best ${s.bestFitness}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Continue goes on past the generation limit', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  assert.ok(await page.evaluate(() => window.kgp.editDraft({ evolution: { generations: 1 } })));
  assert.ok(await page.evaluate(() => window.kgp.applyDraft()));
  await page.evaluate(() => window.kgp.runGenerations(1));
  await page.evaluate(() => window.kgp.start());  // at the limit: says so, stays paused
  let s = await state(page);
  assert.equal(s.running, false);
  assert.match(s.message.text, /Continue goes on/);
  await page.evaluate(() => { window.kgp.setSpeed(4); window.kgp.continueRun(); });
  await page.waitForFunction(() => window.kgp.state().generation >= 2, null, { timeout: 60000, polling: 100 });
  s = await state(page);
  assert.equal(s.lesson, 'start-here', 'applying the edits keeps the lesson');
  assert.equal(JSON.parse(await page.evaluate(() => window.kgp.experimentJson())).evolution.generations, 2);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a method chosen in the Experiment panel waits for Apply and restart, then is in force', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  assert.ok(await page.evaluate(() => window.kgp.editDraft({ method: { name: 'linear' } })));
  let s = await state(page);
  assert.equal(s.pending, true);
  assert.equal(s.method, 'tree', 'nothing changes before Apply');
  await page.evaluate(() => window.kgp.reset());
  assert.equal((await state(page)).method, 'tree', 'Reset restarts what is in force');
  assert.ok(await page.evaluate(() => window.kgp.applyDraft()));
  s = await state(page);
  assert.equal(s.method, 'linear');
  assert.equal(s.pending, false);
  await page.evaluate(() => window.kgp.runGenerations(1));
  const best = JSON.parse(await page.evaluate(() => window.kgp.bestControllerJson()));
  assert.equal(best.method, 'linear', 'the champion is a linear program');
  assert.deepEqual(errors, []);
  await page.close();
});

test("compare mode's export holds each method's statistics and numbers its own progress", async () => {
  const { page, errors } = await openApp(app.browser.context, `${app.server.url}#lesson=methods`);
  assert.equal(await page.evaluate(() => window.kgp.state().lesson), 'methods');
  await page.evaluate(() => window.kgp.runGenerations(1));
  const runs = await page.evaluate(() => window.kgp.compareState());
  assert.equal(runs.length, 5);
  const csv = await page.evaluate(() => window.kgp.compareCsv());
  const lines = csv.trim().split('\n');
  assert.match(lines[0], /^method,generation,/);
  for (const run of runs) {
    const rows = run.statsCsv.trim().split('\n').slice(1);
    assert.equal(rows.length, 1, run.method);
    assert.ok(lines.includes(`${run.method},${rows[0]}`), `${run.method}'s row`);
  }
  // Export comparison downloads the same CSV and the experiment.
  const downloads = [];
  page.on('download', (d) => downloads.push(d));
  await page.evaluate(() => window.kgp.exportComparison());
  for (let i = 0; i < 50 && downloads.length < 2; i++) await page.waitForTimeout(100);
  const files = {};
  for (const d of downloads) files[d.suggestedFilename()] = readFileSync(await d.path(), 'utf8');
  assert.deepEqual(Object.keys(files).sort(), ['comparison.csv', 'experiment.json']);
  assert.equal(files['comparison.csv'], csv);
  assert.equal(JSON.parse(files['experiment.json']).name, 'Five methods, one task');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a phone and large text get one window at a time', async () => {
  const page = await app.browser.context.newPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(app.server.url);
  await page.waitForFunction(() => window.kgp && window.kgp.ready, null, { timeout: 60000 });
  await page.evaluate(() => window.kgp.ready);
  await page.waitForTimeout(300);
  let s = await state(page);
  assert.equal(s.layout.narrow, true);
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.waitForTimeout(300);
  assert.equal((await state(page)).layout.narrow, false);
  await page.evaluate(() => window.kgp.setTextScale(2));
  await page.waitForTimeout(300);
  s = await state(page);
  assert.equal(s.layout.textScale, 2);
  assert.equal(s.layout.narrow, true, '200 % text on 1280 px: one window at a time');
  await page.close();
});
