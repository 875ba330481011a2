// What every end-to-end test imports instead of '@playwright/test':
//
//   import { test, expect, openEasel } from './fixtures';
//   test('draws the teapot', async ({ page, devURL, staticURL }) => { ... });
//
// - Chromium is always Debian's /usr/bin/chromium with the flags below: Playwright
//   never downloads a browser, and Chromium stays off the network.
// - Two servers run the page (see playwright.config.ts):
//     devURL     the Vite dev server, with COOP/COEP: cross-origin isolated,
//                shared memory (the default baseURL, so page.goto('/') goes here)
//     staticURL  dist/ from a plain static server without those headers: not
//                isolated, frames handed over by transfer (the fallback path)
// - pageErrors collects uncaught page errors and console errors; a test can assert
//   on it (expect(pageErrors).toEqual([])).
import { test as base, expect, type Page } from '@playwright/test';
import { CHROMIUM } from '../../scripts/chromium.mjs';

export const devPort = Number(process.env.EASEL_DEV_PORT ?? 5173);
export const staticPort = Number(process.env.EASEL_STATIC_PORT ?? 4180);
export const devURL = `http://127.0.0.1:${devPort}`;
export const staticURL = `http://127.0.0.1:${staticPort}`;

type TestFixtures = { pageErrors: string[] };
type WorkerFixtures = { devURL: string; staticURL: string };

export const test = base.extend<TestFixtures, WorkerFixtures>({
  // Fixed here, not an option, so no config or test can launch another browser.
  launchOptions: [CHROMIUM, { scope: 'worker' }],
  devURL: [devURL, { scope: 'worker', option: true }],
  staticURL: [staticURL, { scope: 'worker', option: true }],
  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(`console: ${m.text()}`);
    });
    await use(errors);
  },
});

export { expect };

/**
 * Opens the demo page at `url` (a full URL, or a path on the default server) and
 * waits for window.easel.ready. Loading compiles the WebAssembly module.
 */
export async function openEasel(page: Page, url = '/', timeout = 60_000): Promise<void> {
  await page.goto(url);
  await readyOn(page, 'easel', timeout);
}

/** Opens the labs page at `url` and waits for window.easelLabs.ready. */
export async function openLabs(page: Page, url = '/labs.html', timeout = 60_000): Promise<void> {
  await page.goto(url);
  await readyOn(page, 'easelLabs', timeout);
}

/**
 * Waits for window[name].ready to settle. A page that registers the site's service
 * worker reloads itself once to be isolated (web/src/isolation.ts): the first
 * document's `ready` never settles, so a wait begun there ends with the reload and
 * is begun again on the next document.
 */
async function readyOn(page: Page, name: 'easel' | 'easelLabs', timeout: number): Promise<void> {
  for (let documents = 1; ; documents++) {
    try {
      await page.waitForFunction((n) => (window as any)[n]?.ready !== undefined, name, { timeout });
      await page.evaluate((n) => (window as any)[n].ready, name);
      return;
    } catch (error) {
      if (documents > 1 || !/context was destroyed|navigat/i.test(String(error))) throw error;
      await page.waitForLoadState('load');
    }
  }
}
