/**
 * The app's state, declared once: one record per key gives its check, its default, its name in a link and
 * whether a link carries it. `State`, `DEFAULTS`, `SCHEMA` and the link keys are all generated from those
 * records, and the enum values (methods, measures, views, languages) are constant arrays that feed both the
 * checks and the controls. The store validates every patch through the checks and links are decoded through
 * them, so no bad value reaches a view.
 */

import { turnInPlane } from '../math/turn';

export const METHODS = ['bisect', 'uniform'] as const;
export const MEASURES = ['paper', 'time', 'angle'] as const;
export const LANGS = ['en', 'uk'] as const;
export const VIEWS = ['circle', 'sphere', 'rotation'] as const;
export type Method = (typeof METHODS)[number];
export type Measure = (typeof MEASURES)[number];
export type Lang = (typeof LANGS)[number];
export type View = (typeof VIEWS)[number];
// issue 15: the figure an embedded page shows alone ('none': the whole app)
export const EMBEDS = ['none', 'circle', 'delta', 'error', 'sphere', 'rotation', 'lab'] as const;
export type Embed = (typeof EMBEDS)[number];
export type Vec3 = [number, number, number];
export type AxisAngle = [number, number, number, number];

import { EXERCISE_IDS, TOUR_STEP_IDS, type ExerciseId } from '../lesson/ids';

export const TOL_MIN = 1e-6;
export const TOL_MAX = 40;

/** A check either accepts a value (possibly normalised) or rejects it with a reason (a `notice.reason.*` word). */
export type Reason = 'notNumber' | 'outOfRange' | 'notAllowed' | 'notVector' | 'zeroVector' | 'ambiguous';
export type Check<T> = (v: unknown) => { ok: true; value: T } | { ok: false; reason: Reason };

const ok = <T>(value: T) => ({ ok: true as const, value });
const bad = <R extends Reason>(reason: R) => ({ ok: false as const, reason });

/**
 * A number written in plain decimal: optional sign, digits with one decimal point, optional exponent.
 * Hexadecimal ("0x10"), binary ("0b101"), "Infinity" and group separators are refused. Numbers that
 * overflow ("1e999") are out of range, not "not a number"; "-0" reads as 0.
 */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

export type NumberRead = { ok: true; value: number } | { ok: false; reason: 'notNumber' | 'outOfRange' | 'ambiguous' };

/** Read a number from a link or a program (a point as decimal mark, no grouping); numbers pass through. */
export function readNumber(v: unknown): NumberRead {
  if (typeof v === 'number') return Number.isFinite(v) ? ok(v === 0 ? 0 : v) : Number.isNaN(v) ? bad('notNumber') : bad('outOfRange');
  if (typeof v !== 'string') return bad('notNumber');
  const s = v.trim();
  if (!DECIMAL.test(s)) return bad('notNumber');
  const n = Number(s);
  if (!Number.isFinite(n)) return bad('outOfRange');
  return ok(n === 0 ? 0 : n);
}

/**
 * Read a number as a person types it, in either language: a decimal point or a decimal comma ("2,5"),
 * spaces, an optional trailing "%" or "°". A comma followed by exactly three digits with no other mark
 * ("1,000") is ambiguous (a thousands separator in English, a decimal comma in Ukrainian) and refused.
 */
export function readTyped(text: string): NumberRead {
  let s = text.trim().replace(/\s*[%°]$/, '').replace(/[\s\u00a0\u202f]/g, '').replace(/^−/, '-');
  // "1,000" could be a thousand or one; "0,085" can only be a decimal (no group starts with 0)
  if (/^[+-]?[1-9]\d{0,2},\d{3}$/.test(s)) return bad('ambiguous');
  if ((s.match(/,/g) ?? []).length === 1 && !s.includes('.')) s = s.replace(',', '.');
  return readNumber(s);
}

/** Degrees wrapped into [0, 360). */
const angle: Check<number> = (v) => {
  const r = readNumber(v);
  if (!r.ok) return r;
  if (Math.abs(r.value) > 1e9) return bad('outOfRange');
  const n = r.value;
  if (n >= 0 && n < 360) return ok(n); // in range: kept exactly (adding 360 and back would move the last digit)
  const w = n - 360 * Math.floor(n / 360);
  return ok(w >= 360 || w === 0 ? 0 : w);
};

const range = (lo: number, hi: number): Check<number> => (v) => {
  const r = readNumber(v);
  if (!r.ok) return r;
  return r.value < lo || r.value > hi ? bad('outOfRange') : r;
};

const oneOf = <T extends string>(values: readonly T[]): Check<T> => (v) =>
  typeof v === 'string' && (values as readonly string[]).includes(v) ? ok(v as T) : bad('notAllowed');

const bool: Check<boolean> = (v) => {
  if (typeof v === 'boolean') return ok(v);
  if (v === '1' || v === 'true') return ok(true);
  if (v === '0' || v === 'false') return ok(false);
  return bad('notAllowed');
};

const parts = (v: unknown, n: number): number[] | undefined => {
  const list = Array.isArray(v) ? v : typeof v === 'string' ? v.split(',') : undefined;
  if (!list || list.length !== n) return undefined;
  const out = list.map(readNumber);
  return out.every((x) => x.ok) ? out.map((x) => (x as { value: number }).value) : undefined;
};

/** Below this length an axis or a direction has no direction to keep. */
const MIN_AXIS = 1e-9;

/**
 * A vector this close to unit length is kept as written. A derived pair is written with 12 decimals
 * (intents.ts, roundDerived), so its length is 1 only to about 1e-12; normalising it would bring back the
 * 17-digit noise the rounding removed. The maths core renormalises what is further than 1e-12 from unit.
 */
const UNIT_KEPT = 1e-10;

/**
 * p[0..2] divided by its length n, except that a vector already of unit length (to UNIT_KEPT) is kept as
 * it is: dividing again would move its last digits, so a checked value would not survive a second check.
 */
const unitKept = (p: number[], n: number): Vec3 =>
  (Math.abs(n - 1) <= UNIT_KEPT ? [p[0]!, p[1]!, p[2]!] : [p[0]! / n, p[1]! / n, p[2]! / n]);

/** A unit 3-vector: any finite non-zero vector, normalised. */
const unit3: Check<Vec3> = (v) => {
  const p = parts(v, 3);
  if (!p) return bad('notVector');
  const n = Math.hypot(p[0]!, p[1]!, p[2]!);
  if (!(n > MIN_AXIS) || !Number.isFinite(n)) return bad('zeroVector');
  return ok(unitKept(p, n));
};

/** Axis (x, y, z, non-zero, normalised) and angle in degrees, [-720, 720]. */
const axisAngle: Check<AxisAngle> = (v) => {
  const p = parts(v, 4);
  if (!p) return bad('notVector');
  const n = Math.hypot(p[0]!, p[1]!, p[2]!);
  if (!(n > MIN_AXIS) || !Number.isFinite(n)) return bad('zeroVector');
  if (Math.abs(p[3]!) > 720) return bad('outOfRange');
  return ok([...unitKept(p, n), p[3]!]);
};

/** A list of distinct views (an array, or names separated by commas). */
const viewList: Check<View[]> = (v) => {
  const list = Array.isArray(v) ? v : typeof v === 'string' ? (v === '' ? [] : v.split(',')) : undefined;
  if (!list || !list.every((x) => typeof x === 'string' && (VIEWS as readonly string[]).includes(x))) return bad('notAllowed');
  return ok([...new Set(list as View[])]);
};

// issue 10: the construction's steps, the plots, the projector palettes
/** The circle's construction revealed step by step: A, B, O → chord → E → F → M → K, K′, E′ → ticks → nodes. */
export const CONSTRUCTION_STEPS = 8;
export const PLOTS = ['delta', 'error'] as const;
export const PROJECTOR = ['light', 'dark'] as const;
export type Plot = (typeof PLOTS)[number];
export type Projector = (typeof PROJECTOR)[number];

/** A whole number in [lo, hi]. */
const intRange = (lo: number, hi: number): Check<number> => (v) => {
  const r = range(lo, hi)(v);
  return r.ok && !Number.isInteger(r.value) ? bad('notAllowed') : r;
};

/** A 3-vector scaled to unit length (the defaults are written with 4 decimals). */
const unit = (v: Vec3): Vec3 => {
  const n = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / n, v[1] / n, v[2] / n];
};

/** One state key: its check, its default, its name in a link, and whether a shared link carries it. */
interface KeyRecord<T> { check: Check<T>; default: T; url?: string; link: boolean }
const key = <T>(check: Check<T>, def: T, link: boolean, url?: string): KeyRecord<T> => ({ check, default: def, link, url });

/**
 * Every key of the state. Angles of A and B on the circle in degrees, [0, 360); t in [0, 1]; the tolerance
 * τ in percent, [TOL_MIN, TOL_MAX]; the sphere's A and B as unit 3-vectors; the rotation view's two
 * orientations as axis-angle (unit axis, angle in degrees). `playing` and `presenting` are session state,
 * never carried by a link.
 */
export const KEYS = {
  a: key(angle, 0, true),
  b: key(angle, 120, true),
  t: key(range(0, 1), 0.25, true),
  tol: key(range(TOL_MIN, TOL_MAX), 2, true),
  method: key(oneOf(METHODS), 'bisect' as Method, true),
  measure: key(oneOf(MEASURES), 'paper' as Measure, true),
  logScale: key(bool, false, true, 'log'),
  playing: key(bool, false, false),
  speed: key(range(0.1, 4), 1, false),
  corrected: key(bool, false, true),
  subdivision: key(bool, true, true, 'sub'),
  view: key(oneOf(VIEWS), 'circle' as View, true),
  sa: key(unit3, unit([0.8504, 0.4497, -0.2733]), true),
  // issue 11: B is 120° from A (in the plane of A and the earlier default), so every view opens at Ω = 120°
  sb: key(unit3, turnInPlane(unit([0.8504, 0.4497, -0.2733]), [-0.4715, 0.7009, 0.5352], (120 * Math.PI) / 180) as Vec3, true),
  qa: key(axisAngle, [0, 0, 1, 0] as AxisAngle, true),
  qb: key(axisAngle, [0, 0, 1, 120] as AxisAngle, true),
  longWay: key(bool, false, true, 'long'),
  lang: key(oneOf(LANGS), 'en' as Lang, true),
  presenting: key(bool, false, false),
  // issue 11: loop playback (in links); the views whose pair a link set explicitly (session only, see intents.ts)
  loop: key(bool, false, true),
  pinned: key(viewList, [] as View[], false),
  // issue 13: the piecewise point P with each piece's parameter corrected (our extension, not the paper's)
  cpw: key(bool, false, true),
  // issue 15: `#embed=circle` (delta, error, sphere, rotation, lab) shows that one figure, for an iframe
  embed: key(oneOf(EMBEDS), 'none' as Embed, true),
  // issue 10: the classroom stage. `step` reveals the construction (circle and sphere) up to that step (the last
  // step shows everything, so a link without it shows the whole figure); `plot` is the one plot the
  // projector layout shows beside the figure; `projector` is its palette (dark room or bright room).
  step: key(intRange(1, CONSTRUCTION_STEPS), CONSTRUCTION_STEPS, true),
  plot: key(oneOf(PLOTS), 'delta' as Plot, true),
  projector: key(oneOf(PROJECTOR), 'light' as Projector, false),
  // issue 12, the lesson: the guided tour's step (0 = no tour, 1… = step number) and the exercise opened by a link
  tour: key(intRange(0, TOUR_STEP_IDS.length), 0, true),
  ex: key(oneOf<ExerciseId | ''>(['', ...EXERCISE_IDS]), '' as ExerciseId | '', true),
  // issue 14: a tone follows δ(t) while t moves; descriptions are also spoken. Session only, never in a link:
  // sound and speech start only on a user action.
  tone: key(bool, false, false),
  voice: key(bool, false, false),
} as const;

type Keys = typeof KEYS;
export type State = { [K in keyof Keys]: Keys[K] extends KeyRecord<infer T> ? T : never };
export type StateKey = keyof State;

const entries = Object.entries(KEYS) as Array<[StateKey, KeyRecord<unknown>]>;

export const DEFAULTS: Readonly<State> = Object.freeze(Object.fromEntries(entries.map(([k, r]) => [k, r.default]))) as State;
export const SCHEMA = Object.fromEntries(entries.map(([k, r]) => [k, r.check])) as { [K in StateKey]: Check<State[K]> };
/** Keys that a shared link carries, in the order a link writes them. */
export const URL_KEYS: readonly StateKey[] = entries.filter(([, r]) => r.link).map(([k]) => k);
/** A key's name in a link (most keys use their own name). */
export const urlName = (k: StateKey): string => KEYS[k].url ?? k;

/** A rejected value, for the notice that the interface shows. `value` is raw text: render it as text only. */
export interface Rejection {
  key: string;
  value: string;
  reason: Reason | 'unknownKey' | 'tooLong';
}

const MAX_HASH = 2000;

/**
 * decodeHash(hash) reads a location hash ("#a=0&b=120…") into a patch. Never throws: every invalid, unknown
 * or hostile entry is dropped and listed in `rejected`. `patch` holds only what the link says; `full` is the
 * state the link describes, every link key it leaves out (or that is invalid) at its default, so opening a
 * link always gives exactly the view it describes.
 */
export function decodeHash(hash: string): { patch: Partial<State>; full: Partial<State>; rejected: Rejection[] } {
  const patch: Partial<State> = {};
  const rejected: Rejection[] = [];
  let text = typeof hash === 'string' ? hash : '';
  if (text.length > MAX_HASH) {
    rejected.push({ key: '#', value: text.slice(0, 40), reason: 'tooLong' });
    text = text.slice(0, MAX_HASH);
  }
  let params: URLSearchParams | null = null;
  try {
    params = new URLSearchParams(text.replace(/^#/, ''));
  } catch {
    rejected.push({ key: '#', value: text.slice(0, 40), reason: 'notAllowed' });
  }
  const byName = new Map<string, StateKey>(URL_KEYS.map((k) => [urlName(k), k]));
  for (const [name, raw] of params ?? []) {
    const k = byName.get(name);
    if (!k) {
      if (name !== '') rejected.push({ key: name.slice(0, 40), value: raw.slice(0, 40), reason: 'unknownKey' });
      continue;
    }
    const res = (SCHEMA[k] as Check<unknown>)(raw);
    if (res.ok) (patch as Record<string, unknown>)[k] = res.value;
    else rejected.push({ key: name, value: raw.slice(0, 40), reason: res.reason });
  }
  const full: Partial<State> = {};
  for (const k of URL_KEYS) (full as Record<string, unknown>)[k] = k in patch ? patch[k] : DEFAULTS[k];
  return { patch, full, rejected };
}

/**
 * A number for a link: the shortest text that reads back to the same double (ECMAScript's Number-to-String
 * is exactly that), so a link never moves a value, however close to a boundary it is.
 */
export const numText = (x: number): string => String(x === 0 ? 0 : x);

const sameValue = (v: unknown, d: unknown): boolean =>
  Array.isArray(v) && Array.isArray(d) ? v.length === d.length && v.every((x, i) => Object.is(x, d[i])) : Object.is(v, d);

/** encodeHash(state) writes the link keys that differ from their defaults (plus a, b, t always). */
export function encodeHash(state: Readonly<State>): string {
  const out: string[] = [];
  for (const k of URL_KEYS) {
    const v = state[k] as unknown;
    if (sameValue(v, DEFAULTS[k]) && k !== 'a' && k !== 'b' && k !== 't') continue;
    let s: string;
    if (Array.isArray(v)) s = (v as number[]).map(numText).join(',');
    else if (typeof v === 'boolean') s = v ? '1' : '0';
    else if (typeof v === 'number') s = numText(v);
    else s = String(v);
    out.push(`${urlName(k)}=${encodeURIComponent(s).replace(/%2C/g, ',')}`);
  }
  return `#${out.join('&')}`;
}

/** The full link to a state: this page's address with the state's hash. */
export function linkFor(state: Readonly<State>, href: string = typeof location !== 'undefined' ? location.href : ''): string {
  return href.replace(/#.*$/, '') + encodeHash(state);
}
