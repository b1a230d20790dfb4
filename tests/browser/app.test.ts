import { describe, expect, it } from 'vitest';
import { mkdirSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { circleConstruction, maxError } from '../../src/math';
import { chromiumAvailable, openPage, SHOTS } from './harness';
import { browserSuite } from './suite';

const RAD = Math.PI / 180;
const run = chromiumAvailable();
const suite = browserSuite(run);
mkdirSync(SHOTS, { recursive: true });

/** Screen centre of every data-point marker, and the unit circle's centre and radius on screen. */
async function measure(page: Page) {
  return page.evaluate(() => {
    const c = document.querySelector('.unit-circle')!.getBoundingClientRect();
    const pts: Record<string, [number, number, string]> = {};
    for (const e of document.querySelectorAll<SVGCircleElement>('.circle-svg [data-point]')) {
      const r = e.getBoundingClientRect();
      pts[e.dataset.point!] = [r.x + r.width / 2, r.y + r.height / 2, e.getAttribute('visibility') ?? 'visible'];
    }
    return { cx: c.x + c.width / 2, cy: c.y + c.height / 2, r: c.width / 2, pts };
  });
}

const readout = (page: Page, id: string) => page.locator(`[data-readout="${id}"]`).textContent();
/** NaN or Infinity anywhere in the document, except inside notices that quote a rejected link value. */
const noBadNumbers = (page: Page) => page.evaluate(() => {
  const doc = document.documentElement.cloneNode(true) as HTMLElement;
  doc.querySelectorAll('.notice').forEach((n) => n.remove());
  return /NaN|Infinity/.test(doc.outerHTML);
});

describe.runIf(run)('the app in Chromium', () => {
  it('loads with a title, ε(120°) from the maths core, and no page or console error', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    expect(await page.title()).toBe('slerp vs nlerp');
    const want = `${(maxError(120 * RAD) * 100).toFixed(2)} %`;
    expect(await readout(page, 'epsilon')).toBe(want);
    expect(want).toBe('9.12 %');
    await page.screenshot({ path: `${SHOTS}/app-default.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  for (const [a, b, t] of [[0, 120, 0.25], [20, 190, 0.8], [300, 10, 0.5], [45, 224.999, 0.1], [90, 91, 0.6], [0, 179.999, 0.5]] as const) {
    it(`draws every construction point within 0.5 px of the maths for a=${a}, b=${b}, t=${t}`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=${a}&b=${b}&t=${t}`);
      const m = await measure(page);
      const c = circleConstruction(a * RAD, b * RAD, t);
      const want: Record<string, readonly [number, number]> = {
        O: [0, 0], A: c.A, B: c.B, E: c.E, F: c.F, M: c.M, K: c.K, "K'": c.K1, "E'": c.E1,
      };
      for (const [name, p] of Object.entries(want)) {
        const got = m.pts[name];
        expect(got, name).toBeDefined();
        expect(got![2], `${name} visible`).toBe('visible');
        const ex = m.cx + m.r * p[0];
        const ey = m.cy - m.r * p[1];
        expect(Math.hypot(got![0] - ex, got![1] - ey), `${name} at (${got![0]}, ${got![1]}) vs (${ex}, ${ey})`).toBeLessThan(0.5);
      }
      expect(await noBadNumbers(page)).toBe(false);
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }

  it('dragging A with the mouse moves it along the circle, and the readouts and the link follow', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    const before = await readout(page, 'omega');
    const m = await measure(page);
    await page.mouse.move(m.cx + m.r, m.cy);
    await page.mouse.down();
    // drag towards 60°, going a little off the circle: the pointer is projected back onto it
    for (let i = 1; i <= 10; i++) {
      const ang = (i * 6 * Math.PI) / 180;
      await page.mouse.move(m.cx + 1.2 * m.r * Math.cos(ang), m.cy - 1.2 * m.r * Math.sin(ang));
    }
    await page.mouse.up();
    await page.waitForTimeout(400);
    const after = await readout(page, 'omega');
    expect(before).toBe('120.00°');
    expect(after).toBe('60.00°');
    const pts = await measure(page);
    const a = pts.pts.A!;
    expect(Math.hypot(a[0] - (m.cx + m.r * Math.cos(Math.PI / 3)), a[1] - (m.cy - m.r * Math.sin(Math.PI / 3)))).toBeLessThan(0.5);
    expect(new URL(page.url()).hash).toMatch(/a=60(&|$)/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a touch drag moves B along the circle (touch events become pointer events with capture)', async () => {
    const context = await suite.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${suite.base}#a=0&b=90&t=0.25`);
    await page.waitForSelector('#app[data-ready="true"]');
    const m = await measure(page);
    const cdp = await context.newCDPSession(page);
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', x: number, y: number) => cdp.send('Input.dispatchTouchEvent', {
      type, touchPoints: type === 'touchEnd' ? [] : [{ x, y, radiusX: 5, radiusY: 5, force: 1, id: 1 }],
    });
    await touch('touchStart', m.cx, m.cy - m.r); // B at 90°
    for (let i = 1; i <= 10; i++) {
      const ang = ((90 + i * 3) * Math.PI) / 180; // to 120°
      await touch('touchMove', m.cx + m.r * Math.cos(ang), m.cy - m.r * Math.sin(ang));
    }
    await touch('touchEnd', 0, 0);
    // on a phone the readouts are below the figure, off screen: they catch up once the drag pauses
    await expect.poll(() => readout(page, 'omega'), { timeout: 2000 }).toBe('120.00°');
    expect(errors).toEqual([]);
    await context.close();
  });

  it('arrow keys move a focused point by 1°, Shift by 10°', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.focus('[data-handle="B"]');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowRight');
    await page.waitForTimeout(100);
    expect(await readout(page, 'omega')).toBe('131.00°');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('play advances t while the slerp and nlerp points move apart and together', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0`);
    await page.click('[data-action="play"]');
    await page.waitForTimeout(700);
    const t = Number((await readout(page, 't'))!);
    expect(t).toBeGreaterThan(0.05);
    expect(t).toBeLessThan(1);
    await page.click('[data-action="play"]');
    await page.waitForTimeout(100); // the pause reaches the readout at the next frame's flush
    const frozen = await readout(page, 't');
    await page.waitForTimeout(300);
    expect(await readout(page, 't')).toBe(frozen);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  for (const [name, b, key] of [['Ω = 0', 0, 'coincident'], ['Ω = π', 180, 'antipodal']] as const) {
    it(`${name} shows its message and no NaN or Infinity anywhere in the document`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=${b}&t=0.5`);
      const notice = page.locator('.figure-notice');
      await expect.poll(() => notice.isVisible()).toBe(true);
      expect(await notice.textContent()).toMatch(key === 'antipodal' ? /opposite/ : /coincide/);
      expect(await page.locator('.figure').getAttribute('data-status')).toBe(key);
      expect(await noBadNumbers(page)).toBe(false);
      // and dragging away from the degenerate state recovers
      await page.focus('[data-handle="B"]');
      await page.keyboard.press('Shift+ArrowLeft');
      await page.waitForTimeout(100);
      expect(await notice.isVisible()).toBe(false);
      await page.screenshot({ path: `${SHOTS}/app-${key}.png` });
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }

  it('an invalid tolerance shows a message and keeps the last valid value', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25&tol=2`);
    await page.fill('#tolerance', 'abc');
    await page.press('#tolerance', 'Enter');
    await expect.poll(() => page.locator('#tol-error').textContent()).toMatch(/number/);
    await page.fill('#tolerance', '0.5');
    await page.press('#tolerance', 'Enter');
    await page.waitForTimeout(100);
    expect(await page.locator('[data-row="sub.pieces"] [data-col="after"]').textContent()).toBe('4');
    await page.fill('#tolerance', '99');
    await page.press('#tolerance', 'Enter');
    await page.waitForTimeout(100);
    expect(await page.locator('#tol-error').textContent()).toMatch(/between/);
    expect(await page.locator('[data-row="sub.pieces"] [data-col="after"]').textContent()).toBe('4');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the paper’s example button gives 120° → 2 × 60°, 9.12 % → 1.86 %, ratio 4.90 and the 4.5 explanation', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=30&b=100&t=0.7&tol=0.1&method=uniform`);
    await page.click('[data-action="paper-example"]');
    await page.waitForTimeout(100);
    const cell = (row: string, col: string) => page.locator(`[data-row="${row}"] [data-col="${col}"]`).textContent();
    expect(await cell('sub.pieces', 'after')).toBe('2');
    expect(await cell('sub.pieceAngle', 'after')).toBe('60.00°');
    expect(await cell('measure.paper', 'before')).toBe('9.12 %');
    expect(await cell('measure.paper', 'after')).toBe('1.86 %');
    const note = (await page.locator('[data-example-note]').textContent())!;
    expect(note).toContain('4.90');
    expect(note).toContain('4.5');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a hostile link falls back to defaults with a visible notice and never injects markup', async () => {
    const hash = '#a=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&b=NaN&t=7&tol=-1&method=%3Cscript%3E&zzz=1';
    const { page, errors } = await openPage(suite.browser, `${suite.base}${hash}`);
    expect(await page.locator('.notice').count()).toBeGreaterThanOrEqual(5);
    expect(await page.locator('img').count()).toBe(0);
    expect(await page.locator('script:not([src])').count()).toBe(0);
    expect(await readout(page, 'omega')).toBe('120.00°');
    expect(await noBadNumbers(page)).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('fits one 1280×720 screen without scrolling, and stacks on a 390×844 phone without sideways scrolling', async () => {
    const big = await openPage(suite.browser, suite.base, { width: 1280, height: 720 });
    const size = await big.page.evaluate(() => [document.documentElement.scrollWidth, document.querySelector('.stage')!.getBoundingClientRect().bottom]);
    expect(size[0]).toBeLessThanOrEqual(1280);
    expect(size[1]).toBeLessThanOrEqual(720);
    await big.page.context().close();
    const phone = await openPage(suite.browser, suite.base, { width: 390, height: 844 });
    expect(await phone.page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(390);
    await phone.page.screenshot({ path: `${SHOTS}/app-phone.png`, fullPage: true });
    // in Ukrainian (longer labels) every header control is still inside the screen, not clipped
    await phone.page.selectOption('#lang', 'uk');
    await phone.page.waitForTimeout(100);
    const rights = await phone.page.locator('.top .tools > *').evaluateAll((es) => es.map((e) => e.getBoundingClientRect().right));
    for (const r of rights) expect(r).toBeLessThanOrEqual(390);
    expect(phone.errors).toEqual([]);
    await phone.page.context().close();
  });
});
