// A tiny static file server for the built web app (scripts/run, the browser tests).
//   node web/serve.mjs DIR [PORT] [HOST]      serves DIR until interrupted (Ctrl-C)
//
// Responses are compressed when the client accepts it (brotli, else gzip; each file compressed
// once and kept until its modification time or size changes), with Vary: Accept-Encoding and
// Content-Length, and carry a strong ETag from the content's hash: with Cache-Control: no-cache
// the browser revalidates on every load and gets a 304 when nothing changed. The app itself
// depends on none of this: any static file server serves it.
import { createHash } from 'node:crypto';
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import zlib from 'node:zlib';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.wasm': 'application/wasm', '.data': 'application/octet-stream', '.json': 'application/json',
  '.css': 'text/css', '.png': 'image/png',
};
const ALREADY_COMPRESSED = new Set(['.png']);

const brotli = promisify(zlib.brotliCompress);
const gzip = promisify(zlib.gzip);
// Brotli at quality 9: quality 11 makes the wasm about a tenth smaller but takes ten times as
// long (seconds), which every fresh server (each browser test file) would wait for.
const ENCODERS = {
  br: (body) => brotli(body, { params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 9,
                                          [zlib.constants.BROTLI_PARAM_SIZE_HINT]: body.length } }),
  gzip: (body) => gzip(body, { level: 9 }),
};
// The short name of each encoding in its ETag (each representation has its own).
const ETAG_SUFFIX = { identity: '', br: '-br', gzip: '-gz' };

/**
 * The encodings the client accepts, from its Accept-Encoding header, best first among those we
 * make (brotli, gzip); empty for identity only. "q=0" refuses one; "*" stands for the others.
 */
export function acceptedEncodings(header) {
  const q = {};
  for (const part of String(header || '').toLowerCase().split(',')) {
    const [name, ...params] = part.trim().split(';').map((s) => s.trim());
    if (!name) continue;
    const weight = params.find((p) => p.startsWith('q='));
    q[name] = weight ? Number(weight.slice(2)) || 0 : 1;
  }
  return Object.keys(ENCODERS).filter((e) => (q[e] ?? q['*'] ?? 0) > 0);
}

/** What the server keeps of one file: its bytes, hash and compressed forms (promises). */
const files = new Map();

async function fileEntry(path) {
  const info = await stat(path);
  if (!info.isFile()) throw new Error('not a file');
  let entry = files.get(path);
  if (!entry || entry.mtimeMs !== info.mtimeMs || entry.size !== info.size) {
    const body = await readFile(path);
    const hash = createHash('sha256').update(body).digest('base64url').slice(0, 32);
    entry = { mtimeMs: info.mtimeMs, size: info.size, body, hash, encoded: {} };
    files.set(path, entry);
  }
  return entry;
}

// The representation to send: {encoding, body}; the identity when compression does not pay.
async function representation(entry, path, acceptEncoding) {
  if (ALREADY_COMPRESSED.has(extname(path))) return { encoding: 'identity', body: entry.body };
  for (const encoding of acceptedEncodings(acceptEncoding)) {
    entry.encoded[encoding] ??= ENCODERS[encoding](entry.body);
    const body = await entry.encoded[encoding];
    if (body.length < entry.body.length) return { encoding, body };
  }
  return { encoding: 'identity', body: entry.body };
}

// Whether If-None-Match names `etag` (weak comparison, as RFC 9110 asks for this header).
function matches(ifNoneMatch, etag) {
  if (!ifNoneMatch) return false;
  const strip = (tag) => tag.trim().replace(/^W\//, '');
  return ifNoneMatch.split(',').some((tag) => tag.trim() === '*' || strip(tag) === etag);
}

async function respond(root, req, res) {
  if (req.method !== 'GET' && req.method !== 'HEAD') {
    res.writeHead(405, { Allow: 'GET, HEAD', 'Content-Type': 'text/plain' });
    return res.end('method not allowed');
  }
  const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
  const file = join(root, path.endsWith('/') ? path + 'index.html' : path);
  let entry;
  try {
    entry = await fileEntry(file);
  } catch {
    res.writeHead(404, { 'Content-Type': 'text/plain' });
    return res.end('not found');
  }
  const { encoding, body } = await representation(entry, file, req.headers['accept-encoding']);
  const etag = `"${entry.hash}${ETAG_SUFFIX[encoding]}"`;
  const headers = { ETag: etag, 'Cache-Control': 'no-cache', Vary: 'Accept-Encoding' };
  if (matches(req.headers['if-none-match'], etag)) {
    res.writeHead(304, headers);
    return res.end();
  }
  if (encoding !== 'identity') headers['Content-Encoding'] = encoding;
  res.writeHead(200, { ...headers, 'Content-Type': TYPES[extname(file)] || 'application/octet-stream',
                       'Content-Length': body.length });
  res.end(req.method === 'HEAD' ? undefined : body);
}

/** Serves `root` on `host`:`port` (0: any free port); resolves to {url, close()}. */
export async function serve(root, port = 0, host = '127.0.0.1') {
  const server = createServer((req, res) => {
    respond(root, req, res).catch(() => {
      if (!res.headersSent) res.writeHead(500, { 'Content-Type': 'text/plain' });
      res.end();
    });
  });
  await new Promise((ok, fail) => { server.once('error', fail); server.listen(port, host, ok); });
  const { port: actual } = server.address();
  return { url: `http://${host}:${actual}/`, close: () => new Promise((ok) => server.close(ok)) };
}

if (import.meta.url === pathToFileURL(process.argv[1] || '').href) {
  const [dir = '.', port = '8080', host = '127.0.0.1'] = process.argv.slice(2);
  const { url } = await serve(resolve(dir), Number(port), host);
  console.log(`Serving ${resolve(dir)} at ${url}  (Ctrl-C to stop)`);
}
