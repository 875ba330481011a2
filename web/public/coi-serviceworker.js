// The site's service worker: on a host that cannot send headers (GitHub Pages), it
// serves the site's own responses again with the headers the site needs, the
// cross-origin isolation pair and the Content Security Policy (site-policy.js).
// The page registers it when it finds itself not isolated and reloads once
// (web/src/isolation.ts); from then on the page has shared memory and threads.
// Responses from other origins pass as they are (the site loads none).
import { contentSecurityPolicy, ISOLATION_HEADERS } from './site-policy.js';

const HEADERS = {
  ...ISOLATION_HEADERS,
  'Cross-Origin-Resource-Policy': 'same-origin',
  'Content-Security-Policy': contentSecurityPolicy(),
};

self.addEventListener('install', () => self.skipWaiting());
self.addEventListener('activate', (event) => event.waitUntil(self.clients.claim()));

self.addEventListener('fetch', (event) => {
  const request = event.request;
  if (new URL(request.url).origin !== self.location.origin) return;
  // A request only a cache may answer cannot be fetched again here.
  if (request.cache === 'only-if-cached' && request.mode !== 'same-origin') return;
  event.respondWith(withSiteHeaders(request));
});

async function withSiteHeaders(request) {
  const response = await fetch(request);
  if (response.status === 0 || response.type === 'opaqueredirect') return response;
  const headers = new Headers(response.headers);
  // The body is handed on decoded: it must not be decoded again.
  headers.delete('Content-Encoding');
  headers.delete('Content-Length');
  for (const [name, value] of Object.entries(HEADERS)) headers.set(name, value);
  return new Response(response.body, { status: response.status, statusText: response.statusText, headers });
}
