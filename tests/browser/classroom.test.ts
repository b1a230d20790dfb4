import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import type { Page } from 'playwright-core';
import { maxError } from '../../src/math';
import { en } from '../../src/i18n/en';
import { lessonEn } from '../../src/lesson/text.en';
import { chromiumAvailable, launch, openPage, serve, SHOTS } from './harness';
import { browserSuite } from './suite';

const RAD = Math.PI / 180;
const run = chromiumAvailable();
const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const suite = browserSuite(run);

const readout = (page: Page, id: string) => page.locator(`[data-readout="${id}"]`).textContent();

async function axe(page: Page) {
  await page.addScriptTag({ content: AXE });
  return page.evaluate(async () => {
    const r = await (window as unknown as { axe: { run(o: unknown): Promise<{ violations: Array<{ id: string; nodes: Array<{ target: string[] }>; help: string }> }> } })
      .axe.run({ runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } });
    return r.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')})`);
  });
}

describe.runIf(run)('languages', () => {
  it('switches to Ukrainian without reloading: text, decimal comma, lang attribute and the link', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.evaluate(() => { (window as unknown as { __marker: number }).__marker = 42; });
    await page.selectOption('#lang', 'uk');
    await page.waitForTimeout(350);
    expect(await page.evaluate(() => (window as unknown as { __marker?: number }).__marker)).toBe(42); // same page, no reload
    expect(await page.getAttribute('html', 'lang')).toBe('uk');
    expect(await readout(page, 'epsilon')).toBe('9,12\u00a0%');
    expect(await page.locator('h1').textContent()).toBe('slerp проти nlerp');
    expect(new URL(page.url()).hash).toContain('lang=uk');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('follows the browser’s language by default', async () => {
    const { page } = await openPage(suite.browser, suite.base, { locale: 'uk-UA' });
    expect(await page.getAttribute('html', 'lang')).toBe('uk');
    await page.context().close();
  });

  it('leaves no English string in the Ukrainian page, the lesson included', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=uk`);
    await page.waitForSelector('#app[data-lesson="ready"]');
    await page.click('[data-action="help"]');
    const text = await page.evaluate(() => document.body.innerText);
    const english = [
      ...Object.values(en).filter((s) => s.replace(/\{\w+\}/g, '').match(/[A-Za-z]{3,}\s+[A-Za-z]{3,}/)),
      lessonEn.heading, lessonEn.intro, ...lessonEn.sections.map((s) => s.title), ...Object.values(lessonEn.demos),
    ].map((s) => s.split(/\{\w+\}/)[0]!.trim()).filter((s) => s.length >= 12);
    for (const s of english) expect(text, s).not.toContain(s);
    const words = text.match(/\b(the|and|with|from|this|that|which|error|angle|piece)\b/gi) ?? [];
    expect(words).toEqual([]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('accessibility (axe-core, WCAG 2.1 A and AA)', () => {
  for (const lang of ['en', 'uk'] as const) {
    for (const view of ['circle', 'sphere', 'rotation'] as const) {
      it(`has no violations: ${lang}, ${view} view, lesson and help dialog`, async () => {
        const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}&view=${view}`, { bypassCSP: true });
        await page.waitForSelector('#app[data-lesson="ready"]');
        await page.waitForSelector(`.figure-host[data-loaded="${view}"]`);
        expect(await axe(page)).toEqual([]);
        if (view === 'circle') {
          await page.keyboard.press('?');
          expect(await page.locator('dialog[open]').count()).toBe(1);
          expect(await axe(page)).toEqual([]);
        }
        expect(errors).toEqual([]);
        await page.context().close();
      });
    }
  }
  it('has no violations in the dark scheme and in presentation mode', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base, { colorScheme: 'dark', bypassCSP: true });
    await page.waitForSelector('#app[data-lesson="ready"]');
    expect(await axe(page)).toEqual([]);
    await page.click('[data-action="present"]');
    await page.waitForTimeout(200);
    expect(await page.evaluate(() => document.documentElement.classList.contains('presenting'))).toBe(true);
    expect(await axe(page)).toEqual([]);
    await page.screenshot({ path: `${SHOTS}/presenting.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('the classroom', () => {
  it('keyboard: space plays and pauses, arrows step t, [ ] change Ω, 1–6 presets, ? and Esc for help', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(60);
    expect(await readout(page, 't')).toBe('0.300');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.press('ArrowLeft');
    await page.waitForTimeout(60);
    expect(await readout(page, 't')).toBe('0.200');
    await page.keyboard.press(']');
    await page.waitForTimeout(60);
    expect(await readout(page, 'omega')).toBe('125.00°');
    await page.keyboard.press('[');
    await page.keyboard.press('[');
    await page.waitForTimeout(60);
    expect(await readout(page, 'omega')).toBe('115.00°');
    for (const [key, want] of [['1', '30.00°'], ['2', '60.00°'], ['3', '90.00°'], ['4', '120.00°'], ['5', '170.00°'], ['6', '180.00°']]) {
      await page.keyboard.press(key!);
      await page.waitForTimeout(60);
      expect(await readout(page, 'omega'), key).toBe(want);
    }
    expect(await page.locator('.figure-notice').isVisible()).toBe(true); // 180°: the antipodal message
    await page.keyboard.press('4');
    await page.keyboard.press(' ');
    await page.waitForTimeout(400);
    expect(await page.getAttribute('[data-action="play"]', 'aria-pressed')).toBe('true');
    await page.keyboard.press(' ');
    await page.waitForTimeout(60);
    expect(await page.getAttribute('[data-action="play"]', 'aria-pressed')).toBe('false');
    await page.keyboard.press('?');
    expect(await page.locator('dialog[open] dt').count()).toBeGreaterThanOrEqual(8);
    await page.keyboard.press('Escape');
    expect(await page.locator('dialog[open]').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('presets are buttons, and the 180° preset shows why slerp is undefined', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=10&b=40`);
    await page.click('[data-preset="120"]');
    await page.waitForTimeout(60);
    expect(await readout(page, 'omega')).toBe('120.00°');
    expect(await page.getAttribute('[data-preset="120"]', 'aria-pressed')).toBe('true');
    await page.click('[data-preset="180"]');
    await page.waitForTimeout(60);
    expect(await page.locator('.figure').getAttribute('data-status')).toBe('antipodal');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('on the sphere a preset turns B within the plane of A and B', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.click('[data-preset="60"]');
    await page.waitForTimeout(100);
    expect(await readout(page, 'omega')).toBe('60.00°');
    expect(await page.getAttribute('[data-preset="60"]', 'aria-pressed')).toBe('true');
    await page.keyboard.press('6'); // 180°: opposite points
    await page.waitForTimeout(100);
    expect(await page.locator('.sphere-figure').getAttribute('data-status')).toBe('antipodal');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('with reduced motion, play advances t in steps of 0.05 instead of smoothly', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0`, { reducedMotion: 'reduce' });
    await page.click('[data-action="play"]');
    await page.waitForTimeout(1000);
    await page.click('[data-action="play"]');
    await page.waitForTimeout(100);
    const t = Number(await readout(page, 't'));
    expect(t).toBeGreaterThan(0);
    expect(Math.abs(t / 0.05 - Math.round(t / 0.05))).toBeLessThan(1e-9);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the lesson’s numbers follow the state, and its demo buttons drive the figures', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.waitForSelector('#app[data-lesson="ready"]');
    expect(await page.locator('.lesson [data-live="e120"]').first().textContent()).toBe(`${(maxError(120 * RAD) * 100).toFixed(2)} %`);
    expect(await page.locator('.lesson [data-live="omega"]').first().textContent()).toBe('120.0°');
    const numbers = await page.locator('.lesson .formula').evaluateAll((fs) => fs.map((f) => Number((f as HTMLElement).dataset.formula)).sort((a, b) => a - b));
    expect(numbers).toEqual([1, 2, 3, 4, 5, 6, 7, 8, 9, 10]); // the paper's formulas, each typeset once
    expect(await page.locator('.lesson .katex-mathml').count()).toBe(10);
    await page.click('[data-demo="near"]');
    // the demo scrolls back to the stage: the readouts, off screen while the lesson was read, catch up as
    // they come into view; the lesson, now off screen, once the changes pause (CATCH_UP_MS)
    await expect.poll(() => readout(page, 'omega'), { timeout: 2000 }).toBe('179.00°');
    await expect.poll(() => page.locator('.lesson [data-live="omega"]').first().textContent(), { timeout: 2000 }).toBe('179.0°');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('exports the plots as SVG and PNG and their data as CSV with a header row', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    const grab = async (sel: string) => {
      const [d] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
      return { name: d.suggestedFilename(), body: readFileSync((await d.path())!) };
    };
    const csv = await grab('#error-plot [data-export="csv"]');
    expect(csv.name).toBe('error-plot.csv');
    const lines = csv.body.toString().trim().split('\n').filter((l) => !l.startsWith('#')); // after the notes
    expect(lines[0]).toMatch(/^omega_deg,epsilon,/);
    const row120 = lines.find((l) => l.startsWith('120,'))!.split(',').map(Number);
    expect(Math.abs(row120[1]! - maxError(120 * RAD))).toBeLessThan(1e-15);
    expect(row120[3]).toBe(2);
    const dcsv = await grab('#delta-plot [data-export="csv"]');
    expect(dcsv.body.toString().split('\n').find((l) => !l.startsWith('#'))).toMatch(/^t,delta_30deg,delta_60deg/);
    const svg = await grab('#delta-plot [data-export="svg"]');
    expect(svg.name).toBe('delta-plot.svg');
    const text = svg.body.toString();
    expect(text).toMatch(/^<svg[^>]+xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    expect(text).toContain('stroke:');
    expect(text).not.toMatch(/NaN|class=/);
    const png = await grab('#error-plot [data-export="png"]');
    expect([...png.body.subarray(0, 4)]).toEqual([0x89, 0x50, 0x4e, 0x47]);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('delivery', () => {
  it('works from a deep sub-path of a static server', async () => {
    const s = await serve('dist', '/deep/sub/path/');
    try {
      const { page, errors } = await openPage(suite.browser, `${s.url}#view=sphere`);
      await page.waitForSelector('.figure-host[data-loaded="sphere"]');
      await page.waitForSelector('#app[data-lesson="ready"]');
      expect(await readout(page, 'omega')).toMatch(/°$/);
      expect(s.requests.every((r) => r.startsWith('/deep/sub/path/'))).toBe(true);
      expect(errors).toEqual([]);
      await page.context().close();
    } finally {
      s.server.close();
    }
  });

  it('the single file works from file:// with no request at all beyond the file itself', async () => {
    const file = pathToFileURL(resolve('dist-single/index.html')).href;
    const context = await suite.browser.newContext({ viewport: { width: 1280, height: 720 } });
    const page = await context.newPage();
    const errors: string[] = [];
    const requests: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    await context.route('**/*', (route) => {
      const url = route.request().url();
      requests.push(url);
      if (url.startsWith('file:') || url.startsWith('data:') || url.startsWith('blob:')) return route.continue();
      return route.abort();
    });
    await page.goto(`${file}#a=0&b=120&t=0.25`);
    await page.waitForSelector('#app[data-ready="true"]');
    await page.waitForSelector('#app[data-lesson="ready"]');
    expect(await readout(page, 'epsilon')).toBe('9.12 %');
    expect(await page.locator('.circle-svg [data-point="M"]').count()).toBe(1);
    expect(await page.locator('.lesson .katex').count()).toBe(10);
    await page.click('#tab-sphere');
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.waitForTimeout(300);
    await page.screenshot({ path: `${SHOTS}/single-file.png` });
    expect(requests.filter((u) => !u.startsWith('data:') && !u.startsWith('blob:'))).toEqual([`${file}#a=0&b=120&t=0.25`.split('#')[0]]);
    expect(errors).toEqual([]);
    await context.close();
  });
});
