import { SCHEMA, type Check, type State } from './schema';

export type Listener = (state: Readonly<State>, changed: ReadonlySet<keyof State>) => void;

export interface Store {
  get(): Readonly<State>;
  /** Validate and apply a patch; unchanged or invalid keys are dropped. Returns the keys rejected. */
  set(patch: Partial<State>): Array<keyof State>;
  subscribe(listener: Listener): () => void;
  /** Notify listeners now of everything changed since the last flush (tests; the clock). */
  flush(): void;
}

const same = (x: unknown, y: unknown): boolean =>
  Array.isArray(x) && Array.isArray(y) ? x.length === y.length && x.every((v, i) => Object.is(v, y[i])) : Object.is(x, y);

/**
 * createStore(initial, schedule): the single source of truth. `set` validates each key through the
 * schema, drops unchanged values, and schedules one flush (by default per animation frame) that notifies
 * every listener once with the set of changed keys. A listener that writes to the store while it is
 * being notified is a feedback loop: that throws, so it is caught in development rather than debugged.
 */
export function createStore(
  initial: State, schedule: (cb: () => void) => void = defaultSchedule, onFlush?: (ms: number, changed: ReadonlySet<keyof State>) => void,
): Store {
  let state: State = { ...initial };
  let pending = new Set<keyof State>();
  let scheduled = false;
  let notifying = false;
  const listeners = new Set<Listener>();

  const flush = (): void => {
    scheduled = false;
    if (pending.size === 0) return;
    const changed = pending;
    pending = new Set();
    notifying = true;
    const start = onFlush ? performance.now() : 0;
    try {
      for (const l of [...listeners]) l(state, changed);
    } finally {
      notifying = false;
    }
    onFlush?.(performance.now() - start, changed);
  };

  return {
    get: () => state,
    set(patch) {
      if (notifying) throw new Error('store.set was called while listeners were being notified (a feedback loop).');
      const rejected: Array<keyof State> = [];
      let next: State | undefined;
      for (const key of Object.keys(patch) as Array<keyof State>) {
        const check = SCHEMA[key] as Check<unknown> | undefined;
        if (!check) continue;
        const res = check(patch[key]);
        if (!res.ok) {
          rejected.push(key);
          continue;
        }
        if (same(state[key], res.value)) continue;
        next ??= { ...state };
        (next as unknown as Record<string, unknown>)[key] = res.value;
        pending.add(key);
      }
      if (next) {
        state = next;
        if (!scheduled) {
          scheduled = true;
          schedule(flush);
        }
      }
      return rejected;
    },
    subscribe(listener) {
      listeners.add(listener);
      return () => listeners.delete(listener);
    },
    flush,
  };
}

function defaultSchedule(cb: () => void): void {
  if (typeof requestAnimationFrame === 'function') requestAnimationFrame(cb);
  else queueMicrotask(cb);
}

/** Keys that only move the animation along: views that do not show t can skip these updates. */
export const TIME_KEYS: ReadonlySet<keyof State> = new Set<keyof State>(['t', 'playing', 'speed']);

/**
 * A listener that runs only for a flush that changed one of `keys`: a view whose text follows the language
 * and a few settings does no work while A is dragged (at 60 updates a second, such no-op rewrites added up).
 */
export function onKeys(keys: ReadonlyArray<keyof State>, listener: Listener): Listener {
  const wanted = new Set(keys);
  return (state, changed) => {
    for (const k of changed) if (wanted.has(k)) { listener(state, changed); return; }
  };
}

/** True when a flush changed something besides `ignore` (null means the first render: always true). */
export function touches(changed: ReadonlySet<keyof State> | null, ignore: ReadonlySet<keyof State>): boolean {
  if (!changed) return true;
  for (const k of changed) if (!ignore.has(k)) return true;
  return false;
}
