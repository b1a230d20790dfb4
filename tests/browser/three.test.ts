import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { construction } from '../../src/math';
import { PALETTE } from '../../src/methods/palette';
import { chromiumAvailable, launch, openPage, serve, SHOTS } from './harness';
import { browserSuite } from './suite';

const run = chromiumAvailable();
const suite = browserSuite(run);

const coords = (page: Page) => page.evaluate(() => Object.fromEntries(
  [...document.querySelectorAll<HTMLElement>('[data-point3d]')].map((e) => [e.dataset.point3d!, e.textContent!.replace(/−/g, '-').split(',').map(Number)]),
));

/** Screen position of a 3-D label (it is translated to its point's projection). */
const labelAt = (page: Page, name: string) => page.evaluate((n) => {
  const l = document.querySelector<HTMLElement>(`.gl-label-${n}`)!;
  const m = /translate\(([-\d.]+)px, ([-\d.]+)px\)/.exec(l.style.transform)!;
  const r = l.parentElement!.getBoundingClientRect();
  return [r.left + Number(m[1]), r.top + Number(m[2])] as [number, number];
}, name);

/**
 * Pixels near each named colour: in a screenshot of the canvas (`png`, HTML labels included), or in the WebGL
 * canvas itself (`sel`: rendered now and copied at once, opaque pixels only, so no HTML label counts).
 */
const pixelCounts = (page: Page, from: { png: string } | { sel: string }, targets: Record<string, [number, number, number]>) => page.evaluate(async ({ from, targets }) => {
  let source: HTMLImageElement | HTMLCanvasElement;
  let opaqueOnly = false;
  if ('png' in from) {
    const img = new Image();
    img.src = `data:image/png;base64,${from.png}`;
    await img.decode();
    source = img;
  } else {
    const gl = document.querySelector<HTMLCanvasElement>(from.sel)!;
    gl.dispatchEvent(new CustomEvent('render-now'));
    source = gl;
    opaqueOnly = true;
  }
  const c = document.createElement('canvas');
  c.width = source.width;
  c.height = source.height;
  const g = c.getContext('2d')!;
  g.drawImage(source, 0, 0);
  const d = g.getImageData(0, 0, c.width, c.height).data;
  const out: Record<string, number> = {};
  for (const [k, [r, gg, b]] of Object.entries(targets)) {
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if ((!opaqueOnly || d[i + 3]! > 200) && Math.abs(d[i]! - r) + Math.abs(d[i + 1]! - gg) + Math.abs(d[i + 2]! - b) < 40) n++;
    out[k] = n;
  }
  return out;
}, { from, targets });

async function colours(page: Page, targets: Record<string, [number, number, number]>) {
  return pixelCounts(page, { png: (await page.locator('.gl-canvas').screenshot()).toString('base64') }, targets);
}

const scenePixels = (page: Page, sel: string, targets: Record<string, [number, number, number]>) => pixelCounts(page, { sel }, targets);

const rgb = (hex: string): [number, number, number] => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as [number, number, number];

/** Count every WebGL context the page asks for from now on (the sphere's probe included). */
const countContexts = (page: Page) => page.evaluate(() => {
  const w = window as unknown as { __contexts: number };
  w.__contexts = 0;
  const orig = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    if (/webgl/.test(type)) w.__contexts++;
    return (orig as (...a: unknown[]) => unknown).call(this, type, ...rest);
  } as typeof orig;
  (document.querySelector('.gl-canvas') as unknown as { __mark: boolean }).__mark = true;
});
const contextsSince = (page: Page) => page.evaluate(() => ({
  contexts: (window as unknown as { __contexts: number }).__contexts,
  sameCanvas: (document.querySelector('.gl-canvas') as unknown as { __mark?: boolean } | null)?.__mark === true,
}));

const setState = (page: Page, patch: object) => page.evaluate(async (p) => {
  (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set(p);
  await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
}, patch);

/** The sphere's labels that are shown, with their boxes. */
const shownLabels = (page: Page) => page.evaluate(() => [...document.querySelectorAll<HTMLElement>('.gl-overlay [data-label]')]
  .filter((l) => !l.hidden).map((l) => { const r = l.getBoundingClientRect(); return { name: l.dataset.label!, x: r.x, y: r.y, w: r.width, h: r.height }; }));
const shownRows = (page: Page) => page.evaluate(() => [...document.querySelectorAll<HTMLElement>('[data-point3d]')]
  .filter((e) => !e.closest('li')!.hidden).map((e) => e.dataset.point3d!));

async function waitForSphere(page: Page) {
  await page.waitForSelector('.figure-host[data-loaded="sphere"]');
  await page.waitForTimeout(300);
}

describe.runIf(run)('the sphere view in Chromium', () => {
  it('draws the sphere and the slerp and nlerp markers (pixel check), and lists the construction', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`);
    await waitForSphere(page);
    const n = await colours(page, { slerp: [0, 114, 178], nlerp: [213, 94, 0], piecewise: [204, 121, 167], globe: [220, 228, 236] });
    expect(n.slerp).toBeGreaterThan(40);
    expect(n.nlerp).toBeGreaterThan(40);
    // the subdivision node on the arc (a few pixels: P itself is under M here, a fraction of a degree away)
    expect(n.piecewise).toBeGreaterThan(4);
    expect(n.globe).toBeGreaterThan(2000);
    await page.screenshot({ path: `${SHOTS}/sphere-default.png` });
    // the listed points obey the construction for the current t (4 decimals)
    const list = await coords(page);
    const c = construction(list.A!, list.B!, 0.3);
    for (const k of ['E', 'F', 'M', 'K'] as const) {
      c[k].forEach((v, i) => expect(Math.abs(v - list[k]![i]!), `${k}[${i}]`).toBeLessThan(2e-4));
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('dragging A moves it on the sphere (list and link change); dragging empty space orbits instead', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`);
    await waitForSphere(page);
    const before = await coords(page);
    // where B's point is drawn: its slider sits over the marker (B's label may move aside for A's)
    const pointAt = async (n: 'A' | 'B') => { const b = (await page.locator(`[data-handle3d="${n}"]`).boundingBox())!; return [b.x + b.width / 2, b.y + b.height / 2] as const; };
    const pointB = () => pointAt('B');
    const bBefore = await pointB();
    // press on A's drawn point (its label may sit away from it, with a leader line)
    const [ax, ay] = await pointAt('A');
    await page.mouse.move(ax, ay);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(ax - 6 * i, ay + 4 * i);
    await page.mouse.up();
    await page.waitForTimeout(400);
    const after = await coords(page);
    expect(after.A).not.toEqual(before.A);
    expect(Math.abs(Math.hypot(...after.A!) - 1)).toBeLessThan(2e-4);
    expect(after.B).toEqual(before.B);
    // dragging a point did not turn the camera: B is still drawn where it was
    const bAfter = await pointB();
    expect(Math.hypot(bAfter[0] - bBefore[0], bAfter[1] - bBefore[1])).toBeLessThan(0.5);
    expect(decodeURIComponent(new URL(page.url()).hash)).toMatch(/sa=/);
    // now drag in an empty corner: the camera turns, A stays where it is on the sphere
    const box = (await page.locator('.gl-canvas').boundingBox())!;
    const [lx, ly] = await labelAt(page, 'A');
    await page.mouse.move(box.x + 15, box.y + box.height - 15);
    await page.mouse.down();
    for (let i = 1; i <= 8; i++) await page.mouse.move(box.x + 15 + 12 * i, box.y + box.height - 15);
    await page.mouse.up();
    await page.waitForTimeout(300);
    expect(await coords(page)).toEqual(after);
    const [mx, my] = await labelAt(page, 'A');
    expect(Math.hypot(mx - lx, my - ly)).toBeGreaterThan(5);
    await page.screenshot({ path: `${SHOTS}/sphere-orbited.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('mounting and disposing the sphere repeatedly frees every geometry and texture', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await waitForSphere(page);
    const cycles = await page.evaluate(() => (window as unknown as { __app: { debug: { cycle(n: number): Promise<unknown> } } }).__app.debug.cycle(6)) as Array<{ mounted: { geometries: number; textures: number }; afterDispose: { geometries: number; textures: number } }>;
    expect(cycles).toHaveLength(6);
    const first = cycles[0]!.mounted;
    expect(first.geometries).toBeGreaterThan(5);
    for (const c of cycles) {
      expect(c.mounted).toEqual(first); // each fresh view holds the same, nothing accumulates
      expect(c.afterDispose).toEqual({ geometries: 0, textures: 0 });
    }
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('multisamples on a GPU only: a software renderer (SwiftShader here) draws without it, by the renderer’s name', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await waitForSphere(page);
    const got = await page.evaluate(() => {
      const probe = document.createElement('canvas').getContext('webgl2')!;
      const info = probe.getExtension('WEBGL_debug_renderer_info');
      const name = `${probe.getParameter(probe.RENDERER)} ${info ? probe.getParameter(info.UNMASKED_RENDERER_WEBGL) : ''}`;
      probe.getExtension('WEBGL_lose_context')?.loseContext();
      const canvas = document.querySelector<HTMLCanvasElement>('.gl-canvas')!;
      return { name, flag: canvas.dataset.antialias, attrs: canvas.getContext('webgl2')!.getContextAttributes()!.antialias };
    });
    const software = /swiftshader|llvmpipe|softpipe|software|basic render driver/i.test(got.name);
    expect(got.name).toMatch(/SwiftShader/i); // the machine these tests run on has no GPU (--disable-gpu)
    expect(got.flag).toBe(String(!software));
    expect(got.attrs).toBe(!software);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a refused WebGL context is asked for again at the next mount: the sphere comes back without a reload', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    // the next view mounted gets no WebGL2 context (a GPU reset, too many contexts)
    await page.evaluate(() => {
      const w = window as unknown as { __getContext: typeof HTMLCanvasElement.prototype.getContext };
      w.__getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, id: string, ...rest: unknown[]) {
        return id === 'webgl2' ? null : (w.__getContext as (...a: unknown[]) => unknown).call(this, id, ...rest);
      } as typeof HTMLCanvasElement.prototype.getContext;
    });
    await page.click('[data-view="sphere"]');
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    expect(await page.locator('.gl-canvas').count()).toBe(0);
    await page.evaluate(() => { HTMLCanvasElement.prototype.getContext = (window as unknown as { __getContext: typeof HTMLCanvasElement.prototype.getContext }).__getContext; });
    await page.click('[data-view="circle"]');
    await page.click('[data-view="sphere"]');
    await waitForSphere(page);
    const n = await colours(page, { slerp: [0, 114, 178], nlerp: [213, 94, 0] });
    expect(n.slerp).toBeGreaterThan(40);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('recovers from a lost WebGL context (WEBGL_lose_context)', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere`);
    await waitForSphere(page);
    await page.evaluate(() => { (window as unknown as { __ext: unknown }).__ext = document.querySelector<HTMLCanvasElement>('.gl-canvas')!.getContext('webgl2')!.getExtension('WEBGL_lose_context'); (window as unknown as { __ext: WEBGL_lose_context }).__ext.loseContext(); });
    await expect.poll(() => page.locator('.sphere-figure').getAttribute('data-gl')).toBe('lost');
    expect(await page.locator('.sphere-figure .figure-notice').textContent()).toMatch(/lost/);
    await page.evaluate(() => (window as unknown as { __ext: WEBGL_lose_context }).__ext.restoreContext());
    await expect.poll(() => page.locator('.sphere-figure').getAttribute('data-gl')).toBe('ok');
    await page.waitForTimeout(300);
    const n = await colours(page, { slerp: [0, 114, 178], nlerp: [213, 94, 0] });
    expect(n.slerp).toBeGreaterThan(40);
    expect(n.nlerp).toBeGreaterThan(40);
    expect(errors.filter((e) => !/CONTEXT_LOST/.test(e))).toEqual([]);
    await page.context().close();
  });

  it('the rotation view: a 120° turn is a 60° arc on S³; the long way turns 240° along a 120° arc', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=rotation&t=0.4`);
    await page.waitForSelector('.figure-host[data-loaded="rotation"]');
    await page.waitForTimeout(300);
    const rot = (k: string) => page.locator(`[data-rot="${k}"]`).textContent();
    expect(await rot('rotation')).toBe('120.0°');
    expect(await rot('arc')).toBe('60.0°');
    expect(await rot('epsilon')).toBe('1.86 %');
    const n = await colours(page, { slerp: [0, 114, 178], nlerp: [213, 94, 0], piecewise: [204, 121, 167] });
    expect(n.slerp).toBeGreaterThan(40);
    expect(n.nlerp).toBeGreaterThan(40);
    await page.screenshot({ path: `${SHOTS}/rotation-default.png` });
    await page.check('#rot-long');
    await page.waitForTimeout(100);
    expect(await rot('rotation')).toBe('240.0°');
    expect(await rot('arc')).toBe('120.0°');
    expect(await rot('epsilon')).toBe('9.12 %');
    expect(Number((await rot('gap'))!.replace('°', ''))).toBeLessThan(20);
    // a zero axis is refused with a message at the group, and the orientation is kept
    await page.fill('#qb-0', '0'); await page.fill('#qb-1', '0'); await page.fill('#qb-2', '0');
    await page.press('#qb-2', 'Enter');
    await page.locator('#qb-2').blur();
    await expect.poll(() => page.locator('[data-field-error="qb"]').textContent()).toMatch(/\(0, 0, 0\)/);
    expect(await page.getAttribute('#qb-0', 'aria-invalid')).toBe('true');
    expect(await rot('rotation')).toBe('240.0°');
    expect(errors).toEqual([]);
    await page.context().close();
  });
  it('step= reveals the sphere in the circle’s order: fewer labelled points and rows at step 2, the . key and ▶ add the next part, labels never overlap', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3&step=2`);
    await waitForSphere(page);
    const names = async () => (await shownLabels(page)).map((l) => l.name).sort();
    expect(await names()).toEqual(['A', 'B', 'O']);
    expect(await shownRows(page)).toEqual(['A', 'B']);
    expect(await page.locator('.steps').isVisible()).toBe(true);
    expect(await page.locator('[data-step-caption]').textContent()).toMatch(/chord AB.*sphere/);
    const nlerp = rgb(PALETTE.nlerp.light);
    const slerp = rgb(PALETTE.slerp.light);
    // nothing of nlerp's is drawn before F (step 4); the chord is
    expect((await scenePixels(page, '.gl-canvas', { nlerp })).nlerp).toBeLessThan(5);
    await page.keyboard.press('.');
    await page.waitForTimeout(80);
    expect(await names()).toEqual(['A', 'B', 'E', 'O']);
    expect(await page.locator('.sphere-figure').getAttribute('data-step')).toBe('3');
    const seen: string[][] = [];
    const px: number[] = [];
    for (let step = 3; step <= 8; step++) {
      if (step > 3) {
        if (step % 2) await page.keyboard.press('.'); else await page.click('[data-action="step-next"]');
        await page.waitForTimeout(80);
      }
      const labels = await shownLabels(page);
      seen.push(labels.map((l) => l.name).sort());
      for (const [i, a] of labels.entries()) {
        for (const b of labels.slice(i + 1)) {
          const ov = Math.min(a.x + a.w, b.x + b.w) - Math.max(a.x, b.x) > 0.5 && Math.min(a.y + a.h, b.y + b.h) - Math.max(a.y, b.y) > 0.5;
          expect(ov, `step ${step}: ${a.name} and ${b.name}`).toBe(false);
        }
      }
      px.push((await scenePixels(page, '.gl-canvas', { slerp })).slerp!);
    }
    expect(seen).toEqual([
      ['A', 'B', 'E', 'O'], ['A', 'B', 'E', 'F', 'O'], ['A', 'B', 'E', 'F', 'M', 'O'], ['A', 'B', 'E', 'F', 'K', 'M', 'O'],
      ['A', 'B', 'E', 'F', 'K', 'M', 'O'], ['A', 'B', 'E', 'F', 'K', 'M', 'O', 'P'],
    ]);
    // step 7 adds the ticks and trails: many more slerp pixels than step 6
    expect(px[4]!).toBeGreaterThan(px[3]! + 100);
    expect(await shownRows(page)).toEqual(['A', 'B', 'E', 'F', 'M', 'K']);
    // a link without step= shows the whole figure
    const all = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`);
    await waitForSphere(all.page);
    expect((await shownLabels(all.page)).length).toBe(8);
    await page.screenshot({ path: `${SHOTS}/sphere-step8.png` });
    expect([...errors, ...all.errors]).toEqual([]);
    await page.context().close();
    await all.page.context().close();
  });

  it('the dark projector palette recolours the sphere and the rotation scenes in place: the palette’s values, no new WebGL context', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`, { width: 1920, height: 1080 });
    await waitForSphere(page);
    const fig = page.locator('.sphere-figure');
    expect(await fig.getAttribute('data-scheme')).toBe('light');
    expect(await fig.getAttribute('data-scene-ink')).toBe(PALETTE.ink.light);
    await page.keyboard.press('p');
    await page.waitForTimeout(200);
    await countContexts(page);
    const before = await page.evaluate(() => (window as unknown as { __app: { debug: { info(): unknown } } }).__app.debug.info());
    expect(await fig.getAttribute('data-scheme')).toBe('present');
    expect(await fig.getAttribute('data-scene-ink')).toBe(PALETTE.ink.present);
    const dark = { ink: rgb(PALETTE.ink.presentDark), slerp: rgb(PALETTE.slerp.presentDark), nlerp: rgb(PALETTE.nlerp.presentDark) };
    const bright = await scenePixels(page, '.gl-canvas', dark);
    await setState(page, { projector: 'dark' });
    expect(await fig.getAttribute('data-scheme')).toBe('presentDark');
    expect(await fig.getAttribute('data-scene-ink')).toBe(PALETTE.ink.presentDark);
    expect(await fig.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.presentDark);
    const inDark = await scenePixels(page, '.gl-canvas', dark);
    for (const k of ['ink', 'slerp', 'nlerp'] as const) {
      expect(inDark[k], k).toBeGreaterThan(30);
      expect(inDark[k], k).toBeGreaterThan(4 * bright[k]!);
    }
    await page.screenshot({ path: `${SHOTS}/sphere-projector-dark.png` });
    // and back: the bright-room colours again, still the same canvas and context
    await setState(page, { projector: 'light' });
    expect(await fig.getAttribute('data-scene-ink')).toBe(PALETTE.ink.present);
    expect(await contextsSince(page)).toEqual({ contexts: 0, sameCanvas: true });
    expect(await page.evaluate(() => (window as unknown as { __app: { debug: { info(): unknown } } }).__app.debug.info())).toEqual(before);
    // the rotation view (a new view, so a new context), then the dark palette: recoloured in place
    await setState(page, { view: 'rotation' });
    await page.waitForSelector('.figure-host[data-loaded="rotation"]');
    await page.waitForTimeout(200);
    const rot = page.locator('.rotation-figure');
    expect(await rot.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.present);
    await countContexts(page);
    await setState(page, { projector: 'dark' });
    expect(await rot.getAttribute('data-scheme')).toBe('presentDark');
    expect(await rot.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.presentDark);
    expect(await rot.getAttribute('data-scene-nlerp')).toBe(PALETTE.nlerp.presentDark);
    expect(await contextsSince(page)).toEqual({ contexts: 0, sameCanvas: true });
    await page.screenshot({ path: `${SHOTS}/rotation-projector-dark.png` });
    // leaving presentation: the system's (light) scheme again
    await page.keyboard.press('Escape');
    await setState(page, {});
    expect(await rot.getAttribute('data-scheme')).toBe('light');
    expect(await rot.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.light);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('follows the system’s dark scheme, live, on the same context', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=sphere&t=0.3`, { colorScheme: 'dark' });
    await waitForSphere(page);
    const fig = page.locator('.sphere-figure');
    expect(await fig.getAttribute('data-scheme')).toBe('dark');
    expect(await fig.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.dark);
    await countContexts(page);
    await page.emulateMedia({ colorScheme: 'light' });
    await expect.poll(() => fig.getAttribute('data-scene-slerp')).toBe(PALETTE.slerp.light);
    expect(await fig.getAttribute('data-scene-ink')).toBe(PALETTE.ink.light);
    expect(await contextsSince(page)).toEqual({ contexts: 0, sameCanvas: true });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('without WebGL', () => {
  it('the sphere says so clearly, the coordinates and the rest of the app keep working, no page error', async () => {
    const noGl = await launch(['--disable-webgl']);
    try {
      const { page, errors } = await openPage(noGl, `${suite.base}#view=sphere&t=0.3`);
      await page.waitForSelector('.figure-host[data-loaded="sphere"]');
      expect(await page.locator('.sphere-figure').getAttribute('data-gl')).toBe('none');
      expect(await page.locator('.sphere-figure .figure-notice').textContent()).toMatch(/WebGL/);
      expect((await coords(page)).M).toHaveLength(3);
      await page.click('#tab-circle');
      await page.waitForSelector('.circle-svg');
      expect(await page.locator('[data-readout="epsilon"]').textContent()).toBe('9.12 %');
      await page.click('#tab-rotation');
      await page.waitForSelector('.figure-host[data-loaded="rotation"]');
      expect(await page.locator('.rotation-figure .figure-notice').textContent()).toMatch(/WebGL/);
      expect(await page.locator('[data-rot="rotation"]').textContent()).toBe('120.0°');
      await page.screenshot({ path: `${SHOTS}/no-webgl.png` });
      expect(errors).toEqual([]);
    } finally {
      await noGl.close();
    }
  });
});
