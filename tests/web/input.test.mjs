// Browser tests of input that cannot hurt: the mouse wheel in every delta mode zooms the world
// view the right way and within limits, Fit shows the whole arena again, and a stretch of random
// input — wheel events of every mode and size (notches, trackpad fractions, flings) anywhere on
// the page, clicks, drags, keys and window resizes — ends with no page error, the viewer still
// answering and running. KGP_INPUT_SECONDS sets the random stretch (default 60).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useApp } from './harness.mjs';

const SECONDS = Number(process.env.KGP_INPUT_SECONDS || 60);
const app = useApp({ width: 1280, height: 800 });

// A wheel event as a browser sends it (deltaMode 0: pixels, 1: lines, 2: pages) at (x, y).
function wheel(page, x, y, deltaY, deltaMode = 0, deltaX = 0) {
  return page.evaluate(([x, y, deltaX, deltaY, deltaMode]) => {
    const canvas = document.getElementById('canvas');
    canvas.dispatchEvent(new WheelEvent('wheel', { clientX: x, clientY: y, deltaX, deltaY, deltaMode, bubbles: true, cancelable: true }));
  }, [x, y, deltaX, deltaY, deltaMode]);
}

const state = (page) => page.evaluate(() => window.kgp.state());
const frames = (page, n = 3) => page.evaluate((n) => new Promise((done) => {
  const next = (k) => (k === 0 ? done() : requestAnimationFrame(() => next(k - 1)));
  next(n);
}), n);

// The mouse at (x, y), seen by the viewer (it learns the position from mouse moves).
async function hover(page, x, y) {
  await page.mouse.move(x, y);
  await frames(page, 2);
}

// The zoom after one wheel event over the middle of the world view, from a fitted view.
async function zoomAfter(page, deltaY, deltaMode) {
  const { view } = await state(page);
  await hover(page, view.x + view.width / 2, view.y + view.height / 2);
  await wheel(page, view.x + view.width / 2, view.y + view.height / 2, deltaY, deltaMode);
  await frames(page);
  return (await state(page)).view.zoom;
}

async function fit(page) {
  const { view } = await state(page);
  await page.mouse.click(view.x + view.width - 16, view.y + 12);  // the Fit button
  await frames(page);
}

test('the wheel zooms the world in when turned up, by one step a notch in every mode, within limits', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  await frames(page);
  assert.equal((await state(page)).view.zoom, 1, 'the view starts fitted');
  const notch = await zoomAfter(page, -100, 0);  // one notch up, as Chrome sends it
  assert.ok(notch > 1.1 && notch < 1.5, `one notch zoomed by ${notch}`);
  await fit(page);
  assert.equal((await state(page)).view.zoom, 1, 'Fit shows the whole arena again');
  assert.equal(await zoomAfter(page, -3, 1), notch, 'three lines (Firefox) are one notch');
  await fit(page);
  assert.ok(Math.abs(await zoomAfter(page, -1, 2) - notch ** 3) < 1e-9, 'a page is three notches');
  await fit(page);
  assert.ok((await zoomAfter(page, 100, 0)) < 1, 'wheel down zooms out');
  await fit(page);
  const trackpad = await zoomAfter(page, -4, 0);  // a trackpad's small step
  assert.ok(trackpad > 1 && trackpad < notch, `a trackpad step zoomed by ${trackpad}`);
  const middle = (await state(page)).view;
  await hover(page, middle.x + middle.width / 2, middle.y + middle.height / 2);
  for (let i = 0; i < 60; ++i) await wheel(page, 0, 0, -1e9, 0);  // a fling far beyond any limit
  await frames(page);
  const view = (await state(page)).view;
  assert.ok(view.zoom <= 40 && view.zoom > 30, `zoomed in to ${view.zoom}`);
  await hover(page, view.x + 40, view.y + 40);
  for (let i = 0; i < 60; ++i) await wheel(page, 0, 0, 1e9, 2);
  await frames(page);
  assert.equal((await state(page)).view.zoom, 0.25, 'zoomed out no further than a quarter');
  await page.evaluate(() => window.kgp.reset());
  await frames(page);
  assert.equal((await state(page)).view.zoom, 1, 'Reset fits the arena');
  assert.equal(await page.isVisible('#stopped'), false);
  assert.deepEqual(errors, []);
});

// Deterministic pseudo-random numbers, so a failure can be replayed.
function random(seed) {
  let s = seed >>> 0;
  return () => ((s = (Math.imul(s, 1664525) + 1013904223) >>> 0) / 2 ** 32);
}

test(`${SECONDS} s of random input leave the viewer working`, { timeout: (SECONDS + 120) * 1000 }, async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  page.on('filechooser', () => {});  // "Open..." may be clicked: leave the chooser unanswered
  const rnd = random(20261222);
  const pick = (list) => list[Math.floor(rnd() * list.length)];
  const sizes = [[1280, 800], [1920, 1080], [390, 844], [800, 600], [1024, 700]];
  const keys = ['Space', 'KeyR', 'KeyS', 'KeyP', 'Digit1', 'Digit3', 'Digit5', 'Escape', 'Tab', 'ArrowLeft', 'ArrowDown',
                'Delete', 'Backspace', 'Enter', 'KeyA', 'KeyZ', 'Equal', 'Minus'];
  let [width, height] = sizes[0];
  const deadline = Date.now() + SECONDS * 1000;
  let actions = 0;
  await page.evaluate(() => { window.kgp.setSpeed(2); window.kgp.start(); });
  while (Date.now() < deadline) {
    const x = rnd() * width, y = rnd() * height, kind = rnd();
    if (kind < 0.35) {
      const mode = pick([0, 0, 1, 2]);
      const size = pick([0.5, 3, 40, 100, 120, 300, 1e4, 1e7]);
      await wheel(page, x, y, (rnd() < 0.5 ? -1 : 1) * size, mode, rnd() < 0.2 ? size : 0);
    } else if (kind < 0.6) {
      await page.mouse.click(x, y, { button: pick(['left', 'left', 'right', 'middle']) });
    } else if (kind < 0.75) {
      await page.mouse.move(x, y);
      await page.mouse.down({ button: pick(['left', 'right']) });
      await page.mouse.move(rnd() * width, rnd() * height, { steps: 4 });
      await page.mouse.up({ button: 'left' });
      await page.mouse.up({ button: 'right' });
    } else if (kind < 0.95) {
      await page.keyboard.press(pick(keys));
    } else {
      [width, height] = pick(sizes);
      await page.setViewportSize({ width, height });
    }
    if (++actions % 25 === 0) {
      await page.evaluate(() => { document.getElementById('share').style.display = 'none'; });  // a dialog the clicks opened
      const s = await state(page);  // still answering
      assert.ok(s.view.zoom >= 0.25 && s.view.zoom <= 40, `zoom ${s.view.zoom}`);
      assert.equal(await page.isVisible('#stopped'), false, `the viewer stopped after ${actions} actions`);
    }
  }
  await page.setViewportSize({ width: 1280, height: 800 });
  await page.evaluate(() => { window.kgp.pause(); window.kgp.reset(); window.kgp.setSpeed(3); window.kgp.start(); });
  const x0 = (await state(page)).robots[0].x;
  await page.waitForFunction((x) => Math.abs(window.kgp.state().robots[0].x - x) > 1, x0, { timeout: 20000 });
  assert.equal(await page.isVisible('#stopped'), false);
  assert.deepEqual(errors, [], `${actions} actions`);
});

test('a trap inside the module shows the stop with Reload and the experiment link', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  await page.evaluate(() => setTimeout(() => { throw new WebAssembly.RuntimeError('divide by zero'); }));
  await page.waitForSelector('#stopped', { state: 'visible', timeout: 5000 });
  assert.match(await page.textContent('#stopped-what'), /divide by zero/);
  await page.waitForSelector('#stopped-link', { state: 'visible', timeout: 5000 });
  assert.match(await page.getAttribute('#stopped-link', 'href'), /#v1\./);
  assert.equal(await page.isVisible('#stopped-reload'), true);
});
