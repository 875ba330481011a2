// What the site's responses carry, in one place: the Content Security Policy and the
// cross-origin isolation headers. Read by the Vite config (the dev and preview
// servers, and the meta tag the build writes into each page), by
// scripts/serve-static.mjs, and by the site's service worker
// (coi-serviceworker.js), which adds the same headers on hosts that cannot send any.

/** The policy, directive by directive. Only the site's own scripts run, plus the
 * WebAssembly module it compiles and student code as Blob modules inside workers;
 * the only connections allowed are to the site itself (and the Blob URLs it makes). */
const POLICY = {
  'default-src': ["'self'"],
  'script-src': ["'self'", "'wasm-unsafe-eval'", 'blob:'],
  'worker-src': ["'self'", 'blob:'],
  'style-src': ["'self'", "'unsafe-inline'"],
  // KaTeX's fonts, from the site (the smallest inlined as data).
  'font-src': ["'self'", 'data:'],
  'img-src': ["'self'", 'data:', 'blob:'],
  'connect-src': ["'self'", 'blob:'],
  'object-src': ["'none'"],
  'base-uri': ["'self'"],
  'form-action': ["'none'"],
};

/**
 * The Content-Security-Policy of the site. `dev`: the Vite dev server's, whose hot
 * reload needs a WebSocket back to it; the built site allows none.
 */
export function contentSecurityPolicy({ dev = false } = {}) {
  const policy = { ...POLICY };
  if (dev) policy['connect-src'] = [...POLICY['connect-src'], 'ws:'];
  return Object.entries(policy)
    .map(([directive, sources]) => `${directive} ${sources.join(' ')}`)
    .join('; ');
}

/** Cross-origin isolation: SharedArrayBuffer, so frames are read in place and the
 * pipeline can run on threads. */
export const ISOLATION_HEADERS = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
};
