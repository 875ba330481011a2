// The page's Content Security Policy: no third-party script runs, on either server.
import { test, expect, openEasel } from './fixtures';

for (const server of ['dev', 'static'] as const) {
  test(`refuses a third-party script (${server} server)`, async ({ page, devURL, staticURL }) => {
    await openEasel(page, server === 'dev' ? `${devURL}/` : `${staticURL}/`);
    const outcome = await page.evaluate(
      () =>
        new Promise<string>((resolve) => {
          document.addEventListener('securitypolicyviolation', (e) => resolve(`blocked ${e.violatedDirective}`), { once: true });
          const s = document.createElement('script');
          s.src = 'https://third-party.invalid/x.js';
          s.onload = () => resolve('loaded');
          document.head.append(s);
          setTimeout(() => resolve('no answer'), 5000);
        }),
    );
    expect(outcome).toMatch(/^blocked script-src/);
    // An inline script is refused too.
    const inline = await page.evaluate(() => {
      const s = document.createElement('script');
      s.textContent = 'window.__inlineRan = true';
      document.head.append(s);
      return (window as any).__inlineRan === true;
    });
    expect(inline).toBe(false);
    // And the page itself still works under the policy.
    await page.evaluate(() => (window as any).easel.load('cube'));
    const { rgba } = await page.evaluate(async () => {
      const p = await (window as any).easel.pixels();
      return { rgba: Array.from(p.rgba.slice(0, 4)) };
    });
    expect(rgba[3]).toBe(255);
  });
}
