// The demo page lives in web/. The WebAssembly modules are static files in
// web/public/wasm/ and are loaded at run time by URL, never bundled: the pthread
// build's worker script finds its .mjs beside it by name, so the files must stay
// together and unrenamed.
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const page = (name: string) => fileURLToPath(new URL(`web/${name}`, import.meta.url));

// Cross-origin isolation gives the page SharedArrayBuffer, so the main thread can
// read finished frames in the worker's memory in place (docs/design.md, Threads).
const isolation = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};

export default defineConfig({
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
    headers: isolation,
  },
  preview: {
    port: 4173,
    strictPort: true,
    headers: isolation,
  },
});
