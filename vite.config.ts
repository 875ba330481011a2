// The demo page lives in web/. The WebAssembly modules are static files in
// web/public/wasm/ and are loaded at run time by URL, never bundled: the pthread
// build's worker script finds its .mjs beside it by name, so the files must stay
// together and unrenamed.
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';

import { contentSecurityPolicy, ISOLATION_HEADERS } from './web/public/site-policy.js';

const page = (name: string) => fileURLToPath(new URL(`web/${name}`, import.meta.url));

/** The site's Content Security Policy as a meta tag at the top of each page: the dev
 * server's (which allows hot reload's WebSocket) when serving, the built site's after. */
function securityPolicyMeta(): Plugin {
  let dev = false;
  return {
    name: 'easel-security-policy',
    configResolved: (config) => void (dev = config.command === 'serve'),
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: contentSecurityPolicy({ dev }) },
        injectTo: 'head-prepend',
      },
    ],
  };
}

// Cross-origin isolation gives the page SharedArrayBuffer, so the main thread can
// read finished frames in the worker's memory in place (docs/design.md, Threads).
// The policy goes in a header too: a worker takes its policy from its own script's
// response, not from the page's meta tag.
const devHeaders = { ...ISOLATION_HEADERS, 'Content-Security-Policy': contentSecurityPolicy({ dev: true }) };
const builtHeaders = { ...ISOLATION_HEADERS, 'Content-Security-Policy': contentSecurityPolicy() };

export default defineConfig({
  plugins: [securityPolicyMeta()],
  root: 'web',
  publicDir: 'public',
  base: './', // relative URLs: dist/ works from any static path
  build: {
    outDir: '../dist',
    emptyOutDir: true,
    target: 'es2022',
    // The code panel's chunk (CodeMirror and acorn, about 700 kB) loads lazily,
    // while the render thread starts: it is not on the path to the first frame.
    chunkSizeWarningLimit: 800,
    // Two pages: the demo, and the labs (their index and each lab, by the URL's hash).
    rolldownOptions: {
      input: { main: page('index.html'), labs: page('labs.html') },
    },
  },
  worker: {
    format: 'es',
  },
  server: {
    port: 5173,
    strictPort: true,
    headers: devHeaders,
  },
  preview: {
    port: 4173,
    strictPort: true,
    headers: builtHeaders,
  },
});
