/**
 * The classroom stage (issue 10) in Chromium: the figure is the hero, labels never collide, the lens, the
 * construction step by step, the projector layout, opposite points, notices, the phone.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { localConstruction } from '../../src/math';
import { chromiumAvailable, openPage, SHOTS } from './harness';
import { browserSuite } from './suite';

const RAD = Math.PI / 180;
const run = chromiumAvailable();
const suite = browserSuite(run);
const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

type Rect = { x: number; y: number; w: number; h: number; name: string };

const setState = (page: Page, patch: object) => page.evaluate(async (p) => {
  (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set(p);
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
}, patch);

/** Visible label boxes, visible point markers, and the box they must stay in, in screen pixels. */
function collect(page: Page, scope: '.circle-svg' | '.gl-overlay') {
  return page.evaluate((sel) => {
    const root = document.querySelector(sel)!;
    const shown = (e: Element) => {
      if ((e as HTMLElement).hidden) return false;
      for (let n: Element | null = e; n && n !== document.body; n = n.parentElement) {
        const cs = getComputedStyle(n);
        if (cs.visibility === 'hidden' || cs.display === 'none') return false;
      }
      return true;
    };
    const box = (e: Element, name: string) => { const r = e.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height, name }; };
    const labels = [...root.querySelectorAll('[data-label]')].filter(shown).map((e) => box(e, (e as HTMLElement).dataset.label!));
    const markers = [...root.querySelectorAll('[data-point]')].filter(shown).map((e) => box(e, (e as HTMLElement).dataset.point!.replace("'", '′')));
    return { labels, markers, frame: box(root, 'frame') };
  }, scope);
}

const overlap = (a: Rect, b: Rect, tol = 0.5) =>
  Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x) > tol && Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y) > tol;

/** Every pair of labels apart, every label off every other point's marker, every label inside the figure. */
function checkLabels(d: { labels: Rect[]; markers: Rect[]; frame: Rect }, what: string): void {
  expect(d.labels.length, what).toBeGreaterThan(0);
  for (const [i, a] of d.labels.entries()) {
    for (const b of d.labels.slice(i + 1)) expect(overlap(a, b), `${what}: labels ${a.name} and ${b.name}`).toBe(false);
    for (const m of d.markers) if (m.name !== a.name) expect(overlap(a, m), `${what}: label ${a.name} over marker ${m.name}`).toBe(false);
    const f = d.frame;
    expect(a.x >= f.x - 0.5 && a.y >= f.y - 0.5 && a.x + a.w <= f.x + f.w + 0.5 && a.y + a.h <= f.y + f.h + 0.5, `${what}: label ${a.name} inside`).toBe(true);
  }
}

/** The states the labels are checked in: Ω × t × (plain, corrected, fine subdivision), A turned around. */
const STATES: Array<Record<string, number | boolean>> = [];
for (const w of [5, 30, 90, 170, 0.001]) {
  for (const t of [0.02, 0.1, 0.5, 0.95]) {
    const variants: Array<Record<string, number | boolean>> = [{ corrected: false, subdivision: false }, { corrected: true, subdivision: false }, { corrected: false, subdivision: true, tol: 0.01 }];
    for (const [k, extra] of variants.entries()) {
      const a = [0, 100, 250, 320][(STATES.length + k) % 4]!;
      STATES.push({ a, b: a + w, t, ...extra });
    }
  }
}

describe.runIf(run)('the classroom stage', () => {
  it(`labels never overlap each other, another point's marker, or the figure's edge: ${STATES.length} states`, async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120`);
    for (const st of STATES) {
      await setState(page, st);
      checkLabels(await collect(page, '.circle-svg'), JSON.stringify(st));
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('labels stay apart in Ukrainian on a phone and on a projector at 1920×1080', async () => {
    for (const [w, h, present] of [[390, 844, false], [1920, 1080, true]] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=uk`, { width: w, height: h });
      if (present) await page.keyboard.press('p');
      for (const st of STATES.filter((_, i) => i % 3 === 0)) {
        await setState(page, st);
        checkLabels(await collect(page, '.circle-svg'), `${w}×${h} ${JSON.stringify(st)}`);
      }
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('the δ plot’s family labels (30° … 170°) never touch one another, in English and Ukrainian, in and out of presentation', async () => {
    for (const [lang, present] of [['en', false], ['uk', false], ['en', true]] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}`, { width: 1280, height: 720 });
      if (present) await page.keyboard.press('p');
      for (const b of [45, 120, 175]) {
        await setState(page, { a: 0, b });
        const boxes = await page.evaluate(() => [...document.querySelectorAll<SVGTextElement>('#delta-plot .family-label')]
          .filter((t) => t.getAttribute('visibility') !== 'hidden')
          .map((t) => { const r = t.getBBox(); return { text: t.textContent, x: r.x, y: r.y, w: r.width, h: r.height }; }));
        expect(boxes.length).toBeGreaterThanOrEqual(5);
        for (let i = 0; i < boxes.length; i++) {
          for (let j = i + 1; j < boxes.length; j++) {
            const [p, q] = [boxes[i]!, boxes[j]!];
            const apart = p.x + p.w <= q.x || q.x + q.w <= p.x || p.y + p.h <= q.y || q.y + q.h <= p.y;
            expect(apart, `${lang}${present ? ' presenting' : ''} Ω = ${b}°: ${p.text} and ${q.text}`).toBe(true);
          }
        }
      }
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('on the sphere too, as the camera and the points move', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    let n = 0;
    for (const t of [0.02, 0.25, 0.5, 0.95]) {
      for (const [sa, sb] of [[[1, 0, 0], [0, 1, 0]], [[0.6, 0.8, 0], [0.6, 0.79, 0.1]], [[0, 0, 1], [-0.9, 0, -0.4]]]) {
        await setState(page, { t, sa, sb, subdivision: true, tol: 0.5 });
        await page.waitForTimeout(30);
        checkLabels(await collect(page, '.gl-overlay'), `sphere ${JSON.stringify({ t, sa, sb })}`);
        n++;
      }
    }
    expect(n).toBe(12);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the figure is the hero: radius ≥ 0.3 × the height at 1280×720 and 1920×1080, and nothing is clipped or scrolls sideways', async () => {
    const sizes: Array<[number, number]> = [[1024, 768], [1280, 720], [1366, 768], [1920, 1080], [390, 844]];
    for (const [w, h] of sizes) {
      for (const lang of ['en', 'uk']) {
        for (const present of w > 500 ? [false, true] : [false]) {
          const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}`, { width: w, height: h });
          if (present) { await page.keyboard.press('p'); await page.waitForTimeout(150); }
          const what = `${w}×${h} ${lang}${present ? ' presenting' : ''}`;
          const res = await page.evaluate(() => {
            const vw = document.documentElement.clientWidth;
            const bad: string[] = [];
            for (const e of document.querySelectorAll<HTMLElement>('header *, .stage *')) {
              if (e.closest('svg, .gl-overlay, .sr-only, [hidden], dialog')) continue;
              const r = e.getBoundingClientRect();
              if (r.width === 0 || getComputedStyle(e).visibility === 'hidden') continue;
              if (r.right > vw + 1 || r.left < -1) bad.push(`${e.tagName}.${e.className} off screen (${Math.round(r.left)}–${Math.round(r.right)})`);
              const cs = getComputedStyle(e);
              // text cut off by its own box (a clipped button, an ellipsis)
              if ((cs.overflowX === 'hidden' || cs.overflowX === 'clip' || cs.textOverflow === 'ellipsis') && e.scrollWidth > e.clientWidth + 1 && e.textContent!.trim() !== '' && !e.querySelector('svg, canvas')) bad.push(`${e.tagName}.${e.className} clips its text`);
            }
            // the header's titles (the tagline included) stay clear of its tools
            const tl = document.querySelector('.titles')!;
            const tools = [...document.querySelectorAll('.top .tools > *')].map((t) => t.getBoundingClientRect()).filter((t) => t.width > 0);
            for (const e of [tl, ...tl.children]) {
              const r = e.getBoundingClientRect();
              for (const t of tools) if (r.width > 0 && Math.min(r.right, t.right) - Math.max(r.left, t.left) > 0.5 && Math.min(r.bottom, t.bottom) - Math.max(r.top, t.top) > 0.5) bad.push(`${e.className} runs under the header's tools`);
            }
            const c = document.querySelector('.unit-circle')!.getBoundingClientRect();
            return { scroll: document.documentElement.scrollWidth - vw, bad, r: c.width / 2, vh: innerHeight };
          });
          expect(res.scroll, what).toBeLessThanOrEqual(0);
          expect(res.bad, what).toEqual([]);
          if ((w === 1280 || w === 1920) && !present) expect(res.r, what).toBeGreaterThanOrEqual(0.3 * res.vh);
          // the right-hand panel: nothing in it scrolls sideways; at 1280×720 and 1366×768 the readouts and the
          // whole subdivision panel are on screen without scrolling the panel (and in English all of it is)
          const panel = await page.evaluate(() => {
            const p = document.querySelector<HTMLElement>('.col-panel')!;
            const top = p.getBoundingClientRect().top;
            const wide = [p, ...p.querySelectorAll<HTMLElement>(':scope > section, .sub-table, .readout-list')].filter((e) => e.scrollWidth > e.clientWidth + 1).map((e) => e.className);
            const below = [...p.querySelectorAll<HTMLElement>(':scope > section')].filter((e) => e.offsetParent !== null && e.getBoundingClientRect().bottom > top + p.clientHeight + 1).map((e) => e.className);
            return { wide, below, inner: p.scrollHeight - p.clientHeight };
          });
          expect(panel.wide, what).toEqual([]);
          if ((w === 1280 || w === 1366) && !present) {
            expect(panel.below.filter((c) => c !== 'a11y-tools'), what).toEqual([]);
            if (lang === 'en' || w === 1366) expect(panel.inner, what).toBeLessThanOrEqual(1);
          }
          // the step bar, at every step (the captions differ in length): ◀ and ▶ on one row, side by side;
          // "step k of n" and the caption clear of them and of each other, inside the figure's column, and
          // the caption never squeezed into a sliver; the bar clear of the figure and the typed values
          for (let k = 1; k <= 8; k++) {
            await setState(page, { step: k });
            const bar = await page.evaluate(() => {
              const b = (sel: string) => { const r = document.querySelector(sel)!.getBoundingClientRect(); return { x: r.x, y: r.y, w: r.width, h: r.height, name: sel }; };
              return {
                prev: b('[data-action="step-prev"]'), next: b('[data-action="step-next"]'), count: b('[data-step-count]'), cap: b('[data-step-caption]'),
                bar: b('.steps'), col: b('.col-figure'), host: b('.col-figure > .figure-host'), typed: b('.col-figure > .typed-values'), vw: document.documentElement.clientWidth,
              };
            });
            const at = `${what} step ${k}`;
            const mid = (r: Rect) => r.y + r.h / 2;
            expect(Math.abs(mid(bar.prev) - mid(bar.next)), `${at}: ◀ and ▶ on one row`).toBeLessThan(1);
            expect(bar.prev.x + bar.prev.w, `${at}: ◀ left of ▶`).toBeLessThanOrEqual(bar.next.x + 0.5);
            for (const [a, c] of [[bar.prev, bar.count], [bar.next, bar.count], [bar.prev, bar.cap], [bar.next, bar.cap], [bar.count, bar.cap]] as const) {
              expect(overlap(a, c), `${at}: ${a.name} clear of ${c.name}`).toBe(false);
            }
            for (const e of [bar.prev, bar.next, bar.count, bar.cap]) {
              expect(e.x >= bar.col.x - 0.5 && e.x + e.w <= Math.min(bar.col.x + bar.col.w, bar.vw) + 0.5, `${at}: ${e.name} inside the figure's column`).toBe(true);
            }
            expect(bar.cap.w, `${at}: caption width`).toBeGreaterThanOrEqual(120);
            expect(overlap(bar.bar, bar.host), `${at}: the bar clear of the figure`).toBe(false);
            expect(overlap(bar.bar, bar.typed), `${at}: the bar clear of the typed values`).toBe(false);
          }
          expect(errors).toEqual([]);
          await page.context().close();
        }
      }
    }
  });

  it('the lens: present at Ω = 2° with a factor of at least 10, its points placed from the exact local offsets, down to Ω = 1e-6°', async () => {
    for (const [deg, t] of [[2, 0.3], [1e-6, 0.3], [30, 0.02]] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=${deg}&t=${t}`);
      const lens = await page.evaluate(() => {
        const f = document.querySelector<SVGRectElement>('[data-lens]')!;
        const at = (n: string) => { const r = document.querySelector(`[data-lens-point="${n}"]`)!.getBoundingClientRect(); return [r.x + r.width / 2, r.y + r.height / 2]; };
        const c = document.querySelector('.unit-circle')!.getBoundingClientRect();
        return {
          shown: getComputedStyle(f).visibility !== 'hidden', zoom: Number(f.dataset.zoom), along: Number(f.dataset.zoomAlong),
          across: Number(f.dataset.zoomAcross), M: at('M'), F: at('F'), E: at('E'), r: c.width / 2, text: document.querySelector('[data-lens-zoom]')!.textContent,
        };
      });
      const what = `Ω = ${deg}°, t = ${t}`;
      expect(lens.shown, what).toBe(true);
      expect(lens.zoom, what).toBeGreaterThanOrEqual(10);
      expect(lens.text, what).toMatch(/×/);
      const loc = localConstruction(deg * RAD, t);
      // F and M apart on screen, each where the exact offsets times the printed factors put them
      expect(Math.abs(lens.F[0]! - lens.M[0]!), what).toBeGreaterThan(10);
      expect(Math.abs(lens.F[0]! - lens.M[0]! - loc.F[0] * lens.along * lens.r), what).toBeLessThan(0.5);
      expect(Math.abs(lens.E[1]! - lens.M[1]! + loc.E[1] * lens.across * lens.r), what).toBeLessThan(0.5);
      await page.screenshot({ path: `${SHOTS}/stage-lens-${deg}.png` });
      expect(errors).toEqual([]);
      await page.context().close();
    }
    // and none where everything is large enough to see (the paper's 120°), nor at t = 0 where all points are A
    for (const hash of ['#a=0&b=120&t=0.25', '#a=0&b=120&t=0.5', '#a=0&b=2&t=0']) {
      const { page } = await openPage(suite.browser, `${suite.base}${hash}`);
      expect(await page.locator('[data-lens]').evaluate((e) => getComputedStyle(e).visibility), hash).toBe('hidden');
      await page.context().close();
    }
  });

  it('the lens in a small embed (320×240): at most 35 % of the figure, its points over 10 px apart, its factor inside it and readable', async () => {
    // Ω = 2° (the link in the brief), and the states nearest the lens's limits: Ω = 30° near t = 0 (the
    // widest factor text) and t = 0.1 at Ω = 30° and 0.01° (the near points' spread close to a tenth of the lens)
    for (const hash of ['a=0&b=2', 'a=0&b=2&t=0.05', 'a=0&b=30&t=0.025', 'a=0&b=30&t=0.1', 'a=0&b=0.01&t=0.1', 'a=0&b=1e-6&t=0.3']) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#embed=circle&${hash}`, { width: 320, height: 240 });
      const m = await page.evaluate(() => {
        const f = document.querySelector<SVGRectElement>('[data-lens]')!;
        const lr = f.getBoundingClientRect();
        const fig = document.querySelector('.circle-svg')!.getBoundingClientRect();
        const pts = [...document.querySelectorAll<SVGElement>('[data-lens-point]')].filter((e) => getComputedStyle(e).visibility !== 'hidden').map((e) => {
          const r = e.getBoundingClientRect();
          return { n: e.dataset.lensPoint!, x: r.x + r.width / 2, y: r.y + r.height / 2 };
        });
        const z = document.querySelector<SVGTextElement>('[data-lens-zoom]')!;
        const zr = z.getBoundingClientRect();
        return {
          shown: getComputedStyle(f).visibility !== 'hidden', zoom: Number(f.dataset.zoom), frac: (lr.width * lr.height) / (fig.width * fig.height),
          lens: { x: lr.x, y: lr.y, w: lr.width, h: lr.height }, fig: { x: fig.x, y: fig.y, w: fig.width, h: fig.height }, pts,
          text: { x: zr.x, y: zr.y, w: zr.width, h: zr.height }, fs: parseFloat(getComputedStyle(z).fontSize), squeeze: z.textLength.baseVal.value > 0 ? z.textLength.baseVal.value / z.getComputedTextLength() : 1,
        };
      });
      expect(m.shown, hash).toBe(true);
      expect(m.zoom, hash).toBeGreaterThanOrEqual(10);
      expect(m.frac, hash).toBeLessThanOrEqual(0.35);
      const inside = (a: { x: number; y: number; w: number; h: number }, b: typeof a) => a.x >= b.x - 0.5 && a.y >= b.y - 0.5 && a.x + a.w <= b.x + b.w + 0.5 && a.y + a.h <= b.y + b.h + 0.5;
      expect(inside(m.lens, m.fig), `${hash}: lens inside the figure`).toBe(true);
      expect(inside(m.text, m.lens), `${hash}: factor text inside the lens`).toBe(true);
      expect(m.fs, hash).toBeGreaterThanOrEqual(12);
      expect(m.squeeze, `${hash}: the factor text narrowed by at most 15 %`).toBeGreaterThanOrEqual(0.85);
      const inLens = m.pts.filter((p) => p.x > m.lens.x && p.x < m.lens.x + m.lens.w && p.y > m.lens.y && p.y < m.lens.y + m.lens.h);
      expect(inLens.map((p) => p.n).sort(), hash).toEqual(['E', 'F', 'K', 'M']);
      for (const [i, p] of inLens.entries()) {
        for (const q of inLens.slice(i + 1)) expect(Math.hypot(p.x - q.x, p.y - q.y), `${hash}: ${p.n}–${q.n}`).toBeGreaterThan(10);
      }
      if (hash === 'a=0&b=2') await page.screenshot({ path: `${SHOTS}/stage-lens-embed-320x240.png` });
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('the construction step by step: step=2 draws fewer points, the buttons and keys step, the link follows', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25&step=2`);
    const points = () => page.evaluate(() => [...document.querySelectorAll('.circle-svg [data-point]')].filter((e) => getComputedStyle(e).visibility !== 'hidden').map((e) => (e as HTMLElement).dataset.point).sort());
    expect(await points()).toEqual(['A', 'B', 'O']);
    expect(await page.locator('[data-part="chord"]').evaluate((e) => getComputedStyle(e).visibility)).toBe('visible');
    expect(await page.locator('[data-step-caption]').textContent()).toMatch(/chord/);
    await page.click('[data-action="step-next"]');
    await page.waitForTimeout(60);
    expect(await points()).toEqual(['A', 'B', 'E', 'O']);
    await page.keyboard.press('.');
    await page.waitForTimeout(60);
    expect(await points()).toContain('F');
    await page.waitForTimeout(400);
    expect(new URL(page.url()).hash).toContain('step=4');
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    await page.keyboard.press(',');
    await page.waitForTimeout(60);
    expect(await page.locator('[data-step-count]').textContent()).toBe('Step 1 of 8');
    const all = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    const n = await all.page.evaluate(() => [...document.querySelectorAll('.circle-svg [data-point]')].filter((e) => getComputedStyle(e).visibility !== 'hidden').length);
    expect(n).toBeGreaterThan(3);
    expect(errors).toEqual([]);
    await page.context().close();
    await all.page.context().close();
  });

  it('opposite points: the message sits beside the figure, A, B, O and the chord stay visible, and A is draggable', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=180&t=0.5`);
    const geo = await page.evaluate(() => {
      const r = (e: Element) => { const b = e.getBoundingClientRect(); return { x: b.x, y: b.y, w: b.width, h: b.height, name: '' }; };
      const notice = document.querySelector('.circle-figure .figure-notice')!;
      const pts = ['A', 'B', 'O'].map((n) => r(document.querySelector(`.circle-svg [data-point="${n}"]`)!));
      const a = pts[0]!;
      const hit = document.elementFromPoint(a.x + a.w / 2, a.y + a.h / 2) as HTMLElement | null;
      return { notice: r(notice), visible: getComputedStyle(notice).display !== 'none', pts, chord: r(document.querySelector('[data-part="chord"]')!), hit: hit?.dataset.handle ?? null };
    });
    expect(geo.visible).toBe(true);
    for (const p of [...geo.pts, geo.chord]) expect(overlap(geo.notice, p)).toBe(false);
    expect(geo.hit).toBe('A');
    // drag A by 30°: the pair is no longer opposite, the message goes (and the figure takes its row back)
    const circle = async () => {
      const c = (await page.locator('.unit-circle').boundingBox())!;
      return { cx: c.x + c.width / 2, cy: c.y + c.height / 2, r: c.width / 2 };
    };
    let g = await circle();
    await page.mouse.move(g.cx + g.r, g.cy);
    await page.mouse.down();
    await page.mouse.move(g.cx + g.r * Math.cos(3 * RAD), g.cy - g.r * Math.sin(3 * RAD));
    await page.waitForTimeout(100);
    g = await circle();
    for (let i = 2; i <= 10; i++) await page.mouse.move(g.cx + g.r * Math.cos(i * 3 * RAD), g.cy - g.r * Math.sin(i * 3 * RAD));
    await page.mouse.up();
    await page.waitForTimeout(100);
    expect(await page.locator('[data-readout="omega"]').textContent()).toBe('150.00°');
    expect(await page.locator('.circle-figure .figure-notice').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('presentation at 1920×1080: legend and readout names visible, no text under 20 px, in both palettes with no WCAG AA violation', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.3`, { width: 1920, height: 1080, bypassCSP: true });
    await page.waitForSelector('#app[data-lesson="ready"]');
    await page.keyboard.press('p');
    await page.waitForTimeout(200);
    for (const palette of ['light', 'dark']) {
      for (const plot of ['delta', 'error']) {
        await setState(page, { plot, projector: palette });
        await page.waitForTimeout(100);
        const res = await page.evaluate(() => {
          const small: string[] = [];
          const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
          for (let n = walker.nextNode(); n; n = walker.nextNode()) {
            const e = n.parentElement!;
            if (!n.textContent!.trim() || e.closest('.sr-only, [hidden], dialog:not([open]), title, .lesson-host, noscript')) continue;
            const r = e.getBoundingClientRect();
            if (r.width === 0 || r.bottom < 0 || r.top > innerHeight) continue;
            const cs = getComputedStyle(e);
            if (cs.visibility === 'hidden' || cs.display === 'none' || e.closest('[visibility="hidden"]')) continue;
            let px = parseFloat(cs.fontSize);
            if (e instanceof SVGElement) px *= (e.ownerSVGElement ?? (e as unknown as SVGSVGElement)).getScreenCTM()!.a;
            if (px < 19.95) small.push(`${e.tagName}.${e.getAttribute('class')} “${n.textContent!.trim().slice(0, 20)}” ${px.toFixed(1)} px`);
          }
          const vis = (sel: string) => [...document.querySelectorAll<HTMLElement>(sel)].filter((e) => e.offsetParent !== null && e.textContent!.trim() !== '').length;
          return { small, legend: vis('.legend .legend-item'), names: vis('.readout-list .name'), plots: vis('.col-plots .plot') };
        });
        expect(res.small.join("; "), `${palette} ${plot}`).toBe("");
        expect(res.legend).toBeGreaterThanOrEqual(4);
        expect(res.names).toBeGreaterThanOrEqual(7);
        expect(res.plots).toBe(1);
      }
      await page.addScriptTag({ content: AXE });
      const violations = await page.evaluate(async () => {
        const r = await (window as unknown as { axe: { run(ctx: unknown, o: unknown): Promise<{ violations: Array<{ id: string; nodes: Array<{ target: string[] }> }> }> } })
          .axe.run(document.querySelector('#app'), { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa'] } });
        return r.violations.map((v) => `${v.id}: ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')}`);
      });
      expect(violations, palette).toEqual([]);
      await page.screenshot({ path: `${SHOTS}/stage-present-${palette}.png` });
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('notices: go by themselves, close with Esc (before any other use of Esc), take no clicks outside their box', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&bogus=1`);
    expect(await page.locator('.notice').count()).toBe(1);
    // the area around the notice (inside the notices' column) lets clicks through to what is below
    const through = await page.evaluate(() => {
      const n = document.querySelector('.notice')!.getBoundingClientRect();
      const e = document.elementFromPoint(n.left + 4, n.bottom + 6);
      return e ? e.closest('.notices') === null : true;
    });
    expect(through).toBe(true);
    await page.waitForTimeout(6600);
    expect(await page.locator('.notice').count()).toBe(0);
    // Esc closes them, and does not also leave presentation mode
    await page.keyboard.press('p');
    await page.click('[data-action="copy-link"]');
    await expect.poll(() => page.locator('.notice').count()).toBe(1);
    await page.keyboard.press('Escape');
    await page.waitForTimeout(60);
    expect(await page.locator('.notice').count()).toBe(0);
    expect(await page.evaluate(() => document.documentElement.classList.contains('presenting'))).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('phone: only the A/B handles take touch-action none, and a swipe on the figure scrolls the page', async () => {
    const context = await suite.browser.newContext({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
    const page = await context.newPage();
    await page.goto(`${suite.base}#a=0&b=120`);
    await page.waitForSelector('#app[data-ready="true"]');
    const ta = await page.evaluate(() => {
      const none: string[] = [];
      for (const e of document.querySelectorAll('*')) if (getComputedStyle(e).touchAction === 'none') none.push((e as HTMLElement).dataset.handle ?? e.tagName);
      return none;
    });
    expect(ta.sort()).toEqual(['A', 'B']);
    const c = (await page.locator('.unit-circle').boundingBox())!;
    const cdp = await context.newCDPSession(page);
    const x = c.x + c.width / 2;
    const y = c.y + c.height * 0.7; // inside the circle, away from A and B
    const touch = (type: 'touchStart' | 'touchMove' | 'touchEnd', ty: number) => cdp.send('Input.dispatchTouchEvent', {
      type, touchPoints: type === 'touchEnd' ? [] : [{ x, y: ty, radiusX: 5, radiusY: 5, force: 1, id: 1 }],
    });
    await touch('touchStart', y);
    for (let i = 1; i <= 12; i++) await touch('touchMove', y - i * 25);
    await touch('touchEnd', 0);
    await page.waitForTimeout(400);
    expect(await page.evaluate(() => scrollY)).toBeGreaterThan(100);
    await context.close();
  });

  it('a view off screen does no work while the reader drags and catches up when the changes pause; on screen it draws at once', async () => {
    // on a phone the δ plot is below the figure: while the reader drags on the figure it is off screen
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`, { width: 390, height: 844 });
    await page.evaluate(() => scrollTo(0, 0));
    const markerAt = (t: number) => 64 + t * (480 - 64 - 16); // the δ plot's x scale (src/plots/frame.ts)
    const cx = () => page.evaluate(() => Number(document.querySelector('[data-plot="delta-t"]')!.getAttribute('cx')));
    const setAndRead = (t: number) => page.evaluate((tt) => {
      const app = (window as unknown as { __app: { store: { set(p: object): void; flush(): void } } }).__app;
      app.store.set({ t: tt });
      app.store.flush();
      return Number(document.querySelector('[data-plot="delta-t"]')!.getAttribute('cx'));
    }, t);
    await page.waitForTimeout(300);
    expect(await page.locator('#delta-plot').evaluate((e) => e.getBoundingClientRect().top)).toBeGreaterThan(844);
    expect(Math.abs((await cx()) - markerAt(0.25))).toBeLessThan(0.01);
    expect(Math.abs((await setAndRead(0.75)) - markerAt(0.25))).toBeLessThan(0.01); // not drawn in the flush
    // a drag: a change every frame for half a second, and the plot below does not move meanwhile
    const during = await page.evaluate(async () => {
      const app = (window as unknown as { __app: { store: { set(p: object): void } } }).__app;
      const seen = new Set<string>();
      for (let i = 0; i < 30; i++) {
        app.store.set({ t: 0.3 + i / 100 });
        await new Promise((r) => requestAnimationFrame(r));
        seen.add(document.querySelector('[data-plot="delta-t"]')!.getAttribute('cx')!);
      }
      return [...seen];
    });
    expect(during).toHaveLength(1);
    await expect.poll(cx, { timeout: 1500 }).toBeCloseTo(markerAt(0.59), 1); // caught up once the changes paused
    await page.locator('#delta-plot').scrollIntoViewIfNeeded();
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    expect(Math.abs((await setAndRead(0.5)) - markerAt(0.5))).toBeLessThan(0.01); // on screen: drawn at once
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('rotation view: the form under the aeroplane fits its box and never runs under the play bar', async () => {
    for (const [w, h] of [[1280, 720], [1366, 768], [1920, 1080]] as const) {
      for (const lang of ['en', 'uk'] as const) {
        const { page, errors } = await openPage(suite.browser, `${suite.base}#view=rotation&t=0.4&lang=${lang}`, { width: w, height: h });
        await page.waitForSelector('.figure-host[data-loaded="rotation"]');
        await page.waitForTimeout(300);
        const r = await page.evaluate(() => {
          const host = document.querySelector('.figure-host') as HTMLElement;
          const box = (s: string) => document.querySelector(s)!.getBoundingClientRect();
          const form = box('.rot-form');
          const bar = box('.tbar');
          const stage = box('.rotation-figure .gl-stage');
          const hostBox = host.getBoundingClientRect();
          return { scrolls: ['auto', 'scroll'].includes(getComputedStyle(host).overflowY), over: host.scrollHeight - host.clientHeight, hostBottom: hostBox.bottom, formBottom: Math.min(form.bottom, hostBox.bottom), barTop: bar.top, stageH: stage.height };
        });
        // in English the whole form fits; where the words are longer it scrolls inside the figure's box
        if (lang === 'en') expect(r.over, `${w}×${h} ${lang}`).toBeLessThanOrEqual(1);
        if (r.over > 1) expect(r.scrolls, `${w}×${h} ${lang}: the form overflows its box without a scroll`).toBe(true);
        expect(r.hostBottom, `${w}×${h} ${lang}`).toBeLessThanOrEqual(r.barTop + 0.5);
        expect(r.formBottom, `${w}×${h} ${lang}`).toBeLessThanOrEqual(r.barTop + 0.5);
        expect(r.stageH, `${w}×${h} ${lang}`).toBeGreaterThanOrEqual(220); // the aeroplane stays over 200 px across
        expect(errors).toEqual([]);
        await page.context().close();
      }
    }
  });
});
