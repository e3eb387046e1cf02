// Browser tests of bad input: share links that do not open, files that are not what the viewer
// reads (through the page's real file input, and dropped onto the page) and scripts that do not
// compile. Each must end with a message in the app and the app still working: state() answers,
// Play advances the run, Reset goes back to generation 0. KGP_SCREENSHOT_DIR=DIR keeps a
// 1280x800 screenshot of the app after each bad input.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import zlib from 'node:zlib';
import { SOURCE, openApp, useApp } from './harness.mjs';

const SHOTS = process.env.KGP_SCREENSHOT_DIR || null;
const app = useApp({ width: 1280, height: 800 });

const experiment = readFileSync(join(SOURCE, 'assets/experiments/obstacle_tree.json'));
const link = (bytes) => '#v1.' + zlib.deflateRawSync(bytes).toString('base64url');

// The message on show, then the app keeps working: Play advances the run, Reset restarts it.
async function checkGoesOn(page, errors, pattern, shotName) {
  const state = await page.evaluate(() => window.kgp.state());
  assert.equal(state.message.error, true, `no error message: ${JSON.stringify(state.message)}`);
  assert.match(state.message.text, pattern);
  await page.waitForTimeout(150);  // drawn
  if (SHOTS) writeFileSync(join(SHOTS, shotName), await page.screenshot());
  const x0 = state.robots[0].x;
  await page.evaluate(() => { window.kgp.setSpeed(3); window.kgp.start(); });
  await page.waitForFunction((x) => Math.abs(window.kgp.state().robots[0].x - x) > 1, x0, { timeout: 20000 });
  await page.evaluate(() => { window.kgp.pause(); window.kgp.reset(); window.kgp.setSpeed(1); });
  const after = await page.evaluate(() => window.kgp.state());
  assert.equal(after.generation, 0);
  assert.equal(await page.isVisible('#stopped'), false, 'the viewer stopped');
  assert.deepEqual(errors, []);
}

test('a share link that does not open says why, and the default experiment runs', async () => {
  const good = zlib.deflateRawSync(Buffer.from(JSON.stringify(JSON.parse(experiment)))).toString('base64url');
  const bomb = zlib.deflateRawSync(Buffer.alloc(32 << 20, 32), { level: 9 }).toString('base64url');
  const cases = [
    ['cut', '#v1.' + good.slice(0, 120), /share link does not open:\nThe link has been damaged or cut short/],
    ['not-base64', '#v1.abc%20def!', /share link does not open:\n.*characters a share link cannot hold/],
    ['not-deflate', '#v1.' + Buffer.from('not deflate data, just text').toString('base64url'), /does not decompress/],
    ['not-utf8', link(Buffer.from([0x7b, 0x22, 0xff, 0xfe, 0x22, 0x7d])), /not UTF-8 text/],
    ['not-json', link(Buffer.from('hello, world')), /did not load:\nshare link:1:1: invalid JSON/],
    ['bad-experiment', link(Buffer.from('{"kgp": "experiment/1", "evolution": {"population": -5}, "seed": "x"}')),
     /share link: \/evolution\/population: value -5 is out of range \[4, 100000\]\nshare link: \/seed: expected/],
    ['deep', link(Buffer.from('['.repeat(200000))), /share link:1:65: nesting deeper than 64 levels/],
    ['huge', '#v1.' + bomb, /larger than 4 MB/],
    ['version', '#v9.abc', /another version/],
  ];
  for (const [name, hash, pattern] of cases) {
    const { page, errors } = await openApp(app.browser.context, app.server.url + hash);
    const state = await page.evaluate(() => window.kgp.state());
    assert.equal(state.lesson, 'start-here', name);  // the page's first lesson
    await checkGoesOn(page, errors, pattern, `robust-link-${name}.png`);
    await page.close();
  }
});

test('the page decoder reads the links it makes and refuses damaged ones', async () => {
  const { page } = await openApp(app.browser.context, app.server.url);
  const result = await page.evaluate(async () => {
    const made = await window.kgp.shareLink();
    const hash = new URL(made).hash;
    const back = await window.kgpShareLink.decode(hash);
    const codes = {};
    for (let i = 0; i < 300; ++i) {  // each cut short, or with a character changed
      const at = 5 + ((i * 7919) % (hash.length - 5));
      const bad = i % 2 ? hash.slice(0, at) : hash.slice(0, at) + (hash[at] === 'A' ? 'B' : 'A') + hash.slice(at + 1);
      const r = await window.kgpShareLink.decode(bad);
      codes[r.ok ? 'ok' : r.code] = (codes[r.ok ? 'ok' : r.code] || 0) + 1;
    }
    const long = await window.kgpShareLink.decode('#v1.' + 'A'.repeat(window.kgpShareLink.MAX_LINK_CHARS + 4));
    return { same: back.ok && back.text === JSON.stringify(JSON.parse(window.kgp.experimentJson())), codes, long: long.code };
  });
  assert.ok(result.same);
  assert.equal(result.long, 'tooLong');
  assert.ok(result.codes.deflate > 100, JSON.stringify(result.codes));
  await page.close();
});

test('a bad file opened or dropped is refused with its name and place, and the run goes on', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  const png = Buffer.from('89504e470d0a1a0a0000000d49484452000000010000000108060000001f15c489', 'hex');
  const big = join(mkdtempSync(join(tmpdir(), 'kgp-big-')), 'big.json');  // too large to hand over as a buffer
  writeFileSync(big, Buffer.alloc(50 << 20, 0x20));
  writeFileSync(big, '{"kgp": "experiment/1", "name": "', { flag: 'r+' });
  const files = [
    ['empty.json', Buffer.alloc(0), /empty\.json did not open:\nempty\.json:1:1: the file is empty/],
    ['picture.png', png, /picture\.png:1:1: not text: a byte that is not UTF-8 \(0x89\)/],
    ['cut.json', experiment.subarray(0, 700), /The experiment did not load:\ncut\.json:\d+:\d+: invalid JSON/],
    ['latin1.json', Buffer.from('{"kgp": "experiment/1", "name": "caf\xe9"}', 'latin1'), /latin1\.json:1:37: not text: a byte that is not UTF-8 \(0xE9\)/],
    ['big.json', big, /big\.json:1:16777217: too long: the viewer reads at most 16 MB/],
    ['stats.csv', Buffer.from('generation,best_fitness\n0,1\n'), /stats\.csv did not open:\nstats\.csv:1:1: not a kgp stats\.csv header/],
    ['summary.json', Buffer.from('{"kgp": "report/1", "groups": 3}'), /summary\.json: \/missing_runs: expected a whole number/],
  ];
  for (const [name, buffer, pattern] of files) {
    await page.setInputFiles('#open-file', typeof buffer === 'string' ? buffer : { name, mimeType: 'application/octet-stream', buffer });
    await page.waitForFunction((n) => window.kgp.state().message.text.includes(n), name, { timeout: 30000 });
    await checkGoesOn(page, errors, pattern, `robust-file-${name.replace('.', '-')}.png`);
  }
  // Dropped onto the page: the same as Open..., and the page stays the app.
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.items.add(new File([new Uint8Array([0, 1, 2, 3])], 'dropped.bin'));
    document.getElementById('canvas').dispatchEvent(new DragEvent('drop', { dataTransfer: data, bubbles: true, cancelable: true }));
  });
  await page.waitForFunction(() => window.kgp.state().message.text.includes('dropped.bin'));
  await checkGoesOn(page, errors, /dropped\.bin:1:1: not text: a NUL byte/, 'robust-file-dropped.png');
  assert.equal(new URL(page.url()).pathname, '/');
  // A good file still opens afterwards.
  const exp = JSON.parse(await page.evaluate(() => window.kgp.experimentJson()));
  exp.name = 'opened after the bad ones';
  await page.setInputFiles('#open-file', { name: 'good.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(exp)) });
  await page.waitForFunction(() => window.kgp.state().experiment === 'opened after the bad ones');
  assert.deepEqual((await page.evaluate(() => window.kgp.state())).message, { text: 'Loaded opened after the bad ones', error: false });
  rmSync(dirname(big), { recursive: true, force: true });
  await page.close();
});

test('a bad script is shown in the editor with its diagnostics, and the one in force stays', async () => {
  const { page, errors } = await openApp(app.browser.context, app.server.url);
  const inForce = JSON.parse(await page.evaluate(() => window.kgp.experimentJson())).task.source;
  const scripts = [
    ['surrogate', '1 + \ud800', /not applied:\nfitness:1:5: /],
    ['control', '1 \u0001\u001b + 2', /not applied:\nfitness:1:3: /],
    ['long', '1 + '.repeat(25000) + '1', /not applied:\nfitness:\d+:\d+: the script is 100001 bytes long; the limit is 16384/],
    ['nul', '1 +\u0000 2', /not applied:\nfitness:1:4: not text: a NUL byte/],
  ];
  for (const [name, source, pattern] of scripts) {
    const r = await page.evaluate((s) => window.kgp.setFitness(s), source);
    assert.equal(r.ok, false, name);
    assert.ok(r.errors.length > 0);
    assert.equal(JSON.parse(await page.evaluate(() => window.kgp.experimentJson())).task.source, inForce);
    await checkGoesOn(page, errors, pattern, `robust-script-${name}.png`);
  }
  // Pasted into the editor (the page's paste event, then Ctrl+V in the editor): it does not
  // compile, so it cannot be applied; the script in force stays.
  await page.mouse.click(150, 690);
  await page.evaluate(() => {
    const data = new DataTransfer();
    data.setData('text/plain', 'let x = 1 +;\n' + '#'.repeat(3000) + '\u0007\n');
    window.dispatchEvent(new ClipboardEvent('paste', { clipboardData: data }));
  });
  await page.keyboard.press('Control+A');
  await page.keyboard.press('Control+V');
  await page.waitForTimeout(300);
  if (SHOTS) writeFileSync(join(SHOTS, 'robust-script-pasted.png'), await page.screenshot());
  await page.mouse.click(640, 5);  // off the editor
  assert.equal(JSON.parse(await page.evaluate(() => window.kgp.experimentJson())).task.source, inForce);
  assert.ok((await page.evaluate(() => window.kgp.setFitness('42'))).ok);
  assert.deepEqual(errors, []);
  await page.close();
});
