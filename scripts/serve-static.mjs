#!/usr/bin/env node
// A plain static file server, as a static host without header control would be: no
// Cross-Origin-Opener-Policy / Cross-Origin-Embedder-Policy, so the page is not
// cross-origin isolated by the server. There the site's service worker isolates it
// (after one reload), and where service workers are off the page takes its fallback
// path (frames handed over by transfer). It does send the site's Content Security
// Policy, as a host that lets a site set that one header would; with --bare it sends
// none, as a host that sends no headers at all (GitHub Pages).
//
//   node scripts/serve-static.mjs [--dir dist] [--port 4180] [--host 127.0.0.1] [--bare]
//
// --port 0 takes any free port; the line it prints names the one it took.
//
// .gz files are sent as they are (application/octet-stream, no Content-Encoding):
// the page decompresses them itself.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

import { contentSecurityPolicy } from '../web/public/site-policy.js';

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 && process.argv[i + 1] ? process.argv[i + 1] : fallback;
}

const dir = path.resolve(option('dir', 'dist'));
const port = Number(option('port', process.env.EASEL_STATIC_PORT ?? 4180));
const host = option('host', '127.0.0.1');
const bare = process.argv.includes('--bare');

const types = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.md': 'text/plain; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
  '.ply': 'application/octet-stream',
  '.gz': 'application/octet-stream',
  '.woff2': 'font/woff2',
};

const POLICY = bare ? {} : { 'Content-Security-Policy': contentSecurityPolicy() };

function send(res, status, body, type = 'text/plain; charset=utf-8') {
  res.writeHead(status, { 'Content-Type': type, 'Content-Length': Buffer.byteLength(body) });
  res.end(body);
}

const server = http.createServer((req, res) => {
  if (req.method !== 'GET' && req.method !== 'HEAD') return send(res, 405, 'method not allowed\n');
  let pathname;
  try {
    pathname = decodeURIComponent(new URL(req.url, 'http://x').pathname);
  } catch {
    return send(res, 400, 'bad request\n');
  }
  let file = path.join(dir, pathname);
  if (file !== dir && !file.startsWith(dir + path.sep)) return send(res, 403, 'forbidden\n');
  fs.stat(file, (err, st) => {
    if (!err && st.isDirectory()) {
      if (!pathname.endsWith('/')) {
        res.writeHead(301, { Location: `${pathname}/` });
        return res.end();
      }
      file = path.join(file, 'index.html');
      try {
        st = fs.statSync(file);
      } catch (e) {
        err = e;
      }
    }
    if (err || !st.isFile()) return send(res, 404, `not found: ${pathname}\n`);
    res.writeHead(200, {
      'Content-Type': types[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
      'Content-Length': st.size,
      'Cache-Control': 'no-cache',
      ...POLICY,
    });
    if (req.method === 'HEAD') return res.end();
    fs.createReadStream(file)
      .on('error', () => res.destroy())
      .pipe(res);
  });
});

server.listen(port, host, () => {
  if (!fs.existsSync(dir)) console.warn(`serve-static: warning: ${dir} does not exist (run vite build)`);
  const what = bare ? 'no headers' : "the site's CSP, no COOP/COEP";
  console.log(`serve-static: ${dir} on http://${host}:${server.address().port}/ (${what})`);
});
for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, () => process.exit(0));
