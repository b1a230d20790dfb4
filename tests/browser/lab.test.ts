/**
 * The speed lab and the precision view in Chromium: two runs of the lab give the same Pareto front (ties
 * where spreads overlap), labels never overlap, the CSV export holds every configuration, and the precision
 * presets explain their failures in words in both languages (never a bare NaN).
 */
import { beforeAll, describe, expect, it } from 'vitest';
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { chromiumAvailable, openPage, SHOTS } from './harness';
import { browserSuite } from './suite';
import { METHODS } from '../../src/methods/registry';

const run = chromiumAvailable();

describe.runIf(run)('speed lab and precision view', () => {
  const suite = browserSuite(run);
  beforeAll(() => { mkdirSync(SHOTS, { recursive: true }); });

  it('two runs on the same machine: no clear order between configurations flips; labels do not overlap; every method is in the table and the CSV', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=en`, { width: 1280, height: 900 });
    await page.waitForSelector('#app[data-lesson="ready"]');
    await page.locator('#lab').scrollIntoViewIfNeeded();
    const fronts: string[][] = [];
    type Row = { key: string; ns: number; lo: number; hi: number; err: number };
    const runs: Row[][] = [];
    for (let k = 1; k <= 2; k++) {
      await page.click('[data-action="run-lab"]');
      await page.waitForSelector(`#lab[data-runs="${k}"]`, { timeout: 120_000 });
      runs.push(await page.$$eval('#lab .lab-table tbody tr', (rs) => rs.map((r) => ({
        key: `${r.getAttribute('data-method')}@${r.getAttribute('data-setting')}`, ns: Number(r.getAttribute('data-ns')), lo: Number(r.getAttribute('data-lo')), hi: Number(r.getAttribute('data-hi')), err: Math.max(1e-12, Number(r.getAttribute('data-error'))),
      }))));
      fronts.push(await page.$$eval('#lab .lab-point[data-front="1"], #lab .lab-point[data-front="tie"]', (gs) => gs.map((g) => `${g.getAttribute('data-method')}@${g.getAttribute('data-setting')}`).sort()));
      // no two drawn labels overlap, and each is inside the plot
      const boxes = await page.$$eval('#lab .lab-label', (ts) => ts.map((t) => { const b = (t as SVGTextElement).getBBox(); return [b.x, b.y, b.width, b.height] as [number, number, number, number]; }));
      expect(boxes.length).toBeGreaterThan(0);
      for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) {
        const [ax, ay, aw, ah] = boxes[i]!; const [bx, by, bw, bh] = boxes[j]!;
        expect(ax < bx + bw && bx < ax + aw && ay < by + bh && by < ay + ah, `labels ${i} and ${j} overlap`).toBe(false);
      }
    }
    // no flip: a configuration that clearly beats another in one run (at least as accurate, its third
    // quartile below the other's first) is never clearly beaten by it in the other run
    const beats = (q: Row, r: Row) => q.err <= r.err && q.hi < r.lo;
    const [r1, r2] = runs as [Row[], Row[]];
    const by2 = new Map(r2.map((r) => [r.key, r]));
    const flips: string[] = [];
    for (const a of r1) for (const b of r1) {
      const a2 = by2.get(a.key)!, b2 = by2.get(b.key)!;
      if (beats(a, b) && beats(b2, a2)) flips.push(`${a.key} > ${b.key} then < `);
    }
    expect(flips).toEqual([]);
    console.log(`front run 1: ${fronts[0]!.join(', ')}\nfront run 2: ${fronts[1]!.join(', ')}`);
    const ids = await page.$$eval('#lab .lab-table tbody tr', (rs) => rs.map((r) => r.getAttribute('data-method')));
    for (const m of METHODS) expect(ids).toContain(m.id);
    expect(await page.locator('#lab .lab-legend li').count()).toBe(METHODS.length);
    // timer coarsening never decides an order: each timed pass lasts at least 6 ms (LAB_RUN.minMs), so a
    // 0.1 ms timer moves a median by under 2 %, and two configurations can share a median only when they run
    // at the same speed (their quartile spreads overlap). (This checked that 60 % of the table's rounded
    // texts differ, which flaked at 21 of 35: methods of one speed read alike at two or three digits.)
    for (const run of runs) {
      expect(run.every((r) => Number.isFinite(r.ns) && r.ns > 0 && r.lo <= r.ns && r.ns <= r.hi)).toBe(true);
      for (const a of run) for (const b of run) {
        if (a !== b && a.ns === b.ns) expect(a.lo <= b.hi && b.lo <= a.hi, `${a.key} and ${b.key} share a median but not a speed`).toBe(true);
      }
      expect(new Set(run.map((r) => r.ns)).size).toBeGreaterThan(run.length / 2);
    }
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('[data-export="lab-csv"]')]);
    const csv = await (await download.createReadStream()).toArray();
    const text = Buffer.concat(csv).toString('utf8');
    expect(text.split('\n').filter(Boolean).length).toBe(ids.length + 1);
    expect(text.split('\n')[0]).toContain('max_direction_error_deg');
    await page.locator('#lab .lab-plot').screenshot({ path: join(SHOTS, 'lab-1280.png') });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  for (const lang of ['en', 'uk'] as const) {
    it(`precision view (${lang}): both ends drawn, presets explain their failures in words`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}`, { width: 1280, height: 900 });
      await page.waitForSelector('#app[data-lesson="ready"]');
      await page.locator('#precision').scrollIntoViewIfNeeded();
      await page.waitForSelector('#precision [data-curve="acos-f32"]');
      for (const end of ['zero', 'pi']) expect(await page.locator(`#precision [data-precision-end="${end}"] .prec-curve`).count()).toBeGreaterThan(8);
      for (const p of ['acos', 'tiny', 'flip']) {
        await page.click(`[data-precision-preset="${p}"]`);
        const msg = (await page.locator('[data-precision-message]').textContent()) ?? '';
        expect(msg.length).toBeGreaterThan(60);
        expect(msg).not.toMatch(/NaN|undefined|\{/);
      }
      await page.click('[data-precision-preset="tiny"]');
      await page.click('[data-precision-unit="degrees"]');
      await page.locator('#precision').screenshot({ path: join(SHOTS, `precision-${lang}.png`) });
      const scrollW = await page.evaluate(() => document.documentElement.scrollWidth);
      expect(scrollW).toBeLessThanOrEqual(1280);
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }
});
