// issue 15: embed mode in a cross-origin iframe, the postMessage API, the share dialog's QR code, the printed handout.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import jsQR from 'jsqr';
import jpeg from 'jpeg-js';
import type { Frame, Page } from 'playwright-core';
import { circleConstruction } from '../../src/math';
import { decodeHash } from '../../src/state/schema';
import { EXERCISES } from '../../src/lesson/exercises';
import { LESSONS } from '../../src/lesson/lesson';
import { COLOR_TOKENS, PALETTE } from '../../src/methods/palette';
import { chromiumAvailable, openPage, serve, SHOTS } from './harness';
import { browserSuite } from './suite';

const RAD = Math.PI / 180;
const run = chromiumAvailable();
const suite = browserSuite(run);

/** pdftoppm (Debian's poppler-utils) turns the printed PDF into images; in CI its absence is a failure. */
function popplerAvailable(): boolean {
  try { execFileSync('pdftoppm', ['-v'], { stdio: 'ignore' }); return true; } catch { /* missing */ }
  const msg = 'pdftoppm not found: install it with apt-get install -y poppler-utils (.ci/run does).';
  if (process.env.CI) throw new Error(`${msg} The print test must not be skipped in CI.`);
  console.warn(`\n*** SKIPPING THE PRINT TEST: ${msg} ***\n`);
  return false;
}

let parent: Awaited<ReturnType<typeof serve>> | null = null;
beforeAll(async () => { if (run) parent = await serve('docs'); });
afterAll(() => { parent?.server.close(); });

type Msg = { type: string; state?: Record<string, unknown>; changed?: string[]; errors?: Array<{ key: string; reason: string }>; message?: string; id?: unknown };

/** The example course page (another port, so another origin) with the explainer embedded at src. */
async function parentPage(src: string, w: number, h: number): Promise<{ page: Page; frame: Frame; errors: string[] }> {
  const context = await suite.browser.newContext({ viewport: { width: Math.max(w + 80, 800), height: h + 400 } });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  await page.goto(`${parent!.url}embed-example.html?src=${encodeURIComponent(src)}&w=${w}&h=${h}`);
  await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:ready'));
  const frame = page.frames().find((f) => f.url().startsWith(suite.base))!;
  await frame.waitForSelector('#app[data-ready="true"]');
  return { page, frame, errors };
}

const received = (page: Page) => page.evaluate(() => (window as unknown as { received: Msg[] }).received);
const send = (page: Page, m: unknown) => page.evaluate((x) => (window as unknown as { send(m: unknown): void }).send(x), m);

/** What of the embed would need scrolling, is outside the frame, or is too small to be the figure. */
async function fitReport(frame: Frame, figure: string) {
  return frame.evaluate((fig) => {
    const d = document.documentElement;
    const W = d.clientWidth;
    const H = d.clientHeight;
    const out: string[] = [];
    if (d.scrollWidth > W || d.scrollHeight > H) out.push(`scroll area ${d.scrollWidth}×${d.scrollHeight} in ${W}×${H}`);
    if (window.innerWidth !== W || window.innerHeight !== H) out.push('scrollbars take room');
    for (const e of document.querySelectorAll<HTMLElement>('.embed *')) {
      // inside a figure the figure's own box is checked; a point's invisible hit area may reach past the edge
      if (e.closest('svg, .gl-overlay') || e.classList.contains('handle')) continue;
      const r = e.getBoundingClientRect();
      if (r.width === 0 || r.height === 0 || getComputedStyle(e).visibility === 'hidden') continue;
      if (r.left < -0.5 || r.top < -0.5 || r.right > W + 0.5 || r.bottom > H + 0.5) out.push(`${e.tagName}.${e.className} at ${r.left},${r.top},${r.right},${r.bottom}`);
    }
    const sel = { circle: '.circle-svg', delta: '#delta-plot .plot-svg', error: '#error-plot .plot-svg', sphere: 'canvas.gl-canvas', rotation: 'canvas.gl-canvas', lab: '.lab' }[fig]!;
    const f = document.querySelector(sel);
    const r = f?.getBoundingClientRect();
    const share = r ? (Math.min(r.width, W) * Math.min(r.height, H)) / (W * H) : 0;
    const chrome = ['.top', '.view-tabs', '.lesson-host', '.col-panel'].filter((s) => document.querySelector(s));
    return { out, share, chrome };
  }, figure);
}

describe.runIf(run)('embed mode, in an iframe on another origin', () => {
  for (const [w, h] of [[480, 360], [320, 240]] as const) {
    it(`shows each figure alone, filling a ${w}×${h} frame without scrollbars`, async () => {
      const { page, frame, errors } = await parentPage(`${suite.base}#embed=circle`, w, h);
      expect(new URL(frame.url()).origin).not.toBe(new URL(page.url()).origin);
      for (const fig of ['circle', 'delta', 'error', 'sphere', 'rotation', 'lab']) {
        for (const lang of ['en', 'uk']) {
          await page.evaluate((src) => {
            (window as unknown as { received: Msg[] }).received.length = 0;
            (document.getElementById('explainer') as HTMLIFrameElement).src = src;
          }, `${suite.base}?${fig}-${lang}#embed=${fig}&lang=${lang}&a=10&b=100&t=0.3`); // a new query: a new document
          await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:ready'));
          const f = page.frames().find((x) => x.url().includes(`embed=${fig}&lang=${lang}`))!;
          await f.waitForSelector('#app[data-ready="true"]');
          if (fig === 'sphere' || fig === 'rotation') await f.waitForSelector(`.figure-host[data-loaded="${fig}"]`);
          if (fig === 'lab') await f.waitForSelector('.embed[data-loaded="lab"]');
          await page.waitForTimeout(150);
          const r = await fitReport(f, fig);
          expect(r.out, `${fig} ${lang} ${w}×${h}`).toEqual([]);
          expect(r.chrome, `${fig}: no header, tabs, panel or lesson`).toEqual([]);
          expect(r.share, `${fig} ${lang}: the figure's share of the frame`).toBeGreaterThan(fig === 'lab' ? 0.3 : 0.4);
          // the other link keys apply: Ω = 90° from a = 10, b = 100 (the circle's pair; the presets show it)
          if (fig !== 'rotation' && fig !== 'lab' && fig !== 'sphere') expect(await f.getAttribute('[data-preset="90"]', 'aria-pressed')).toBe('true');
          expect(await f.getAttribute('html', 'lang')).toBe(lang);
          if (lang === 'en') await page.locator('#explainer').screenshot({ path: `${SHOTS}/embed-${fig}-${w}x${h}.png` });
        }
      }
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }

  it('sets and reads the state through postMessage, reports every change, and refuses b: "NaN"', async () => {
    const { page, frame, errors } = await parentPage(`${suite.base}#embed=circle`, 480, 360);
    const ready = (await received(page)).find((m) => m.type === 'slerp-explainer:ready')!;
    expect(ready.state).toMatchObject({ a: 0, b: 120, t: 0.25, embed: 'circle' });

    await send(page, { type: 'slerp-explainer:set', state: { a: 0, b: 60, t: 0.5 } });
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:change' && m.state!.b === 60));
    const change = (await received(page)).find((m) => m.type === 'slerp-explainer:change')!;
    expect(change.changed!.sort()).toEqual(['b', 't']);
    expect(change.state).toMatchObject({ a: 0, b: 60, t: 0.5 });
    // the figure follows: M drawn at slerp(A, B, ½) within 0.5 px
    await page.waitForTimeout(100);
    const m = await frame.evaluate(() => {
      const c = document.querySelector('.unit-circle')!.getBoundingClientRect();
      const p = document.querySelector('[data-point="M"]')!.getBoundingClientRect();
      return { cx: c.x + c.width / 2, cy: c.y + c.height / 2, r: c.width / 2, x: p.x + p.width / 2, y: p.y + p.height / 2 };
    });
    const want = circleConstruction(0, 60 * RAD, 0.5).M;
    expect(Math.hypot(m.x - (m.cx + m.r * want[0]), m.y - (m.cy - m.r * want[1]))).toBeLessThan(0.5);

    await send(page, { type: 'slerp-explainer:get', id: 'q1' });
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:state'));
    const state = (await received(page)).find((m) => m.type === 'slerp-explainer:state')!;
    expect(state.id).toBe('q1');
    expect(state.state).toMatchObject({ a: 0, b: 60, t: 0.5, tol: 2, lang: 'en', embed: 'circle', view: 'circle' });

    await send(page, { type: 'slerp-explainer:set', state: { t: 0.9, b: 'NaN' } });
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:error'));
    const error = (await received(page)).find((m) => m.type === 'slerp-explainer:error')!;
    expect(error.errors).toEqual([expect.objectContaining({ key: 'b', value: 'NaN', reason: 'notNumber' })]);
    expect(error.message).toContain('b = NaN is not a number');
    await send(page, { type: 'slerp-explainer:get', id: 'q2' });
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.id === 'q2'));
    const after = (await received(page)).find((m) => m.id === 'q2')!;
    expect(after.state).toMatchObject({ b: 60, t: 0.5 }); // nothing of the refused message was applied

    // the frame's keys: → steps t by 0.05, K plays (and every change is reported to the parent)
    await frame.locator('.embed-figure').click({ position: { x: 5, y: 5 } });
    await frame.locator('body').press('ArrowRight');
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:change' && m.state!.t === 0.55));
    await frame.locator('body').press('k');
    await page.waitForFunction(() => (window as unknown as { received: Msg[] }).received.some((m) => m.type === 'slerp-explainer:change' && m.state!.playing === true));
    await send(page, { type: 'slerp-explainer:set', state: { playing: false, t: 0.5 } });
    // the link follows the state too (the embed writes its hash like the app)
    await page.waitForTimeout(400);
    expect(new URL(frame.url()).hash).toContain('b=60');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('answers only the embedding window: a sibling frame that writes to it gets nothing, and nothing changes', async () => {
    const { page } = await parentPage(`${suite.base}#embed=circle`, 480, 360);
    // a second frame on the parent's origin (about:blank inherits it) posts to the explainer and listens
    const answers = await page.evaluate(async () => {
      const sib = document.createElement('iframe');
      document.body.append(sib);
      const w = sib.contentWindow!;
      const got: unknown[] = [];
      w.addEventListener('message', (e) => got.push(e.data));
      const explainer = (document.getElementById('explainer') as HTMLIFrameElement).contentWindow!;
      explainer.postMessage({ type: 'slerp-explainer:get' }, '*');
      // post as the sibling: run postMessage inside the sibling's realm so event.source is the sibling
      (w as unknown as { eval(s: string): unknown }).eval("parent.frames[0].postMessage({ type: 'slerp-explainer:set', state: { b: 33 } }, '*'); parent.frames[0].postMessage({ type: 'slerp-explainer:get' }, '*');");
      await new Promise((r) => setTimeout(r, 500));
      return got;
    });
    expect(answers).toEqual([]);
    const last = (await received(page)).filter((m) => m.type === 'slerp-explainer:state');
    expect(last.at(-1)!.state!.b).toBe(120); // the parent's own get is answered, and b was not set to 33
    await page.context().close();
  });

  it('works in the single offline file as well (the API answers a file:// frame with "*")', async () => {
    const file = `file://${join(process.cwd(), 'dist-single', 'index.html')}`;
    const context = await suite.browser.newContext({ viewport: { width: 480, height: 360 } });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(`${file}#embed=delta&b=60`);
    await page.waitForSelector('#app[data-ready="true"]');
    const r = await fitReport(page.mainFrame(), 'delta');
    expect(r.out).toEqual([]);
    expect(r.share).toBeGreaterThan(0.4);
    expect(await page.locator('[data-preset="60"]').getAttribute('aria-pressed')).toBe('true');
    expect(errors).toEqual([]);
    await context.close();
  });
});

/** Decode a QR code from a screenshot (JPEG at full quality, read back with jpeg-js) with jsQR. */
function decodeQr(shot: Buffer): string | null {
  const img = jpeg.decode(shot, { useTArray: true });
  return jsQR(new Uint8ClampedArray(img.data.buffer, img.data.byteOffset, img.data.length), img.width, img.height)?.data ?? null;
}

describe.runIf(run)('the share dialog', () => {
  it('gives the exact link, the iframe snippet and a QR code that decodes to the link', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=20&b=110&t=0.35&tol=0.5&lang=uk`);
    const qrRequests = () => page.evaluate(() => performance.getEntriesByType('resource').filter((e) => /\/qr-[^/]*\.js$/.test(e.name)).length);
    expect(await qrRequests()).toBe(0); // the encoder is not loaded before the dialog opens
    await page.click('[data-action="share"]');
    await page.waitForSelector('[data-qr] svg');
    expect(await qrRequests()).toBe(1);
    const link = await page.inputValue('[data-share-link]');
    expect(link.startsWith(suite.base)).toBe(true);
    const { patch, rejected } = decodeHash(new URL(link).hash);
    expect(rejected).toEqual([]);
    expect(patch).toMatchObject({ a: 20, b: 110, t: 0.35, tol: 0.5, lang: 'uk' });
    const shot = await page.locator('.qr-slot').screenshot({ type: 'jpeg', quality: 100 });
    expect(decodeQr(shot)).toBe(link);
    const snippet = await page.inputValue('[data-share-snippet]');
    expect(snippet).toMatch(/^<iframe src="[^"]+#[^"]*embed=circle[^"]*" width="480" height="360"/);
    const src = snippet.match(/src="([^"]+)"/)![1]!.replace(/&amp;/g, '&');
    expect(src).toContain('a=20&b=110&t=0.35&tol=0.5');
    // choosing another figure changes the snippet, and the state follows live while the dialog is open
    await page.selectOption('[data-share-figure]', 'error');
    expect(await page.inputValue('[data-share-snippet]')).toContain('embed=error');
    await page.evaluate(() => (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set({ b: 80 }));
    await page.waitForFunction(() => (document.querySelector('[data-share-link]') as HTMLInputElement).value.includes('b=80'));
    await page.waitForFunction(() => document.querySelector<HTMLElement>('[data-qr]')!.dataset.qr!.includes('b=80'));
    const moved = await page.inputValue('[data-share-link]');
    expect(decodeQr(await page.locator('.qr-slot').screenshot({ type: 'jpeg', quality: 100 }))).toBe(moved);
    expect(await page.inputValue('[data-share-snippet]')).toContain('embed=error');
    await page.screenshot({ path: `${SHOTS}/share-dialog-uk.png` });
    await page.keyboard.press('Escape');
    expect(await page.locator('.share-dialog').evaluate((d) => (d as HTMLDialogElement).open)).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('in presentation mode the QR code fills most of a 1920×1080 screen, and still decodes', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=60&t=0.5`, { width: 1920, height: 1080 });
    await page.click('[data-action="present"]');
    await page.click('[data-action="share"]');
    await page.waitForSelector('[data-qr] svg');
    const box = (await page.locator('.qr-svg').boundingBox())!;
    const modules = Number(await page.getAttribute('.qr-svg', 'data-qr-modules')) + 8;
    expect(box.height).toBeGreaterThan(0.6 * 1080);
    expect(box.y + box.height).toBeLessThanOrEqual(1080);
    // each module at least 12 px: on a 2.5 m wide projection, about 16 mm, readable from 10 m
    expect(box.width / modules).toBeGreaterThan(12);
    const link = await page.inputValue('[data-share-link]');
    expect(decodeHash(new URL(link).hash).patch).toMatchObject({ a: 0, b: 60, t: 0.5 });
    expect(decodeQr(await page.locator('.qr-slot').screenshot({ type: 'jpeg', quality: 100 }))).toBe(link);
    await page.screenshot({ path: `${SHOTS}/share-presenting.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

/** Colours of the printed palette (src/methods/palette.ts's print scheme), as the PDF renders them. */
const rgb = (hex: string) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));
const INK = { slerp: rgb(PALETTE.slerp.print), nlerp: rgb(PALETTE.nlerp.print) } as const;

interface PageImage { w: number; h: number; px: Buffer }
/** Read a binary PPM (pdftoppm's default) into RGB. */
function readPpm(file: string): PageImage {
  const buf = readFileSync(file);
  const head = buf.subarray(0, 64).toString('latin1').split(/\s+/);
  const w = Number(head[1]);
  const h = Number(head[2]);
  const headerLen = buf.length - w * h * 3;
  return { w, h, px: buf.subarray(headerLen) };
}
/** Pixels near colour c in the rectangle (fractions of the page). */
function count(img: PageImage, c: readonly number[], x0 = 0, y0 = 0, x1 = 1, y1 = 1, tol = 40): number {
  let n = 0;
  for (let y = Math.floor(y0 * img.h); y < Math.floor(y1 * img.h); y++) {
    for (let x = Math.floor(x0 * img.w); x < Math.floor(x1 * img.w); x++) {
      const i = (y * img.w + x) * 3;
      if (Math.abs(img.px[i]! - c[0]!) + Math.abs(img.px[i + 1]! - c[1]!) + Math.abs(img.px[i + 2]! - c[2]!) < tol) n++;
    }
  }
  return n;
}
/** Share of dark pixels (a dark background would make it large). */
function darkShare(img: PageImage): number {
  let n = 0;
  for (let i = 0; i < img.px.length; i += 3) if (img.px[i]! + img.px[i + 1]! + img.px[i + 2]! < 150) n++;
  return n / (img.w * img.h);
}
/** Non-white pixels within `mm` of the page's edge (the print margin must stay empty: nothing is cut). */
function edgeInk(img: PageImage, mmW: number, mm: number): number {
  const m = Math.round((mm / mmW) * img.w);
  let n = 0;
  for (let y = 0; y < img.h; y++) {
    for (let x = 0; x < img.w; x++) {
      if (x >= m && x < img.w - m && y >= m && y < img.h - m) continue;
      const i = (y * img.w + x) * 3;
      if (img.px[i]! + img.px[i + 1]! + img.px[i + 2]! < 720) n++;
    }
  }
  return n;
}

describe.runIf(run && popplerAvailable())('the printed handout', () => {
  const dir = mkdtempSync(join(tmpdir(), 'handout-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));

  for (const lang of ['en', 'uk'] as const) {
    for (const format of ['A4', 'Letter'] as const) {
      it(`prints on ${format} in ${lang}: one or two pages with the figure, both plots and nothing cut at the edge`, async () => {
        const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25&lang=${lang}`);
        await page.waitForSelector('#app[data-lesson="ready"]');
        const pdf = await page.pdf({ format, printBackground: true, preferCSSPageSize: false });
        const file = join(dir, `handout-${lang}-${format}.pdf`);
        writeFileSync(file, pdf);
        const pages = Number(/Pages:\s+(\d+)/.exec(execFileSync('pdfinfo', [file]).toString())![1]);
        expect(pages).toBeGreaterThanOrEqual(1);
        expect(pages).toBeLessThanOrEqual(2);
        execFileSync('pdftoppm', ['-r', '100', file, join(dir, `p-${lang}-${format}`)]);
        const images = readdirSync(dir).filter((f) => f.startsWith(`p-${lang}-${format}`)).sort().map((f) => readPpm(join(dir, f)));
        expect(images).toHaveLength(pages);
        const first = images[0]!;
        const [pw, ph] = format === 'A4' ? [210, 297] : [215.9, 279.4];
        /** Ink of colour c in a rectangle given in millimetres from the page's top left corner. */
        const ink = (c: readonly number[], x0: number, y0: number, x1: number, y1: number) => count(first, c, x0 / pw, y0 / ph, x1 / pw, y1 / ph);
        // the figure (top left, below the heading: the slerp arc and ticks, nlerp's F and ray), the readouts beside it
        // (text only), and below them δ(t) (left) and ε(Ω) (right) with their nlerp curves
        const figure = { slerp: ink(INK.slerp, 13, 35, 110, 140), nlerp: ink(INK.nlerp, 13, 35, 110, 140) };
        const readouts = ink(INK.slerp, 112, 35, 200, 140);
        const plots = { delta: ink(INK.nlerp, 13, 145, 106, 240), error: ink(INK.nlerp, 108, 145, 203, 240) };
        expect(figure.slerp, 'slerp ink in the figure').toBeGreaterThan(150);
        expect(figure.nlerp, 'nlerp ink in the figure').toBeGreaterThan(60);
        expect(readouts, 'the readouts are text, not a figure').toBeLessThan(figure.slerp / 4);
        expect(plots.delta, 'δ(t) curve').toBeGreaterThan(250);
        expect(plots.error, 'ε(Ω) curve').toBeGreaterThan(250);
        for (const img of images) {
          expect(darkShare(img), 'no dark background').toBeLessThan(0.04);
          expect(edgeInk(img, pw, 8), 'nothing in the page margin').toBe(0);
        }
        // the exercises, on the last page: every one, with its question but not its hints, solutions or buttons
        const text = execFileSync('pdftotext', ['-f', String(pages), '-l', String(pages), file, '-']).toString().replace(/\s+/g, ' ');
        const T = LESSONS[lang].exercises;
        expect(text).toContain(T.title);
        EXERCISES.forEach((ex, i) => expect(text, `exercise ${i + 1}`).toContain(`${i + 1}. ${T.items[ex.id].title.slice(0, 12)}`));
        for (const hidden of [T.hint, T.solution, T.check, T.link, T.clear]) expect(text).not.toContain(hidden);
        console.log(`handout ${lang} ${format}: ${pages} page(s), figure ink ${JSON.stringify(figure)}, readouts ${readouts}, plots ${JSON.stringify(plots)}`);
        expect(errors).toEqual([]);
        await page.context().close();
      });
    }
  }

  it('paper takes the palette’s print colours from any screen scheme: light, dark, either projector palette', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base, { colorScheme: 'dark' });
    const tokens = () => page.evaluate((ks) => Object.fromEntries(ks.map((k) => [k, getComputedStyle(document.documentElement).getPropertyValue(`--c-${k}`).trim()])), COLOR_TOKENS);
    const want = Object.fromEntries(COLOR_TOKENS.map((k) => [k, PALETTE[k].print]));
    expect(await tokens()).toEqual(Object.fromEntries(COLOR_TOKENS.map((k) => [k, PALETTE[k].dark]))); // the screen, dark
    await page.emulateMedia({ media: 'print' });
    for (const classes of [[], ['presenting'], ['presenting', 'projector-dark']]) {
      await page.evaluate((c) => { document.documentElement.classList.remove('presenting', 'projector-dark'); document.documentElement.classList.add(...c); }, classes);
      expect(await tokens(), classes.join(' ') || 'dark system scheme').toEqual(want);
      expect(await page.evaluate(() => getComputedStyle(document.body).backgroundColor), classes.join(' ')).toBe('rgb(255, 255, 255)');
    }
    await page.emulateMedia({ media: 'screen', colorScheme: 'light' });
    await page.evaluate(() => document.documentElement.classList.remove('presenting', 'projector-dark'));
    expect(await tokens()).toEqual(Object.fromEntries(COLOR_TOKENS.map((k) => [k, PALETTE[k].light])));
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('prints the stage whole at any page width: the desktop columns’ containment is for the screen only', async () => {
    for (const width of [794, 1123, 1400]) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120`, { width, height: 900 });
      await page.emulateMedia({ media: 'print' });
      const got = await page.evaluate(() => {
        const r = (q: string) => document.querySelector(q)!.getBoundingClientRect();
        return { stage: r('#stage').height, circle: r('.circle-svg').height, delta: r('#delta-plot svg').height, readouts: r('.col-panel').height };
      });
      // before, from 1100 px on, the stage printed 27 px tall with the figures spilling out of it
      expect(got.stage, `${width} px`).toBeGreaterThan(got.circle);
      expect(got.circle, `${width} px`).toBeGreaterThan(300);
      expect(got.delta, `${width} px`).toBeGreaterThan(150);
      expect(got.readouts, `${width} px`).toBeGreaterThan(100);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('prints the sphere view from a still of its WebGL canvas', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.25`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.waitForTimeout(500);
    const file = join(dir, 'sphere.pdf');
    writeFileSync(file, await page.pdf({ format: 'A4', printBackground: true }));
    execFileSync('pdftoppm', ['-r', '80', '-f', '1', '-l', '1', file, join(dir, 'sphere')]);
    const img = readPpm(join(dir, readdirSync(dir).find((f) => f.startsWith('sphere-'))!));
    expect(count(img, INK.slerp, 0, 0.05, 0.6, 0.55, 90), 'the sphere’s slerp arc').toBeGreaterThan(30);
    expect(existsSync(file)).toBe(true);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
