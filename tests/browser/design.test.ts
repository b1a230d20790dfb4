/**
 * Issue 9 in the real page: 3-D views release their WebGL contexts, the sphere's coordinates come from the
 * model while the context is lost, copy link encodes the store, a hashchange gives exactly the linked view,
 * links round-trip every double, hostile values never widen the page.
 */
import { describe, expect, it } from 'vitest';
import { construction } from '../../src/math';
import { chromiumAvailable, openPage } from './harness';
import { browserSuite } from './suite';

const run = chromiumAvailable();
const suite = browserSuite(run);

describe.runIf(run)('one path for every value (issue 9)', () => {
  // 20 cycles make 40 WebGL views or more, over twice Chromium's limit of 16 live contexts: a leak would warn
  it('20 circle → sphere → rotation cycles: no "too many contexts" warning, at most two live WebGL contexts', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    const warnings: string[] = [];
    page.on('console', (m) => { if (/too many active webgl contexts/i.test(m.text())) warnings.push(m.text()); });
    // count every WebGL context the page creates, and which are still alive
    await page.evaluate(() => {
      const made: WebGL2RenderingContext[] = [];
      (window as unknown as { __contexts: typeof made }).__contexts = made;
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, opts?: unknown) {
        const c = get.call(this, type as '2d', opts as CanvasRenderingContext2DSettings);
        if (c && /webgl/.test(type) && !made.includes(c as unknown as WebGL2RenderingContext)) made.push(c as unknown as WebGL2RenderingContext);
        return c;
      } as typeof get;
    });
    for (let i = 0; i < 20; i++) {
      for (const v of ['sphere', 'rotation', 'circle'] as const) {
        await page.click(`[data-view="${v}"]`);
        if (v !== 'circle') await page.waitForSelector(`.figure-host[data-loaded="${v}"]`);
      }
    }
    await page.click('[data-view="sphere"]');
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    const { total, live } = await page.evaluate(() => {
      const made = (window as unknown as { __contexts: WebGL2RenderingContext[] }).__contexts;
      return { total: made.length, live: made.filter((g) => !g.isContextLost()).length };
    });
    console.log(`WebGL contexts made over 20 tab cycles: ${total}; alive at the end: ${live}`);
    expect(total).toBeGreaterThanOrEqual(40); // the views really were mounted each time
    expect(live).toBeLessThanOrEqual(2);
    expect(warnings).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('while the context is lost, the coordinate list still follows t (it reads the model, not the renderer)', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`);
    await page.waitForSelector('.sphere-figure[data-gl="ok"]');
    await page.evaluate(() => {
      const ext = document.querySelector<HTMLCanvasElement>('.gl-canvas')!.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __ext: WEBGL_lose_context }).__ext = ext;
      ext.loseContext();
    });
    await expect.poll(() => page.locator('.sphere-figure').getAttribute('data-gl')).toBe('lost');
    await page.evaluate(() => (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set({ t: 0.7 }));
    const s = await page.evaluate(() => (window as unknown as { __app: { store: { get(): { sa: number[]; sb: number[] } } } }).__app.store.get());
    const want = construction(s.sa, s.sb, 0.7);
    await expect.poll(async () => (await page.locator('[data-point3d="M"]').textContent())!.replace(/−/g, '-').split(',').map(Number))
      .toEqual(want.M.map((v) => Number(v.toFixed(4))));
    expect(errors.filter((e) => !/CONTEXT_LOST/.test(e))).toEqual([]);
    await page.context().close();
  });

  it('copy link right after a change copies the new state; a hashchange keeps nothing the new link leaves out', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25&tol=5`);
    await page.context().grantPermissions(['clipboard-read', 'clipboard-write'], { origin: suite.origin });
    await page.evaluate(() => (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set({ b: 77 }));
    await page.click('[data-action="copy-link"]'); // well within the 250 ms the hash waits
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toMatch(/[#&]b=77(&|$)/);
    await page.evaluate(() => { location.hash = '#a=0&b=120&t=0.25'; });
    await expect.poll(() => page.evaluate(() => (window as unknown as { __app: { store: { get(): { tol: number; b: number } } } }).__app.store.get().tol)).toBe(2);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a link survives any change exactly: b = 179.9999996, tol = 0.0000014 are not rounded away', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=179.9999996&t=0.5&tol=0.0000014`);
    await page.evaluate(() => (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set({ t: 0.4 }));
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/t=0\.4/);
    const hash = await page.evaluate(() => location.hash);
    expect(hash).toMatch(/b=179\.9999996(&|$)/);
    expect(hash).toMatch(/tol=0\.0000014|tol=1\.4e-6/);
    expect(await page.locator('[data-readout="delta"]').textContent()).not.toBe('—'); // not opposite points
    expect(errors).toEqual([]);
    await page.context().close();
  });

  for (const width of [1280, 390]) {
    it(`a long unbroken value in a link wraps in its notice and never widens the page (${width} px)`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=${'W'.repeat(400)}`, { width, height: width > 500 ? 720 : 844 });
      await page.waitForSelector('.notice');
      const { scroll, client, box } = await page.evaluate(() => ({
        scroll: document.documentElement.scrollWidth, client: document.documentElement.clientWidth,
        box: document.querySelector('.notice')!.getBoundingClientRect().right,
      }));
      expect(scroll).toBeLessThanOrEqual(client);
      expect(box).toBeLessThanOrEqual(client);
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }

  it('the no-WebGL message on the rotation view follows a language switch', async () => {
    const { launch } = await import('./harness');
    const browser = await launch(['--disable-webgl']);
    const { page, errors } = await openPage(browser, `${suite.base}#view=rotation`);
    await page.waitForSelector('.figure-host[data-loaded="rotation"]');
    const en = await page.locator('.rotation-figure .figure-notice').textContent();
    await page.selectOption('#lang', 'uk');
    await expect.poll(() => page.locator('.rotation-figure .figure-notice').textContent()).not.toBe(en);
    expect(await page.locator('.rotation-figure .figure-notice').textContent()).toMatch(/[а-яіїєґ]/i);
    expect(errors).toEqual([]);
    await browser.close();
  });
});
