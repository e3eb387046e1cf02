// The share-link decoder (web/share_link.js) under node, with no browser: links made by its
// encoder and by zlib open; every way a link can be bad gives its own error; and thousands of
// random and damaged links (a fixed seed: the same cases every run) each end, quickly, in
// either an experiment text or an error, never an exception.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import zlib from 'node:zlib';

const require = createRequire(import.meta.url);
const shareLink = require('../../web/share_link.js');
const SOURCE = process.env.KGP_SOURCE_DIR || new URL('../..', import.meta.url).pathname;
const PAGE = 'http://127.0.0.1:8080/';
const CASES = 15000 * Number(process.env.KGP_FUZZ_SCALE || 1);  // per random test

const experiments = readdirSync(join(SOURCE, 'assets/experiments')).sort()
  .map((f) => readFileSync(join(SOURCE, 'assets/experiments', f), 'utf8'));
const hashOf = (link) => new URL(link).hash;
const packed = (bytes) => '#v1.' + zlib.deflateRawSync(bytes).toString('base64url');

// A small deterministic generator (mulberry32).
function random(seed) {
  let a = seed >>> 0;
  const next = () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  next.int = (n) => Math.floor(next() * n);
  next.pick = (items) => items[next.int(items.length)];
  return next;
}

// decode(), which must settle within `ms` with a well-formed answer.
async function decodeChecked(hash, ms = 10000) {
  let timer;
  const timeout = new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`no answer in ${ms} ms`)), ms); });
  try {
    const r = await Promise.race([shareLink.decode(hash), timeout]);
    assert.equal(typeof r.ok, 'boolean');
    if (r.ok) {
      assert.equal(typeof r.text, 'string');
      assert.ok(Buffer.byteLength(r.text) <= shareLink.MAX_TEXT_BYTES);
    } else {
      assert.ok(r.code in shareLink.PROBLEMS, `code ${r.code}`);
      assert.ok(typeof r.message === 'string' && r.message.length > 0);
    }
    return r;
  } finally {
    clearTimeout(timer);
  }
}

const ALPHABET = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
function randomText(rng, length) {
  const kind = rng.int(4);
  let s = '';
  for (let i = 0; i < length; ++i) {
    if (kind === 0) s += ALPHABET[rng.int(64)];
    else if (kind === 1) s += String.fromCharCode(32 + rng.int(95));
    else if (kind === 2) s += String.fromCharCode(rng.int(0x10000));  // lone surrogates too
    else s += rng() < 0.95 ? ALPHABET[rng.int(64)] : rng.pick(['=', '+', '/', '%20', '.', '#', ' ', '\n', 'é']);
  }
  return s;
}

test('links made by the encoder and by zlib open, the old format unchanged', async () => {
  for (const text of experiments) {
    const link = await shareLink.encode(text, PAGE);
    assert.match(link, /^http:\/\/127\.0\.0\.1:8080\/#v1\.[A-Za-z0-9_-]+$/);
    const compact = JSON.stringify(JSON.parse(text));
    assert.deepEqual(await decodeChecked(hashOf(link)), { ok: true, text: compact });
    // What zlib makes, as base64url, as standard base64 with padding, without the '#'.
    const bytes = zlib.deflateRawSync(Buffer.from(compact));
    assert.equal(hashOf(link), '#v1.' + bytes.toString('base64url'));
    assert.equal((await decodeChecked('#v1.' + bytes.toString('base64'))).text, compact);
    assert.equal((await decodeChecked('v1.' + bytes.toString('base64url'))).text, compact);
  }
});

test('each way a link can be bad has its own error', async () => {
  const bomb = zlib.deflateRawSync(Buffer.alloc(shareLink.MAX_TEXT_BYTES + 1, 32), { level: 9 });
  const good = (await shareLink.encode(experiments[0], PAGE)).split('#')[1];
  const cases = [
    ['', 'none'], ['#', 'none'], ['#view', 'none'], [undefined, 'none'], [42, 'none'],
    ['#v', 'cut'], ['#v1', 'cut'], ['#v1.A', 'cut'], ['#' + good.slice(0, good.length - 4), null],
    ['#v2.abc', 'version'], ['#v10.abc', 'version'],
    ['#v1.', 'empty'],
    ['#v1.' + 'A'.repeat(shareLink.MAX_LINK_CHARS + 4), 'tooLong'],
    ['#v1.ab%20cd', 'base64'], ['#v1.abc!', 'base64'], ['#v1.ab\u00e9c', 'base64'],
    ['#v1.' + Buffer.from('this is not deflate at all').toString('base64url'), 'deflate'],
    ['#' + good.slice(0, 63), 'deflate'],
    ['#v1.' + bomb.toString('base64url'), 'tooLarge'],
    [packed(Buffer.from([0x7b, 0x22, 0xff, 0xfe, 0x22, 0x7d])), 'utf8'],
    [packed(Buffer.from([0x22, 0xed, 0xa0, 0x80, 0x22])), 'utf8'],  // a surrogate
  ];
  for (const [hash, code] of cases) {
    const r = await decodeChecked(hash);
    if (code === null) assert.equal(r.ok, false, 'a link cut short does not open');
    else assert.equal(r.code, code, `${String(hash).slice(0, 40)}: ${JSON.stringify(r).slice(0, 200)}`);
  }
  // Non-JSON, or JSON that is no experiment, is the viewer's to refuse (with its place).
  assert.deepEqual(await decodeChecked(packed(Buffer.from('hello'))), { ok: true, text: 'hello' });
});

test('random links end in an experiment text or an error', async () => {
  const rng = random(20240611);
  const prefixes = ['', '#', '#v', '#v1', '#v1.', '#v1.', '#v1.', '#v2.', '#v1.', 'v1.'];
  const t0 = Date.now();
  const codes = {};
  for (let i = 0; i < CASES; ++i) {
    let hash;
    if (i % 3 === 2) {  // random bytes, compressed or not, correctly encoded
      const bytes = Buffer.from(Array.from({ length: rng.int(400) }, () => rng.int(256)));
      hash = '#v1.' + (rng() < 0.5 ? zlib.deflateRawSync(bytes) : bytes).toString('base64url');
    } else {
      hash = rng.pick(prefixes) + randomText(rng, rng.int(rng() < 0.1 ? 20000 : 300));
    }
    const r = await decodeChecked(hash);
    codes[r.ok ? 'ok' : r.code] = (codes[r.ok ? 'ok' : r.code] || 0) + 1;
  }
  console.log(`share links, random: ${CASES} cases in ${((Date.now() - t0) / 1000).toFixed(1)} s`, JSON.stringify(codes));
});

test('damaged links end in an experiment text or an error', async () => {
  const rng = random(7);
  const links = [];
  for (const text of experiments) links.push((await shareLink.encode(text, PAGE)).split('#')[1]);
  const t0 = Date.now();
  const codes = {};
  for (let i = 0; i < CASES; ++i) {
    let link = rng.pick(links);
    for (let n = 1 + rng.int(3); n > 0; --n) {
      const at = 4 + rng.int(link.length - 3);
      switch (rng.int(6)) {
        case 0: link = link.slice(0, at); break;  // cut
        case 1: link = link.slice(0, at) + ALPHABET[rng.int(64)] + link.slice(at + 1); break;
        case 2: link = link.slice(0, at) + randomText(rng, 1 + rng.int(4)) + link.slice(at); break;
        case 3: link = link.slice(0, at) + link.slice(at + 1 + rng.int(8)); break;
        case 4: link += link.slice(4, 4 + rng.int(200)); break;  // junk after the end
        default: {  // a bit flipped in the compressed bytes
          const bytes = Buffer.from(link.slice(3), 'base64url');
          if (bytes.length) bytes[rng.int(bytes.length)] ^= 1 << rng.int(8);
          link = 'v1.' + bytes.toString('base64url');
        }
      }
    }
    const r = await decodeChecked('#' + link);
    codes[r.ok ? 'ok' : r.code] = (codes[r.ok ? 'ok' : r.code] || 0) + 1;
  }
  console.log(`share links, damaged: ${CASES} cases in ${((Date.now() - t0) / 1000).toFixed(1)} s`, JSON.stringify(codes));
  assert.ok(codes.deflate > 0 && codes.ok > 0);
});
