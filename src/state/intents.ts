/**
 * Every user intent as one pure function from the state to a patch: buttons, keys, the clock, the lesson's
 * demos and the tour all call these, so the same intent does the same thing whichever control asked for it.
 * Each is aware of the view on screen: "set Ω to 60°" moves B on the circle, turns B within the plane of A
 * and B on the sphere, and sets the turn between the two orientations in the rotation view.
 *
 * An intent never touches the DOM or the store: `store.set(intent(store.get()))` applies it, and a test
 * can call it on any state.
 */
import { angleBetween, quatFromAxisAngle, quatToAxisAngle, relativeTurn, turnInPlane, withTurn } from '../math';
import { DEFAULTS, LANGS, linkFor, VIEWS, type AxisAngle, type State, type StateKey, type Vec3, type View } from './schema';
import { PAPER_EXAMPLE } from './examples';

export type Patch = Partial<State>;
export type Intent = (s: Readonly<State>) => Patch;

const RAD = Math.PI / 180;

/** The Ω presets of the lesson, in degrees (keys 1–6). */
export const PRESETS = [30, 60, 90, 120, 170, 180] as const;
/** `[` and `]` move Ω by this many degrees, on a grid of this step. */
export const OMEGA_STEP = 5;
/** The arrow keys and the step buttons move t by this much, on a grid of this step. */
export const T_STEP = 0.05;
/** Ω of every view lies in [0°, 180°]. */
export const OMEGA_MAX = 180;
/** A preset counts as the current Ω within this many degrees. */
const PRESET_MATCH = 1e-6;

/** The state keys that hold each view's pair. */
export const PAIR_KEYS: Record<View, readonly StateKey[]> = { circle: ['a', 'b'], sphere: ['sa', 'sb'], rotation: ['qa', 'qb'] };

/** Apply intents one after another, each seeing the state the previous ones left; returns the combined patch. */
export function chain(s: Readonly<State>, ...intents: Intent[]): Patch {
  let cur: Readonly<State> = s;
  let patch: Patch = {};
  for (const f of intents) {
    const p = f(cur);
    cur = { ...cur, ...p };
    patch = { ...patch, ...p };
  }
  return patch;
}

/** Remove rounding noise below 1e-13 from a value near a multiple of 1e-9 (0.6000000000000001 → 0.6). */
const tidy = (x: number): number => {
  const r = Math.round(x * 1e9) / 1e9;
  return Math.abs(x - r) < 1e-13 ? (r === 0 ? 0 : r) : x;
};

const quatOf = (q: AxisAngle) => quatFromAxisAngle(q.slice(0, 3), q[3] * RAD);

/** Where B lies from A on the circle: +1 counter-clockwise (the short way), −1 clockwise. */
function circleSide(s: Readonly<State>): 1 | -1 {
  const diff = (((s.b - s.a) % 360) + 360) % 360;
  return diff > 180 ? -1 : 1;
}

/**
 * omegaOf(s, view) is the angle, in degrees in [0, 180], that the presets, `[` `]` and the Ω field set in
 * that view: ∠AOB on the circle and on the sphere, and the turn between the two orientations (the shorter
 * way) in the rotation view.
 */
export function omegaOf(s: Readonly<State>, view: View = s.view): number {
  if (view === 'sphere') return angleBetween(s.sa, s.sb) / RAD;
  if (view === 'rotation') return relativeTurn(quatOf(s.qa), quatOf(s.qb)).angle / RAD;
  const diff = (((s.b - s.a) % 360) + 360) % 360;
  return diff > 180 ? 360 - diff : diff;
}

/**
 * setOmega(s, deg, view): the patch that makes that view's Ω equal to deg (clamped to [0, 180]), keeping
 * its first point or orientation where it is: on the circle B moves to A ± Ω on the side it was on; on
 * the sphere B turns within the plane of A and B; in the rotation view qB becomes qA turned by Ω about
 * the axis of the turn from qA to qB.
 */
export function setOmega(s: Readonly<State>, deg: number, view: View = s.view): Patch {
  if (!Number.isFinite(deg)) return {};
  const w = Math.min(OMEGA_MAX, Math.max(0, deg));
  if (view === 'circle') return { b: s.a + circleSide(s) * w };
  if (view === 'sphere') return { sb: turnInPlane(s.sa, s.sb, w * RAD) as Vec3 };
  const qbAxis = s.qb.slice(0, 3);
  const identityStart = Math.abs(s.qa[3] % 360) === 0;
  if (identityStart) {
    // qA is no turn at all: qB is the turn itself, written exactly (axis of the turn, angle Ω)
    const { axis } = relativeTurn(quatOf(s.qa), quatOf(s.qb));
    const u = axis ?? (qbAxis as Vec3);
    return { qb: [tidy(u[0]), tidy(u[1]), tidy(u[2]), w] };
  }
  const q = withTurn(quatOf(s.qa), quatOf(s.qb), w * RAD, qbAxis);
  const { axis, angle } = quatToAxisAngle(q);
  const deg2 = angle / RAD;
  if (deg2 === 0) return { qb: [qbAxis[0]!, qbAxis[1]!, qbAxis[2]!, 0] };
  return { qb: [tidy(axis[0]), tidy(axis[1]), tidy(axis[2]), tidy(deg2)] };
}

/** `]` (dir = 1) and `[` (dir = −1): Ω to the next multiple of 5° up or down, stopping at 0° and 180°. */
export function nudgeOmega(s: Readonly<State>, dir: 1 | -1): Patch {
  const cur = omegaOf(s);
  const k = cur / OMEGA_STEP;
  const next = dir > 0 ? (Math.floor(k + 1e-9) + 1) * OMEGA_STEP : (Math.ceil(k - 1e-9) - 1) * OMEGA_STEP;
  const w = Math.min(OMEGA_MAX, Math.max(0, next));
  if (Math.abs(w - cur) < 1e-12) return {};
  return setOmega(s, w);
}

/** A preset: Ω = deg in the view on screen (the rotation view sets the turn, it never switches view). */
export const preset = (s: Readonly<State>, deg: number): Patch => setOmega(s, deg);

/** The preset equal to the current Ω of the view on screen, if any (to highlight it). */
export function matchingPreset(s: Readonly<State>, view: View = s.view): number | null {
  const w = omegaOf(s, view);
  return PRESETS.find((p) => Math.abs(p - w) < PRESET_MATCH) ?? null;
}

/** t moved dir steps of 0.05, snapped to the 0.05 grid and kept in [0, 1]; stepping pauses playback. */
export function stepT(s: Readonly<State>, dir: number): Patch {
  const next = Math.round((s.t + dir * T_STEP) / T_STEP) * T_STEP;
  return { t: Math.min(1, Math.max(0, Math.round(next * 1e9) / 1e9)), playing: false };
}

/** t set directly (the slider, a typed value); pauses playback. Out-of-range values are the field's to refuse. */
export const setT = (_s: Readonly<State>, t: number): Patch => ({ t, playing: false });

/** Play or pause; playing again from the end starts over at t = 0. */
export function togglePlay(s: Readonly<State>): Patch {
  return { playing: !s.playing, ...(s.t >= 1 && !s.playing ? { t: 0 } : {}) };
}

/** The end of a pass: start over when looping, otherwise stop at t = 1. */
const atEnd = (s: Readonly<State>, over: number): Patch => (s.loop ? { t: Math.min(1, Math.max(0, over)) } : { t: 1, playing: false });

/** One frame of playback, dt seconds: a pass takes 4 s at speed 1. */
export function advance(s: Readonly<State>, dt: number): Patch {
  if (!s.playing) return {};
  const t = s.t + (dt * s.speed) / 4;
  return t >= 1 ? atEnd(s, t - 1) : { t };
}

/** One step of playback with reduced motion: t jumps by 0.05. */
export function advanceStep(s: Readonly<State>): Patch {
  if (!s.playing) return {};
  if (s.t >= 1) return atEnd(s, 0);
  const t = Math.min(1, Math.round((s.t + T_STEP) / T_STEP) * T_STEP);
  return t >= 1 && !s.loop ? { t: 1, playing: false } : { t: Math.round(t * 1e9) / 1e9 };
}

/**
 * Switch the figure to view v keeping the current Ω: v's pair is turned to the Ω of the view on screen,
 * unless a link set v's pair explicitly (a pin), in which case the link's pair is shown and the pin is used up.
 */
export function switchView(s: Readonly<State>, v: View): Patch {
  if (v === s.view) return {};
  if (s.pinned.includes(v)) return { view: v, pinned: s.pinned.filter((x) => x !== v) };
  return { view: v, ...alignedPair(s, v) };
}

/**
 * Two views show the same Ω within this many degrees: below it a switch does not turn the other pair, and a
 * link's pair needs no pin. It is far above the rounding of a derived pair (roundDerived, ≤ 1e-9°), so a
 * rounded pair never counts as a different Ω and never makes a switch re-derive the pair the user set.
 */
export const ALIGN_DEG = 1e-6;

/**
 * Derived pairs are written on these grids: 1e-12 for a unit vector's components, 1e-9° for angles: at
 * most 12 significant digits, and Ω moves by less than 1e-9° (the circle's 1e-9° is 2e-11 of its radius).
 */
const UNIT_GRID = 1e12;
const DEG_GRID = 1e9;
/** Nearest multiple of 1/grid (k/grid is the double nearest that decimal, so a link writes it short). */
const onGrid = (x: number, grid: number): number => {
  const r = Math.round(x * grid) / grid;
  return r === 0 ? 0 : r;
};
/** Degrees wrapped into [0, 360) and put on the 1e-9° grid (360 wraps to 0). */
const degOnGrid = (x: number): number => {
  const r = onGrid(x - 360 * Math.floor(x / 360), DEG_GRID);
  return r >= 360 ? 0 : r;
};

/**
 * A pair derived for view v (turned to Ω = w for a switch or a link, not set by the user), rounded to a
 * precision no figure can show, so a link does not carry 17-digit noise for it: the second point's angle
 * to 1e-9°, a unit vector's components to 1e-12 (the first point is kept: it is the user's, or the default).
 * Kept exact near 0° and 180° (within 1e-6°), where rounding could turn a near-opposite pair into an
 * opposite one, and whenever the rounded pair would be more than 1e-9° away from w.
 */
function roundDerived(s: Readonly<State>, v: View, w: number, p: Patch): Patch {
  if (!(w > ALIGN_DEG && w < OMEGA_MAX - ALIGN_DEG)) return p;
  let r: Patch;
  if (v === 'circle' && p.b !== undefined) r = { b: degOnGrid(p.b) };
  else if (v === 'sphere' && p.sb) r = { sb: p.sb.map((x) => onGrid(x, UNIT_GRID)) as Vec3 };
  else if (v === 'rotation' && p.qb) r = { qb: [onGrid(p.qb[0], UNIT_GRID), onGrid(p.qb[1], UNIT_GRID), onGrid(p.qb[2], UNIT_GRID), onGrid(p.qb[3], DEG_GRID)] };
  else return p;
  return Math.abs(omegaOf({ ...s, ...r }, v) - w) <= 1e-9 ? r : p;
}

/** View v's pair turned to the Ω of the view on screen ({} when it is already there), rounded (roundDerived). */
function alignedPair(s: Readonly<State>, v: View): Patch {
  const w = omegaOf(s);
  if (Math.abs(omegaOf(s, v) - w) < ALIGN_DEG) return {};
  return roundDerived(s, v, w, setOmega(s, w, v));
}

/**
 * The state a link should carry: the pairs of the views not on screen as the reader would see them after
 * switching (turned to the current Ω, and rounded as switchView rounds them), so that a link always opens
 * the views its author would see.
 */
export function linkState(s: Readonly<State>): State {
  let out: State = { ...s };
  for (const v of VIEWS) if (v !== s.view && !s.pinned.includes(v)) out = { ...out, ...alignedPair(s, v) };
  return out;
}

/** The link to share for a state (copy link, exports, the share dialog): linkFor of linkState. */
export const shareLink = (s: Readonly<State>, href?: string): string => linkFor(linkState(s), href);

/**
 * The views whose pair a link sets explicitly with an Ω different from the view it opens: switching to
 * them shows the link's pair rather than turning it to the current Ω.
 */
export function pinsFromLink(patch: Partial<State>, state: Readonly<State>): View[] {
  const w = omegaOf(state);
  return VIEWS.filter((v) => v !== state.view && PAIR_KEYS[v].some((k) => k in patch) && Math.abs(omegaOf(state, v) - w) >= ALIGN_DEG);
}

/** Back to the defaults, keeping the language, the view, and presentation mode; Ω follows the view on screen. */
export function reset(s: Readonly<State>): Patch {
  return { ...DEFAULTS, lang: s.lang, view: s.view, presenting: s.presenting, pinned: [] };
}

/** The paper's example (120° halved once by MID at τ = 2 %), on the view on screen. */
export function paperExample(s: Readonly<State>): Patch {
  if (s.view === 'circle') return { ...PAPER_EXAMPLE, playing: false };
  const { a: _a, b: _b, ...rest } = PAPER_EXAMPLE;
  return { ...rest, ...setOmega(s, 120), playing: false };
}

export const toggleLoop: Intent = (s) => ({ loop: !s.loop });
export const toggleCorrected: Intent = (s) => ({ corrected: !s.corrected });
export const toggleSubdivision: Intent = (s) => ({ subdivision: !s.subdivision });
export const toggleLang: Intent = (s) => ({ lang: LANGS[(LANGS.indexOf(s.lang) + 1) % LANGS.length]! });
export const togglePresenting: Intent = (s) => ({ presenting: !s.presenting });

/** A view where Ω is an angle between two points (the rotation view's Ω is a turn): the lesson's Ω demos go there. */
const toPointView: Intent = (s) => (s.view === 'rotation' ? switchView(s, 'circle') : {});
const omegaDemo = (deg: number, extra: Patch): Intent => (s) => chain(s, toPointView, (x) => setOmega(x, deg), () => extra);

/** The lesson's demo buttons, one intent each. */
export const LESSON_DEMOS = {
  play: (_s: Readonly<State>): Patch => ({ t: 0, playing: true }),
  half: (_s: Readonly<State>): Patch => ({ t: 0.5, playing: false }),
  wide: omegaDemo(150, { t: 0, playing: true }),
  opposite: omegaDemo(180, { playing: false }),
  near: omegaDemo(179, { t: 0.05, playing: false }),
  paper: (s: Readonly<State>): Patch => chain(s, toPointView, paperExample),
  corrected: (s: Readonly<State>): Patch => chain(s, (x) => switchView(x, 'circle'), () => ({ corrected: true })),
  rotation: (s: Readonly<State>): Patch => switchView(s, 'rotation'),
} satisfies Record<string, Intent>;
export type LessonDemo = keyof typeof LESSON_DEMOS;
