/**
 * Curves you can hear (in the manner of Desmos's Audio Trace): a curve becomes a tone whose pitch follows
 * its value and whose stereo position follows x, left to right, with a tick where it crosses a level
 * (zero for δ(t), the tolerance τ for ε(Ω)), a chime at its maximum, a lower chime at its minimum and a
 * soft click at the current position. Web Audio only, no sound files.
 *
 * planTrace is pure (data in, a plan of frequencies, pans and events out) and unit-tested; scheduleTrace
 * turns a plan into audio nodes on any BaseAudioContext, so a test renders it through an OfflineAudioContext
 * and measures the pitch in the samples.
 */
import { hermiteAt, type Knot, type XY } from '../math/curves';

export type EventKind = 'cross' | 'max' | 'min' | 'mark';

export interface TraceEvent { time: number; kind: EventKind; x: number }

export interface TracePlan {
  duration: number;
  /** Frequency (Hz) and pan (−1 left … 1 right) at equal time steps over the duration. */
  freq: Float32Array;
  pan: Float32Array;
  events: TraceEvent[];
}

/** Two octaves, A3 to A5: low enough to be pleasant, wide enough to hear a 5 % change in value. */
export const F_LOW = 220;
export const F_HIGH = 880;
export const PAN_WIDTH = 0.9;

/** Pitch of value v on [lo, hi], exponential in v (equal steps in v are equal musical intervals). */
export function pitchOf(v: number, lo: number, hi: number, fLow = F_LOW, fHigh = F_HIGH): number {
  if (!(hi > lo) || !Number.isFinite(v)) return Math.sqrt(fLow * fHigh);
  const u = Math.min(1, Math.max(0, (v - lo) / (hi - lo)));
  return fLow * (fHigh / fLow) ** u;
}

export interface TraceOptions {
  /** Seconds for the whole curve. */
  duration?: number;
  /** Plot the value on a log scale (as the ε plot can): pitch then follows log10 of the value. */
  log?: boolean;
  /** The level whose crossings tick: 0 for δ(t), τ for ε(Ω). */
  level?: number;
  /** The current x, marked with a soft click. */
  mark?: number | null;
  steps?: number;
}

const yOf = (v: number, log: boolean, floor: number): number => (log ? Math.log10(Math.max(v, floor)) : v);

const hasSlope = (p: XY): p is Knot => typeof (p as { dy?: unknown }).dy === 'number';

/**
 * planTrace(points, options): the sound of a curve given as points sorted by x. Pitch runs over the curve's
 * own range (its minimum is the lowest note, its maximum the highest), so the shape can be heard at any Ω.
 * Events: every crossing of `level` strictly inside the curve, the maximum, an interior minimum, and `mark`.
 */
export function planTrace(points: ReadonlyArray<XY>, options: TraceOptions = {}): TracePlan {
  const duration = options.duration ?? 3;
  const steps = options.steps ?? 512;
  const log = options.log ?? false;
  const pts = points.filter((p) => Number.isFinite(p.x) && Number.isFinite(p.y));
  const freq = new Float32Array(steps);
  const pan = new Float32Array(steps);
  if (pts.length < 2) return { duration, freq: freq.fill(Math.sqrt(F_LOW * F_HIGH)), pan, events: [] };
  const x0 = pts[0]!.x;
  const x1 = pts[pts.length - 1]!.x;
  const span = x1 - x0 || 1;
  const positive = pts.filter((p) => p.y > 0).map((p) => p.y);
  const floor = positive.length ? Math.min(...positive) : 1e-12;
  let lo = Infinity;
  let hi = -Infinity;
  let iMax = 0;
  let iMin = 0;
  pts.forEach((p, i) => {
    const y = yOf(p.y, log, floor);
    if (y > hi) { hi = y; iMax = i; }
    if (y < lo) { lo = y; iMin = i; }
  });
  // Resample at equal x steps between the curve's points: along the Hermite segment where the points carry
  // slopes (δ(t)'s knots, drawn as those segments), linearly otherwise.
  let j = 0;
  for (let i = 0; i < steps; i++) {
    const x = x0 + (span * i) / (steps - 1);
    while (j < pts.length - 2 && pts[j + 1]!.x < x) j++;
    const a = pts[j]!;
    const b = pts[j + 1]!;
    const u = b.x > a.x ? Math.min(1, Math.max(0, (x - a.x) / (b.x - a.x))) : 0;
    const y = !log && hasSlope(a) && hasSlope(b) ? hermiteAt(a, b, u) : yOf(a.y, log, floor) * (1 - u) + yOf(b.y, log, floor) * u;
    freq[i] = pitchOf(y, lo, hi);
    pan[i] = PAN_WIDTH * (2 * (x - x0) / span - 1);
  }
  const at = (x: number) => ((x - x0) / span) * duration;
  const events: TraceEvent[] = [];
  const level = options.level;
  if (level !== undefined && Number.isFinite(level)) {
    // a crossing strictly inside the curve: the sign of y − level changes (a run of exact zeros between
    // two opposite signs is one crossing, at the first zero); touching the level at an end is not one
    let prev: XY | null = null;
    let zeroAt: number | null = null;
    for (const p of pts) {
      const d = p.y - level;
      if (d === 0) { zeroAt ??= p.x; continue; }
      if (prev && Math.sign(prev.y - level) !== Math.sign(d)) {
        const dp = prev.y - level;
        const x = zeroAt ?? prev.x + (p.x - prev.x) * (dp / (dp - d));
        if (x > x0 && x < x1) events.push({ time: at(x), kind: 'cross', x });
      }
      prev = p;
      zeroAt = null;
    }
  }
  if (hi > lo) {
    events.push({ time: at(pts[iMax]!.x), kind: 'max', x: pts[iMax]!.x });
    if (iMin > 0 && iMin < pts.length - 1) events.push({ time: at(pts[iMin]!.x), kind: 'min', x: pts[iMin]!.x });
  }
  if (options.mark !== undefined && options.mark !== null && Number.isFinite(options.mark)) {
    const x = Math.min(x1, Math.max(x0, options.mark));
    events.push({ time: at(x), kind: 'mark', x });
  }
  events.sort((p, q) => p.time - q.time);
  return { duration, freq, pan, events };
}

/** The voice of each event: partials (Hz), waveform, length (s) and loudness. */
const EVENT_SOUND: Record<EventKind, { partials: number[]; type: OscillatorType; length: number; gain: number }> = {
  cross: { partials: [2637], type: 'square', length: 0.04, gain: 0.16 },
  max: { partials: [1568, 2349, 3136], type: 'sine', length: 0.32, gain: 0.32 },
  min: { partials: [1047, 1568], type: 'sine', length: 0.32, gain: 0.32 },
  mark: { partials: [1319], type: 'triangle', length: 0.07, gain: 0.32 },
};

export interface Playing { end: number; stop(): void }

/**
 * scheduleTrace(ctx, plan): the tone (a sine whose frequency and pan follow the plan) and the event sounds,
 * from `start` (default: now + 50 ms). Returns when it ends and a stop() that silences it at once.
 */
export function scheduleTrace(
  ctx: BaseAudioContext, plan: TracePlan, opts: { start?: number; tone?: boolean; events?: boolean; destination?: AudioNode } = {},
): Playing {
  const start = opts.start ?? ctx.currentTime + 0.05;
  const out = opts.destination ?? ctx.destination;
  const master = ctx.createGain();
  master.gain.value = 0.5;
  master.connect(out);
  const sources: AudioScheduledSourceNode[] = [];
  const end = start + plan.duration;
  if (opts.tone ?? true) {
    const osc = ctx.createOscillator();
    osc.type = 'sine';
    osc.frequency.setValueAtTime(plan.freq[0]!, start);
    osc.frequency.setValueCurveAtTime(plan.freq, start, plan.duration);
    const env = ctx.createGain();
    env.gain.setValueAtTime(0, start);
    env.gain.linearRampToValueAtTime(0.5, start + 0.03);
    env.gain.setValueAtTime(0.5, end - 0.05);
    env.gain.linearRampToValueAtTime(0, end);
    const panner = ctx.createStereoPanner();
    panner.pan.setValueAtTime(plan.pan[0]!, start);
    panner.pan.setValueCurveAtTime(plan.pan, start, plan.duration);
    osc.connect(env).connect(panner).connect(master);
    osc.start(start);
    osc.stop(end + 0.01);
    sources.push(osc);
  }
  if (opts.events ?? true) {
    for (const e of plan.events) {
      const p = plan.pan[Math.min(plan.pan.length - 1, Math.round((e.time / plan.duration) * (plan.pan.length - 1)))] ?? 0;
      sources.push(...playEvent(ctx, e.kind, start + e.time, p, master));
    }
  }
  return {
    end,
    stop() {
      const now = ctx.currentTime;
      master.gain.cancelScheduledValues(now);
      master.gain.setValueAtTime(0, now);
      for (const s of sources) { try { s.stop(); } catch { /* not started or already stopped */ } }
      master.disconnect();
    },
  };
}

/** One event sound at time `at`, panned to `pan`, into `out`. */
export function playEvent(ctx: BaseAudioContext, kind: EventKind, at: number, pan: number, out: AudioNode): AudioScheduledSourceNode[] {
  const spec = EVENT_SOUND[kind];
  const env = ctx.createGain();
  env.gain.setValueAtTime(0, at);
  env.gain.linearRampToValueAtTime(spec.gain, at + 0.004);
  env.gain.exponentialRampToValueAtTime(0.0001, at + spec.length);
  const p = ctx.createStereoPanner();
  p.pan.value = Math.max(-1, Math.min(1, pan));
  env.connect(p).connect(out);
  return spec.partials.map((f, i) => {
    const o = ctx.createOscillator();
    o.type = spec.type;
    o.frequency.value = f;
    const g = ctx.createGain();
    g.gain.value = 1 / (i + 1);
    o.connect(g).connect(env);
    o.start(at);
    o.stop(at + spec.length + 0.02);
    return o;
  });
}

/**
 * A tone that follows a value while it changes (δ(t) while t is scrubbed or played): update() glides the
 * pitch and the pan there and keeps it sounding; after `hold` seconds without an update it fades out.
 */
export function createFollower(ctx: BaseAudioContext, out: AudioNode = ctx.destination, hold = 0.35) {
  const osc = ctx.createOscillator();
  osc.type = 'sine';
  const gain = ctx.createGain();
  gain.gain.value = 0;
  const panner = ctx.createStereoPanner();
  osc.connect(gain).connect(panner).connect(out);
  osc.start();
  return {
    update(freq: number, pan: number) {
      const now = ctx.currentTime;
      osc.frequency.setTargetAtTime(freq, now, 0.02);
      panner.pan.setTargetAtTime(Math.max(-1, Math.min(1, pan)), now, 0.02);
      gain.gain.cancelScheduledValues(now);
      gain.gain.setTargetAtTime(0.16, now, 0.02);
      gain.gain.setTargetAtTime(0, now + hold, 0.08);
    },
    event(kind: EventKind, pan: number) { playEvent(ctx, kind, ctx.currentTime + 0.01, pan, out); },
    silence() { const now = ctx.currentTime; gain.gain.cancelScheduledValues(now); gain.gain.setTargetAtTime(0, now, 0.03); },
    dispose() { try { osc.stop(); } catch { /* already stopped */ } osc.disconnect(); gain.disconnect(); panner.disconnect(); },
  };
}

export type Follower = ReturnType<typeof createFollower>;
