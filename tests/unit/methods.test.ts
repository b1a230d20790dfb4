import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion } from 'three';
import { angularError, nlerpInto, slerpInto, slerpTextbookInto } from '../../src/math';
import { DD_PI, ddAdd, ddDiv, ddAngle, ddMul, ddSinCos, ddSlerp, ddSub, dd, ddAtan2, ddSqrt, pointErrors } from '../../src/math/dd';
import {
  EBERLY_2011_CORRECTED_MAX_ERROR, EBERLY_2011_ONE_PLUS_MU, EBERLY_MAX_ERROR, EBERLY_R_MAX_ERROR, EBERLY_R_U, eberly, eberlyCoeffs, eberlyRatiosInto,
} from '../../src/math/fastslerp';
import { cpwPieceError, planCorrectedPieces, planPiecesForAngle, correctedPiecewiseInto, pieceCoeff } from '../../src/math/cpiecewise';
import { METHODS, publishedArcBound, type MethodRecord } from '../../src/methods/registry';
import { buildConfigs, makePairs, toFloat32 } from '../../src/methods/measure';
import { LOCALES } from '../../src/i18n';
import { PALETTE, SCENE_PALETTE, hexOf, paletteCss, sceneHex, schemeOf, type Scheme } from '../../src/methods/palette';
import { readFileSync } from 'node:fs';

const DEG = Math.PI / 180;

/** Pairs at chosen arc angles (4-D), in a random orientation, as exact doubles. */
function pairsAt(angles: number[], seed = 3): Array<[number[], number[]]> {
  const r = (() => { let s = seed; return () => ((s = (s * 16807) % 2147483647) / 2147483647) - 0.5; })();
  return angles.map((w) => {
    const a = [r(), r(), r(), r()];
    const na = Math.hypot(...a);
    const ua = a.map((x) => x / na);
    let q = [r(), r(), r(), r()];
    const d = q.reduce((s, x, k) => s + x * ua[k]!, 0);
    q = q.map((x, k) => x - d * ua[k]!);
    const nq = Math.hypot(...q);
    const b = ua.map((x, k) => Math.cos(w) * x + Math.sin(w) * (q[k]! / nq));
    const nb = Math.hypot(...b);
    return [ua, b.map((x) => x / nb)];
  });
}

/** Largest direction and length error of an n-D kernel against the double-double slerp, over dense t. */
function measure(m: MethodRecord, setting: number, pairs: Array<[number[], number[]]>, nt = 129) {
  let direction = 0;
  let length = 0;
  const out = new Float64Array(4);
  for (const [a, b] of pairs) {
    const ref = ddSlerp(a, b);
    const k = m.nd(a, b, setting);
    for (let j = 0; j <= nt; j++) {
      const t = j / nt;
      k(out, t);
      const e = pointErrors(out, ref.at(t));
      direction = Math.max(direction, e.direction);
      length = Math.max(length, Math.abs(e.length));
    }
  }
  return { direction, length };
}

describe('double-double reference', () => {
  it('sin, cos, atan2 and sqrt agree with their defining identities to ~1e-31', () => {
    for (const x of [1e-9, 0.3, 1, 1.5707963267948966, 2.5, 3.141592653589793]) {
      const [s, c] = ddSinCos(dd(x));
      // s² + c² = 1 in double-double
      const one = ddSub(ddAdd(ddMul(s, s), ddMul(c, c)), dd(1));
      expect(Math.abs(one[0])).toBeLessThan(1e-30);
      // atan2(sin x, cos x) = x
      const back = ddAtan2(s, c);
      expect(Math.abs(ddSub(back, dd(x))[0])).toBeLessThan(1e-30 * Math.max(1, x));
    }
    const r = ddSqrt(dd(2));
    expect(Math.abs(ddSub(ddMul(r, r), dd(2))[0])).toBeLessThan(1e-30);
    // known values through the double-double π: sin(π/6) = ½, cos(π/3) = ½, sin(5π/6) = ½
    for (const [num, den, which] of [[1, 6, 0], [1, 3, 1], [5, 6, 0]] as const) {
      const v = ddSinCos(ddDiv(ddMul(DD_PI, dd(num)), dd(den)))[which];
      expect(Math.abs(ddSub(v, dd(0.5))[0])).toBeLessThan(1e-31);
    }
  });

  it('the app’s slerpInto is within 3 ulps of 1 (6.7e-16 rad) of the double-double slerp, also near 0 and π', () => {
    const out = new Float64Array(4);
    let worst = 0;
    for (const [a, b] of pairsAt([1e-9, 1e-5, 0.01, 0.5, 1.5, 2.5, Math.PI - 1e-5, Math.PI - 1e-9])) {
      const ref = ddSlerp(a, b);
      for (let j = 0; j <= 32; j++) worst = Math.max(worst, pointErrors(slerpInto(out, a, b, j / 32), ref.at(j / 32)).direction);
    }
    expect(worst).toBeLessThan(3 * 2 ** -52);
    expect(worst).toBeGreaterThan(0); // rounding is visible at this resolution: the measure is not blind
  });

  it('acos(a·b) loses digits near 0 where the atan2 angle does not (the reference sees the difference)', () => {
    const [[a, b]] = pairsAt([1e-7]) as [[number[], number[]]];
    const exact = ddAngle(a, b);
    const atan = 2 * Math.atan2(Math.hypot(...a.map((x, k) => x - b[k]!)), Math.hypot(...a.map((x, k) => x + b[k]!)));
    const acos = Math.acos(Math.min(1, a.reduce((s, x, k) => s + x * b[k]!, 0)));
    expect(Math.abs(atan - exact[0]) / exact[0]).toBeLessThan(1e-14);
    expect(Math.abs(acos - exact[0]) / exact[0]).toBeGreaterThan(1e-10);
  });
});

describe('Eberly constants and kernel', () => {
  it('holds the published tables of Geometric Tools: 16 balanced u_n with their bounds, the restricted 12, the 2011 constants', () => {
    expect(EBERLY_MAX_ERROR).toHaveLength(16);
    expect(EBERLY_R_U).toHaveLength(12);
    expect(EBERLY_R_MAX_ERROR).toHaveLength(12);
    expect(EBERLY_2011_ONE_PLUS_MU).toHaveLength(16);
    expect(EBERLY_2011_CORRECTED_MAX_ERROR).toHaveLength(16);
    // each bound shrinks with the degree
    for (let i = 1; i < 16; i++) expect(EBERLY_MAX_ERROR[i]!).toBeLessThan(EBERLY_MAX_ERROR[i - 1]!);
  });

  it('measured weight error sin(tA)/sin A stays within the published bound for every degree, and uses most of it', () => {
    const r = new Float64Array(2);
    for (let n = 1; n <= 16; n++) {
      const c = eberly(n);
      let worst = 0;
      for (let i = 0; i <= 90; i++) {
        const A = (i / 90) * (Math.PI / 2);
        for (let j = 0; j <= 100; j++) {
          const t = j / 100;
          eberlyRatiosInto(r, t, Math.cos(A), c);
          const exact = A === 0 ? t : Math.sin(t * A) / Math.sin(A);
          worst = Math.max(worst, Math.abs(r[1]! - exact));
        }
      }
      expect(worst).toBeLessThanOrEqual(EBERLY_MAX_ERROR[n - 1]! * (1 + 1e-6) + 4e-16);
      // the bound is attained (to the grid's resolution): a wrong constant would show here
      expect(worst).toBeGreaterThan(EBERLY_MAX_ERROR[n - 1]! * 0.9);
    }
  });

  it('the restricted constants (A ≤ π/4, degrees 1–12) meet their published maxima and use most of them', () => {
    const r = new Float64Array(2);
    for (let n = 1; n <= 12; n++) {
      const c = eberlyCoeffs(n, EBERLY_R_U[n - 1]!);
      let worst = 0;
      for (let i = 0; i <= 90; i++) {
        const A = (i / 90) * (Math.PI / 4);
        for (let j = 0; j <= 100; j++) {
          const t = j / 100;
          eberlyRatiosInto(r, t, Math.cos(A), c);
          worst = Math.max(worst, Math.abs(r[1]! - (A === 0 ? t : Math.sin(t * A) / Math.sin(A))));
        }
      }
      // the last few bounds (≤ 1e-12) sit at the rounding level of the evaluation itself
      expect(worst).toBeLessThanOrEqual(EBERLY_R_MAX_ERROR[n - 1]! * (1 + 1e-6) + 2e-16);
      if (EBERLY_R_MAX_ERROR[n - 1]! > 1e-12) expect(worst).toBeGreaterThan(EBERLY_R_MAX_ERROR[n - 1]! * 0.9);
    }
  });

  it('the 2011 constants have the corrected (ten times larger) maxima, not the paper’s table', () => {
    const r = new Float64Array(2);
    for (const n of [2, 4, 8]) {
      const c = eberlyCoeffs(n, EBERLY_2011_ONE_PLUS_MU[n - 1]!);
      let worst = 0;
      for (let i = 0; i <= 180; i++) {
        const A = (i / 180) * (Math.PI / 2);
        for (let j = 0; j <= 100; j++) { eberlyRatiosInto(r, j / 100, Math.cos(A), c); worst = Math.max(worst, Math.abs(r[1]! - (A === 0 ? j / 100 : Math.sin((j / 100) * A) / Math.sin(A)))); }
      }
      expect(worst / EBERLY_2011_CORRECTED_MAX_ERROR[n - 1]!).toBeGreaterThan(0.9);
      expect(worst / EBERLY_2011_CORRECTED_MAX_ERROR[n - 1]!).toBeLessThan(1.0001);
      // and worse than the balanced constants of the same degree
      expect(worst).toBeGreaterThan(EBERLY_MAX_ERROR[n - 1]!);
    }
  });
});

describe('corrected piecewise nlerp (our extension)', () => {
  it('its error on one piece grows as W⁵ (against W³ for plain nlerp)', () => {
    const e1 = cpwPieceError(0.1);
    const e2 = cpwPieceError(0.05);
    expect(Math.log2(e1 / e2)).toBeGreaterThan(4.9);
    expect(Math.log2(e1 / e2)).toBeLessThan(5.1);
    expect(Math.log2(angularError(0.1) / angularError(0.05))).toBeCloseTo(3, 1);
  });

  it('the piece error matches a dense evaluation of the kernel against the double-double slerp', () => {
    for (const W of [0.02, 0.2, 0.6]) {
      const [[a, b]] = pairsAt([W]) as [[number[], number[]]];
      const ref = ddSlerp(a, b);
      const out = new Float64Array(4);
      let worst = 0;
      for (let j = 0; j <= 4000; j++) {
        const t = j / 4000;
        correctedPiecewiseInto(out, [a, b], pieceCoeff(W), t);
        worst = Math.max(worst, pointErrors(out, ref.at(t)).direction);
      }
      expect(Math.abs(worst - cpwPieceError(W)) / cpwPieceError(W)).toBeLessThan(1e-3);
    }
  });

  it('a 90° arc needs 5 pieces instead of 20 for 4.5e-4°', () => {
    expect(planCorrectedPieces(Math.PI / 2, 4.5e-4 * DEG).pieces).toBe(5);
    expect(planPiecesForAngle(Math.PI / 2, 4.5e-4 * DEG).pieces).toBe(20);
  });

  it('both planners are exact: n pieces meet τ and n − 1 do not (property)', () => {
    fc.assert(fc.property(fc.double({ min: 1e-3, max: Math.PI - 1e-3, noNaN: true }), fc.double({ min: -9, max: -1, noNaN: true }), (omega, lg) => {
      const tol = 10 ** lg;
      for (const [plan, err] of [[planCorrectedPieces, cpwPieceError], [planPiecesForAngle, angularError]] as const) {
        const p = plan(omega, tol);
        expect(err(omega / p.pieces)).toBeLessThanOrEqual(tol);
        if (p.pieces > 1) expect(err(omega / (p.pieces - 1))).toBeGreaterThan(tol);
      }
    }), { numRuns: 300 });
  });
});

describe('the method registry', () => {
  const pairs = makePairs(64, 90, 5);
  it('every record has its strings in every locale and a colour in the palette', () => {
    for (const m of METHODS) {
      for (const L of Object.values(LOCALES)) { expect(L[m.name]).toBeTruthy(); expect(L[m.note]).toBeTruthy(); }
      expect(PALETTE[m.color]).toBeTruthy();
    }
    expect(new Set(METHODS.map((m) => m.id)).size).toBe(METHODS.length);
  });

  it('each flat 4-D kernel equals its n-D form on the same pairs (1e-15)', () => {
    const out = new Float64Array(4);
    const ref = new Float64Array(4);
    for (const m of METHODS) {
      for (const s of m.labSettings) {
        const b = m.build(pairs, s);
        for (let i = 0; i < pairs.n; i += 7) {
          const a4 = pairs.flat.subarray(i * 8, i * 8 + 4);
          const b4 = pairs.flat.subarray(i * 8 + 4, i * 8 + 8);
          const nd = m.nd(a4, b4, s);
          for (const t of [0, 0.13, 0.5, 0.77, 1]) {
            b.kernel(out, i, t);
            nd(ref, t);
            for (let k = 0; k < 4; k++) expect(Math.abs(out[k]! - ref[k]!), `${m.id} ${s} t=${t}`).toBeLessThan(1e-15);
          }
        }
      }
    }
  });

  it('each float32 kernel is close to its float64 kernel, but not identical (it really rounds to float32)', () => {
    const p32 = toFloat32(pairs);
    const o32 = new Float32Array(4);
    const o64 = new Float64Array(4);
    for (const m of METHODS) {
      const s = m.labSettings[0]!;
      const k32 = m.build32(p32, s);
      const k64 = m.build(pairs, s).kernel;
      let worst = 0;
      let differs = false;
      for (let i = 0; i < pairs.n; i++) for (const t of [0.1, 0.37, 0.5, 0.9]) {
        k32(o32, i, t); k64(o64, i, t);
        for (let k = 0; k < 4; k++) { worst = Math.max(worst, Math.abs(o32[k]! - o64[k]!)); if (o32[k] !== o64[k]) differs = true; }
      }
      expect(worst, m.id).toBeLessThan(2e-6);
      expect(differs, m.id).toBe(true);
    }
  });

  it('every method and every setting appears in the lab and in the bench', () => {
    const lab = buildConfigs(pairs, 'lab');
    const bench = buildConfigs(pairs, 'bench');
    for (const m of METHODS) {
      expect(lab.some((c) => c.method === m), m.id).toBe(true);
      for (const s of m.settings) expect(bench.some((c) => c.method === m && c.setting === s)).toBe(true);
    }
    const benchSrc = readFileSync('bench/node.ts', 'utf8');
    expect(benchSrc).toContain("buildConfigs(pairs, 'bench')");
    const labSrc = readFileSync('src/lab/run.ts', 'utf8');
    expect(labSrc).toContain("buildConfigs(pairs, 'lab')");
  });

  it('the palette is one source: CSS custom properties and three.js numbers come from the same values', () => {
    const css = paletteCss();
    for (const [token, v] of Object.entries(PALETTE)) {
      expect(css).toContain(`--c-${token}: ${v.light};`);
      expect(hexOf(token as keyof typeof PALETTE)).toBe(parseInt(v.light.slice(1), 16));
    }
    // the stylesheet no longer defines method colours of its own
    expect(readFileSync('src/styles.css', 'utf8')).not.toMatch(/--c-(slerp|nlerp|corrected|piecewise)\s*:/);
  });

  it('the 3-D scenes take the scheme in force: presentation picks the projector palette, else the system scheme', () => {
    expect(schemeOf(false, 'light', false)).toBe('light');
    expect(schemeOf(false, 'dark', false)).toBe('light'); // the projector palette only applies while presenting
    expect(schemeOf(false, 'light', true)).toBe('dark');
    expect(schemeOf(true, 'light', true)).toBe('present');
    expect(schemeOf(true, 'dark', false)).toBe('presentDark');
    for (const scheme of ['light', 'dark', 'present', 'presentDark'] as Scheme[]) {
      const c = sceneHex(scheme);
      for (const [token, v] of [...Object.entries(PALETTE), ...Object.entries(SCENE_PALETTE)]) {
        expect(v[scheme], `${token} ${scheme}`).toMatch(/^#[0-9a-f]{6}$/);
        expect(c[token as keyof typeof c]).toBe(parseInt(v[scheme].slice(1), 16));
      }
    }
    // the light scheme keeps the scene's earlier colours
    expect(sceneHex('light').globe).toBe(0x9ab3cc);
    expect(sceneHex('light').ink).toBe(hexOf('ink'));
  });
});

describe('each kernel’s error against the double-double reference and its published bound', () => {
  const pairs = pairsAt(Array.from({ length: 48 }, (_, i) => ((i + 1) / 48) * 89.9 * DEG)); // below 90°: no sign flip
  const byId = (id: string) => METHODS.find((m) => m.id === id)!;

  it('exact methods: slerp, textbook, three.js and formula (3) within 1e-15 rad of the reference', () => {
    for (const id of ['slerp', 'textbook', 'three', 'corrected']) {
      const e = measure(byId(id), 0, pairs, 65);
      expect(e.direction, id).toBeLessThan(1e-15);
      expect(e.length, id).toBeLessThan(1e-15);
    }
  });

  it('nlerp: 4.06° at 89.9°, within Kapoulkine’s published 8.15° rotation (4.07° on S³)', () => {
    const e = measure(byId('nlerp'), 0, pairs);
    const bound = publishedArcBound(byId('nlerp').published!(0)!);
    expect(e.direction / DEG).toBeCloseTo(angularError(89.9 * DEG) / DEG, 3);
    expect(e.direction).toBeLessThanOrEqual(bound);
    expect(e.direction / bound).toBeGreaterThan(0.99);
    expect(e.length).toBeLessThan(1e-15);
  });

  it('onlerp stays within its published bound; fnlerp exceeds its published 0.40° rotation by 20 %', () => {
    const on = measure(byId('onlerp'), 0, pairs);
    expect(on.direction).toBeLessThanOrEqual(publishedArcBound(byId('onlerp').published!(0)!));
    expect(on.direction / DEG).toBeGreaterThan(0.021);
    const fn = measure(byId('fnlerp'), 0, pairs);
    const fb = publishedArcBound(byId('fnlerp').published!(0)!);
    // Kapoulkine's post gives 6.96632e-3 rad (0.40°) of rotation for K₀; measured it is 0.479° (0.2397° on S³)
    expect(fn.direction / fb).toBeGreaterThan(1.15);
    expect(fn.direction / fb).toBeLessThan(1.25);
  });

  it('Eberly degree 8: direction 4.6e-4°, length error 2.9e-5, both within the bound its published weight error implies', () => {
    const m = byId('eberly');
    for (const n of [2, 4, 8, 12]) {
      const e = measure(m, n, pairs);
      const E = EBERLY_MAX_ERROR[n - 1]!;
      expect(e.direction).toBeLessThanOrEqual(Math.asin(2 * E));
      expect(e.length).toBeLessThanOrEqual(2 * E);
      if (n === 8) {
        expect(e.direction / DEG).toBeGreaterThan(4.0e-4);
        expect(e.direction / DEG).toBeLessThan(5.0e-4);
        expect(e.length).toBeGreaterThan(2.0e-5);
      }
    }
  });

  it('piecewise methods meet their angle tolerance, within 0.5 % of it (the planners do not over-subdivide)', () => {
    for (const id of ['piecewise-uniform', 'cpiecewise']) {
      for (const tolDeg of [1e-2, 1e-4]) {
        const e = measure(byId(id), tolDeg * DEG, pairs, 257);
        expect(e.direction, id).toBeLessThanOrEqual(tolDeg * DEG * (1 + 1e-9));
        expect(e.length).toBeLessThan(1e-15);
      }
    }
    // on 90° exactly the plan is tight: the error sits just below τ
    const [[a, b]] = pairsAt([Math.PI / 2]) as [[number[], number[]]];
    const e = measure(byId('cpiecewise'), 1e-3 * DEG, [[a, b]], 4001);
    expect(e.direction / (1e-3 * DEG)).toBeGreaterThan(0.5);
  });

  it('textbook and three.js agree with the references the app uses elsewhere (no regression in the baselines)', () => {
    const out = new Float64Array(4);
    const o2 = new Float64Array(4);
    for (const [a, b] of pairs.slice(0, 5)) {
      slerpTextbookInto(out, a, b, 0.3);
      Quaternion.slerpFlat(o2 as unknown as number[], 0, a, 0, b, 0, 0.3);
      for (let k = 0; k < 4; k++) expect(Math.abs(out[k]! - o2[k]!)).toBeLessThan(1e-15);
      nlerpInto(out, a, b, 0.5);
      slerpInto(o2, a, b, 0.5);
      for (let k = 0; k < 4; k++) expect(Math.abs(out[k]! - o2[k]!)).toBeLessThan(1e-15);
    }
  });
});
