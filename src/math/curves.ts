/** The plots' curves as pure functions of the maths: no DOM here. Angles in the data are degrees. */
import { delta, maxError, maxErrorAt } from './lag';
import { planSubdivision, type SubdivisionMethod } from './subdivide';

/** The three ways to measure the error of one nlerp: the paper's (per piece), global time, and angle. */
export type Measure = 'paper' | 'time' | 'angle';

export const FAMILY_DEG = [30, 60, 90, 120, 150, 170] as const;
const RAD = Math.PI / 180;

export interface XY { x: number; y: number }

/**
 * How far (in δ) a chord between two samples may stray from the curve before the interval is split:
 * 1e-4 is 0.04 px on the plot's 480 × 300 drawing (0.16 px on a slide exported at 4×), with 67 points for
 * small Ω and 245 at Ω = 179.9° (2e-5 gave 203–611 points, each one more number to format and parse per frame).
 */
const DELTA_FLATNESS = 1e-4;
const MAX_REFINE_DEPTH = 14;

/**
 * δ(t) for t on [0, 1]: `steps` even intervals (t = ½, the inflection, is always a sample), each split further where the curve bends (the chord's
 * midpoint more than DELTA_FLATNESS from the curve), so the near-vertical rise at t → 0 for Ω → 180°
 * is followed as closely as the flat middle; plus the exact t* where the maximum sits.
 */
export function deltaCurve(omegaDeg: number, steps = 64): XY[] {
  const w = omegaDeg * RAD;
  const pts: XY[] = [{ x: 0, y: delta(0, w) }];
  const refine = (t0: number, y0: number, t1: number, y1: number, depth: number): void => {
    const tm = (t0 + t1) / 2;
    const ym = delta(tm, w);
    if (depth < MAX_REFINE_DEPTH && Math.abs(ym - (y0 + y1) / 2) > DELTA_FLATNESS) {
      refine(t0, y0, tm, ym, depth + 1);
      refine(tm, ym, t1, y1, depth + 1);
    } else {
      pts.push({ x: t1, y: y1 });
    }
  };
  for (let i = 0; i < steps; i++) {
    const t0 = i / steps;
    const t1 = (i + 1) / steps;
    refine(t0, pts[pts.length - 1]!.y, t1, delta(t1, w), 0);
  }
  // The peak and trough are exact points of the curve, so the drawn maximum is the true ε.
  const ts = maxErrorAt(w);
  pts.push({ x: ts, y: delta(ts, w) }, { x: 1 - ts, y: delta(1 - ts, w) });
  return pts.sort((p, q) => p.x - q.x);
}

/** The error of one piece of angle Ω (radians) in the chosen measure, for an arc cut in n pieces. */
export function measureOf(measure: Measure, pieceAngle: number, n: number): number {
  const e = maxError(pieceAngle);
  if (measure === 'time') return e / n;
  if (measure === 'angle') return (pieceAngle * e) / RAD; // degrees
  return e;
}

/** ε(Ω) over (0°, 180°) in the chosen measure. */
export function errorCurve(measure: Measure, steps = 360): XY[] {
  const pts: XY[] = [];
  for (let i = 1; i < steps; i++) {
    const d = (180 * i) / steps;
    pts.push({ x: d, y: measureOf(measure, d * RAD, 1) });
  }
  pts.push({ x: 179.9, y: measureOf(measure, 179.9 * RAD, 1) });
  return pts;
}

/**
 * The error after subdivision at tolerance τ (fraction) for every Ω: a sawtooth that rises with Ω and
 * drops where the planner adds pieces. The jumps are placed exactly (at Ω = k·Ω_max for uniform, at
 * 2^k·Ω_max for bisection), each drawn as a vertical step between two points at the same Ω.
 */
export function staircase(measure: Measure, tau: number, method: SubdivisionMethod, steps = 360): XY[] {
  const xs = new Set<number>();
  for (let i = 1; i < steps; i++) xs.add((180 * i) / steps);
  xs.add(179.9);
  const omax = planSubdivision(0.0001, tau, method).maxPieceAngle / RAD;
  const jumps: number[] = [];
  if (omax > 0 && omax < 180) {
    if (method === 'uniform') for (let k = 1; k * omax < 180 && jumps.length < 2000; k++) jumps.push(k * omax);
    else for (let k = 0; 2 ** k * omax < 180; k++) jumps.push(2 ** k * omax);
  }
  for (const j of jumps) xs.add(j);
  const pts: XY[] = [];
  for (const d of [...xs].sort((p, q) => p - q)) {
    const plan = planSubdivision(d * RAD, tau, method);
    if (jumps.includes(d)) {
      // left limit: the largest error this piece count allows, then the drop after the extra nodes
      pts.push({ x: d, y: measureOf(measure, plan.pieceAngle, plan.pieces) });
      const after = planSubdivision(Math.min(d * (1 + 1e-9), 179.9999) * RAD, tau, method);
      pts.push({ x: d, y: measureOf(measure, after.pieceAngle, after.pieces) });
    } else {
      pts.push({ x: d, y: measureOf(measure, plan.pieceAngle, plan.pieces) });
    }
  }
  return pts;
}

