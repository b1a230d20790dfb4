/**
 * The one derive stage: every value a view draws, built once per store flush from the state. Each derived
 * value names its inputs (state keys or other derived values, as PhET's DerivedProperty does) and is
 * recomputed only when one of them changed; views receive `(model, changed)` and never call the maths
 * themselves. There is one cache of subdivision nodes, for whichever pair the active view shows.
 */
import {
  angleBetween, angularError, circleConstruction, localConstruction, type LocalConstruction, construction, deltaCurve, errorCurve, FAMILY_DEG, isMathError, maxAngleForError,
  maxError, measureOf, nlerpInto, piecewiseNlerpInto, planSubdivision, quatFromAxisAngle, shortestPath, slerpInto,
  SMALL_ANGLE_T_STAR, staircase, subdivide, unitAngle,
  type CircleConstruction, type Construction, type ConstructionStatus, type Point2, type Quat, type SubdivisionPlan, type XY, type Knot,
} from '../math';
import { correctedPiecewiseInto, pieceCoeff } from '../math/cpiecewise';
import { MAX_DRAWN_NODES } from '../math/thresholds';
import type { State, StateKey } from './schema';

const RAD = Math.PI / 180;

export interface Plan {
  plan: SubdivisionPlan | null;
  /** Why planning failed (an antipodal pair, too many pieces): a MathError code. */
  error: string | null;
}

/** Equal-t ticks on the arc, and the great-circle arc itself, for the pair on screen (A and B only). */
/** The arc sampled for drawing (empty where a view draws it itself, as the circle does) and the equal-t ticks. */
export interface ArcModel { arc: number[][]; slerpTicks: number[][]; nlerpTicks: number[][] }

/** The rotation view: the quaternion path, the turn it makes, and the three orientations at t. */
export interface RotationModel {
  qa: Quat;
  /** The end the path heads for: qB, or −qB when taking the long way. */
  target: Quat;
  /** The angle on S³ of the path taken, and the turn of the object (twice that). */
  arc: number;
  rotation: number;
  antipodal: boolean;
}

export interface RotationPose { slerp: Quat; nlerp: Quat; piecewise: Quat; gap: number }

/** The piecewise-nlerp point at t on the active view's pair, and its angle to the slerp point (radians). */
export interface Piecewise { point: number[]; gap: number }

export interface DeltaPlotModel {
  family: Array<{ omega: number; points: Knot[] }>;
  current: Knot[] | null;
}

export interface ErrorPlotModel {
  curve: XY[];
  stairs: XY[] | null;
  /** Ω_max(τ) in degrees. */
  omegaMax: number;
  /** The active pair's error before and after subdivision, in the chosen measure (null when undefined). */
  current: number | null;
  currentAfter: number | null;
}

/** The paper's worked example and the numbers the lesson quotes, all from the maths core. */
export interface Figures {
  e30: number;
  e60: number;
  e120: number;
  /** ε(120°) / ε(60°): the exact form of the paper's "4.5 times". */
  ratio: number;
  smallAngleTStar: number;
}

export interface Model {
  state: Readonly<State>;
  circle: CircleConstruction;
  circleArc: ArcModel;
  sphere: Construction;
  sphereArc: ArcModel;
  /** The parts of the arc F and M have covered so far on the sphere (F's follows F, ahead or behind). */
  sphereTrails: { slerp: number[][]; nlerp: number[][]; count: number };
  rotation: RotationModel;
  rotationConstruction: Construction;
  /** The pair the current view shows (circle, sphere, or quaternions on S³): plots and readouts follow it. */
  active: Construction | CircleConstruction;
  omegaDeg: number;
  activeStatus: ConstructionStatus;
  plan: Plan;
  /** Subdivision nodes of the active pair (empty when off-screen, failed, or more than MAX_DRAWN_NODES). */
  nodes: number[][];
  piecewise: Piecewise | null;
  pose: RotationPose;
  deltaPlot: DeltaPlotModel;
  errorPlot: ErrorPlotModel;
  figures: Figures;
  /** issue 10: the circle's construction in M's frame, for the lens (null unless 0 < Ω < 180° on the circle). */
  circleLens: CircleLens | null;
}

/** The circle's construction seen from M (exact offsets, src/math/lens.ts) and the largest gaps over t. */
export interface CircleLens {
  local: LocalConstruction;
  /** Equal pieces P is computed on (1 without subdivision). */
  pieces: number;
  /** The largest angle F–M over t, and P–M with the pieces (radians). */
  gapF: number;
  gapP: number;
}

export type ModelKey = Exclude<keyof Model, 'state'>;
export type Changed = ReadonlySet<StateKey | ModelKey>;

interface Node<K extends ModelKey> {
  inputs: ReadonlyArray<StateKey | ModelKey>;
  compute(s: Readonly<State>, m: Model): Model[K];
}

const ARC_N = 129;
const TICKS = 21;

/** Points of the arc from A to B at n equal steps of t (slerp) and, for ticks, nlerp's points at the same t. */
function arcModel(A: ReadonlyArray<number>, B: ReadonlyArray<number>, ok: boolean, arcPoints = ARC_N): ArcModel {
  const n = A.length;
  const make = (count: number) => Array.from({ length: count }, () => new Array<number>(n).fill(0));
  if (!ok) return { arc: [], slerpTicks: [], nlerpTicks: [] };
  const out = { arc: make(arcPoints), slerpTicks: make(TICKS), nlerpTicks: make(TICKS) };
  out.arc.forEach((p, i) => slerpInto(p, A, B, i / (ARC_N - 1)));
  out.slerpTicks.forEach((p, i) => slerpInto(p, A, B, i / (TICKS - 1)));
  out.nlerpTicks.forEach((p, i) => nlerpInto(p, A, B, i / (TICKS - 1)));
  return out;
}

const planOf = (omega: number, tolPercent: number, method: State['method']): Plan => {
  try {
    return { plan: planSubdivision(omega, tolPercent / 100, method), error: null };
  } catch (e) {
    if (isMathError(e)) return { plan: null, error: e.code };
    throw e;
  }
};

// Buffers the per-t values are written into (no allocation while t moves).
const trailBuf = { slerp: Array.from({ length: ARC_N }, () => [0, 0, 0]), nlerp: Array.from({ length: ARC_N }, () => [0, 0, 0]) };
const poseBuf: RotationPose = { slerp: [1, 0, 0, 0], nlerp: [1, 0, 0, 0], piecewise: [1, 0, 0, 0], gap: 0 };

/** The derived values in dependency order: each names its inputs and is recomputed only when one changed. */
const NODES: { [K in ModelKey]: Node<K> } = {
  circle: { inputs: ['a', 'b', 't'], compute: (s) => circleConstruction(s.a * RAD, s.b * RAD, s.t) },
  // the circle draws its arc as an SVG arc: only the ticks are sampled (the sphere needs the polyline)
  circleArc: { inputs: ['a', 'b'], compute: (_, m) => arcModel(m.circle.A, m.circle.B, m.circle.status === 'ok', 0) },
  sphere: { inputs: ['sa', 'sb', 't'], compute: (s) => construction(s.sa, s.sb, s.t) },
  sphereArc: { inputs: ['sa', 'sb'], compute: (s, m) => arcModel(s.sa, s.sb, m.sphere.status === 'ok') },
  sphereTrails: {
    inputs: ['sphere'],
    compute: (s, m) => {
      const c = m.sphere;
      if (c.status !== 'ok') return { slerp: trailBuf.slerp, nlerp: trailBuf.nlerp, count: 0 };
      const count = Math.max(2, Math.round(c.t * (ARC_N - 1)) + 1);
      // F's own angle from A: behind M before t = ½, ahead of it after
      const tf = unitAngle(s.sa, c.F) / c.omega;
      for (let i = 0; i < count; i++) {
        slerpInto(trailBuf.slerp[i]!, s.sa, s.sb, (c.t * i) / (count - 1));
        slerpInto(trailBuf.nlerp[i]!, s.sa, s.sb, (tf * i) / (count - 1));
      }
      return { slerp: trailBuf.slerp, nlerp: trailBuf.nlerp, count };
    },
  },
  rotation: {
    inputs: ['qa', 'qb', 'longWay'],
    compute: (s) => {
      const qa = quatFromAxisAngle(s.qa.slice(0, 3), s.qa[3] * RAD);
      const near = shortestPath(qa, quatFromAxisAngle(s.qb.slice(0, 3), s.qb[3] * RAD));
      const target = (s.longWay ? near.map((x) => -x) : near) as Quat;
      const arc = angleBetween(qa, target);
      return { qa, target, arc, rotation: 2 * arc, antipodal: construction(qa, target, 0).status === 'antipodal' };
    },
  },
  rotationConstruction: { inputs: ['rotation', 't'], compute: (s, m) => construction(m.rotation.qa, m.rotation.target, s.t) },
  active: {
    inputs: ['view', 'circle', 'sphere', 'rotationConstruction'],
    compute: (s, m) => (s.view === 'sphere' ? m.sphere : s.view === 'rotation' ? m.rotationConstruction : m.circle),
  },
  omegaDeg: { inputs: ['active'], compute: (_, m) => m.active.omega / RAD },
  activeStatus: { inputs: ['active'], compute: (_, m) => m.active.status },
  plan: {
    inputs: ['omegaDeg', 'activeStatus', 'tol', 'method'],
    compute: (s, m) => (m.active.status === 'antipodal' ? { plan: null, error: 'antipodal' } : planOf(m.active.omega, s.tol, s.method)),
  },
  nodes: {
    inputs: ['view', 'a', 'b', 'sa', 'sb', 'rotation', 'plan'],
    compute: (s, m) => {
      const p = m.plan.plan;
      if (!p || p.pieces + 1 > MAX_DRAWN_NODES) return [];
      const [A, B]: [ReadonlyArray<number>, ReadonlyArray<number>] = s.view === 'sphere' ? [s.sa, s.sb]
        : s.view === 'rotation' ? [m.rotation.qa, m.rotation.target] : [m.circle.A, m.circle.B];
      try {
        return subdivide(A, B, p);
      } catch {
        return [];
      }
    },
  },
  piecewise: {
    inputs: ['nodes', 't', 'active', 'cpw'],
    compute: (s, m) => {
      if (m.nodes.length < 2 || m.active.status !== 'ok') return null;
      const out = new Array<number>(m.nodes[0]!.length).fill(0);
      // issue 13: corrected pieces put P within cpwPieceError(Ω′) of M instead of Ω′·ε(Ω′)
      const point = s.cpw ? correctedPiecewiseInto(out, m.nodes, pieceCoeff(m.active.omega / (m.nodes.length - 1)), s.t) : piecewiseNlerpInto(out, m.nodes, s.t);
      return { point, gap: unitAngle(point, m.active.M) };
    },
  },
  pose: {
    inputs: ['rotationConstruction', 'nodes', 'view', 'cpw'],
    compute: (s, m) => {
      const { qa, target } = m.rotation;
      const t = m.rotationConstruction.t;
      slerpInto(poseBuf.slerp, qa, target, t);
      nlerpInto(poseBuf.nlerp, qa, target, t);
      if (s.view === 'rotation' && m.nodes.length >= 2 && s.cpw) correctedPiecewiseInto(poseBuf.piecewise, m.nodes, pieceCoeff(m.rotation.arc / (m.nodes.length - 1)), t);
      else if (s.view === 'rotation' && m.nodes.length >= 2) piecewiseNlerpInto(poseBuf.piecewise, m.nodes, t);
      else nlerpInto(poseBuf.piecewise, qa, target, t);
      // the turn between the slerp and nlerp orientations is twice their angle on S³
      // a new record over the same buffers: the quaternions are written in place, the record marks the change
      return { ...poseBuf, gap: m.rotation.antipodal ? 0 : 2 * unitAngle(poseBuf.slerp, poseBuf.nlerp) };
    },
  },
  deltaPlot: {
    inputs: ['omegaDeg', 'activeStatus'],
    compute: (_, m) => ({ family: familyCurves(), current: m.active.status === 'ok' ? deltaCurve(m.omegaDeg) : null }),
  },
  errorPlot: {
    inputs: ['measure', 'tol', 'method', 'subdivision', 'omegaDeg', 'activeStatus', 'plan'],
    compute: (s, m) => {
      const ok = m.active.status === 'ok';
      const p = m.plan.plan;
      return {
        curve: errorCurveFor(s.measure),
        stairs: s.subdivision ? staircaseFor(s.measure, s.tol, s.method) : null,
        omegaMax: omegaMaxFor(s.tol),
        current: ok ? measureOf(s.measure, m.active.omega, 1) : null,
        currentAfter: ok && p && s.subdivision ? measureOf(s.measure, p.pieceAngle, p.pieces) : null,
      };
    },
  },
  circleLens: {
    inputs: ['circle', 'view', 'subdivision', 'plan'],
    compute: (s, m) => {
      const c = m.circle;
      if (s.view !== 'circle' || c.status !== 'ok') return null;
      const p = m.plan.plan;
      const pieces = s.subdivision && p && p.pieces > 1 ? p.pieces : 1;
      return { local: localConstruction(c.omega, c.t, pieces), pieces, gapF: angularError(c.omega), gapP: pieces > 1 ? angularError(c.omega / pieces) : 0 };
    },
  },
  figures: {
    inputs: [],
    compute: () => {
      const e60 = maxError(60 * RAD);
      const e120 = maxError(120 * RAD);
      return { e30: maxError(30 * RAD), e60, e120, ratio: e120 / e60, smallAngleTStar: SMALL_ANGLE_T_STAR };
    },
  },
};

/** Cache the last result of f for arguments equal by Object.is (curves that depend on a few settings only). */
function memo<A extends unknown[], R>(f: (...args: A) => R): (...args: A) => R {
  let last: A | undefined;
  let value: R;
  return (...args: A) => {
    if (!last || args.length !== last.length || args.some((x, i) => !Object.is(x, last![i]))) {
      value = f(...args);
      last = args;
    }
    return value;
  };
}

const familyCurves = memo((): Array<{ omega: number; points: Knot[] }> => FAMILY_DEG.map((w) => ({ omega: w, points: deltaCurve(w) })));
const errorCurveFor = memo((m: State['measure']): XY[] => errorCurve(m));
const staircaseFor = memo((m: State['measure'], tolPercent: number, method: State['method']): XY[] => staircase(m, tolPercent / 100, method));
const omegaMaxFor = memo((tolPercent: number): number => maxAngleForError(tolPercent / 100) / RAD);

export interface Derive {
  /** The model for `state`, given the keys changed since the last call (null: compute everything). */
  update(state: Readonly<State>, changed: ReadonlySet<StateKey> | null): { model: Model; changed: Changed };
  /** How many times each value was computed (the derive tests read it). */
  readonly counts: Readonly<Record<ModelKey, number>>;
}

export function createDerive(): Derive {
  let model: Model | null = null;
  const counts = Object.fromEntries(Object.keys(NODES).map((k) => [k, 0])) as Record<ModelKey, number>;
  return {
    counts,
    update(state, changedKeys) {
      const changed = new Set<StateKey | ModelKey>(changedKeys ?? []);
      const first = model === null || changedKeys === null;
      const next = { ...(model ?? {}), state } as Model;
      for (const name of Object.keys(NODES) as ModelKey[]) {
        const node = NODES[name] as Node<typeof name>;
        if (!first && !node.inputs.some((i) => changed.has(i))) continue;
        const value = node.compute(state, next);
        counts[name]++;
        // a recomputed value equal to the last one (a number, a status) changes nothing downstream
        if (!first && Object.is(value, next[name])) continue;
        (next as unknown as Record<string, unknown>)[name] = value;
        changed.add(name);
      }
      model = next;
      return { model: next, changed };
    },
  };
}

/** derive(state): the whole model for one state, computed from scratch (tests, exports, the lesson). */
export function derive(state: Readonly<State>): Model {
  return createDerive().update(state, null).model;
}

export type { Point2 };
