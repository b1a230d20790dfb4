import { tanMinusX } from './epsilon';
import { MathError } from './errors';

/** t* for Ω → 0: 1/2 − 1/√12. */
export const SMALL_ANGLE_T_STAR = 0.5 - 1 / Math.sqrt(12);

function checkOmega(omega: number): void {
  if (!Number.isFinite(omega) || omega < 0) {
    throw new MathError('bad-parameter', 'The angle Ω must be a finite number of radians, at least 0.');
  }
  if (omega >= Math.PI) {
    throw new MathError('antipodal', 'At Ω = 180° the points are opposite and the arc is not unique.');
  }
}

function checkT(t: number): number {
  if (!Number.isFinite(t)) throw new MathError('bad-parameter', 'The parameter t must be a finite number.');
  return t < 0 ? 0 : t > 1 ? 1 : t;
}

/** δ without validation, for the hot paths that already checked t ∈ [0,1] and Ω ∈ [0, π). */
export function deltaUnchecked(t: number, omega: number): number {
  if (omega === 0) return 0;
  const h = omega / 2;
  const u = t - 0.5;
  // tan(2uh) − 2u·tan h, written as g(2uh) − 2u·g(h) with g(x) = tan x − x: no cancellation at small Ω.
  return (tanMinusX(2 * u * h) - 2 * u * tanMinusX(h)) / (2 * Math.tan(h));
}

/**
 * dδ/dt without validation: −1 + (Ω/2)·sec²((t − ½)Ω) / tan(Ω/2), written as ((Ω/2)·tan²((t − ½)Ω) − g(Ω/2)) / tan(Ω/2)
 * with g(x) = tan x − x, so small Ω loses nothing to cancellation (the slope is O(Ω²) there).
 */
export function deltaSlopeUnchecked(t: number, omega: number): number {
  if (omega === 0) return 0;
  const h = omega / 2;
  const q = Math.tan((t - 0.5) * omega);
  return (h * q * q - tanMinusX(h)) / Math.tan(h);
}

/**
 * delta(t, Ω) is the lag function (2): the parameter shift with SLERP(t) = NLERP(t + δ(t)),
 *   δ(t) = 1/2 − t + tan((t − 1/2)Ω) / (2 tan(Ω/2)).
 * t is clamped to [0, 1]; Ω in radians, 0 ≤ Ω < π (Ω ≥ π: MathError 'antipodal'). δ ≡ 0 at Ω = 0.
 */
export function delta(t: number, omega: number): number {
  checkOmega(omega);
  return deltaUnchecked(checkT(t), omega);
}

/** The half-width a of the maximum: tan²a = (tan h − h)/h with h = Ω/2 (cos²a = Ω / (2 tan(Ω/2))). */
function maxHalfWidth(omega: number): number {
  const h = omega / 2;
  return Math.atan(Math.sqrt(tanMinusX(h) / h));
}

/** maxErrorAt(Ω) is t*, where δ reaches its maximum ε(Ω); t* → 1/2 − 1/√12 as Ω → 0, → 0 as Ω → π. */
export function maxErrorAt(omega: number): number {
  checkOmega(omega);
  if (omega === 0) return SMALL_ANGLE_T_STAR;
  return 0.5 - maxHalfWidth(omega) / omega;
}

/**
 * maxError(Ω) is ε(Ω) = max δ(t) over t, formula (8), in closed form:
 *   a = arccos √(Ω / (2 tan(Ω/2))),  ε = a/Ω − tan a / (2 tan(Ω/2)),
 * evaluated as δ(t*) through the cancellation-free δ, so it stays accurate as Ω → 0 (ε ≈ Ω²/(36√3)).
 */
export function maxError(omega: number): number {
  checkOmega(omega);
  if (omega === 0) return 0;
  return deltaUnchecked(0.5 - maxHalfWidth(omega) / omega, omega);
}

/**
 * maxGapAt(Ω) is the parameter t at which the angle between NLERP(t) and SLERP(t) (∠FOM) is largest.
 * F = NLERP(t) is the slerp point of parameter s with s + δ(s) = t, so ∠FOM = Ω·δ(s), largest (Ω·ε) at
 * s = t*: that is t = t* + ε(Ω), not t* itself. → 1/2 − 1/√12 as Ω → 0.
 */
export function maxGapAt(omega: number): number {
  return maxErrorAt(omega) + maxError(omega);
}

/** angularError(Ω) = Ω·ε(Ω): the largest angle (radians) between the nlerp and the slerp point. */
export function angularError(omega: number): number {
  return omega * maxError(omega);
}

/**
 * maxAngleForError(τ) is Ω_max(τ), the largest Ω with ε(Ω) ≤ τ: the inverse of ε, found by bisection
 * down to adjacent doubles, so ε(Ω_max) ≤ τ always holds. τ ≥ 1/2 gives π (every Ω < π qualifies).
 */
export function maxAngleForError(tau: number): number {
  if (!Number.isFinite(tau) || tau < 0) {
    throw new MathError('bad-parameter', 'The tolerance τ must be a finite number, at least 0.');
  }
  if (tau === 0) return 0;
  if (tau >= 0.5) return Math.PI;
  // ε(Ω) ≈ Ω²/(36√3) for small Ω and ε grows faster than that, so this bracket holds the root.
  let hi = Math.min(Math.PI, Math.sqrt(36 * Math.sqrt(3) * tau) * 1.0000001);
  while (maxError(Math.min(hi, Math.PI * (1 - 1e-16))) <= tau && hi < Math.PI) hi = Math.min(Math.PI, hi * 2);
  let lo = 0;
  for (;;) {
    const m = lo + (hi - lo) / 2;
    if (m <= lo || m >= hi) break;
    if (m < Math.PI && maxError(m) <= tau) lo = m;
    else hi = m;
  }
  return lo;
}
