// The static file server (web/serve.mjs), over plain HTTP without a browser: the wasm comes
// compressed (brotli or gzip) when the client accepts it and as it is when not, the bytes
// always decompress to the file; strong ETags per representation answer a revalidation with
// 304, and a file that changes on disk is served anew.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { mkdtemp, readFile, rm, utimes, writeFile } from 'node:fs/promises';
import http from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import zlib from 'node:zlib';
import { acceptedEncodings, serve } from '../../web/serve.mjs';

const WEB_DIR = process.env.KGP_WEB_DIR || new URL('../../build/web/app', import.meta.url).pathname;
const WASM = 'kgp-web.wasm';
let server;

before(async () => {
  assert.ok(existsSync(join(WEB_DIR, WASM)), `no web app in ${WEB_DIR}`);
  server = await serve(WEB_DIR);
});
after(() => server?.close());

// One GET (or `method`) of `path` with `headers`: {status, headers, body} with the raw bytes.
function get(base, path, headers = {}, method = 'GET') {
  return new Promise((resolve, reject) => {
    const req = http.request(new URL(path, base), { method, headers, agent: false }, (res) => {
      const chunks = [];
      res.on('data', (c) => chunks.push(c));
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
    });
    req.on('error', reject);
    req.end();
  });
}

const DECODERS = { br: zlib.brotliDecompressSync, gzip: zlib.gunzipSync };

test('the wasm is served compressed when the client accepts it, and decompresses to the file', async () => {
  const file = await readFile(join(WEB_DIR, WASM));
  const sizes = { raw: file.length };
  for (const [accept, encoding] of [['gzip, deflate, br', 'br'], ['gzip', 'gzip'], ['br;q=0, gzip;q=0.5', 'gzip']]) {
    const r = await get(server.url, WASM, { 'Accept-Encoding': accept });
    assert.equal(r.status, 200);
    assert.equal(r.headers['content-encoding'], encoding, accept);
    assert.equal(r.headers['content-type'], 'application/wasm');
    assert.equal(r.headers.vary, 'Accept-Encoding');
    assert.equal(Number(r.headers['content-length']), r.body.length);
    assert.ok(r.body.length < file.length * 0.6, `${encoding}: ${r.body.length} of ${file.length} bytes`);
    assert.ok(DECODERS[encoding](r.body).equals(file), `${encoding} bytes decompress to the file`);
    sizes[encoding] = r.body.length;
  }
  console.log(`${WASM} as served: ${JSON.stringify(sizes)} bytes`);
});

test('without an acceptable encoding the file is sent as it is', async () => {
  const file = await readFile(join(WEB_DIR, WASM));
  for (const headers of [{}, { 'Accept-Encoding': 'identity' }, { 'Accept-Encoding': 'gzip;q=0, br;q=0' }, { 'Accept-Encoding': 'deflate' }]) {
    const r = await get(server.url, WASM, headers);
    assert.equal(r.status, 200);
    assert.equal(r.headers['content-encoding'], undefined, JSON.stringify(headers));
    assert.equal(Number(r.headers['content-length']), file.length);
    assert.ok(r.body.equals(file));
  }
  const head = await get(server.url, WASM, {}, 'HEAD');
  assert.equal(head.status, 200);
  assert.equal(Number(head.headers['content-length']), file.length);
  assert.equal(head.body.length, 0);
});

test('strong ETags per representation; If-None-Match revalidates with a 304', async () => {
  const plain = await get(server.url, 'index.html');
  const br = await get(server.url, 'index.html', { 'Accept-Encoding': 'br' });
  assert.match(plain.headers.etag, /^"[A-Za-z0-9_-]{16,}"$/, 'a strong, quoted ETag');
  assert.equal(plain.headers['cache-control'], 'no-cache');
  assert.notEqual(br.headers.etag, plain.headers.etag, 'each encoding has its own ETag');
  const again = await get(server.url, 'index.html', { 'If-None-Match': plain.headers.etag });
  assert.equal(again.status, 304);
  assert.equal(again.body.length, 0);
  assert.equal(again.headers.etag, plain.headers.etag);
  const weak = await get(server.url, 'index.html', { 'Accept-Encoding': 'br', 'If-None-Match': `"x", W/${br.headers.etag}` });
  assert.equal(weak.status, 304, 'If-None-Match compares weakly, in a list');
  const other = await get(server.url, 'index.html', { 'If-None-Match': br.headers.etag });
  assert.equal(other.status, 200, "the brotli ETag does not validate the identity");
  assert.equal((await get(server.url, 'no-such-file.js')).status, 404);
});

test('a file that changes on disk is served anew, with a new ETag', async () => {
  const dir = await mkdtemp(join(tmpdir(), 'kgp-serve-'));
  const own = await serve(dir);
  try {
    const path = join(dir, 'a.js');
    await writeFile(path, 'const first = 1;\n'.repeat(200));
    const first = await get(own.url, 'a.js', { 'Accept-Encoding': 'gzip' });
    await writeFile(path, 'const second = 2;\n'.repeat(200));
    await utimes(path, new Date(), new Date(Date.now() + 5000));
    const second = await get(own.url, 'a.js', { 'Accept-Encoding': 'gzip' });
    assert.notEqual(second.headers.etag, first.headers.etag);
    assert.equal(zlib.gunzipSync(second.body).toString(), 'const second = 2;\n'.repeat(200));
    assert.equal((await get(own.url, 'a.js', { 'Accept-Encoding': 'gzip', 'If-None-Match': first.headers.etag })).status, 200);
  } finally {
    await own.close();
    await rm(dir, { recursive: true, force: true });
  }
});

test('Accept-Encoding is read with its weights', () => {
  assert.deepEqual(acceptedEncodings('gzip, deflate, br'), ['br', 'gzip']);
  assert.deepEqual(acceptedEncodings('br;q=0, gzip'), ['gzip']);
  assert.deepEqual(acceptedEncodings('*'), ['br', 'gzip']);
  assert.deepEqual(acceptedEncodings('*;q=0, gzip;q=0.1'), ['gzip']);
  assert.deepEqual(acceptedEncodings(''), []);
  assert.deepEqual(acceptedEncodings(undefined), []);
});
