// A tiny static file server for the built web app (scripts/run, the browser tests).
//   node web/serve.mjs DIR [PORT] [HOST]      serves DIR until interrupted (Ctrl-C)
import { createServer } from 'node:http';
import { readFile } from 'node:fs/promises';
import { extname, join, normalize, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript',
  '.wasm': 'application/wasm', '.data': 'application/octet-stream', '.json': 'application/json',
  '.css': 'text/css', '.png': 'image/png',
};

/** Serves `root` on `host`:`port` (0: any free port); resolves to {url, close()}. */
export async function serve(root, port = 0, host = '127.0.0.1') {
  const server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    const file = join(root, path.endsWith('/') ? path + 'index.html' : path);
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'Content-Type': TYPES[extname(file)] || 'application/octet-stream', 'Cache-Control': 'no-cache' });
      res.end(body);
    } catch {
      res.writeHead(404, { 'Content-Type': 'text/plain' });
      res.end('not found');
    }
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
