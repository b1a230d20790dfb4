import { describe, expect, it } from 'vitest';
import { createDeltaPlot } from '../../src/plots/deltaPlot';
import { createErrorPlot } from '../../src/plots/errorPlot';
import { deltaCurve, errorCurve, FAMILY_DEG, staircase } from '../../src/math/curves';
import { delta, maxError, maxErrorAt, planSubdivision } from '../../src/math';
import { H, MARGIN, W } from '../../src/plots/frame';

const RAD = Math.PI / 180;
const svg = () => document.createElementNS('http://www.w3.org/2000/svg', 'svg');
const num = (e: Element | null, a: string) => Number(e!.getAttribute(a));

describe('plot data', () => {
  it('δ curves contain their exact peak and trough', () => {
    const pts = deltaCurve(120);
    const ts = maxErrorAt(120 * RAD);
    expect(pts.find((p) => p.x === ts)!.y).toBe(maxError(120 * RAD));
    expect(Math.max(...pts.map((p) => p.y))).toBe(maxError(120 * RAD));
    expect(Math.min(...pts.map((p) => p.y))).toBeCloseTo(-maxError(120 * RAD), 14);
  });

  it('the staircase never exceeds τ in the paper’s measure, and drops exactly where nodes are added', () => {
    for (const method of ['bisect', 'uniform'] as const) {
      const pts = staircase('paper', 0.02, method);
      expect(Math.max(...pts.map((p) => p.y))).toBeLessThanOrEqual(0.02);
      const omax = planSubdivision(1e-4, 0.02, method).maxPieceAngle / RAD;
      const at = pts.filter((p) => p.x === omax);
      expect(at).toHaveLength(2);
      expect(at[0]!.y).toBeCloseTo(0.02, 12);
      expect(at[1]!.y).toBeLessThan(0.02 / 3.5);
    }
  });

  it('the ε curve in the angle measure is Ω·ε(Ω) in degrees', () => {
    const p = errorCurve('angle').find((q) => q.x === 90)!;
    expect(p.y).toBeCloseTo(90 * maxError(90 * RAD), 12);
  });
});

describe('plots as functions of data', () => {
  const base = {
    family: FAMILY_DEG.map((w) => ({ omega: w, points: deltaCurve(w, 50) })),
    xTitle: 't', yTitle: 'δ', familyLabel: (w: number) => `${w}°`, peakLabel: 'peak', centreLabel: 'centre',
    fx: String, fy: String,
  };

  it('the δ(t) plot puts its marker, centre of symmetry and peak guides where the data says', () => {
    const s = svg();
    const plot = createDeltaPlot(s);
    const w = 120 * RAD;
    const t = 0.25;
    plot.update({ ...base, current: deltaCurve(120, 50), omegaDeg: 120, t, delta: delta(t, w), tStar: maxErrorAt(w), epsilon: maxError(w) });
    expect(s.querySelectorAll('.curve-family')).toHaveLength(6);
    const marker = s.querySelector('[data-plot="delta-t"]');
    const x0 = MARGIN.left;
    const x1 = W - MARGIN.right;
    expect(num(marker, 'cx')).toBeCloseTo(x0 + t * (x1 - x0), 1);
    const centre = s.querySelector('[data-plot="centre"]');
    expect(num(centre, 'cx')).toBeCloseTo((x0 + x1) / 2, 1);
    expect(num(centre, 'cy')).toBeCloseTo((MARGIN.top + H - MARGIN.bottom) / 2, 1);
    expect(s.outerHTML).not.toMatch(/NaN|Infinity/);
    // the current curve is bold and labelled families skip the one that equals it
    const hidden = [...s.querySelectorAll('.family-label')].filter((e) => e.getAttribute('visibility') === 'hidden');
    expect(hidden.map((e) => e.textContent)).toEqual(['120°']);
  });

  it('the δ(t) plot hides its current-curve marks (no NaN) when there is no current curve', () => {
    const s = svg();
    createDeltaPlot(s).update({ ...base, current: null, omegaDeg: 180, t: 0.5, delta: 0, tStar: 0, epsilon: 0.5 });
    expect(s.querySelector('[data-plot="delta-t"]')!.getAttribute('visibility')).toBe('hidden');
    expect(s.outerHTML).not.toMatch(/NaN|Infinity/);
  });

  it('the ε(Ω) plot draws τ, Ω_max and the current point; the log scale keeps every number finite', () => {
    for (const log of [false, true]) {
      const s = svg();
      createErrorPlot(s).update({
        curve: errorCurve('paper'), stairs: staircase('paper', 1e-6, 'bisect'), log, tolerance: 1e-6, omegaMax: 1.2, omegaDeg: 120,
        current: maxError(120 * RAD), currentAfter: 1e-7, xTitle: 'Ω', yTitle: 'ε', tolLabel: 'τ', omegaMaxLabel: 'Ωmax', fx: String, fy: String,
      });
      expect(s.outerHTML).not.toMatch(/NaN|Infinity/);
      const tol = s.querySelector('[data-plot="tolerance"]')!;
      expect(num(tol, 'y1')).toBeLessThan(H - MARGIN.bottom + (log ? 0 : 0.01));
      if (log) expect(num(tol, 'y1')).toBeLessThan(H - MARGIN.bottom - 20); // visible above the axis
      const now = s.querySelector('[data-plot="epsilon-now"]')!;
      expect(num(now, 'cx')).toBeCloseTo(MARGIN.left + (120 / 180) * (W - MARGIN.left - MARGIN.right), 1);
    }
  });
});

describe('δ(t) sampling follows steep curves (issue 9, bug 12)', () => {
  it('at Ω = 179.9° the drawn polyline stays within 0.5 px of δ(t), including the rise at t < 0.005', () => {
    const pts = deltaCurve(179.9);
    const w = 179.9 * RAD;
    // the plot's scales: x over the plot width, y over ±max|δ| rounded up (never less than 0.5 here)
    const pxX = (W - MARGIN.left - MARGIN.right);
    const pxY = (H - MARGIN.top - MARGIN.bottom) / (2 * 0.5);
    let worst = 0;
    for (let i = 0; i < 20000; i++) {
      const t = (i / 20000) ** 2; // dense near t = 0
      let j = 1;
      while (j < pts.length - 1 && pts[j]!.x < t) j++;
      const a = pts[j - 1]!;
      const b = pts[j]!;
      const f = b.x === a.x ? 0 : (t - a.x) / (b.x - a.x);
      const y = a.y + f * (b.y - a.y);
      // distance in pixels, measured vertically (an upper bound on the distance to the curve)
      worst = Math.max(worst, Math.abs(y - delta(t, w)) * pxY);
    }
    expect(pxX).toBeGreaterThan(0);
    expect(worst).toBeLessThan(0.5);
  });
});

describe('the plots’ accessible names', () => {
  it('say the current Ω at once when drawn and when the language changes, and once the changes pause during a drag', async () => {
    const { mountDeltaPlot, mountErrorPlot } = await import('../../src/views/plotViews');
    const { createModelSource, CATCH_UP_MS } = await import('../../src/state/model');
    const { createStore } = await import('../../src/state/store');
    const { DEFAULTS } = await import('../../src/state/schema');
    const host = document.createElement('div');
    document.body.append(host);
    const store = createStore({ ...DEFAULTS, a: 0, b: 120 }, () => {});
    const model = createModelSource(store);
    const offs = [mountDeltaPlot(host, model), mountErrorPlot(host, store, model)];
    const names = () => [...host.querySelectorAll('svg.plot-svg')].map((s) => s.getAttribute('aria-label'));
    expect(names().every((n) => /Ω = 120[.,]0°/.test(n!))).toBe(true);
    // a drag: Ω changes every frame, the names wait for the pause
    for (const b of [110, 100, 90]) { store.set({ b }); store.flush(); }
    expect(names().every((n) => /Ω = 120[.,]0°/.test(n!))).toBe(true);
    await new Promise((r) => setTimeout(r, CATCH_UP_MS + 60));
    expect(names().every((n) => /Ω = 90[.,]0°/.test(n!))).toBe(true);
    // the language: at once
    store.set({ lang: 'uk' }); store.flush();
    expect(names().every((n) => /Ω = 90[.,]0°/.test(n!) && /Графік/.test(n!))).toBe(true);
    // playing: t moves every frame, which says nothing new about Ω and must not hold the new name back
    store.set({ b: 60 }); store.flush();
    for (let k = 0; k < 30; k++) {
      store.set({ t: (k + 1) / 40 }); store.flush();
      await new Promise((r) => setTimeout(r, 16));
    }
    expect(names().every((n) => /Ω = 60[.,]0°/.test(n!))).toBe(true);
    offs.forEach((o) => o());
    model.dispose();
    host.remove();
  });
});
