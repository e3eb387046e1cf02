// Browser tests of drawing only when the picture can change (web/main.cpp): a paused viewer
// left alone draws no frames; a mouse move, an API call and a running evolution draw, and the
// viewer settles back to idle afterwards — with the paused state drawn before it does.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { openApp, useApp } from './harness.mjs';

const app = useApp({ width: 1280, height: 800 });

const drawn = (page) => page.evaluate(() => window.kgp.framesDrawn());
// Frames drawn while `during` runs and `ms` after it.
async function framesWhile(page, ms, during = async () => {}) {
  const before = await drawn(page);
  await during();
  await page.waitForTimeout(ms);
  return (await drawn(page)) - before;
}
// Waits out the settling frames that follow any change (half a second in web/main.cpp).
const settle = (page) => page.waitForTimeout(1200);

test('a paused viewer with no input draws no frames, and draws again on input', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  assert.ok(await drawn(page) > 0, 'the first frames were drawn');
  await settle(page);
  assert.ok(await framesWhile(page, 2000) <= 1, 'paused and left alone, it idles');
  const moved = await framesWhile(page, 300, async () => {
    for (let i = 0; i < 10; ++i) await page.mouse.move(600 + 10 * i, 400);
  });
  assert.ok(moved >= 3, `a mouse move drew ${moved} frames`);
  await settle(page);
  assert.ok(await framesWhile(page, 1000) <= 1, 'idle again after the mouse stopped');
  const wheel = await framesWhile(page, 300, () => page.mouse.wheel(0, -100));
  assert.ok(wheel >= 1, 'the wheel draws');
  await settle(page);
  const stepped = await framesWhile(page, 300, () => page.evaluate(() => window.kgp.step(5)));
  assert.ok(stepped >= 1, 'an API call draws');
  await settle(page);
  const key = await framesWhile(page, 300, () => page.keyboard.press('Shift'));
  assert.ok(key >= 1, 'a key draws');
  assert.deepEqual(errors, []);
  await page.close();
});

test('evolution draws every frame, and the viewer idles once it stops', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  await settle(page);
  await page.evaluate(() => { window.kgp.setSpeed(1); window.kgp.start(); });
  const running = await framesWhile(page, 2000);
  assert.ok(running >= 20, `x 10 drew ${running} frames in 2 s`);
  await page.evaluate(() => window.kgp.pause());
  await settle(page);
  assert.ok(await framesWhile(page, 2000) <= 1, 'idle once paused');
  // runGenerations polls kgp_busy every animation frame: it must still finish, and the paused
  // state it ends in must be drawn (turbo skips drawing most frames while it runs).
  const before = await drawn(page);
  const s = await page.evaluate(() => window.kgp.runGenerations(1));
  assert.equal(s.generation, 1);
  assert.equal(s.running, false);
  const after = await framesWhile(page, 400);
  assert.ok(after >= 1, `the paused state was drawn after runGenerations (${after} frames)`);
  assert.ok(await drawn(page) > before);
  await settle(page);
  assert.ok(await framesWhile(page, 1500) <= 1, 'idle after runGenerations');
  assert.deepEqual(errors, []);
  await page.close();
});
