import { describe, expect, it } from 'vitest';
import { createDeltaPlot } from '../../src/plots/deltaPlot';
import { createErrorPlot } from '../../src/plots/errorPlot';
import { deltaCurve, errorCurve, FAMILY_DEG, staircase } from '../../src/math/curves';
import { delta, deltaSlopeUnchecked, maxError, maxErrorAt, planSubdivision } from '../../src/math';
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
    family: FAMILY_DEG.map((w) => ({ omega: w, points: deltaCurve(w) })),
    xTitle: 't', yTitle: 'δ', familyLabel: (w: number) => `${w}°`, peakLabel: 'peak', centreLabel: 'centre',
    fx: String, fy: String,
  };

  it('the δ(t) plot puts its marker, centre of symmetry and peak guides where the data says', () => {
    const s = svg();
    const plot = createDeltaPlot(s);
    const w = 120 * RAD;
    const t = 0.25;
    plot.update({ ...base, current: deltaCurve(120), omegaDeg: 120, t, delta: delta(t, w), tStar: maxErrorAt(w), epsilon: maxError(w) });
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

describe('δ(t) is drawn as cubic Béziers through exact knots (issue 9, bug 12; issue 10)', () => {
  // the drawn curve's points at 41 fractions of each Bézier, each compared with the true curve: the distance
  // to δ's tangent line there, in pixels (the vertical gap alone would be huge on the near-vertical rise at
  // t → 0 for Ω → 180°, where a 0.005 px rounding in x moves the curve by pixels vertically)
  const base = {
    family: FAMILY_DEG.map((w) => ({ omega: w, points: deltaCurve(w) })),
    xTitle: 't', yTitle: 'δ', familyLabel: (w: number) => `${w}°`, peakLabel: 'peak', centreLabel: 'centre',
    fx: String, fy: String,
  };
  const worstGap = (omegaDeg: number) => {
    const s = svg();
    const plot = createDeltaPlot(s);
    const w = omegaDeg * RAD;
    const e = maxError(w);
    plot.update({ ...base, current: deltaCurve(omegaDeg), omegaDeg, t: 0.25, delta: delta(0.25, w), tStar: maxErrorAt(w), epsilon: e });
    const d = s.querySelector('path.curve-current')!.getAttribute('d')!;
    expect(d).toMatch(/^M[^C]+(C[^C]+)+$/);
    const x0 = MARGIN.left;
    const sx = W - MARGIN.left - MARGIN.right;
    // the y scale from what is drawn: the zero line at δ = 0, the peak guide at δ = ε
    const zero = num(s.querySelector('.zero-line'), 'y1');
    const sy = (num(s.querySelectorAll('.guide')[1]!, 'y1') - zero) / e;
    const [m, ...cs] = d.split('C');
    let p0 = m!.slice(1).split(',').map(Number);
    let worst = 0;
    for (const c of cs) {
      const [ax, ay, bx, by, qx, qy] = c.split(',').map(Number) as [number, number, number, number, number, number];
      for (let k = 0; k <= 40; k++) {
        const u = k / 40;
        const v = 1 - u;
        const px = v * v * v * p0[0]! + 3 * v * v * u * ax + 3 * v * u * u * bx + u * u * u * qx;
        const py = v * v * v * p0[1]! + 3 * v * v * u * ay + 3 * v * u * u * by + u * u * u * qy;
        const t = Math.min(1, Math.max(0, (px - x0) / sx));
        const slope = (deltaSlopeUnchecked(t, w) * sy) / sx;
        worst = Math.max(worst, Math.abs(py - (zero + sy * delta(t, w))) / Math.hypot(1, slope));
      }
      p0 = [qx, qy];
    }
    return { worst, segments: cs.length };
  };

  it('within 0.05 px of δ(t) at any Ω (0.024 px at worst), including the rise at t < 0.005 for Ω = 179.9°, with far fewer points than chords', () => {
    for (const omega of [0.5, 30, 90, 120, 150, 170, 179, 179.9]) {
      const { worst, segments } = worstGap(omega);
      expect(worst, `Ω = ${omega}°`).toBeLessThan(0.05);
      // the chords this replaces took 67–245 points for the same 1e-4 bound
      expect(segments, `Ω = ${omega}°`).toBeLessThanOrEqual(50);
    }
  });

  it('the knots hold δ and its slope exactly, the peak and trough among them', () => {
    for (const omega of [1e-6, 10, 120, 179.9]) {
      const w = omega * RAD;
      const k = deltaCurve(omega);
      expect(k[0]!.x).toBe(0);
      expect(k[k.length - 1]!.x).toBe(1);
      for (let i = 1; i < k.length; i++) expect(k[i]!.x).toBeGreaterThan(k[i - 1]!.x);
      for (const p of k) {
        expect(p.y).toBe(delta(p.x, w));
        // the slope: dδ/dt = −1 + (Ω/2)·sec²((t − ½)Ω) / tan(Ω/2), or for tiny Ω its series (Ω/2)²·(12u² − 1)/3, u = t − ½
        const u = p.x - 0.5;
        const want = omega < 1 ? ((w / 2) ** 2 * (12 * u * u - 1)) / 3 : -1 + (w / 2) / (Math.cos(u * w) ** 2 * Math.tan(w / 2));
        expect(Math.abs(p.dy - want), `Ω = ${omega}°, t = ${p.x}`).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(want)) + (omega < 1 ? 1e-9 * Math.abs(want) : 0));
      }
      const ts = maxErrorAt(w);
      const peak = k.find((p) => p.x === ts)!;
      expect(peak.y).toBe(maxError(w));
      expect(Math.abs(peak.dy)).toBeLessThan(1e-9);
    }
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
