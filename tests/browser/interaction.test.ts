/**
 * Issue 11: interaction that never surprises — keys whatever has focus, one Ω across the views, typed
 * values, reset and loop, exports for slides, and words that follow the numbers. Each test drives the built
 * app as a reader would (mouse and keyboard mixed) and checks values, not just that something happened.
 */
import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import type { Page } from 'playwright-core';
import { chromiumAvailable, openPage, SHOTS } from './harness';
import { browserSuite } from './suite';

const run = chromiumAvailable();
const suite = browserSuite(run);

const readout = (page: Page, id: string) => page.locator(`[data-readout="${id}"]`).textContent();
const playing = async (page: Page) => (await page.getAttribute('[data-action="play"]', 'aria-pressed')) === 'true';
const state = (page: Page) => page.evaluate(() => (window as unknown as { __app: { store: { get(): Record<string, unknown> } } }).__app.store.get());
const settle = (page: Page) => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
/** The live sentence (src/a11y announces it a moment after the last change). */
const live = async (page: Page, want: RegExp) => {
  await expect.poll(() => page.locator('[data-announce]').textContent(), { timeout: 4000 }).toMatch(want);
  return page.locator('[data-announce]').textContent();
};

describe.runIf(run)('keys that work whatever has focus', () => {
  it('click a preset, then K plays and Space plays; K again pauses', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0`);
    await page.click('[data-preset="60"]');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('60.00°');
    await page.keyboard.press('k');
    await settle(page);
    expect(await playing(page)).toBe(true);
    await page.keyboard.press('K');
    await settle(page);
    expect(await playing(page)).toBe(false);
    // the preset clicked with the mouse kept no focus: Space plays instead of pressing it again
    await page.click('[data-preset="90"]');
    await page.keyboard.press(' ');
    await settle(page);
    expect(await playing(page)).toBe(true);
    expect(await readout(page, 'omega')).toBe('90.00°');
    await page.keyboard.press(' ');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('Space on a focused checkbox only toggles it; K still plays from there', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0`);
    await page.click('#toggle-corrected');
    await settle(page);
    expect((await state(page)).corrected).toBe(true);
    await page.keyboard.press(' ');
    await settle(page);
    expect((await state(page)).corrected).toBe(false);
    expect(await playing(page)).toBe(false); // not also play
    await page.keyboard.press('k');
    await settle(page);
    expect(await playing(page)).toBe(true);
    expect((await state(page)).corrected).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('← on a focused tab switches the tab only; the arrows on the t slider move only the slider; typing in a field runs no shortcut', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.focus('#tab-circle');
    await page.keyboard.press('ArrowRight');
    await settle(page);
    const s = await state(page);
    expect(s.view).toBe('sphere');
    expect(s.t).toBe(0.25);
    await page.focus('#t-slider');
    await page.keyboard.press('ArrowRight');
    await settle(page);
    expect((await state(page)).t).toBeCloseTo(0.251, 12); // the slider's own step, not 0.05
    await page.fill('#tolerance', '');
    await page.focus('#tolerance');
    await page.keyboard.type('k1]');
    await settle(page);
    expect(await playing(page)).toBe(false);
    expect(Math.abs(Number((await state(page)).b) - 120)).toBeLessThan(1e-9);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the help dialog lists the keys and closes on Esc and on a click outside it', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    await page.keyboard.press('?');
    const keys = await page.locator('dialog[open] dt').allTextContents();
    expect(keys).toEqual(expect.arrayContaining(['K', 'Space', '← →', '[ ]', '1 – 6', 'P', 'L', '?', 'Esc']));
    await page.keyboard.press('Escape');
    expect(await page.locator('dialog[open]').count()).toBe(0);
    await page.click('[data-action="help"]');
    const box = (await page.locator('dialog[open]').boundingBox())!;
    await page.mouse.click(box.x + box.width / 2, box.y + 10); // inside: stays open
    expect(await page.locator('dialog[open]').count()).toBe(1);
    await page.mouse.click(5, 700); // outside, on the backdrop
    expect(await page.locator('dialog[open]').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('one Ω across the views', () => {
  it('#a=0&b=300 then ] gives Ω = 65°; [ and ] stop at 0° and 180°', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=300`);
    await page.keyboard.press(']');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('65.00°');
    expect((await state(page)).b).toBe(295);
    await page.keyboard.press('1'); // 30°
    for (let i = 0; i < 8; i++) await page.keyboard.press('[');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('0.00°');
    await page.keyboard.press('6');
    await page.keyboard.press(']');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('180.00°');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('switching Circle → Sphere keeps Ω = 120°, ] grows the sphere’s Ω, and the preset stays highlighted', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    expect(await page.getAttribute('[data-preset="120"]', 'aria-pressed')).toBe('true');
    await page.click('#tab-sphere');
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('120.00°');
    expect(await page.getAttribute('[data-preset="120"]', 'aria-pressed')).toBe('true');
    await page.keyboard.press(']');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('125.00°');
    expect(await page.inputValue('#omega-field')).toBe('125');
    await page.click('[data-preset="60"]');
    await page.click('#tab-circle');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('60.00°');
    expect(await page.getAttribute('[data-preset="60"]', 'aria-pressed')).toBe('true');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the link after Sphere, moving B, back to Circle: no 17-digit noise for the derived pairs, the moved B exact, reopened the same', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    await page.click('#tab-sphere');
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    await page.focus('[data-handle3d="B"]');
    for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowUp'); // B moved by the reader, 3° of latitude
    await page.keyboard.press('ArrowLeft');
    await settle(page);
    const moved = (await state(page)) as { sa: number[]; sb: number[] };
    await page.click('#tab-circle');
    await settle(page);
    await page.waitForFunction(() => location.hash.includes('sb='));
    const hash = await page.evaluate(() => location.hash);
    const field = (name: string) => (new URLSearchParams(hash.slice(1)).get(name) ?? '').split(',').filter((x) => x !== '');
    const sig = (x: string) => x.replace(/^-/, '').replace('.', '').replace(/^0+/, '').replace(/0+$/, '').length;
    for (const name of ['b', 'qb']) for (const x of field(name)) expect(sig(x), `${name}=${x} in ${hash}`).toBeLessThanOrEqual(12);
    expect(field('sb').map(Number)).toEqual(moved.sb); // the reader's B, every digit
    const before = (await state(page)) as Record<string, number[] | number>;
    const { page: p2, errors: e2 } = await openPage(suite.browser, `${suite.base}${hash}`);
    const after = (await state(p2)) as Record<string, number[] | number>;
    for (const k of ['a', 'b', 'sa', 'sb', 'qa']) expect(after[k], k).toEqual(before[k]); // the same state, so the same figure
    // the rotation view, where the author's page derives its pair on the switch and the link carried it
    for (const p of [page, p2]) {
      await p.click('#tab-rotation');
      await p.waitForSelector('.figure-host[data-loaded="rotation"]');
      await settle(p);
    }
    expect(((await state(p2)) as { qb: number[] }).qb).toEqual(((await state(page)) as { qb: number[] }).qb);
    expect(((await state(p2)) as { qb: number[] }).qb.map(String)).toEqual(field('qb'));
    expect(await readout(p2, 'omega')).toBe(await readout(page, 'omega'));
    await p2.click('#tab-sphere');
    await p2.waitForSelector('.figure-host[data-loaded="sphere"]');
    await settle(p2);
    expect(((await state(p2)) as { sb: number[] }).sb).toEqual(moved.sb);
    expect(errors).toEqual([]);
    expect(e2).toEqual([]);
    await page.context().close();
    await p2.context().close();
  });

  it('in the rotation view a preset or key 2 sets the turn and stays there; the Ω field acts on it too', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=rotation`);
    await page.waitForSelector('.figure-host[data-loaded="rotation"]');
    expect(await page.getAttribute('[data-preset="120"]', 'aria-pressed')).toBe('true');
    await page.click('[data-preset="30"]');
    await settle(page);
    expect((await state(page)).view).toBe('rotation');
    expect(await page.locator('[data-rot="rotation"]').textContent()).toBe('30.0°');
    await page.keyboard.press('2');
    await settle(page);
    expect((await state(page)).view).toBe('rotation');
    expect(await page.locator('[data-rot="rotation"]').textContent()).toBe('60.0°');
    expect(await page.getAttribute('[data-preset="60"]', 'aria-pressed')).toBe('true');
    await page.fill('#omega-field', '45,5');
    await page.press('#omega-field', 'Enter');
    await settle(page);
    expect(await page.locator('[data-rot="rotation"]').textContent()).toBe('45.5°');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('typed values', () => {
  it('Ω, A, B and t typed on the circle, with clear messages and nothing applied until valid', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25`);
    await page.fill('#field-b', '75.5');
    await page.press('#field-b', 'Enter');
    await settle(page);
    expect(await readout(page, 'omega')).toBe('75.50°');
    await page.fill('#omega-field', '200');
    await page.press('#omega-field', 'Enter');
    expect(await page.locator('[data-field-error="omega-field"]').textContent()).toBe('Ω must be between 0° and 180°; nothing was changed.');
    expect(await page.getAttribute('#omega-field', 'aria-invalid')).toBe('true');
    expect(await readout(page, 'omega')).toBe('75.50°');
    await page.fill('#field-t', 'abc');
    await page.press('#field-t', 'Enter');
    expect(await page.locator('[data-field-error="field-t"]').textContent()).toMatch(/“abc” is not a number/);
    await page.fill('#field-t', '0,4');
    await page.press('#field-t', 'Enter');
    await settle(page);
    expect(await readout(page, 't')).toBe('0.400');
    expect(await page.locator('[data-field-error="field-t"]').textContent()).toBe('');
    await page.fill('#field-a', '1,000');
    await page.press('#field-a', 'Enter');
    expect(await page.locator('[data-field-error="field-a"]').textContent()).toMatch(/could group thousands or mark decimals. Write 1000 or 1.000/);
    // a preset clears the invalid Ω entry and its mark
    await page.click('[data-preset="90"]');
    await settle(page);
    expect(await page.getAttribute('#omega-field', 'aria-invalid')).toBeNull();
    expect(await page.locator('[data-field-error="omega-field"]').textContent()).toBe('');
    expect(await page.inputValue('#omega-field')).toBe('90');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the tolerance accepts "2,5" and "2.5 %" in both languages and names the range for "-1"', async () => {
    for (const lang of ['en', 'uk'] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}`);
      await page.fill('#tolerance', '2,5');
      await page.press('#tolerance', 'Enter');
      await settle(page);
      expect((await state(page)).tol).toBe(2.5);
      await page.fill('#tolerance', '3.5 %');
      await page.press('#tolerance', 'Enter');
      await settle(page);
      expect((await state(page)).tol).toBe(3.5);
      await page.fill('#tolerance', '-1');
      await page.press('#tolerance', 'Enter');
      expect(await page.locator('#tol-error').textContent()).toBe(lang === 'en'
        ? 'The tolerance τ must be between 1·10⁻⁶ % and 40 %; nothing was changed.'
        : 'Допустима похибка τ має бути від 1·10⁻⁶\u00a0% до 40\u00a0%; нічого не змінено.');
      expect((await state(page)).tol).toBe(3.5);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('the rotation axis is read as a whole: 3, Tab, 4, Tab, 0, Tab gives (0.6, 0.8, 0); the invalid mark clears on a valid value', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#view=rotation`);
    await page.waitForSelector('.figure-host[data-loaded="rotation"]');
    await page.click('#qb-0');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('3');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('4');
    await page.keyboard.press('Tab');
    await page.keyboard.press('Control+A');
    await page.keyboard.type('0');
    await page.keyboard.press('Tab'); // to the angle: still inside the group, nothing read yet
    expect((await state(page)).qb).toEqual([0, 0, 1, 120]);
    await page.keyboard.press('Tab'); // leaves the group: read as a whole
    await settle(page);
    const qb = (await state(page)).qb as number[];
    expect(Math.abs(qb[0]! - 0.6)).toBeLessThan(1e-15);
    expect(Math.abs(qb[1]! - 0.8)).toBeLessThan(1e-15);
    expect(qb[2]).toBe(0);
    expect(qb[3]).toBe(120);
    expect(await page.inputValue('#qb-0')).toBe('0.6');
    expect(await page.inputValue('#qb-1')).toBe('0.8');
    // an invalid entry is marked; a valid state from elsewhere clears the mark
    await page.fill('#qb-3', '0x10');
    await page.press('#qb-3', 'Enter');
    expect(await page.getAttribute('#qb-3', 'aria-invalid')).toBe('true');
    expect(await page.locator('[data-field-error="qb"]').textContent()).toMatch(/not a number/);
    await page.click('[data-preset="90"]');
    await settle(page);
    expect(await page.getAttribute('#qb-3', 'aria-invalid')).toBeNull();
    expect(await page.locator('[data-field-error="qb"]').textContent()).toBe('');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('reset and loop', () => {
  it('Reset returns to the defaults keeping the language and the view; loop is off by default and in the link', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=30&b=100&t=0.7&tol=5&lang=uk&view=sphere&corrected=1`);
    await page.waitForSelector('.figure-host[data-loaded="sphere"]');
    expect(await page.getAttribute('[data-action="loop"]', 'aria-pressed')).toBe('false');
    await page.click('[data-action="loop"]');
    await page.waitForTimeout(400);
    expect(new URL(page.url()).hash).toContain('loop=1');
    await page.click('[data-action="reset"]');
    await page.waitForTimeout(400);
    const s = await state(page);
    expect(s).toMatchObject({ a: 0, b: 120, t: 0.25, tol: 2, lang: 'uk', view: 'sphere', corrected: false, loop: false });
    expect(await readout(page, 'omega')).toBe('120,00°');
    expect(new URL(page.url()).hash).toBe('#a=0&b=120&t=0.25&view=sphere&lang=uk');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('with loop on, playback starts over after t = 1 instead of stopping', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#t=0.9&loop=1`);
    await page.keyboard.press('k');
    // past t = 1 it starts over and keeps playing (however slowly this machine draws frames)
    await expect.poll(async () => Number(await readout(page, 't')) < 0.5 && await playing(page), { timeout: 20_000 }).toBe(true);
    await page.keyboard.press('k');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('exports for slides', () => {
  const grab = async (page: Page, sel: string) => {
    const [d] = await Promise.all([page.waitForEvent('download'), page.click(sel)]);
    return { name: d.suggestedFilename(), body: readFileSync((await d.path())!) };
  };

  it('every SVG and PNG export carries its title, legend, state and link; the circle figure exports; CSVs start with notes', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.3`);
    const svg = (await grab(page, '#delta-plot [data-export="svg"]')).body.toString();
    expect(svg).toMatch(/^<svg[^>]+xmlns="http:\/\/www.w3.org\/2000\/svg"/);
    expect(svg).toContain('>Lag function δ(t)</text>');
    expect(svg).toContain('>Ω = 120.00°, t = 0.300, τ = 2.00 %, nodes: halve with MID (the paper)</text>');
    expect(svg).toContain('δ(t) for the current Ω');
    expect(svg).toMatch(/<a href="http:\/\/127\.0\.0\.1:\d+\/#a=0&amp;b=120&amp;t=0\.3"/);
    expect(svg).not.toMatch(/NaN|class=/);
    const circle = await grab(page, '[data-figure-export] [data-export="svg"]');
    expect(circle.name).toBe('circle-figure.svg');
    const ctext = circle.body.toString();
    expect(ctext).toContain('>slerp and nlerp on the unit circle</text>');
    expect(ctext).toContain('Ω = 120.00°');
    expect(ctext).toContain('data-point="M"'); // the figure itself is inside
    const png = await grab(page, '[data-figure-export] [data-export="png"]');
    expect([...png.body.subarray(0, 4)]).toEqual([0x89, 0x50, 0x4e, 0x47]);
    const figureWidth = await page.evaluate(() => document.querySelector<SVGSVGElement>('svg.circle-svg')!.viewBox.baseVal.width);
    expect(png.body.readUInt32BE(16)).toBe(2 * Math.max(560, Math.ceil(figureWidth))); // drawn at twice the slide's size
    const csv = (await grab(page, '#error-plot [data-export="csv"]')).body.toString().split('\n');
    expect(csv[0]).toBe('# slerp vs nlerp: Error ε(Ω) of nlerp, and after subdivision');
    expect(csv[1]).toBe('# Ω = 120.00°, t = 0.300, τ = 2.00 %, nodes: halve with MID (the paper)');
    expect(csv[2]).toMatch(/^# omega_deg: degrees/);
    expect(csv[3]).toMatch(/^# Open this state: http/);
    expect(csv[4]).toMatch(/^omega_deg,epsilon,/);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the sphere and the rotation view export as PNG (a snapshot with its labels), not as SVG', async () => {
    for (const view of ['sphere', 'rotation'] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#view=${view}&lang=uk`);
      await page.waitForSelector(`.figure-host[data-loaded="${view}"]`);
      await page.waitForTimeout(300);
      expect(await page.locator('[data-figure-export] [data-export="svg"]').isVisible()).toBe(false);
      const png = await grab(page, '[data-figure-export] [data-export="png"]');
      expect(png.name).toBe(`${view}-figure.png`);
      expect([...png.body.subarray(0, 4)]).toEqual([0x89, 0x50, 0x4e, 0x47]);
      expect(png.body.length).toBeGreaterThan(20_000); // a drawn scene, not an empty frame
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });
});

describe.runIf(run)('words that follow the numbers', () => {
  it('plurals in both languages: 1 piece, 2 pieces; 1 частина, 2 частини, 5 частин', async () => {
    const cases: Array<[string, string, string]> = [
      ['en', '#a=0&b=30', 'one piece: its error'],
      ['en', '#a=0&b=120', '2 pieces of 60.00° each'],
      ['uk', '#a=0&b=30', 'одна частина: її похибка'],
      ['uk', '#a=0&b=120', '2 частини по 60,00°'],
      ['uk', '#a=0&b=150&tol=0.5&method=uniform', '5 частин по 30,00°'],
    ];
    for (const [lang, hash, want] of cases) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}${hash}&lang=${lang}`);
      await page.waitForSelector('#app[data-lesson="ready"]');
      const text = await page.locator('.lesson').textContent();
      expect(text, `${lang} ${hash}`).toContain(want);
      expect(text).not.toMatch(/\b1 pieces\b|\b2 частин\b/);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('"behind" before t = ½ and "ahead" after it, in both languages', async () => {
    const want = {
      en: [/t = 0\.25 the nlerp point F is [\d.]+° behind the slerp point M/, /t = 0\.75 the nlerp point F is [\d.]+° ahead of the slerp point M/, /t = 0\.50? the nlerp point F coincides with the slerp point M/],
      uk: [/t = 0,25 точка nlerp F відстає від точки slerp M на [\d,]+°/, /t = 0,75 точка nlerp F випереджає точку slerp M на [\d,]+°/, /t = 0,50? точка nlerp F збігається з точкою slerp M/],
    };
    for (const lang of ['en', 'uk'] as const) {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=120&t=0.25&lang=${lang}`);
      await live(page, want[lang][0]!);
      await page.fill('#field-t', lang === 'uk' ? '0,75' : '0.75');
      await page.press('#field-t', 'Enter');
      await live(page, want[lang][1]!);
      await page.fill('#field-t', '0.5');
      await page.press('#field-t', 'Enter');
      await live(page, want[lang][2]!);
      expect(errors).toEqual([]);
      await page.context().close();
    }
  });

  it('Ω = 0.001° reads 0.001°, 179.9° never reads 180°, and Ω_max has a real subscript', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#a=0&b=0.001`);
    expect(await readout(page, 'omega')).toBe('0.001°');
    expect(await page.locator('[data-omega-label]').textContent()).toBe('Ω = 0.001°');
    await page.evaluate(() => { location.hash = '#a=0&b=179.9'; });
    await page.waitForTimeout(200);
    expect(await readout(page, 'omega')).toBe('179.90°');
    expect(await live(page, /^Ω 179\.9/)).not.toContain('180°');
    await page.evaluate(() => { location.hash = '#a=0&b=179.9999996'; });
    await page.waitForTimeout(200);
    expect(await readout(page, 'omega')).toBe('179.9999996°');
    const omax = page.locator('#error-plot text', { hasText: 'max' }).first();
    expect(await omax.locator('tspan').nth(1).textContent()).toBe('max');
    expect(await omax.locator('tspan').nth(1).getAttribute('dy')).toBe('0.3em');
    expect(await omax.textContent()).not.toContain('_');
    await page.waitForSelector('#app[data-lesson="ready"]');
    const planner = page.locator('.lesson-section', { hasText: 'How many cuts' });
    expect(await planner.textContent()).not.toContain('Ω_max');
    expect(await planner.locator('sub', { hasText: 'max' }).count()).toBe(2); // Ω_max(τ) and ⌈log₂(Ω/Ω_max)⌉
    await page.screenshot({ path: `${SHOTS}/interaction-near-180.png` });
    expect(errors).toEqual([]);
    await page.context().close();
  });
});
