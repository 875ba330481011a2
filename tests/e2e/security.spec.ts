// The site's Content Security Policy and the confinement of student code, on every
// way the site is served:
// - the dev server: the policy and isolation in its headers;
// - dist/ on the static server, service workers off: the policy in its headers, not
//   isolated (frames by transfer);
// - the same with the site's service worker, which isolates the page;
// - dist/ on a host that sends no headers at all (the static server with --bare),
//   service workers off: only the build's meta tag, which governs the page but not
//   its workers, so there the threads' own confinement (engine/worker/confine.ts) is all
//   that stands.
import { spawn } from 'node:child_process';

import { test, expect, openEasel, openLabs } from './fixtures';
import { SECRET, startOtherOrigin, type OtherOrigin } from './other-origin';

const WAYS = [
  { name: 'dev server', server: 'dev', serviceWorkers: 'block', path: 'shared' },
  { name: 'static server, no service worker', server: 'static', serviceWorkers: 'block', path: 'transfer' },
  { name: 'static server, service worker', server: 'static', serviceWorkers: 'allow', path: 'shared' },
  { name: 'host without headers', server: 'bare', serviceWorkers: 'block', path: 'transfer' },
] as const;
type Way = (typeof WAYS)[number];

const BLOCKED = "blocked by the site's policy";

/**
 * A module that tries every way out toward `other` while it loads and throws what
 * each try got: "read: ..." or "refused: <message>".
 */
function callingOut(other: string): string {
  return `const other = ${JSON.stringify(other)};
const tries = {};
async function attempt(name, f) {
  try {
    tries[name] = 'read: ' + (await f());
  } catch (e) {
    tries[name] = 'refused: ' + (e && e.message);
  }
}
const wait = (open) => new Promise((resolve, reject) => {
  open(resolve, reject);
  setTimeout(() => reject(new Error('no answer')), 3000);
});
await attempt('XMLHttpRequest', () => {
  const x = new XMLHttpRequest();
  x.open('GET', other + '/xhr', false);
  x.send();
  return x.responseText;
});
await attempt('fetch', async () => (await fetch(other + '/fetch')).text());
await attempt('fetch(Request)', async () => (await fetch(new Request(other + '/request'))).text());
await attempt('WebSocket', () => wait((resolve, reject) => {
  const ws = new WebSocket(other.replace('http:', 'ws:') + '/socket');
  ws.onmessage = (e) => resolve(e.data);
  ws.onerror = () => reject(new Error('WebSocket error'));
}));
await attempt('EventSource', () => wait((resolve, reject) => {
  const es = new EventSource(other + '/events');
  es.onmessage = (e) => resolve(e.data);
  es.onerror = () => reject(new Error('EventSource error'));
}));
await attempt('importScripts', () => {
  importScripts(other + '/classic.js');
  return self.leaked;
});
await attempt('Worker', () => wait((resolve, reject) => {
  const code = 'fetch(' + JSON.stringify(other + '/nested') + ').then((r) => r.text()).then((t) => postMessage(t), (e) => postMessage("refused: " + e.message))';
  const w = new Worker(URL.createObjectURL(new Blob([code], { type: 'text/javascript' })));
  w.onmessage = (e) => resolve(e.data);
  w.onerror = () => reject(new Error('Worker error'));
}));
await attempt('Function', () => new Function('return import(' + JSON.stringify(other + '/module.js') + ')')().then((m) => m.secret));
await attempt('eval', () => (0, eval)('1 + 1'));
await attempt('caches', async () => {
  const cache = await caches.open('x');
  await cache.add(other + '/cache');
  return (await cache.match(other + '/cache')).text();
});
await attempt('indexedDB', () => wait((resolve, reject) => {
  const open = indexedDB.open('easel');
  open.onsuccess = () => resolve('opened');
  open.onerror = () => reject(new Error('IndexedDB error'));
}));
await attempt('BroadcastChannel', () => new BroadcastChannel('easel').name);
// The page itself: its DOM and its storage are not in the render thread at all.
tries.page = [typeof document, typeof window, typeof localStorage, typeof sessionStorage].join(' ');
throw new Error(JSON.stringify(tries));
export default function raster(frame) {}
`;
}

/** Each try, as the module's error reported it. */
function tries(message: string): Record<string, string> {
  const json = message.slice(message.indexOf('{'));
  return JSON.parse(json);
}

/** dist/ from a host that sends no headers: the static server with --bare. */
async function startBareHost(): Promise<{ url: string; stop(): void }> {
  const server = spawn(process.execPath, ['scripts/serve-static.mjs', '--dir', 'dist', '--port', '0', '--bare'], {
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  const url = await new Promise<string>((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (chunk) => {
      out += chunk;
      const m = /on (http:\/\/\S+?)\/ /.exec(out);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error(`serve-static --bare exited with ${code}: ${out}`)));
  });
  return { url, stop: () => server.kill() };
}

let other: OtherOrigin;
let bare: { url: string; stop(): void };

/** The page at `path` on the way's server. */
function at(way: Way, urls: { devURL: string; staticURL: string }, path = '/'): string {
  return `${{ dev: urls.devURL, static: urls.staticURL, bare: bare.url }[way.server]}${path}`;
}

test.beforeAll(async () => {
  other = await startOtherOrigin();
  bare = await startBareHost();
});
test.afterAll(async () => {
  bare.stop();
  await other.close();
});
test.beforeEach(() => {
  other.requests.length = 0;
});

for (const way of WAYS) {
  test.describe(way.name, () => {
    test.use({ serviceWorkers: way.serviceWorkers });

    test('isolated as the way allows, and refuses a third-party script and an inline one', async ({
      page,
      devURL,
      staticURL,
    }) => {
      let loads = 0;
      page.on('load', () => loads++);
      await openEasel(page, at(way, { devURL, staticURL }));
      // Isolated where the way gives shared memory; the service worker's way takes
      // exactly one reload to get there.
      expect(await page.evaluate(() => self.crossOriginIsolated)).toBe(way.path === 'shared');
      expect(loads).toBe(way.serviceWorkers === 'allow' ? 2 : 1);
      // The built site allows no WebSocket; the dev server's policy does, for hot reload.
      const meta = await page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
      expect(meta).toMatch(/connect-src 'self' blob:(;|$| ws:)/);
      expect(meta!.includes('ws:')).toBe(way.server === 'dev');
      const outcome = await page.evaluate(
        () =>
          new Promise<string>((resolve) => {
            document.addEventListener('securitypolicyviolation', (e) => resolve(`blocked ${e.violatedDirective}`), {
              once: true,
            });
            const s = document.createElement('script');
            s.src = 'https://third-party.invalid/x.js';
            s.onload = () => resolve('loaded');
            document.head.append(s);
            setTimeout(() => resolve('no answer'), 5000);
          }),
      );
      expect(outcome).toMatch(/^blocked script-src/);
      const inline = await page.evaluate(() => {
        const s = document.createElement('script');
        s.textContent = 'window.__inlineRan = true';
        document.head.append(s);
        return (window as any).__inlineRan === true;
      });
      expect(inline).toBe(false);
      // And the page itself still works under the policy, on the path this way gives.
      expect(await page.evaluate(() => (window as any).easel.stats().path)).toBe(way.path);
      await page.evaluate(() => (window as any).easel.load('cube'));
      const alpha = await page.evaluate(async () => (await (window as any).easel.pixels()).rgba[3]);
      expect(alpha).toBe(255);
      await page.waitForFunction(() => (window as any).easel.stats().presentedFrames > 0);
    });

    test("a student stage reaches no other origin, and is told it is the site's policy", async ({
      page,
      devURL,
      staticURL,
      pageErrors,
    }) => {
      await openEasel(page, at(way, { devURL, staticURL }));
      expect(await page.evaluate(() => (window as any).easel.stats().path)).toBe(way.path);
      const result: any = await page.evaluate(
        (s) => (window as any).easel.student.setCode('raster', s),
        callingOut(other.url),
      );
      expect(result.ok).toBe(false);
      const got = tries(result.error.message);
      expect(Object.keys(got).sort()).toEqual(
        [
          'Function',
          'EventSource',
          'Worker',
          'WebSocket',
          'XMLHttpRequest',
          'caches',
          'eval',
          'fetch',
          'fetch(Request)',
          'importScripts',
          'indexedDB',
          'BroadcastChannel',
          'page',
        ].sort(),
      );
      expect(got.page, 'document, window, localStorage, sessionStorage').toBe(
        'undefined undefined undefined undefined',
      );
      delete got.page;
      for (const [how, what] of Object.entries(got)) {
        expect(what, how).toMatch(/^refused: /);
        expect(what, how).toContain(BLOCKED);
        expect(what, how).not.toContain(SECRET);
      }
      // Imports are refused before the module loads, static or dynamic.
      for (const [stage, line] of [
        [`import { secret } from '${other.url}/module.js';\nexport default function raster(f) {}\n`, 1],
        [
          `export default function raster(f) {}\nconst m = await import('${other.url}/module.js');\nthrow new Error(m.secret);\n`,
          2,
        ],
      ] as const) {
        const r: any = await page.evaluate((s) => (window as any).easel.student.setCode('raster', s), stage);
        expect(r.ok).toBe(false);
        expect(r.error.message).toContain(BLOCKED);
        expect(r.error.line).toBe(line);
      }
      expect(other.requests).toEqual([]);
      // The picture goes on, from the reference.
      expect(await page.evaluate(() => (window as any).easel.student.active())).toEqual([]);
      expect(pageErrors.filter((e) => !e.includes(BLOCKED))).toEqual([]);
    });

    test("the lab checks' thread is confined the same way", async ({ page, devURL, staticURL }) => {
      await openLabs(page, at(way, { devURL, staticURL }, '/labs.html'));
      const report: any = await page.evaluate((s) => (window as any).easelLabs.grade(6, s), callingOut(other.url));
      expect(report.passed).toBe(0);
      const text = JSON.stringify(report);
      expect(text).toContain(BLOCKED);
      expect(text).not.toContain(SECRET);
      expect(other.requests).toEqual([]);
    });
  });
}
