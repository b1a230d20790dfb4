/**
 * Issue 14 in the real browser: axe in every view, presentation mode and forced colours, both languages; a
 * keyboard-only Tab walk checked on the accessibility tree; the live sentence and the Describe text; the
 * audio trace rendered through an OfflineAudioContext and its pitch measured in the samples; voicing;
 * 200 % zoom; the sphere's points as sliders.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { circleConstruction, delta, maxError, maxErrorAt } from '../../src/math';
import { describeScene, liveFacts, liveSentence, lonLat } from '../../src/a11y/describe';
import { derive } from '../../src/state/derive';
import { DEFAULTS, decodeHash, type State } from '../../src/state/schema';
import { chromiumAvailable, openPage, SHOTS } from './harness';
import { browserSuite } from './suite';

const RAD = Math.PI / 180;
const DEG = 180 / Math.PI;
const run = chromiumAvailable();
const suite = browserSuite(run);
const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

async function axe(page: Page): Promise<string[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ content: AXE });
  return page.evaluate(async () => {
    const r = await (window as unknown as { axe: { run(o: unknown): Promise<{ violations: Array<{ id: string; nodes: Array<{ target: string[] }>; help: string }> }> } })
      .axe.run({ runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } });
    return r.violations.map((v) => `${v.id}: ${v.help} (${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join(' | ')})`);
  });
}

/** The state a link opens (as the app decodes it), for computing the expected text in Node. */
const stateOf = (hash: string, lang: State['lang'] = 'en'): State => ({ ...DEFAULTS, lang, ...decodeHash(hash).patch });
const live = (page: Page) => page.locator('[data-announce]').textContent();

describe.runIf(run)('axe-core (WCAG 2.1 A and AA): every view, presentation, forced colours, both languages', () => {
  for (const lang of ['en', 'uk'] as const) {
    for (const view of ['circle', 'sphere', 'rotation'] as const) {
      it(`${lang}, ${view}: plain, forced colours, presentation, presentation with forced colours`, async () => {
        const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}&view=${view}`, { bypassCSP: true });
        await page.waitForSelector(`.figure-host[data-loaded="${view}"]`);
        await page.waitForSelector('#app[data-lesson="ready"]');
        await page.keyboard.press('d'); // the Describe text is part of the page a reader sees
        await page.waitForSelector('[data-describe]:not([hidden])');
        expect(await axe(page), 'plain').toEqual([]);
        await page.emulateMedia({ forcedColors: 'active' });
        expect(await axe(page), 'forced colours').toEqual([]);
        await page.emulateMedia({ forcedColors: 'none' });
        await page.click('[data-action="present"]');
        await page.waitForFunction(() => document.documentElement.classList.contains('presenting'));
        expect(await axe(page), 'presentation').toEqual([]);
        await page.emulateMedia({ forcedColors: 'active' });
        expect(await axe(page), 'presentation, forced colours').toEqual([]);
        if (view === 'circle') await page.screenshot({ path: `${SHOTS}/a11y-forced-present-${lang}.png` });
        expect(errors).toEqual([]);
        await page.context().close();
      });
    }
  }
});

describe.runIf(run)('the figure described in words', () => {
  it('says "behind" at #t=0.25 and "ahead" at #t=0.75, with ∠FOM from src/math, in English and Ukrainian', async () => {
    for (const lang of ['en', 'uk'] as const) {
      for (const [t, word] of [[0.25, lang === 'en' ? 'behind' : 'відстає від'], [0.75, lang === 'en' ? 'ahead of' : 'випереджає']] as const) {
        const hash = `#t=${t}&lang=${lang}`;
        const { page, errors } = await openPage(suite.browser, `${suite.base}${hash}`);
        const text = await live(page);
        const gap = (circleConstruction(0, 120 * RAD, t).gap * DEG).toFixed(1);
        const g = lang === 'uk' ? gap.replace('.', ',') : gap;
        expect(text).toContain(word);
        expect(text).toContain(lang === 'en' ? `is ${g}° ${word} the slerp point M` : `M на ${g}°`);
        const s = stateOf(hash, lang);
        expect(text).toBe(liveSentence(lang, liveFacts(derive(s))));
        expect(errors).toEqual([]);
        await page.context().close();
      }
    }
  });

  it('announces the new state once the reader stops moving t (debounced), and nothing while playing', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0.25`);
    await page.focus('#t-slider');
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight'); // 0.255 … slider steps of 0.001
    await page.waitForTimeout(900);
    const announced = await page.evaluate(() => (window as unknown as { __app: { a11y: { announced: string[] } } }).__app.a11y.announced);
    expect(announced).toHaveLength(1); // five key presses, one sentence
    const t = Number(await page.locator('#t-slider').inputValue());
    const s = { ...stateOf('#t=0.25'), t };
    expect(announced[0]).toBe(liveSentence('en', liveFacts(derive(s))));
    expect(await live(page)).toBe(announced[0]);
    await page.click('[data-action="play"]');
    await page.waitForTimeout(700);
    const during = await page.evaluate(() => (window as unknown as { __app: { a11y: { announced: string[] } } }).__app.a11y.announced.length);
    expect(during).toBe(1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('Describe (button or D) reads the whole scene, the same text the pure function gives', async () => {
    for (const [hash, lang] of [['#a=10&b=130&t=0.3&corrected=1', 'en'], ['#view=sphere&t=0.6&lang=uk', 'uk'], ['#view=rotation&long=1', 'en']] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}${hash}`);
      await page.waitForSelector('.figure-host[data-loaded]');
      await page.click('[data-action="describe"]');
      await page.waitForSelector('[data-describe]:not([hidden])');
      await page.waitForFunction(() => (document.querySelector('[data-describe]')!.textContent ?? '').length > 100);
      const s = stateOf(hash, lang);
      expect(await page.locator('[data-describe]').textContent()).toBe(describeScene(lang, derive(s)));
      expect(await page.getAttribute('[data-describe]', 'aria-live')).toBe('polite');
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });
});

/**
 * Render a trace twice through an OfflineAudioContext, without and with its event sounds, and measure per
 * 40 ms window: the tone's frequency from the zero crossings of the mono mix (L + R), the loudness of each
 * channel, and the event sounds alone (the difference of the two renders, which share the same tone) with
 * their own zero-crossing frequency.
 */
async function renderTrace(page: Page, kind: 'delta' | 'error') {
  return page.evaluate(async (kind) => {
    const rate = 44100;
    const start = 0.05;
    const app = (window as unknown as { __app: { a11y: { trace(k: string, c: BaseAudioContext, o: unknown): { plan: { duration: number } } | null } } }).__app;
    const render = async (events: boolean) => {
      const ctx = new OfflineAudioContext(2, Math.ceil(rate * 3.3), rate);
      const r = app.a11y.trace(kind, ctx, { start, events });
      if (!r) return null;
      const buf = await ctx.startRendering();
      return { duration: r.plan.duration, L: buf.getChannelData(0), R: buf.getChannelData(1) };
    };
    const clean = await render(false);
    const full = await render(true);
    if (!clean || !full) return null;
    const { L, R } = clean;
    const win = Math.round(rate * 0.04);
    /** Frequency from zero crossings, over the span from the first crossing to the last (a burst may be short). */
    const zc = (f: (i: number) => number, i0: number) => {
      let n = 0;
      let first = -1;
      let last = -1;
      for (let i = i0; i < i0 + win; i++) {
        const a = f(i - 1);
        const b = f(i);
        if ((a < 0 && b >= 0) || (a >= 0 && b < 0)) { n++; if (first < 0) first = i; last = i; }
      }
      return n > 2 ? (n - 1) / 2 / ((last - first) / rate) : 0;
    };
    const mono = (i: number) => L[i]! + R[i]!;
    const ev = (i: number) => full.L[i]! + full.R[i]! - mono(i);
    const out: Array<{ t: number; f: number; l: number; r: number; ev: number; evf: number }> = [];
    for (let i0 = Math.round(start * rate) + win; i0 + win <= Math.round((start + clean.duration) * rate) - win; i0 += win) {
      let el = 0; let er = 0; let ee = 0;
      for (let i = i0; i < i0 + win; i++) { el += L[i]! ** 2; er += R[i]! ** 2; ee += ev(i) ** 2; }
      out.push({ t: (i0 + win / 2) / rate - start, f: zc(mono, i0), l: Math.sqrt(el / win), r: Math.sqrt(er / win), ev: Math.sqrt(ee / win), evf: zc(ev, i0) });
    }
    return { duration: clean.duration, windows: out };
  }, kind);
}

/** Spearman's rank correlation. */
function spearman(x: number[], y: number[]): number {
  const rank = (v: number[]) => { const o = v.map((val, i) => [val, i] as const).sort((a, b) => a[0] - b[0]); const r = new Array<number>(v.length); o.forEach(([, i], k) => { r[i] = k; }); return r; };
  const rx = rank(x);
  const ry = rank(y);
  const n = x.length;
  const mean = (n - 1) / 2;
  let sxy = 0; let sxx = 0; let syy = 0;
  for (let i = 0; i < n; i++) { sxy += (rx[i]! - mean) * (ry[i]! - mean); sxx += (rx[i]! - mean) ** 2; syy += (ry[i]! - mean) ** 2; }
  return sxy / Math.sqrt(sxx * syy);
}

describe.runIf(run)('curves you can hear (Web Audio, OfflineAudioContext)', () => {
  it('the δ(t) trace: measured pitch rises and falls with δ(t), pans left to right, ticks at t = ½, chimes at t*', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#b=120&t=0.25`);
    const clean = (await renderTrace(page, 'delta'))!;
    const w = 120 * RAD;
    const ts = clean.windows.map((x) => x.t / clean.duration);
    const fs = clean.windows.map((x) => x.f);
    expect(spearman(fs, ts.map((t) => delta(t, w)))).toBeGreaterThan(0.99);
    const iMax = fs.indexOf(Math.max(...fs));
    const iMin = fs.indexOf(Math.min(...fs));
    expect(Math.abs(ts[iMax]! - maxErrorAt(w))).toBeLessThan(0.03);
    expect(Math.abs(ts[iMin]! - (1 - maxErrorAt(w)))).toBeLessThan(0.03);
    // rises to t*, falls to 1 − t*, rises again (every step, within the ±25 Hz a 40 ms window can resolve)
    for (let i = 1; i < fs.length; i++) {
      const up = ts[i]! < maxErrorAt(w) - 0.02 || ts[i - 1]! > 1 - maxErrorAt(w) + 0.02;
      const down = ts[i - 1]! > maxErrorAt(w) + 0.02 && ts[i]! < 1 - maxErrorAt(w) - 0.02;
      if (up) expect(fs[i]! - fs[i - 1]!, `t=${ts[i]}`).toBeGreaterThan(-26);
      if (down) expect(fs[i]! - fs[i - 1]!, `t=${ts[i]}`).toBeLessThan(26);
    }
    // the middle of the curve (δ = 0) sits between the extremes: about 440 Hz, two octaves 220…880 Hz overall
    expect(Math.max(...fs)).toBeGreaterThan(780);
    expect(Math.min(...fs)).toBeLessThan(260);
    // left to right: the left channel is louder at the start, the right at the end
    const first = clean.windows[1]!;
    const last = clean.windows[clean.windows.length - 2]!;
    expect(first.l).toBeGreaterThan(3 * first.r);
    expect(last.r).toBeGreaterThan(3 * last.l);
    // the event sounds alone: a burst where the curve crosses zero, at its maximum, its minimum and at the
    // current t, silence elsewhere; the zero-crossing tick is higher than the chimes, and both are above the tone
    const loudest = Math.max(...clean.windows.map((x) => x.ev));
    const bursts = clean.windows.filter((x) => x.ev > 0.02).map((x) => ({ t: x.t / clean.duration, f: x.evf }));
    expect(loudest).toBeGreaterThan(0.05);
    const firstAt = (x: number) => bursts.find((b) => b.t >= x - 0.02 && b.t <= x + 0.02);
    const tick = firstAt(0.5);
    const chime = firstAt(maxErrorAt(w));
    expect(tick, 'tick at t = 0.5').toBeDefined();
    expect(chime, 'chime at t*').toBeDefined();
    expect(firstAt(1 - maxErrorAt(w)), 'chime at 1 − t*').toBeDefined();
    expect(firstAt(0.25), 'click at the current t').toBeDefined();
    expect(bursts.every((b) => [0.5, 0.25, maxErrorAt(w), 1 - maxErrorAt(w)].some((x) => b.t > x - 0.02 && b.t < x + 0.13))).toBe(true);
    expect(tick!.f).toBeGreaterThan(2000);
    expect(chime!.f).toBeGreaterThan(1200);
    expect(Math.abs(tick!.f - chime!.f)).toBeGreaterThan(300);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the ε(Ω) trace rises all the way (ε grows with Ω), and a real context plays only after a key press', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#b=120`);
    const r = (await renderTrace(page, 'error'))!;
    const fs = r.windows.map((x) => x.f);
    const omegas = r.windows.map((x) => (x.t / r.duration) * 179.4 + 0.5);
    expect(spearman(fs, omegas.map((o) => maxError(o * RAD)))).toBeGreaterThan(0.98);
    await page.context().close();
    expect(errors).toEqual([]);

    // count AudioContexts made by the page: none on load, on play or on scrubbing; one after H
    const ctx = await suite.browser.newContext({ viewport: { width: 1280, height: 720 } });
    await ctx.addInitScript(() => {
      const W = window as unknown as { AudioContext: typeof AudioContext; __made: number };
      W.__made = 0;
      const Real = W.AudioContext;
      W.AudioContext = class extends Real { constructor(o?: AudioContextOptions) { super(o); W.__made++; } };
    });
    const p2 = await ctx.newPage();
    const e2: string[] = [];
    p2.on('pageerror', (e) => e2.push(e.message));
    await p2.goto(`${suite.base}#t=0.2`);
    await p2.waitForSelector('#app[data-ready="true"]');
    await p2.click('[data-action="play"]');
    await p2.waitForTimeout(400);
    await p2.focus('#t-slider');
    await p2.keyboard.press('ArrowRight');
    expect(await p2.evaluate(() => (window as unknown as { __made: number }).__made)).toBe(0);
    await p2.keyboard.press('h');
    expect(await p2.evaluate(() => (window as unknown as { __made: number }).__made)).toBe(1);
    await p2.keyboard.press('Escape');
    expect(e2).toEqual([]);
    await ctx.close();
  });
});

describe.runIf(run)('voicing', () => {
  it('speaks the description in the page language when asked, and is silently absent without speech synthesis', async () => {
    const ctx = await suite.browser.newContext({ viewport: { width: 1280, height: 720 } });
    await ctx.addInitScript(() => {
      const said: Array<{ text: string; lang: string }> = [];
      (window as unknown as { __said: typeof said }).__said = said;
      Object.defineProperty(window, 'speechSynthesis', { configurable: true, value: { cancel() {}, getVoices: () => [], speak(u: { text: string; lang: string }) { said.push({ text: u.text, lang: u.lang }); } } });
    });
    const page = await ctx.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${suite.base}#lang=uk&t=0.75`);
    await page.waitForSelector('#app[data-ready="true"]');
    expect(await page.isVisible('[data-a11y="voice"]')).toBe(true);
    await page.keyboard.press('d');
    expect(await page.evaluate(() => (window as unknown as { __said: unknown[] }).__said)).toEqual([]); // off by default
    await page.check('[data-a11y="voice"]');
    await page.keyboard.press('d');
    const said = await page.evaluate(() => (window as unknown as { __said: Array<{ text: string; lang: string }> }).__said);
    expect(said).toHaveLength(1);
    expect(said[0]!.lang).toBe('uk-UA');
    const s = stateOf('#lang=uk&t=0.75', 'uk');
    expect(said[0]!.text).toBe(describeScene('uk', derive(s)));
    await ctx.close();

    const ctx2 = await suite.browser.newContext();
    await ctx2.addInitScript(() => { Object.defineProperty(window, 'speechSynthesis', { configurable: true, value: undefined }); });
    const p2 = await ctx2.newPage();
    p2.on('pageerror', (e) => errors.push(e.message));
    await p2.goto(suite.base);
    await p2.waitForSelector('#app[data-ready="true"]');
    expect(await p2.evaluate(() => window.speechSynthesis)).toBeUndefined();
    expect(await p2.isVisible('[data-a11y="voice"]')).toBe(false);
    await p2.keyboard.press('d');
    expect(errors).toEqual([]);
    await ctx2.close();
  });
});

interface Stop { tag: string; id: string; action: string; role: string; name: string; x: number; y: number; w: number }

/** Tab through the page from the top; each stop's role and name are read from Chromium's accessibility tree. */
async function tabWalk(page: Page, max = 260): Promise<Stop[]> {
  const cdp = await page.context().newCDPSession(page);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const stops: Stop[] = [];
  let first = '';
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    const key = await page.evaluate(() => {
      const e = document.activeElement as HTMLElement | null;
      if (!e || e === document.body) return '';
      if (!e.dataset.walk) e.dataset.walk = String(Math.random());
      e.dataset.reached = '1';
      return e.dataset.walk;
    });
    if (!key) continue;
    if (key === first) break;
    if (!first) first = key;
    const { result } = await cdp.send('Runtime.evaluate', { expression: 'document.activeElement' });
    const ax = await cdp.send('Accessibility.getPartialAXTree', { objectId: result.objectId!, fetchRelatives: false });
    const node = ax.nodes.find((n) => !n.ignored) ?? ax.nodes[0]!;
    const info = await page.evaluate(() => {
      const e = document.activeElement as HTMLElement;
      const r = e.getBoundingClientRect();
      return { tag: e.tagName.toLowerCase(), id: e.id, action: e.dataset.action ?? e.dataset.view ?? e.dataset.handle ?? e.dataset.handle3d ?? e.dataset.preset ?? '', x: r.x + window.scrollX, y: r.y, w: r.width };
    });
    stops.push({ ...info, role: String(node.role?.value ?? ''), name: String(node.name?.value ?? '') });
  }
  await cdp.detach();
  return stops;
}

/** Every element a keyboard user should reach: visible, enabled, not taken out of the Tab order. */
const tabbables = (page: Page) => page.evaluate(() => [...document.querySelectorAll<HTMLElement>(
  'a[href], button, input, select, textarea, [tabindex], summary',
)].filter((e) => {
  if ((e as HTMLButtonElement).disabled || e.tabIndex < 0 || e.closest('[inert], dialog:not([open])')) return false;
  // a radio group is one Tab stop (its checked button); the arrow keys move within it
  const radio = e as HTMLInputElement;
  if (radio.type === 'radio' && radio.name) {
    const group = [...document.querySelectorAll<HTMLInputElement>(`input[type=radio][name="${radio.name}"]`)];
    if (radio !== (group.find((r) => r.checked) ?? group[0])) return false;
  }
  const r = e.getBoundingClientRect();
  const cs = getComputedStyle(e);
  if (e.classList.contains('skip-link')) return true; // off screen until focused
  return (r.width > 0 || r.height > 0) && cs.visibility !== 'hidden' && !e.closest('[hidden]');
}).map((e) => { if (!e.dataset.walk) e.dataset.walk = String(Math.random()); return e.dataset.walk; }));

describe.runIf(run)('the keyboard alone', () => {
  for (const view of ['circle', 'sphere', 'rotation'] as const) {
    it(`${view}: Tab reaches every control, each with a role and a name on the accessibility tree, in a sensible order`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#view=${view}`);
      await page.waitForSelector(`.figure-host[data-loaded="${view}"]`);
      await page.waitForSelector('#app[data-lesson="ready"]');
      const want = await tabbables(page);
      const stops = await tabWalk(page);
      const reached = new Set(await page.evaluate(() => [...document.querySelectorAll<HTMLElement>('[data-reached]')].map((e) => e.dataset.walk!)));
      const missed = await page.evaluate((keys) => keys.map((k) => document.querySelector(`[data-walk="${k}"]`)!.outerHTML.slice(0, 120)), want.filter((k) => !reached.has(k)));
      expect(missed).toEqual([]);
      expect(stops.length).toBeGreaterThanOrEqual(want.length);
      for (const s of stops) {
        expect(s.name.trim(), `${s.tag}#${s.id}[${s.action}] role ${s.role}`).not.toBe('');
        expect(s.role, `${s.tag}#${s.id}`).not.toMatch(/^(generic|none|)$/);
      }
      // the skip link comes first; the header's tools, then the tabs, then the figure, then the t bar
      expect(stops[0]!.action).toBe('skip');
      const at = (pred: (s: Stop) => boolean) => stops.findIndex(pred);
      const tab = at((s) => s.role === 'tab');
      const fig = at((s) => s.action === 'A' || s.role === 'slider' && s.action !== '');
      const play = at((s) => s.action === 'play');
      expect(at((s) => s.id === 'lang')).toBeLessThan(tab);
      if (view !== 'rotation') expect(tab).toBeLessThan(fig);
      if (view !== 'rotation') expect(fig).toBeLessThan(play);
      expect(at((s) => s.action === 'describe')).toBeGreaterThan(play);
      if (view === 'circle') {
        // Enter on the skip link puts focus on the figure, and the next Tab is point A
        await page.focus('.skip-link');
        await page.keyboard.press('Enter');
        expect(await page.evaluate(() => document.activeElement?.id)).toBe('figure-panel');
        await page.keyboard.press('Tab');
        expect(await page.evaluate(() => (document.activeElement as HTMLElement).dataset.handle)).toBe('A');
        expect(new URL(page.url()).hash).not.toContain('figure-panel'); // the hash stays the state
      }
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }

  it('shortcuts work wherever focus is, except for keys the focused control uses (found in the keyboard-only pass)', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0.25`);
    const announced = () => page.evaluate(() => (window as unknown as { __app: { a11y: { announced: string[] } } }).__app.a11y.announced.length);
    // on the t slider: its arrows move t by its own step only (not also by the global 0.05), letters are shortcuts
    await page.focus('#t-slider');
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(900); // and let the debounced sentence for the new t be said
    expect(Number(await page.locator('#t-slider').inputValue())).toBeCloseTo(0.251, 9);
    await page.keyboard.press('?');
    expect(await page.locator('dialog[open]').count()).toBe(1);
    await page.keyboard.press('Escape');
    await page.focus('#t-slider');
    await page.keyboard.press('d');
    await page.waitForSelector('[data-describe]:not([hidden])');
    // on point A: D describes; in a text field, D is a letter
    await page.focus('[data-handle="A"]');
    const before = await announced();
    await page.keyboard.press('d');
    await page.waitForTimeout(100);
    expect(await announced()).toBe(before + 1);
    const field = page.locator('input[type="text"], input[inputmode="decimal"]').first();
    await field.focus();
    const now = await announced();
    await page.keyboard.press('d');
    await page.waitForTimeout(100);
    expect(await announced()).toBe(now);
    expect(await field.inputValue()).toContain('d');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a circle handle announces its value when a pointer lets it go, not in every frame of the drag; keys change it at once', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120`);
    const h = page.locator('[data-handle="A"]');
    expect(await h.getAttribute('aria-valuenow')).toBe('0.0');
    const c = (await page.locator('.unit-circle').boundingBox())!;
    const [cx, cy, r] = [c.x + c.width / 2, c.y + c.height / 2, c.width / 2];
    const at = (deg: number) => [cx + r * Math.cos(deg * Math.PI / 180), cy - r * Math.sin(deg * Math.PI / 180)] as const;
    await page.mouse.move(...at(0));
    await page.mouse.down();
    for (const deg of [10, 20, 30]) await page.mouse.move(...at(deg), { steps: 2 });
    // the drag has moved A (the store and the drawn point follow), the slider's value waits for the release
    await expect.poll(() => page.evaluate(() => (window as unknown as { __app: { store: { get(): { a: number } } } }).__app.store.get().a)).toBeCloseTo(30, 0);
    await page.waitForTimeout(100);
    expect(await h.getAttribute('aria-valuenow')).toBe('0.0');
    await page.mouse.up();
    const a = await page.evaluate(() => (window as unknown as { __app: { store: { get(): { a: number } } } }).__app.store.get().a);
    await expect.poll(() => h.getAttribute('aria-valuenow')).toBe(a.toFixed(1));
    expect(await h.getAttribute('aria-valuetext')).toBe(`A at ${a.toFixed(1)}°`);
    await h.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => h.getAttribute('aria-valuenow')).toBe(Math.round(a + 1).toFixed(1));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a sphere handle, too, announces its value when the pointer lets the point go; keys change it at once', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.25`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.waitForTimeout(300);
    const h = page.locator('[data-handle3d="A"]');
    const before = await h.getAttribute('aria-valuenow');
    const sa = () => page.evaluate(() => (window as unknown as { __app: { store: { get(): { sa: number[] } } } }).__app.store.get().sa);
    const sa0 = await sa();
    const b = (await h.boundingBox())!;
    const [x0, y0] = [b.x + b.width / 2, b.y + b.height / 2];
    await page.mouse.move(x0, y0);
    await page.mouse.down();
    for (let k = 1; k <= 4; k++) await page.mouse.move(x0 - 12 * k, y0 + 6 * k, { steps: 2 });
    // A has moved on the sphere; its slider's value waits for the release
    await expect.poll(async () => Math.hypot(...(await sa()).map((v, i) => v - sa0[i]!))).toBeGreaterThan(0.05);
    await page.waitForTimeout(100);
    expect(await h.getAttribute('aria-valuenow')).toBe(before);
    await page.mouse.up();
    const now = await sa();
    const lon = lonLat(now).lon;
    await expect.poll(() => h.getAttribute('aria-valuenow')).toBe(String(Math.round(lon * 10) / 10));
    expect(await h.getAttribute('aria-valuetext')).toContain(`longitude ${lon.toFixed(1)}°`);
    await h.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => Number(await h.getAttribute('aria-valuenow'))).toBeCloseTo(lon + 1, 1);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('no keyboard trap: the help dialog keeps focus while open and gives it back on Esc; the focus ring is visible', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    await page.focus('[data-action="help"]');
    await page.keyboard.press('Enter');
    expect(await page.locator('dialog[open]').count()).toBe(1);
    // the sound and description keys are listed with the others
    const keys = await page.locator('dialog[open] dt').allTextContents();
    for (const k of ['H', 'E', 'D', 'T']) expect(keys).toContain(k);
    for (let i = 0; i < 4; i++) {
      await page.keyboard.press('Tab');
      expect(await page.evaluate(() => !!document.activeElement?.closest('dialog[open]') || document.activeElement === document.body)).toBe(true);
    }
    await page.keyboard.press('Escape');
    expect(await page.locator('dialog[open]').count()).toBe(0);
    expect(await page.evaluate(() => (document.activeElement as HTMLElement).dataset.action)).toBe('help');
    // a visible focus ring on buttons and on the circle's handles
    await page.keyboard.press('Tab');
    const ring = await page.evaluate(() => { const cs = getComputedStyle(document.activeElement!); return `${cs.outlineStyle} ${cs.outlineWidth}`; });
    expect(ring).toBe('solid 3px');
    // the circle's handles: a ring drawn inside them (a box shadow), and in forced colours (no shadows there) an outline
    await page.focus('[data-handle="A"]');
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowLeft');
    const handleRing = () => page.evaluate(() => { const cs = getComputedStyle(document.querySelector('[data-handle="A"]')!); return { shadow: cs.boxShadow, outline: `${cs.outlineStyle} ${cs.outlineWidth}` }; });
    expect((await handleRing()).shadow).toMatch(/3px/);
    await page.emulateMedia({ forcedColors: 'active' });
    expect((await handleRing()).outline).toBe('solid 3px');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the sphere’s A and B are sliders over the drawn points, with the angle in degrees in aria-valuetext', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.waitForTimeout(300);
    const b = page.locator('[data-handle3d="B"]');
    expect(await b.getAttribute('role')).toBe('slider');
    const before = await b.getAttribute('aria-valuetext');
    expect(before).toMatch(/^B at longitude [\d.]+°, latitude −?[\d.]+°; [\d.]+° from A$/);
    // placed over B's drawn marker (the label placer moves the label itself off the point): the canvas
    // pixels under the handle's centre are B's dark ink
    const c = await page.evaluate(() => {
      const m = (document.querySelector('[data-handle3d="B"]') as HTMLElement).style.transform.match(/translate\(([-\d.]+)px, ([-\d.]+)px\)/)!;
      const r = document.querySelector('.gl-canvas')!.getBoundingClientRect();
      return { x: r.left + Number(m[1]), y: r.top + Number(m[2]) };
    });
    const png = await page.screenshot({ clip: { x: c.x - 2, y: c.y - 2, width: 5, height: 5 } });
    const dark = await page.evaluate(async (b64) => {
      const img = new Image(); img.src = `data:image/png;base64,${b64}`; await img.decode();
      const cv = document.createElement('canvas'); cv.width = img.width; cv.height = img.height;
      const g = cv.getContext('2d')!; g.drawImage(img, 0, 0);
      const d = g.getImageData(0, 0, cv.width, cv.height).data;
      let n = 0; for (let i = 0; i < d.length; i += 4) if (d[i]! + d[i + 1]! + d[i + 2]! < 200) n++;
      return n / (d.length / 4);
    }, png.toString('base64'));
    expect(dark).toBeGreaterThan(0.5);
    const lon0 = Number(await b.getAttribute('aria-valuenow'));
    await b.focus();
    await page.keyboard.press('ArrowRight');
    await page.waitForTimeout(100);
    expect(Number(await b.getAttribute('aria-valuenow'))).toBeCloseTo(lon0 + 1, 1);
    await page.keyboard.press('Shift+ArrowUp');
    await page.waitForTimeout(400);
    expect(await b.getAttribute('aria-valuetext')).not.toBe(before);
    expect(new URL(page.url()).hash).toContain('sb=');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('display', () => {
  it('forced colours: every point, curve and label of the circle and the plots is drawn in a colour unlike the background', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0.3&corrected=1`);
    await page.emulateMedia({ forcedColors: 'active' });
    await page.waitForTimeout(100);
    const bad = await page.evaluate(() => {
      const bg = getComputedStyle(document.body).backgroundColor;
      const out: string[] = [];
      const els = document.querySelectorAll<SVGElement>('.circle-svg [data-point], .circle-svg .label, .circle-svg .arc, .circle-svg .chord, .circle-svg .ray, .circle-svg .tick, .plot-svg path.curve-current, .plot-svg .curve-stairs, .plot-svg .plot-marker, .plot-svg .axis text, .plot-svg .tol-line');
      for (const e of els) {
        if (e.getAttribute('visibility') === 'hidden' || (e.getAttribute('d') ?? 'x') === '') continue;
        const cs = getComputedStyle(e);
        const paints = [cs.fill, cs.stroke].filter((c) => c !== 'none' && c !== bg && !/rgba\(0, 0, 0, 0\)/.test(c));
        if (paints.length === 0) out.push(`${e.tagName}.${e.getAttribute('class')}[${e.getAttribute('data-point') ?? ''}] fill ${cs.fill} stroke ${cs.stroke} on ${bg}`);
        if (Number(cs.opacity) < 0.5) out.push(`${e.getAttribute('class')} opacity ${cs.opacity}`);
      }
      return { out, n: els.length };
    });
    expect(bad.n).toBeGreaterThan(30);
    expect(bad.out).toEqual([]);
    await page.screenshot({ path: `${SHOTS}/a11y-forced.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('200 % zoom (1280×720 at 2×, and 400 %: 320 px): no horizontal scrolling, every control on screen when focused', async () => {
    for (const [width, height] of [[640, 360], [320, 480]] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=uk`, { width, height });
      await page.waitForSelector('#app[data-lesson="ready"]');
      expect(await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth)).toBeLessThanOrEqual(0);
      const stops = await tabWalk(page);
      const off = stops.filter((s) => s.action !== 'skip' && (s.x < -1 || s.x + Math.min(s.w, 44) > width + 1));
      expect(off.map((s) => `${s.tag}#${s.id}[${s.action}] x=${s.x} w=${s.w}`)).toEqual([]);
      await page.screenshot({ path: `${SHOTS}/a11y-zoom-${width}.png` });
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('reduced motion: no CSS transition or animation runs longer than 0.01 ms', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base, { reducedMotion: 'reduce' });
    const long = await page.evaluate(() => [...document.querySelectorAll('*')].filter((e) => {
      const cs = getComputedStyle(e);
      const ms = (v: string) => Math.max(...v.split(',').map((x) => (x.trim().endsWith('ms') ? parseFloat(x) : parseFloat(x) * 1000)));
      return ms(cs.transitionDuration) > 0.01 || ms(cs.animationDuration) > 0.01;
    }).length);
    expect(long).toBe(0);
    // the teacher's page carries the accessibility section
    await page.waitForSelector('#app[data-lesson="ready"]');
    expect(await page.locator('#lesson-teacher h4').allTextContents()).toContain('Accessibility in the classroom');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
