import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { angleBetween, quatFromAxisAngle, relativeTurn, turnInPlane, withTurn } from '../../src/math';
import { DEFAULTS, decodeHash, encodeHash, type State } from '../../src/state/schema';
import { createStore } from '../../src/state/store';
import {
  advance, advanceStep, chain, LESSON_DEMOS, linkState, matchingPreset, nudgeOmega, omegaOf, paperExample, pinsFromLink,
  preset, PRESETS, reset, setOmega, stepT, switchView, togglePlay,
} from '../../src/state/intents';

const RAD = Math.PI / 180;
const at = (patch: Partial<State>): State => {
  const store = createStore({ ...DEFAULTS }, () => {});
  store.set(patch);
  return { ...store.get() };
};
/** Apply a patch through the store's checks (angles wrapped, vectors normalised), as the app does. */
const apply = (s: State, p: Partial<State>): State => {
  const store = createStore(s, () => {});
  expect(store.set(p)).toEqual([]);
  return { ...store.get() };
};
const det3 = (a: number[], b: number[], c: number[]) =>
  a[0]! * (b[1]! * c[2]! - b[2]! * c[1]!) - a[1]! * (b[0]! * c[2]! - b[2]! * c[0]!) + a[2]! * (b[0]! * c[1]! - b[1]! * c[0]!);

describe('Ω intents on the circle', () => {
  it('] always grows Ω, also with B clockwise of A: #a=0&b=300 then ] gives Ω = 65°', () => {
    const s = at(decodeHash('#a=0&b=300').patch);
    expect(omegaOf(s)).toBe(60);
    const next = apply(s, nudgeOmega(s, 1));
    expect(next.b).toBe(295);
    expect(omegaOf(next)).toBe(65);
    expect(omegaOf(apply(next, nudgeOmega(next, -1)))).toBe(60);
  });

  it('[ and ] stop at 0° and 180° and move on the 5° grid', () => {
    let s = at({ a: 10, b: 13 });
    s = apply(s, nudgeOmega(s, -1));
    expect(omegaOf(s)).toBe(0);
    expect(nudgeOmega(s, -1)).toEqual({}); // nothing below 0°: it never grows again
    s = at({ a: 10, b: 187 });
    s = apply(s, nudgeOmega(s, 1));
    expect(omegaOf(s)).toBe(180);
    expect(nudgeOmega(s, 1)).toEqual({});
    s = at({ a: 0, b: 103.42 });
    expect(omegaOf(apply(s, nudgeOmega(s, 1)))).toBe(105);
    expect(omegaOf(apply(s, nudgeOmega(s, -1)))).toBe(100);
  });

  it('] grows Ω for any A and B (property)', () => {
    fc.assert(fc.property(fc.double({ min: 0, max: 359.999, noNaN: true }), fc.double({ min: 0, max: 359.999, noNaN: true }), (a, b) => {
      const s = at({ a, b });
      const w = omegaOf(s);
      const up = omegaOf(apply(s, nudgeOmega(s, 1)));
      const down = omegaOf(apply(s, nudgeOmega(s, -1)));
      expect(up).toBeGreaterThanOrEqual(w - 1e-9);
      expect(up).toBeLessThanOrEqual(180);
      expect(down).toBeLessThanOrEqual(w + 1e-9);
      expect(down).toBeGreaterThanOrEqual(0);
      if (w < 175) expect(up).toBeGreaterThan(w);
      if (w > 5) expect(down).toBeLessThan(w);
    }));
  });

  it('a preset keeps A and the side B is on', () => {
    const s = at({ a: 40, b: 10 });
    const p = apply(s, preset(s, 90));
    expect(p.a).toBe(40);
    expect(p.b).toBe(310);
    expect(matchingPreset(p)).toBe(90);
  });
});

describe('Ω intents on the sphere and in the rotation view', () => {
  it('on the sphere, B turns within the plane of A and B', () => {
    const s = at({ view: 'sphere' });
    const p = apply(s, preset(s, 60));
    expect(p.sa).toEqual(s.sa);
    expect(Math.abs(angleBetween(p.sa, p.sb) - 60 * RAD)).toBeLessThan(1e-12);
    expect(Math.abs(det3(s.sa, s.sb, p.sb))).toBeLessThan(1e-12);
    expect(matchingPreset(p)).toBe(60);
    const q = apply(p, nudgeOmega(p, 1));
    expect(Math.abs(omegaOf(q) - 65)).toBeLessThan(1e-9);
    const opp = apply(p, preset(p, 180));
    expect(Math.hypot(...opp.sa.map((x, i) => x + opp.sb[i]!))).toBeLessThan(1e-12);
  });

  it('in the rotation view a preset sets the turn and never leaves the view', () => {
    const s = at({ view: 'rotation' });
    expect(omegaOf(s)).toBeCloseTo(120, 12);
    const p = preset(s, 30);
    expect(p).toEqual({ qb: [0, 0, 1, 30] });
    expect(p.view).toBeUndefined();
    const q = at({ view: 'rotation', qa: [1, 0, 0, 90], qb: [0, 1, 0, 90] });
    const before = relativeTurn(quatFromAxisAngle([1, 0, 0], 90 * RAD), quatFromAxisAngle([0, 1, 0], 90 * RAD));
    const r = apply(q, setOmega(q, 60));
    expect(Math.abs(omegaOf(r) - 60)).toBeLessThan(1e-9);
    const after = relativeTurn(quatFromAxisAngle(r.qa.slice(0, 3), r.qa[3] * RAD), quatFromAxisAngle(r.qb.slice(0, 3), r.qb[3] * RAD));
    for (let i = 0; i < 3; i++) expect(Math.abs(after.axis![i]! - before.axis![i]!)).toBeLessThan(1e-12);
    expect(matchingPreset(r)).toBe(60);
  });

  it('the rotation view’s ] and [ stop at 0° and 180° of turn', () => {
    let s = at({ view: 'rotation', qb: [0, 0, 1, 178] });
    s = apply(s, nudgeOmega(s, 1));
    expect(s.qb).toEqual([0, 0, 1, 180]);
    expect(nudgeOmega(s, 1)).toEqual({});
    s = at({ view: 'rotation', qb: [0, 0, 1, 340] }); // 20° the short way, about −z
    expect(omegaOf(s)).toBeCloseTo(20, 9);
    s = apply(s, nudgeOmega(s, 1));
    expect(omegaOf(s)).toBeCloseTo(25, 9);
  });

  it('turnInPlane and withTurn land at the asked angle (property)', () => {
    const v3 = fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
      .filter((v) => Math.hypot(...v) > 1e-3);
    fc.assert(fc.property(v3, v3, fc.double({ min: 0, max: Math.PI, noNaN: true }), (a, b, w) => {
      const c = turnInPlane(a, b, w);
      expect(Math.abs(Math.hypot(...c) - 1)).toBeLessThan(1e-14);
      expect(Math.abs(angleBetween(a, c) - w)).toBeLessThan(1e-9);
      const qa = quatFromAxisAngle(a, 1.1);
      const qb = quatFromAxisAngle(b, -0.4);
      const q = withTurn(qa, qb, w);
      expect(Math.abs(relativeTurn(qa, q).angle - w)).toBeLessThan(1e-9);
    }));
  });
});

describe('one Ω across the views', () => {
  it('the defaults agree: every view opens at Ω = 120°', () => {
    for (const v of ['circle', 'sphere', 'rotation'] as const) expect(Math.abs(omegaOf(DEFAULTS, v) - 120)).toBeLessThan(1e-9);
  });

  it('switching views keeps Ω: the other view’s pair is turned to it', () => {
    let s = at({ a: 0, b: 60 });
    s = apply(s, switchView(s, 'sphere'));
    expect(s.view).toBe('sphere');
    expect(Math.abs(omegaOf(s) - 60)).toBeLessThan(1e-9);
    s = apply(s, nudgeOmega(s, 1));
    s = apply(s, switchView(s, 'rotation'));
    expect(Math.abs(omegaOf(s) - 65)).toBeLessThan(1e-9);
    s = apply(s, preset(s, 170));
    s = apply(s, switchView(s, 'circle'));
    expect(omegaOf(s)).toBeCloseTo(170, 9);
    expect(switchView(s, 'circle')).toEqual({});
  });

  it('a link that sets another view’s pair explicitly pins it: the first switch shows the link’s pair', () => {
    const { patch } = decodeHash('#a=0&b=60&sa=1,0,0&sb=0,1,0');
    const s0 = at(patch);
    const pinned = pinsFromLink(patch, s0);
    expect(pinned).toEqual(['sphere']); // the circle is on screen; the rotation pair is not in the link
    const s = apply(s0, { pinned });
    const sw = apply(s, switchView(s, 'sphere'));
    expect(sw.sb).toEqual([0, 1, 0]);
    expect(sw.pinned).toEqual([]);
    // a pair the link sets at the same Ω needs no pin
    expect(pinsFromLink(decodeHash('#a=0&b=90&sa=1,0,0&sb=0,1,0').patch, at(decodeHash('#a=0&b=90&sa=1,0,0&sb=0,1,0').patch))).toEqual([]);
  });

  it('a link carries the pairs of the hidden views turned to the current Ω', () => {
    let s = at({ view: 'sphere' });
    s = apply(s, preset(s, 60));
    const link = linkState(s);
    expect(omegaOf(link, 'circle')).toBeCloseTo(60, 12);
    expect(omegaOf(link, 'rotation')).toBeCloseTo(60, 9);
    const opened = at(decodeHash(encodeHash(link)).patch);
    expect(pinsFromLink(decodeHash(encodeHash(link)).patch, opened)).toEqual([]);
    expect(encodeHash(linkState(DEFAULTS))).toBe(encodeHash(DEFAULTS)); // the default link stays short
  });
});

describe('time, reset and the paper’s example', () => {
  it('steps t on the 0.05 grid and pauses', () => {
    expect(stepT(at({ t: 0.25, playing: true }), 1)).toEqual({ t: 0.3, playing: false });
    expect(stepT(at({ t: 0.98 }), 1)).toEqual({ t: 1, playing: false });
    expect(stepT(at({ t: 0.02 }), -1)).toEqual({ t: 0, playing: false });
  });

  it('play from the end starts over; a pass stops at t = 1 unless it loops', () => {
    expect(togglePlay(at({ t: 1 }))).toEqual({ playing: true, t: 0 });
    const s = at({ t: 0.99, playing: true });
    expect(advance(s, 0.1)).toEqual({ t: 1, playing: false });
    const l = at({ t: 0.99, playing: true, loop: true });
    const p = advance(l, 0.1);
    expect(p.playing).toBeUndefined();
    expect(p.t!).toBeCloseTo(0.015, 12);
    expect(advance(at({ t: 0.5 }), 0.1)).toEqual({}); // paused: the clock does nothing
    expect(advanceStep(at({ t: 0.95, playing: true }))).toEqual({ t: 1, playing: false });
    expect(advanceStep(at({ t: 1, playing: true, loop: true }))).toEqual({ t: 0 });
  });

  it('reset returns to the defaults but keeps the language and the view', () => {
    const s = at({ a: 33, b: 99, t: 0.7, tol: 5, lang: 'uk', view: 'sphere', corrected: true, loop: true });
    const r = apply(s, reset(s));
    expect(r).toEqual({ ...DEFAULTS, lang: 'uk', view: 'sphere' });
  });

  it('the paper’s example sets Ω = 120° on the view on screen', () => {
    const s = at({ view: 'sphere', tol: 7 });
    const p = apply(s, paperExample(s));
    expect(p.view).toBe('sphere');
    expect(p.tol).toBe(2);
    expect(Math.abs(omegaOf(p) - 120)).toBeLessThan(1e-9);
    expect(paperExample(at({ b: 30 }))).toMatchObject({ a: 0, b: 120, tol: 2 });
  });

  it('the lesson’s Ω demos act on the view on screen, from the rotation view on the circle', () => {
    const sphere = at({ view: 'sphere' });
    const w = apply(sphere, LESSON_DEMOS.wide(sphere));
    expect(w.view).toBe('sphere');
    expect(Math.abs(omegaOf(w) - 150)).toBeLessThan(1e-9);
    expect(w.playing).toBe(true);
    const rot = at({ view: 'rotation' });
    const o = apply(rot, LESSON_DEMOS.opposite(rot));
    expect(o.view).toBe('circle');
    expect(omegaOf(o)).toBe(180);
    expect(chain(rot, LESSON_DEMOS.rotation)).toEqual({});
    expect(PRESETS).toEqual([30, 60, 90, 120, 170, 180]);
  });
});

// Link noise: the pairs switchView and linkState derive for the other views are written to a precision no
// figure can show (1e-12 for unit-vector components, 1e-9° for angles); the pair the user set stays exact.
describe('derived pairs in a link', () => {
  /** Significant digits of a number as a link writes it ("0.30901699437494745" has 17). */
  const sigDigits = (text: string) => text.replace(/^[+-]/, '').replace(/e.*$/i, '').replace('.', '').replace(/^0+/, '').replace(/0+$/, '').length;
  const fields = (hash: string) => new URLSearchParams(hash.slice(1));
  const numbers = (hash: string, name: string) => (fields(hash).get(name) ?? '').split(',').filter((x) => x !== '');
  const quat = (q: readonly number[]) => quatFromAxisAngle(q.slice(0, 3), q[3]! * RAD);
  /** Distance between two orientations (q and −q are the same). */
  const quatGap = (p: readonly number[], q: readonly number[]) => {
    const a = quat(p); const b = quat(q);
    return Math.min(Math.hypot(...a.map((x, i) => x - b[i]!)), Math.hypot(...a.map((x, i) => x + b[i]!)));
  };
  /** Distance between two points of the circle given by their angles in degrees. */
  const circleGap = (x: number, y: number) => Math.hypot(Math.cos(x * RAD) - Math.cos(y * RAD), Math.sin(x * RAD) - Math.sin(y * RAD));
  const PAIR = { circle: ['a', 'b'], sphere: ['sa', 'sb'], rotation: ['qa', 'qb'] } as const;
  const URL = { a: 'a', b: 'b', sa: 'sa', sb: 'sb', qa: 'qa', qb: 'qb' } as const;

  it('the reported case: sphere, drag, back to the circle, copy the link', () => {
    // the reader opens the app, presses the sphere tab and drags B (a value of full precision, as a drag gives)
    let s = at({});
    s = apply(s, switchView(s, 'sphere'));
    const dragged = turnInPlane(s.sa, [0.3, -0.5, 0.81], 47.3 * RAD) as [number, number, number];
    s = apply(s, { sb: dragged });
    const user = { sa: s.sa, sb: s.sb };
    const w = omegaOf(s);
    // the exact derivations, for the figure each view should show
    const exactB = setOmega(s, w, 'circle').b!;
    const exactQb = setOmega(s, w, 'rotation').qb!;
    s = apply(s, switchView(s, 'circle'));
    const hash = encodeHash(linkState(s));
    // the derived pairs: b (the circle's, derived by the switch) and qb (the rotation's, derived for the link)
    for (const name of ['b', 'qb']) for (const x of numbers(hash, name)) expect(sigDigits(x), `${name}=${x} in ${hash}`).toBeLessThanOrEqual(12);
    // the user's own pair is exact: the shortest text of each double, read back to the same double
    const opened = at(decodeHash(hash).patch);
    expect(opened.sa).toEqual(user.sa);
    expect(opened.sb).toEqual(user.sb);
    expect(numbers(hash, 'sb').map(Number)).toEqual(user.sb);
    // reopening the link gives the same figure within 1e-9, in every view, and pins no view
    expect(circleGap(opened.b, exactB)).toBeLessThan(1e-9);
    expect(quatGap(opened.qb, exactQb)).toBeLessThan(1e-9);
    expect(pinsFromLink(decodeHash(hash).patch, opened)).toEqual([]);
    for (const v of ['sphere', 'rotation'] as const) expect(Math.abs(omegaOf(opened, v) - w)).toBeLessThan(1e-9);
    // switching back shows the dragged B exactly: it was never re-derived from the rounded circle pair
    const back = apply(s, switchView(s, 'sphere'));
    expect(back.sb).toEqual(user.sb);
    expect(back.sa).toEqual(user.sa);
    // and the reopened link, shared again, is the same link
    expect(encodeHash(linkState(opened))).toBe(hash);
  });

  it('for any user pair on any view and any switch: derived pairs are short, the user pair exact, the figure the same (property)', () => {
    const d = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
    const v3 = fc.tuple(d(-1, 1), d(-1, 1), d(-1, 1)).filter((v) => Math.hypot(...v) > 1e-3);
    const views = fc.constantFrom('circle', 'sphere', 'rotation' as const);
    fc.assert(fc.property(views, views, views, d(0, 359.9), d(0.01, 179.9), v3, v3, d(0.01, 179.9), v3, d(-300, 300), d(0.01, 179.9),
      (from, to, then, a, wc, sa, sdir, ws, axis, qaAngle, wr) => {
        fc.pre(from !== to);
        // the user sets the pair of the view on screen: by hand (drag, typed values)
        let s = at({ view: from });
        if (from === 'circle') s = apply(s, { a, b: a + wc });
        if (from === 'sphere') s = apply(s, { sa: sa as [number, number, number] }), s = apply(s, { sb: turnInPlane(s.sa, sdir, ws * RAD) as [number, number, number] });
        if (from === 'rotation') s = apply(s, { qa: [...(axis as [number, number, number]), qaAngle] }), s = apply(s, setOmega(s, wr));
        const w = omegaOf(s);
        fc.pre(w > 0.01 && w < 179.9);
        const user = PAIR[from].map((k) => s[k]);
        const exact = Object.fromEntries((['circle', 'sphere', 'rotation'] as const).filter((v) => v !== from).map((v) => [v, setOmega(s, w, v)]));
        s = apply(s, switchView(s, to));
        if (then !== to && then !== from) s = apply(s, switchView(s, then)); // a second switch, to the third view
        const hash = encodeHash(linkState(s));
        const opened = at(decodeHash(hash).patch);
        // the user's pair exactly as set, written in its shortest round-trip form
        PAIR[from].forEach((k, i) => expect(opened[k], `${k} in ${hash}`).toEqual(user[i]));
        for (const v of ['circle', 'sphere', 'rotation'] as const) {
          if (v === from) continue;
          const k = PAIR[v][1];
          for (const x of numbers(hash, URL[k])) expect(sigDigits(x), `${k}=${x} in ${hash}`).toBeLessThanOrEqual(12);
          const want = exact[v] as Partial<State>;
          if (v === 'circle') expect(circleGap(opened.b, want.b!)).toBeLessThan(1e-9);
          if (v === 'sphere') expect(Math.hypot(...opened.sb.map((x, i) => x - want.sb![i]!))).toBeLessThan(1e-9);
          if (v === 'rotation') expect(quatGap(opened.qb, want.qb!)).toBeLessThan(1e-9);
          expect(Math.abs(omegaOf(opened, v) - w)).toBeLessThan(1e-9);
        }
        expect(pinsFromLink(decodeHash(hash).patch, opened)).toEqual([]);
      }), { numRuns: 300 });
  });
});
