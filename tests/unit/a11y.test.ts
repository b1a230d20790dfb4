/** Issue 14: the figure in words, the sound plan of a curve, the sphere's keyboard points, voicing. */
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  circleConstruction, delta, maxAngleForError, maxError, maxErrorAt, maxGapAt, nlerp, slerp, unitAngle,
} from '../../src/math';
import {
  angleShort, describeScene, liveFacts, liveSentence, lonLat, pluralOf, relation, spherePointPatch, sphereValueText, tolText,
} from '../../src/a11y/describe';
import { F_HIGH, F_LOW, pitchOf, planTrace } from '../../src/a11y/audio';
import { createVoice } from '../../src/a11y/voice';
import { deltaCurve, errorCurve } from '../../src/math/curves';
import { derive } from '../../src/state/derive';
import { DEFAULTS, type State } from '../../src/state/schema';

const RAD = Math.PI / 180;
const DEG = 180 / Math.PI;
const state = (patch: Partial<State>): State => ({ ...DEFAULTS, ...patch });
const sentence = (patch: Partial<State>) => { const s = state(patch); return liveSentence(s.lang, liveFacts(derive(s))); };

describe('the live sentence', () => {
  it('says "behind" at t = 0.25 and "ahead" at t = 0.75 with ∠FOM from the maths core (Ω = 120°)', () => {
    for (const [t, word, uk] of [[0.25, 'behind', 'відстає від'], [0.75, 'ahead of', 'випереджає']] as const) {
      const c = circleConstruction(0, 120 * RAD, t);
      const gap = (unitAngle(c.F, c.M) * DEG).toFixed(1);
      expect(sentence({ t })).toContain(`at t = ${t} the nlerp point F is ${gap}° ${word} the slerp point M`);
      expect(sentence({ t, lang: 'uk' })).toContain(`при t = ${String(t).replace('.', ',')} точка nlerp F ${uk} точк${uk === 'відстає від' ? 'и' : 'у'} slerp M на ${gap.replace('.', ',')}°`);
    }
    // the whole sentence, its numbers each taken from src/math
    const w = 120 * RAD;
    const tg = (maxGapAt(w)).toFixed(2);
    const big = (w * maxError(w) * DEG).toFixed(2);
    expect(sentence({ t: 0.25 })).toBe(`Ω 120°; at t = 0.25 the nlerp point F is ${(circleConstruction(0, w, 0.25).gap * DEG).toFixed(1)}° behind the slerp point M; the largest gap, ${big}°, comes at t = ${tg}; 2 pieces keep ε within 2 %.`);
  });

  it('follows the sign of δ for any Ω and t (fast-check), and says they meet at t = ½', () => {
    fc.assert(fc.property(fc.double({ min: 0.5, max: 179, noNaN: true }), fc.double({ min: 0.01, max: 0.99, noNaN: true }), (b, t) => {
      fc.pre(Math.abs(t - 0.5) > 1e-6);
      const text = sentence({ b, t });
      const lags = delta(t, b * RAD) > 0;
      expect(lags).toBe(t < 0.5);
      expect(text.includes(' behind ')).toBe(lags);
      expect(text.includes(' ahead of ')).toBe(!lags);
    }), { numRuns: 300 });
    expect(sentence({ t: 0.5 })).toContain('F coincides with the slerp point M');
    expect(sentence({ t: 0 })).toContain('F coincides');
    expect(relation(0, 0)).toBe('meet');
  });

  it('speaks of orientations in the rotation view (a turn of 2Ω) and names the degenerate pairs', () => {
    const s = state({ view: 'rotation', t: 0.75 });
    const d = derive(s);
    const text = liveSentence('en', liveFacts(d));
    expect(text).toMatch(/^a turn of 120°, an arc of 60° on S³; at t = 0\.75 the nlerp aeroplane is turned [\d.]+° further than the slerp one/);
    const qa = [0, 0, 0, 1];
    const qb = [0, 0, Math.sin(60 * RAD), Math.cos(60 * RAD)];
    const g = 2 * unitAngle(nlerp(qa, qb, 0.75), slerp(qa, qb, 0.75)) * DEG;
    expect(text).toContain(`turned ${g.toFixed(1)}° further`);
    expect(sentence({ b: 180 })).toContain('opposite');
    expect(sentence({ b: 0 })).toContain('coincide');
    expect(sentence({ b: 0, lang: 'uk' })).toContain('збігаються');
  });

  it('counts pieces with the right plural in both languages, and never prints 0.0° for a tiny gap', () => {
    expect(['one', 'few', 'many', 'many', 'one', 'few'].map((c, i) => [c, pluralOf('uk', [1, 2, 5, 11, 21, 22][i]!)])
      .every(([c, p]) => c === p)).toBe(true);
    expect(sentence({ lang: 'uk' })).toContain('при розбитті на 2 частини ε не перевищує 2\u00a0%');
    expect(sentence({ b: 30, lang: 'uk' })).toContain('при розбитті на 1 частину ε не перевищує 2\u00a0%');
    expect(sentence({ b: 30 })).toContain('1 piece keeps ε within 2 %');
    expect(sentence({ b: 179, tol: 0.01, lang: 'uk' })).toMatch(/на \d+ частин(и)? ε не перевищує/);
    expect(angleShort('en', 1.7e-5)).toBe('1.7·10⁻⁵°');
    expect(angleShort('en', 0.5)).toBe('0.50°');
    expect(angleShort('uk', 10.948)).toBe('10,9°');
    expect(tolText('en', 2)).toBe('2 %');
    expect(tolText('uk', 0.5)).toBe('0,5\u00a0%');
    expect(tolText('en', 1e-6)).toBe('0.000001 %');
    const tiny = sentence({ b: 2, t: 0.05 });
    expect(tiny).not.toMatch(/ 0\.0°/);
  });

  it('maxGapAt: ∠FOM is largest at t = t* + ε, where it equals Ω·ε', () => {
    for (const wd of [2, 30, 90, 120, 170]) {
      const w = wd * RAD;
      const gapAt = (t: number) => circleConstruction(0, w, t).gap;
      const t0 = maxGapAt(w);
      expect(t0).toBeCloseTo(maxErrorAt(w) + maxError(w), 15);
      expect(Math.abs(gapAt(t0) - w * maxError(w))).toBeLessThan(1e-12 * Math.max(1, w));
      expect(gapAt(t0)).toBeGreaterThanOrEqual(gapAt(t0 - 1e-3));
      expect(gapAt(t0)).toBeGreaterThanOrEqual(gapAt(t0 + 1e-3));
    }
  });
});

describe('Describe: the whole scene', () => {
  it('names every point of the circle with its position from the construction', () => {
    const s = state({ t: 0.25, corrected: true });
    const text = describeScene('en', derive(s));
    const c = circleConstruction(0, 120 * RAD, 0.25);
    const polar = (p: number[]) => ((Math.atan2(p[1]!, p[0]!) * DEG + 360) % 360).toFixed(1);
    expect(text).toContain('A is at 0.0° and B at 120.0°, so Ω = 120°.');
    expect(text).toContain('counter-clockwise');
    expect(text).toContain(`E, on chord AB, is at (${c.E[0].toFixed(2)}; ${c.E[1].toFixed(2)})`);
    expect(text).toContain(`F = E/|E| is on the circle at ${polar(c.F)}°`);
    expect(text).toContain(`the slerp point M at ${polar(c.M)}°`);
    expect(text).toContain(`K, where ray OM meets the chord, at (${c.K[0].toFixed(2)}; ${c.K[1].toFixed(2)})`);
    expect(text).toContain('K′ at x = ');
    expect(text).toContain('lands on M');
    expect(text).toContain('2 pieces of 60.0°');
    expect(text).toContain(`maximum ε = ${(maxError(120 * RAD) * 100).toFixed(2)} % is at t* = ${maxErrorAt(120 * RAD).toFixed(3)}`);
    expect(text).toContain(`reached at Ω_max = ${(maxAngleForError(0.02) * DEG).toFixed(2)}°`);
    expect(text).toContain('After subdivision into 2 pieces it reads 1.86 %.');
    const uk = describeScene('uk', derive(s));
    expect(uk).toContain('Точка A лежить на колі під кутом 0,0° до осі абсцис, точка B — під кутом 120,0°, отже, Ω = 120°.');
    expect(uk).toContain('Після розбиття на 2 частини — 1,86\u00a0%.');
    expect(uk).not.toMatch(/[A-Za-z]{4,} [a-z]{3,}/); // no English phrase left in Ukrainian
  });

  it('describes the sphere by longitude and latitude, and the degenerate pair by its notice only', () => {
    const s = state({ view: 'sphere' });
    const text = describeScene('en', derive(s));
    const A = lonLat(s.sa);
    expect(text).toContain(`A is at longitude ${A.lon.toFixed(1)}°, latitude ${A.lat.toFixed(1)}°`);
    const opp = state({ b: 180 });
    expect(describeScene('en', derive(opp))).not.toContain('shorter arc');
  });
});

describe('the sphere points as keyboard sliders', () => {
  it('arrows change longitude and latitude by 1° (10° with Shift), latitude kept below the pole', () => {
    const s = state({ view: 'sphere' });
    const before = lonLat(s.sb);
    const right = lonLat((spherePointPatch(s, 'sb', 'ArrowRight', 1) as Partial<State>).sb!);
    expect(right.lon - before.lon).toBeCloseTo(1, 4);
    expect(right.lat - before.lat).toBeCloseTo(0, 4);
    const up = lonLat((spherePointPatch(s, 'sb', 'ArrowUp', 10) as Partial<State>).sb!);
    expect(up.lat - before.lat).toBeCloseTo(10, 4);
    let t = s;
    for (let i = 0; i < 30; i++) t = { ...t, ...spherePointPatch(t, 'sa', 'ArrowUp', 10) };
    expect(lonLat(t.sa).lat).toBeCloseTo(89.9, 3);
    expect(spherePointPatch(s, 'sa', 'Enter', 1)).toBeNull();
    expect(sphereValueText('en', 'B', s.sb, 103.4)).toBe(`B at longitude ${before.lon.toFixed(1)}°, latitude ${before.lat.toFixed(1)}°; 103.4° from A`);
  });
});

describe('the audio trace plan', () => {
  it('pitch rises and falls with δ(t), pans left to right, and marks the zero crossing, the maximum and the minimum', () => {
    const w = 120 * RAD;
    const pts = deltaCurve(120);
    const plan = planTrace(pts, { level: 0, mark: 0.25, duration: 3, steps: 301 });
    const eps = maxError(w);
    for (let i = 0; i < 301; i++) {
      const t = i / 300;
      // the plan follows the plotted Hermite segments, which stay within 1e-4 of δ between the knots
      const want = pitchOf(delta(t, w), -eps, eps);
      expect(Math.abs(plan.freq[i]! - want) / want).toBeLessThan(2e-3);
      expect(plan.pan[i]).toBeCloseTo(0.9 * (2 * t - 1), 6);
    }
    expect(Math.max(...plan.freq)).toBeCloseTo(F_HIGH, 0);
    expect(Math.min(...plan.freq)).toBeCloseTo(F_LOW, 0);
    const kinds = plan.events.map((e) => `${e.kind}@${e.x.toFixed(6)}`);
    expect(kinds).toEqual([`max@${maxErrorAt(w).toFixed(6)}`, 'mark@0.250000', 'cross@0.500000', `min@${(1 - maxErrorAt(w)).toFixed(6)}`]);
    expect(plan.events.find((e) => e.kind === 'cross')!.time).toBeCloseTo(1.5, 9);
  });

  it('ε(Ω) ticks where it crosses τ (at Ω_max) and chimes at its maximum, on a linear or log scale', () => {
    for (const log of [false, true]) {
      const plan = planTrace(errorCurve('paper'), { level: 0.02, mark: 120, log });
      const cross = plan.events.filter((e) => e.kind === 'cross');
      expect(cross).toHaveLength(1);
      expect(Math.abs(cross[0]!.x - maxAngleForError(0.02) * DEG)).toBeLessThan(0.05);
      expect(plan.events.filter((e) => e.kind === 'max').map((e) => e.x)).toEqual([179.9]);
      expect(plan.events.some((e) => e.kind === 'min')).toBe(false); // ε is smallest at the left end: no chime
      for (let i = 1; i < plan.freq.length; i++) expect(plan.freq[i]!).toBeGreaterThanOrEqual(plan.freq[i - 1]! - 1e-3);
    }
  });

  it('a flat or empty curve gives a steady middle tone and no events', () => {
    const flat = planTrace([{ x: 0, y: 0 }, { x: 1, y: 0 }], { level: 0 });
    expect(new Set(flat.freq).size).toBe(1);
    expect(flat.events).toEqual([]);
    expect(planTrace([], {}).events).toEqual([]);
  });
});

describe('voicing', () => {
  it('is absent without speech synthesis and speaks in the page language where it exists', () => {
    const none = createVoice({} as Window & typeof globalThis);
    expect(none.available).toBe(false);
    expect(() => none.speak('x', 'en')).not.toThrow();
    const said: Array<{ text: string; lang: string }> = [];
    class U { lang = ''; voice: unknown = null; constructor(public text: string) {} }
    const fake = {
      speechSynthesis: { cancel() {}, speak(u: U) { said.push({ text: u.text, lang: u.lang }); }, getVoices: () => [{ lang: 'uk-UA', name: 'uk' }] },
      SpeechSynthesisUtterance: U,
    } as unknown as Window & typeof globalThis;
    const v = createVoice(fake);
    expect(v.available).toBe(true);
    v.speak('Ω 120°', 'uk');
    expect(said).toEqual([{ text: 'Ω 120°', lang: 'uk-UA' }]);
  });
});

describe('forced colours in the one palette source', () => {
  it('maps every colour token to a system colour, after the dark and presentation rules', async () => {
    const { COLOR_TOKENS, FORCED, paletteCss } = await import('../../src/methods/palette');
    const css = paletteCss();
    const forced = css.slice(css.indexOf('@media (forced-colors: active)'));
    expect(css.indexOf('@media (forced-colors: active)')).toBeGreaterThan(css.indexOf(':root.presenting {'));
    for (const k of COLOR_TOKENS) {
      expect(FORCED[k]).toMatch(/^(Canvas|CanvasText|LinkText|GrayText|Highlight|HighlightText|ButtonText|ButtonFace)$/);
      expect(forced).toContain(`--c-${k}: ${FORCED[k]};`);
    }
  });
});
