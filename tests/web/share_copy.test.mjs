// Browser tests of the share box's Copy link: it copies with the Clipboard API where the page
// may use it, with the older execCommand('copy') on a plain-http page (no secure context, as
// simulated here), says "Copied" on the button for about two seconds, and where nothing can
// copy leaves the link selected with a hint to press Ctrl+C.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useApp } from './harness.mjs';

const app = useApp({ width: 1280, height: 800 });

// Opens the app with `init` run in the page before its scripts, then the share box.
async function openShareBox(init) {
  const page = await app.browser.context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  if (init) await page.addInitScript(init);
  await page.goto(app.server.url);
  await page.waitForFunction(() => window.kgp && window.kgp.ready, null, { timeout: 60000 });
  await page.evaluate(() => window.kgp.ready);
  await page.evaluate(() => {
    window.copies = [];
    document.addEventListener('copy', () => {
      const el = document.activeElement;
      window.copies.push({ id: el.id, start: el.selectionStart, end: el.selectionEnd, length: (el.value || '').length });
    });
    window.kgpShell.shareLink(window.kgp.experimentJson());
  });
  await page.waitForSelector('#share', { state: 'visible' });
  await page.waitForFunction(() => document.getElementById('share-link').value.includes('#v1.'));
  return { page, errors };
}
const label = (page) => page.textContent('#share-copy');

// No secure context: the Clipboard API is not offered.
const insecure = () => Object.defineProperty(window, 'isSecureContext', { get: () => false });

test('on a plain-http page Copy link copies the selected link and says Copied for a while', async () => {
  const { page, errors } = await openShareBox(insecure);
  await page.click('#share-copy');
  await page.waitForFunction(() => document.getElementById('share-copy').textContent === 'Copied', null, { timeout: 2000 });
  const copies = await page.evaluate(() => window.copies);
  assert.equal(copies.length, 1, 'one copy');
  assert.equal(copies[0].id, 'share-link', 'the link field was copied');
  assert.deepEqual([copies[0].start, copies[0].end], [0, copies[0].length], 'the whole link was selected');
  assert.equal(await page.isVisible('#share-hint'), false);
  await page.waitForTimeout(1500);
  assert.equal(await label(page), 'Copied', 'still says so after 1.5 s');
  await page.waitForTimeout(1200);
  assert.equal(await label(page), 'Copy link', 'back after about 2 s');
  assert.deepEqual(errors, []);
  await page.close();
});

test('where nothing can copy, the link is left selected with a hint to press Ctrl+C', async () => {
  const { page, errors } = await openShareBox(() => {
    Object.defineProperty(window, 'isSecureContext', { get: () => false });
    document.execCommand = () => false;
  });
  await page.click('#share-copy');
  await page.waitForSelector('#share-hint', { state: 'visible', timeout: 2000 });
  assert.match(await page.textContent('#share-hint'), /Ctrl\+C/);
  assert.equal(await label(page), 'Copy link');
  const selection = await page.evaluate(() => {
    const input = document.getElementById('share-link');
    return { focused: document.activeElement === input, start: input.selectionStart, end: input.selectionEnd, length: input.value.length };
  });
  assert.ok(selection.focused, 'the link field has the focus');
  assert.deepEqual([selection.start, selection.end], [0, selection.length], 'the whole link is selected');
  assert.deepEqual(errors, []);
  await page.close();
});

test('in a secure context Copy link puts the link on the clipboard', async () => {
  await app.browser.context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: app.server.url });
  const { page, errors } = await openShareBox();
  await page.click('#share-copy');
  await page.waitForFunction(() => document.getElementById('share-copy').textContent === 'Copied', null, { timeout: 2000 });
  const [link, clipboard] = await page.evaluate(async () => [document.getElementById('share-link').value, await navigator.clipboard.readText()]);
  assert.equal(clipboard, link);
  assert.deepEqual(errors, []);
  await page.close();
});
