// End-to-end tests in Debian's Chromium against two servers of the same page:
//   the Vite dev server (sends COOP/COEP: cross-origin isolated)   EASEL_DEV_PORT, 5173
//   dist/ on a plain static server (no such headers)                EASEL_STATIC_PORT, 4180
// Tests import { test, expect } from tests/e2e/fixtures.ts, which fixes the browser
// and gives them devURL and staticURL (also in EASEL_DEV_URL, EASEL_STATIC_URL).
// scripts/test.mjs builds dist/ first, picks free ports and asks for the JSON
// report (EASEL_E2E_JSON).
import { defineConfig } from '@playwright/test';

import { CHROMIUM } from './scripts/chromium.mjs';
import { devPort, devURL, staticPort, staticURL } from './tests/e2e/fixtures';

// For code that runs in the test processes without the fixtures (helpers, benches).
process.env.EASEL_DEV_URL = devURL;
process.env.EASEL_STATIC_URL = staticURL;

const ci = !!process.env.CI;
const json = process.env.EASEL_E2E_JSON;

// Tests compile a WebAssembly module and measure frame rates on 2 cores: one page
// at a time unless EASEL_E2E_WORKERS asks for more.
const workers = Number(process.env.EASEL_E2E_WORKERS ?? 1);

export default defineConfig({
  testDir: 'tests/e2e',
  outputDir: 'test-results/e2e',
  workers,
  fullyParallel: false,
  forbidOnly: ci,
  retries: 0,
  timeout: 90_000, // compiling the module and loading the 871k-triangle dragon take seconds
  expect: { timeout: 15_000 },
  reporter: json ? [['list'], ['json', { outputFile: json }]] : [['list']],
  use: {
    browserName: 'chromium',
    launchOptions: CHROMIUM,
    baseURL: devURL,
    // A desktop window, where both of the demo's side panels start open;
    // tests/e2e/layout.spec.ts tries a laptop's sizes.
    viewport: { width: 1680, height: 1000 },
    navigationTimeout: 30_000,
    actionTimeout: 15_000,
    screenshot: 'only-on-failure',
    trace: 'retain-on-failure',
    // The static server's page would install the site's service worker and be
    // isolated after one reload; tests of the fallback path need it not to.
    // tests/e2e/security.spec.ts allows it for the way that needs it.
    serviceWorkers: 'block',
  },
  webServer: [
    {
      command: `node node_modules/vite/bin/vite.js --host 127.0.0.1 --port ${devPort} --strictPort --bypass-lock`,
      url: `${devURL}/@vite/client`, // answers whatever the page is
      reuseExistingServer: !ci,
      timeout: 120_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
    {
      command: `node scripts/serve-static.mjs --dir dist --port ${staticPort} --host 127.0.0.1`,
      port: staticPort,
      reuseExistingServer: !ci,
      timeout: 30_000,
      stdout: 'ignore',
      stderr: 'pipe',
    },
  ],
});
