/** The plots' curves as pure functions of the maths: no DOM here. Angles in the data are degrees. */
import { delta, deltaSlopeUnchecked, maxError, maxErrorAt } from './lag';
import { planSubdivision, type SubdivisionMethod } from './subdivide';

/** The three ways to measure the error of one nlerp: the paper's (per piece), global time, and angle. */
export type Measure = 'paper' | 'time' | 'angle';

export const FAMILY_DEG = [30, 60, 90, 120, 150, 170] as const;
const RAD = Math.PI / 180;

export interface XY { x: number; y: number }

/**
 * A point of δ(t) with the curve's slope there: consecutive knots are joined by the cubic Hermite segment
 * through both points with both slopes (a cubic Bézier with control points a third of the way along each
 * tangent), which follows δ far more closely per point than a chord does.
 */
export interface Knot extends XY { dy: number }

/** The cubic Hermite segment from knot a to knot b at fraction u ∈ [0, 1] of the interval. */
export function hermiteAt(a: Knot, b: Knot, u: number): number {
  const h = b.x - a.x;
  const u2 = u * u;
  const u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a.y + (u3 - 2 * u2 + u) * h * a.dy + (-2 * u3 + 3 * u2) * b.y + (u3 - u2) * h * b.dy;
}

/**
 * How far (in δ) a Hermite segment may stray from the curve: 1e-4 is 0.04 px on the plot's 480 × 300 drawing
 * (0.16 px on a slide exported at 4×), the same bound the chords it replaces had. A segment's error is
 * largest near its middle (it vanishes with its slope at both ends), so the middle is checked, against 0.9 of
 * the bound for the segments whose error peaks a little off it. That takes 7 knots up to Ω = 60°, 13 at 120°,
 * 19 at 150° and 45 at 179.9° (up to 79 closer to 180°), where the chords needed 67–245 points: each point is
 * numbers to format and parse, in every frame of a drag.
 */
const DELTA_TOLERANCE = 1e-4;
const MIDDLE_CHECK = 0.9 * DELTA_TOLERANCE;
/**
 * Splits stop 20 halvings below a start interval (t steps of 2.4e-7): only for Ω within ~1e-8° of 180°, whose
 * rise at t → 0 is narrower still, is δ then missed by more than the bound, and by under 0.02 px as drawn.
 */
const MAX_REFINE_DEPTH = 20;
/** The starting knots: t = ½ (the inflection) is one of them. */
const START_STEPS = 4;

/**
 * δ(t) for t on [0, 1] as Hermite knots: START_STEPS even intervals plus the exact t* and 1 − t* where the
 * maximum and minimum sit (so the drawn peak is the true ε, with slope 0), each interval split at its middle
 * while the segment misses δ there by more than MIDDLE_CHECK, so the near-vertical rise at t → 0 for
 * Ω → 180° is followed as closely as the flat middle.
 */
export function deltaCurve(omegaDeg: number): Knot[] {
  const w = omegaDeg * RAD;
  const knot = (t: number): Knot => ({ x: t, y: delta(t, w), dy: deltaSlopeUnchecked(t, w) });
  const ts = maxErrorAt(w);
  const starts: number[] = [];
  for (let i = 0; i <= START_STEPS; i++) starts.push(i / START_STEPS);
  starts.push(ts, 1 - ts);
  starts.sort((p, q) => p - q);
  const pts: Knot[] = [knot(starts[0]!)];
  const refine = (a: Knot, b: Knot, depth: number): void => {
    const m = knot((a.x + b.x) / 2);
    if (depth < MAX_REFINE_DEPTH && Math.abs(hermiteAt(a, b, 0.5) - m.y) > MIDDLE_CHECK) {
      refine(a, m, depth + 1);
      refine(m, b, depth + 1);
    } else {
      pts.push(b);
    }
  };
  for (let i = 1; i < starts.length; i++) {
    if (starts[i]! - starts[i - 1]! < 1e-12) continue; // t* on a grid point
    refine(pts[pts.length - 1]!, knot(starts[i]!), 0);
  }
  return pts;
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

