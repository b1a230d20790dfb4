import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { Quaternion } from 'three';
import {
  MathError, angleBetween, angularError, circleConstruction, correctedNlerp, delta, lerp, maxAngleForError,
  maxError, maxErrorAt, mid, nlerp, nlerpInto, normalize, piecewiseNlerp, piecewiseNlerpInto, planSubdivision,
  closestOnSphere, projectToCircle, projectToSphere, quatArcAngle, quatFromAxisAngle, quatSlerp, rotationAngle, shortestPath, quatToAxisAngle,
  slerp, slerpInterpolator, deltaCurve, hermiteAt, slerpInto, slerpTextbookInto, subdivide, tanMinusX, SMALL_ANGLE_T_STAR,
} from '../../src/math';

const RUNS = { numRuns: 1000 };
const deg = (d: number) => (d * Math.PI) / 180;
const dist = (a: ArrayLike<number>, b: ArrayLike<number>) => {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += (a[i]! - b[i]!) ** 2;
  return Math.sqrt(s);
};
const len = (v: ArrayLike<number>) => Math.sqrt(Array.from(v).reduce((s, x) => s + x * x, 0));

/** A random unit vector of dimension n (Gaussian-free: components in [-1,1], rejected near zero). */
const unitVec = (n: number) =>
  fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: n, maxLength: n })
    .filter((v) => len(v) > 0.1)
    .map((v) => normalize(v));

/** A pair of unit vectors of dimension n whose angle is below π − 1e-3 (a unique arc). */
const pair = (n: number) => fc.tuple(unitVec(n), unitVec(n)).filter(([a, b]) => angleBetween(a, b) < Math.PI - 1e-3);
const dims = fc.constantFrom(2, 3, 4);
const anyPair = dims.chain((n) => pair(n));
const tArb = fc.double({ min: 0, max: 1, noNaN: true });

/** A rotation of a by angle omega in the plane of a and a unit vector orthogonal to it. */
function pairAtAngle(omega: number, n = 3): [number[], number[]] {
  const a = new Array(n).fill(0);
  const b = new Array(n).fill(0);
  a[0] = 1;
  b[0] = Math.cos(omega);
  b[1] = Math.sin(omega);
  return [a, b];
}

describe('degenerate cases', () => {
  it('A = B: slerp, nlerp and correctedNlerp return A; δ ≡ 0; ε = 0', () => {
    const a = normalize([0.3, -0.4, 0.5]);
    for (const t of [0, 0.25, 0.5, 1]) {
      expect(dist(slerp(a, a, t), a)).toBeLessThan(1e-15);
      expect(dist(nlerp(a, a, t), a)).toBeLessThan(1e-15);
      expect(dist(correctedNlerp(a, a, t), a)).toBeLessThan(1e-15);
      expect(delta(t, 0)).toBe(0);
    }
    expect(maxError(0)).toBe(0);
    expect(angularError(0)).toBe(0);
    expect(maxErrorAt(0)).toBeCloseTo(SMALL_ANGLE_T_STAR, 15);
    expect(slerpInterpolator(a, a)(0.3)).toEqual(Array.from(slerp(a, a, 0.3)));
    expect(planSubdivision(0, 1e-3, 'bisect').pieces).toBe(1);
  });

  it('A = −B: slerp, nlerp, correctedNlerp, mid and the interpolator throw MathError "antipodal", never NaN', () => {
    const a = [0, 0, 1];
    const b = [0, 0, -1];
    for (const f of [() => slerp(a, b, 0.3), () => nlerp(a, b, 0.3), () => correctedNlerp(a, b, 0.3),
      () => mid(a, b), () => slerpInterpolator(a, b), () => slerpInto([0, 0, 0], a, b, 0.5),
      () => delta(0.3, Math.PI), () => maxError(Math.PI), () => planSubdivision(Math.PI, 0.01, 'uniform')]) {
      expect(f).toThrowError(MathError);
      try { f(); } catch (e) { expect((e as MathError).code).toBe('antipodal'); expect((e as Error).message).toMatch(/opposite|180/); }
    }
  });

  it('Ω = 1e-9: slerp is unit, at angle tΩ, and ε ≈ Ω²/(36√3) to 1e-12 relative', () => {
    const omega = 1e-9;
    const [a, b] = pairAtAngle(omega);
    expect(angleBetween(a, b)).toBeCloseTo(omega, 20);
    for (const t of [0.1, 0.5, 0.9]) {
      const m = slerp(a, b, t);
      expect(Math.abs(len(m) - 1)).toBeLessThan(1e-15);
      expect(Math.abs(angleBetween(a, m) - t * omega)).toBeLessThan(1e-20);
    }
    const approx = omega ** 2 / (36 * Math.sqrt(3));
    expect(Math.abs(maxError(omega) / approx - 1)).toBeLessThan(1e-12);
    expect(maxErrorAt(omega)).toBeCloseTo(SMALL_ANGLE_T_STAR, 12);
  });

  it('Ω = π − 1e-9: slerp is unit, at angle tΩ; δ and ε are finite; ε → 1/2, t* → 0', () => {
    const omega = Math.PI - 1e-9;
    const [a, b] = pairAtAngle(omega);
    expect(Math.abs(angleBetween(a, b) - omega)).toBeLessThan(1e-15);
    for (const t of [0, 0.1, 0.5, 0.9, 1]) {
      const m = slerp(a, b, t);
      expect(Math.abs(len(m) - 1)).toBeLessThan(1e-12);
      expect(Math.abs(angleBetween(a, m) - t * omega)).toBeLessThan(1e-12);
      expect(Number.isFinite(delta(t, omega))).toBe(true);
    }
    expect(maxError(omega)).toBeGreaterThan(0.4999);
    expect(maxError(omega)).toBeLessThan(0.5);
    expect(maxErrorAt(omega)).toBeLessThan(1e-3);
    const plan = planSubdivision(omega, 0.01, 'bisect');
    expect(plan.maxError).toBeLessThanOrEqual(0.01);
  });

  it('out may alias an input (slerpInto, nlerpInto, piecewiseNlerpInto)', () => {
    const a = normalize([1, 2, 3, 4]);
    const b = normalize([-2, 1, 0.5, 3]);
    const want = slerp(a, b, 0.3);
    const a1 = a.slice();
    slerpInto(a1, a1, b, 0.3);
    expect(dist(a1, want)).toBeLessThan(1e-15);
    const b1 = b.slice();
    slerpInto(b1, a, b1, 0.3);
    expect(dist(b1, want)).toBeLessThan(1e-15);
    const wantN = nlerp(a, b, 0.7);
    const a2 = a.slice();
    nlerpInto(a2, a2, b, 0.7);
    expect(dist(a2, wantN)).toBeLessThan(1e-15);
    const nodes = subdivide(a, b, planSubdivision(angleBetween(a, b), 1e-3, 'bisect')).map((v) => v.slice());
    const wantP = piecewiseNlerp(nodes, 0.3);
    const out = nodes[1]!;
    piecewiseNlerpInto(out, nodes, 0.3 * 0 + 0.1);
    expect(len(out)).toBeCloseTo(1, 14);
    // out aliased with a node: the result is that of the unaliased call at the same t
    expect(dist(out, piecewiseNlerp(subdivide(a, b, planSubdivision(angleBetween(a, b), 1e-3, 'bisect')), 0.1))).toBeLessThan(1e-15);
    // and it is piecewise nlerp: within the plan's angle error of slerp (chord ≤ angle)
    expect(dist(wantP, slerp(a, b, 0.3))).toBeLessThanOrEqual(planSubdivision(angleBetween(a, b), 1e-3, 'bisect').angularError);
  });

  for (const n of [2, 3, 4]) {
    it(`n = ${n}: slerp, nlerp and the construction identities hold`, () => {
      const a = normalize(Array.from({ length: n }, (_, i) => i + 1));
      const b = normalize(Array.from({ length: n }, (_, i) => (i % 2 ? -1 : 2) * (n - i)));
      const omega = angleBetween(a, b);
      const m = slerp(a, b, 0.25);
      expect(m).toHaveLength(n);
      expect(Math.abs(angleBetween(a, m) - 0.25 * omega)).toBeLessThan(1e-12);
      expect(Math.abs(angleBetween(m, b) - 0.75 * omega)).toBeLessThan(1e-12);
      expect(dist(correctedNlerp(a, b, 0.25), m)).toBeLessThan(1e-12);
      expect(dist(nlerp(a, b, 0.25), normalize(lerp(a, b, 0.25)))).toBeLessThan(1e-15);
    });
  }
});

describe('bad input', () => {
  it('rejects mismatched dimensions, zero, non-finite vectors and NaN t with a typed, readable error', () => {
    const cases: Array<[() => unknown, string]> = [
      [() => slerp([1, 0], [1, 0, 0], 0.5), 'dimension'],
      [() => slerp([1], [1], 0.5), 'dimension'],
      [() => slerp([0, 0], [1, 0], 0.5), 'zero-vector'],
      [() => slerp([Number.NaN, 0], [1, 0], 0.5), 'non-finite'],
      [() => nlerp([Infinity, 0], [1, 0], 0.5), 'non-finite'],
      [() => slerp([1, 0], [0, 1], Number.NaN), 'bad-parameter'],
      [() => delta(0.2, -1), 'bad-parameter'],
      [() => maxAngleForError(Number.NaN), 'bad-parameter'],
      [() => planSubdivision(1, 0, 'bisect'), 'bad-parameter'],
      [() => planSubdivision(1, 0.01, 'spline' as never), 'bad-parameter'],
      [() => planSubdivision(Math.PI - 1e-3, 1e-300, 'uniform'), 'too-many-pieces'],
      [() => normalize([0, 0, 0]), 'zero-vector'],
      [() => quatFromAxisAngle([0, 0, 0], 1), 'zero-vector'],
    ];
    for (const [f, code] of cases) {
      let err: unknown;
      try { f(); } catch (e) { err = e; }
      expect(err, code).toBeInstanceOf(MathError);
      expect((err as MathError).code).toBe(code);
      expect((err as MathError).message.length).toBeGreaterThan(10);
    }
  });

  it('normalises non-unit inputs and clamps t to [0, 1]', () => {
    expect(dist(slerp([2, 0], [0, 5], 0.5), [Math.SQRT1_2, Math.SQRT1_2])).toBeLessThan(1e-15);
    expect(slerp([1, 0], [0, 1], -3)).toEqual(slerp([1, 0], [0, 1], 0));
    expect(dist(slerp([1, 0], [0, 1], 7), [0, 1])).toBeLessThan(1e-15);
    expect(delta(-1, 1)).toBe(0);
    expect(delta(2, 1)).toBe(0);
  });
});

describe('properties (fast-check, 1000 runs each)', () => {
  it('|slerp| = 1 and the angle from A to slerp(t) is tΩ', () => {
    fc.assert(fc.property(anyPair, tArb, ([a, b], t) => {
      const m = slerp(a, b, t);
      const omega = angleBetween(a, b);
      return Math.abs(len(m) - 1) < 1e-12 && Math.abs(angleBetween(a, m) - t * omega) < 1e-12;
    }), RUNS);
  });

  it('endpoints: slerp(0) = A, slerp(1) = B; nlerp the same', () => {
    fc.assert(fc.property(anyPair, ([a, b]) =>
      dist(slerp(a, b, 0), a) < 1e-12 && dist(slerp(a, b, 1), b) < 1e-12 &&
      dist(nlerp(a, b, 0), a) < 1e-15 && dist(nlerp(a, b, 1), b) < 1e-15), RUNS);
  });

  it('slerp agrees with three.js Quaternion.slerpQuaternions on 4-D unit pairs to 1e-12', () => {
    // three.js computes sin Ω as √(1 − cos²Ω): its relative error is about ε/sin²Ω, 2.2e-12 at Ω = 0.01
    // (seed 202992385 found Ω = 0.01000 with an error of 1.0e-12: three.js's digits, not ours; see the
    // Ω = 1e-9 test). Where that bound is under 1e-13 (Ω > 0.05) three.js is exact enough to compare with.
    const wide = pair(4).filter(([a, b]) => angleBetween(a, shortestPath(a, b)) > 0.05);
    fc.assert(fc.property(wide, tArb, ([a, b0], t) => {
      const b = shortestPath(a, b0); // three.js always takes the shorter path on S³
      const q = new Quaternion().slerpQuaternions(new Quaternion(...(a as [number, number, number, number])),
        new Quaternion(...b), t);
      return dist(slerp(a, b, t), [q.x, q.y, q.z, q.w]) < 1e-12 &&
        dist(quatSlerp(a, b0, t), [q.x, q.y, q.z, q.w]) < 1e-12;
    }), RUNS);
  });

  it('the interpolator agrees with slerp to 1e-15', () => {
    fc.assert(fc.property(anyPair, tArb, ([a, b], t) => dist(slerpInterpolator(a, b)(t), slerp(a, b, t)) < 1e-15), RUNS);
  });

  it('the textbook formula (7) agrees with slerp to 1e-12 when 1e-4 < Ω < π − 0.05 (acos loses digits outside)', () => {
    // acos(c) has an error of about ε/sin Ω, and (7) divides by sin Ω again: near π that reaches 1e-12
    // (seed 181382256: Ω = π − 0.0053, error 1.01e-12, the textbook formula's digits; slerp keeps them
    // because it builds the tangent from A + B there). Away from both ends the formula is exact to 1e-12.
    const wide = anyPair.filter(([a, b]) => angleBetween(a, b) > 1e-4 && angleBetween(a, b) < Math.PI - 0.05);
    fc.assert(fc.property(wide, tArb, ([a, b], t) =>
      dist(slerpTextbookInto(new Array(a.length), a, b, t), slerp(a, b, t)) < 1e-12), RUNS);
    // where it does lose digits: Ω = 1e-11 collapses to A with acos, while slerp keeps tΩ
    const a = [0, 1, 0, 0];
    const b = normalize([1e-11, 1, 0, 0]);
    expect(dist(slerpTextbookInto([0, 0, 0, 0], a, b, 0.5), a)).toBe(0);
    expect(Math.abs(angleBetween(a, slerp(a, b, 0.5)) - 0.5e-11)).toBeLessThan(1e-24);
  });

  it('correctedNlerp agrees with slerp to 1e-12', () => {
    fc.assert(fc.property(anyPair, tArb, ([a, b], t) => dist(correctedNlerp(a, b, t), slerp(a, b, t)) < 1e-12), RUNS);
  });

  const omegaArb = fc.double({ min: 1e-6, max: Math.PI - 1e-6, noNaN: true });
  it('δ(1 − t) = −δ(t); δ(0) = δ(1/2) = δ(1) = 0', () => {
    // s = 1 − t is rounded; t' = 1 − s is exact (Sterbenz), so (t', s) is an exact mirror pair
    fc.assert(fc.property(tArb, omegaArb, (t, w) => {
      const s = 1 - t;
      const t1 = 1 - s;
      return Math.abs(delta(s, w) + delta(t1, w)) < 1e-12 && delta(0, w) === 0 && delta(0.5, w) === 0 && delta(1, w) === 0;
    }), RUNS);
  });

  it('δ > 0 on (0, 1/2) and δ < 0 on (1/2, 1)', () => {
    const inner = fc.double({ min: 1e-3, max: 0.5 - 1e-3, noNaN: true });
    fc.assert(fc.property(inner, fc.double({ min: 1e-2, max: Math.PI - 1e-6, noNaN: true }), (t, w) =>
      delta(t, w) > 0 && delta(1 - t, w) < 0), RUNS);
  });

  it('the larger Ω, the larger ε and the smaller t*', () => {
    // t* = 0.2113… − 0.006415·Ω² + O(Ω⁴): two angles whose t* differ by less than an ulp of 0.21 (2.8e-17)
    // cannot be ordered in double precision (Ω = 1e-6 and 1.001e-6 differ by 1.3e-17), so t* is required
    // to fall strictly only where the true fall, 0.006415·(hi² − lo²), is at least 8 ulps; below that
    // it may not rise by more than one ulp. ε ~ Ω²/(36√3) changes by a relative 2ΔΩ/Ω: always resolvable.
    const ULP = 2 ** -54; // an ulp of numbers in [0.125, 0.25)
    fc.assert(fc.property(omegaArb, omegaArb, (w1, w2) => {
      if (Math.abs(w1 - w2) < 1e-9) return true;
      const [lo, hi] = w1 < w2 ? [w1, w2] : [w2, w1];
      const resolvable = 0.006415 * (hi * hi - lo * lo) >= 8 * ULP;
      const tOk = resolvable ? maxErrorAt(lo) > maxErrorAt(hi) : maxErrorAt(hi) <= maxErrorAt(lo) + ULP;
      return maxError(lo) < maxError(hi) && tOk;
    }), RUNS);
    // the seed that found it: the pair is not resolvable, and the check above accepts it
    expect(Math.abs(maxErrorAt(1.001e-6) - maxErrorAt(1e-6))).toBeLessThanOrEqual(ULP);
  });

  it('planSubdivision never under-counts: every piece fits τ, one piece (or halving) fewer would not', () => {
    const tauArb = fc.double({ min: 1e-8, max: 0.4, noNaN: true });
    fc.assert(fc.property(fc.double({ min: 1e-9, max: Math.PI - 1e-9, noNaN: true }), tauArb,
      fc.constantFrom('bisect' as const, 'uniform' as const), (w, tau, method) => {
        const plan = planSubdivision(w, tau, method);
        const fewer = method === 'uniform' ? plan.pieces - 1 : plan.pieces / 2;
        const ok = maxError(w / plan.pieces) <= tau && plan.maxError <= tau;
        const minimal = plan.pieces === 1 || maxError(w / fewer) > tau;
        const bisectShape = method === 'uniform' || plan.pieces === 2 ** plan.depth;
        return ok && minimal && bisectShape && Math.abs(plan.pieceAngle * plan.pieces - w) < 1e-12;
      }), RUNS);
  });

  it('maxAngleForError inverts ε: ε(Ω_max(τ)) ≤ τ < ε(Ω_max(τ)·(1 + 1e-12))', () => {
    fc.assert(fc.property(fc.double({ min: 1e-10, max: 0.499, noNaN: true }), (tau) => {
      const w = maxAngleForError(tau);
      return maxError(w) <= tau && maxError(Math.min(w * (1 + 1e-12), Math.PI - 1e-16)) > tau;
    }), RUNS);
  });

  it('subdivided nodes lie on the arc at equal angles, and piecewise nlerp stays within τ of slerp', () => {
    fc.assert(fc.property(pair(3), fc.double({ min: 1e-4, max: 0.1, noNaN: true }), fc.constantFrom('bisect' as const, 'uniform' as const), tArb,
      ([a, b], tau, method, t) => {
        const omega = angleBetween(a, b);
        const plan = planSubdivision(omega, tau, method);
        const nodes = subdivide(a, b, plan);
        if (nodes.length !== plan.pieces + 1) return false;
        for (let i = 1; i < nodes.length; i++) {
          if (Math.abs(angleBetween(nodes[i - 1]!, nodes[i]!) - plan.pieceAngle) > 1e-11) return false;
        }
        // the angular gap between piecewise nlerp and slerp is at most Ω′·ε(Ω′)
        const gap = angleBetween(piecewiseNlerp(nodes, t), slerp(a, b, t));
        return gap <= plan.angularError + 1e-12;
      }), { numRuns: 300 });
  });
});

describe('ε(Ω): closed form against brute force, and the paper’s numbers', () => {
  it('matches the maximum of δ on a fine grid (10⁵ steps, then golden-section refine) to 1e-12', () => {
    for (let d = 1; d < 180; d += 7) {
      const w = deg(d);
      let best = 0;
      let bestT = 0;
      for (let i = 0; i <= 100000; i++) {
        const t = (i / 100000) * 0.5;
        const v = delta(t, w);
        if (v > best) { best = v; bestT = t; }
      }
      let lo = Math.max(0, bestT - 1e-5);
      let hi = Math.min(0.5, bestT + 1e-5);
      for (let k = 0; k < 80; k++) {
        const m1 = lo + (hi - lo) * 0.382;
        const m2 = lo + (hi - lo) * 0.618;
        if (delta(m1, w) < delta(m2, w)) lo = m1; else hi = m2;
      }
      const brute = Math.max(best, delta((lo + hi) / 2, w));
      expect(Math.abs(maxError(w) - brute), `Ω = ${d}°`).toBeLessThan(1e-12);
      expect(Math.abs(maxErrorAt(w) - (lo + hi) / 2), `t* at ${d}°`).toBeLessThan(1e-6);
    }
  });

  it('agrees with the textbook closed form a = arccos √(Ω / (2 tan(Ω/2))) away from 0', () => {
    for (let d = 10; d < 180; d += 10) {
      const w = deg(d);
      const a = Math.acos(Math.sqrt(w / (2 * Math.tan(w / 2))));
      const eps = a / w - Math.tan(a) / (2 * Math.tan(w / 2));
      expect(Math.abs(maxError(w) - eps)).toBeLessThan(1e-12);
      expect(Math.abs(maxErrorAt(w) - (0.5 - a / w))).toBeLessThan(1e-12);
    }
  });

  it('reproduces the paper: ε(30°) = 0.4458 %, ε(60°) = 1.8616 %, ε(120°) = 9.1236 %, ratio 4.90', () => {
    expect(maxError(deg(30)) * 100).toBeCloseTo(0.4458, 4);
    expect(maxError(deg(60)) * 100).toBeCloseTo(1.8616, 4);
    expect(maxError(deg(120)) * 100).toBeCloseTo(9.1236, 4);
    expect(maxError(deg(120)) / maxError(deg(60))).toBeCloseTo(4.90, 2);
    const plan = planSubdivision(deg(120), 0.02, 'bisect');
    expect(plan.pieces).toBe(2);
    expect(plan.pieceAngle).toBeCloseTo(deg(60), 15);
  });

  it('δ matches a geometric root-finder: the chord parameter whose ray hits the slerp point', () => {
    for (const d of [5, 45, 90, 135, 175]) {
      const w = deg(d);
      const [a, b] = pairAtAngle(w, 2);
      for (const t of [0.1, 0.3, 0.7]) {
        const m = slerp(a, b, t);
        // solve cross(lerp(s), m) = 0 for s by bisection
        let lo = 0;
        let hi = 1;
        const f = (s: number) => { const e = lerp(a, b, s); return e[0]! * m[1]! - e[1]! * m[0]!; };
        for (let k = 0; k < 200; k++) { const c = (lo + hi) / 2; if (f(lo) * f(c) <= 0) hi = c; else lo = c; }
        expect(Math.abs((lo + hi) / 2 - t - delta(t, w))).toBeLessThan(1e-14);
      }
    }
  });

  it('tanMinusX is continuous across its series threshold and exact at small x', () => {
    const x = 0.25 - 1e-12;
    expect(Math.abs(tanMinusX(x) / (Math.tan(x) - x) - 1)).toBeLessThan(1e-14);
    expect(tanMinusX(1e-6)).toBeCloseTo(1e-18 / 3, 30);
    expect(tanMinusX(-0.1)).toBeCloseTo(-(Math.tan(0.1) - 0.1), 15);
  });
});

describe('quaternions', () => {
  it('a 120° rotation is a 60° arc on S³; q and −q are the same rotation; the long way is 360° − 120°', () => {
    const qa = quatFromAxisAngle([0, 0, 1], 0);
    const qb = quatFromAxisAngle([0, 0, 1], deg(120));
    expect(rotationAngle(qa, qb)).toBeCloseTo(deg(120), 14);
    expect(quatArcAngle(qa, qb)).toBeCloseTo(deg(60), 14);
    const neg = qb.map((x) => -x);
    expect(rotationAngle(qa, neg)).toBeCloseTo(deg(120), 14);
    expect(quatArcAngle(qa, neg, true)).toBeCloseTo(deg(120), 14);
    expect(dist(shortestPath(qa, neg), qb)).toBeLessThan(1e-15);
    // halfway along the long way is a 120° turn about the opposite axis (240° of 360° − 120°, halved)
    const long = quatSlerp(qa, qb, 0.5, true);
    const { axis, angle } = quatToAxisAngle(long);
    expect(angle).toBeCloseTo(deg(120), 13);
    expect(axis[2]).toBeCloseTo(-1, 13);
    expect(quatToAxisAngle(quatSlerp(qa, qb, 0.5)).axis[2]).toBeCloseTo(1, 13);
  });
});

describe('construction and constrain functions', () => {
  it('K lies on chord AB and on ray OM; F = E/|E|; K′, E′ are on the x axis', () => {
    fc.assert(fc.property(fc.double({ min: -7, max: 7, noNaN: true }), fc.double({ min: -7, max: 7, noNaN: true }), tArb, (al, be, t) => {
      const c = circleConstruction(al, be, t);
      if (c.status !== 'ok') return true;
      const { A, B, K, M, E, F } = c;
      const onChord = Math.abs((B[0] - A[0]) * (K[1] - A[1]) - (B[1] - A[1]) * (K[0] - A[0])) < 1e-12;
      const onRay = Math.abs(K[0] * M[1] - K[1] * M[0]) < 1e-12 && K[0] * M[0] + K[1] * M[1] > 0;
      const f = normalize(E);
      return onChord && onRay && dist(f, F) < 1e-15 && c.K1[1] === 0 && c.E1[1] === 0 && c.correctedResidual < 1e-12;
    }), RUNS);
  });

  it('reports coincident and antipodal pairs with finite points only', () => {
    const same = circleConstruction(1, 1, 0.3);
    expect(same.status).toBe('coincident');
    const opp = circleConstruction(0, Math.PI, 0.5);
    expect(opp.status).toBe('antipodal');
    for (const c of [same, opp]) {
      for (const v of Object.values(c)) {
        if (Array.isArray(v)) expect(v.every(Number.isFinite)).toBe(true);
        else if (typeof v === 'number') expect(Number.isFinite(v)).toBe(true);
      }
    }
    expect(circleConstruction(0, deg(179.999), 0.5).status).toBe('ok');
  });

  it('projectToCircle and projectToSphere constrain a pointer to the surface', () => {
    expect(projectToCircle(3, 3)).toBeCloseTo(Math.PI / 4, 15);
    expect(projectToCircle(0, 0, 1.25)).toBe(1.25);
    expect(projectToCircle(Number.NaN, 1, 0.5)).toBe(0.5);
    expect(projectToSphere([0, 0, 5], [0, 0, -1])).toEqual([0, 0, 1]);
    expect(projectToSphere([0, 2, 5], [0, 0, -1])).toBeNull();
    // a ray that misses the sphere is constrained to its silhouette, the nearest point of the sphere
    const edge = closestOnSphere([0, 2, 5], [0, 0, -1])!;
    expect(edge[0]).toBeCloseTo(0, 15);
    expect(edge[1]).toBeCloseTo(1, 15);
    expect(edge[2]).toBeCloseTo(0, 15);
    expect(closestOnSphere([0, 0, 0], [0, 0, 0])).toBeNull();
    const p = projectToSphere([0.3, 0.2, 4], [0, 0, -1])!;
    expect(Math.abs(len(p) - 1)).toBeLessThan(1e-15);
    expect(p[2]).toBeGreaterThan(0);
  });
});

describe('δ(t) as Hermite knots (the plot draws these segments)', () => {
  it('every segment stays within 1e-4 of δ between its knots, for Ω every 0.1° up to 179.9° and 200 random Ω up to 180° − 1e-6°', () => {
    const omegas = [...Array.from({ length: 1800 }, (_, i) => i / 10), 179.9,
      ...fc.sample(fc.double({ min: 0, max: 180 - 1e-6, noNaN: true }), { numRuns: 200, seed: 20261214 })];
    let worst = 0;
    for (const om of omegas) {
      const w = deg(om);
      const k = deltaCurve(om);
      expect(k.length).toBeLessThanOrEqual(80);
      for (let j = 1; j < k.length; j++) {
        const a = k[j - 1]!;
        const b = k[j]!;
        expect(b.x).toBeGreaterThan(a.x);
        for (let s = 1; s < 32; s++) {
          const u = s / 32;
          worst = Math.max(worst, Math.abs(hermiteAt(a, b, u) - delta(a.x + u * (b.x - a.x), w)));
        }
      }
    }
    expect(worst).toBeLessThan(1e-4);
    expect(worst).toBeGreaterThan(1e-5); // the bound is used, not far exceeded by wasted knots
  });
});
