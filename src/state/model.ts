/**
 * The model source: runs the derive stage once per store flush and hands every view the same model and
 * the set of what changed (state keys and derived values). Views subscribe here, not to the store, for
 * anything they draw; they call store.set only to express an intent.
 */
import { createDerive, type Changed, type Model, type ModelKey } from './derive';
import type { Store } from './store';
import { debounced } from '../ui/debounce';

export type ModelListener = (model: Model, changed: Changed) => void;

export interface SubscribeOptions {
  /**
   * The element the listener draws into. While it is off screen (scrolled away, or not displayed) its
   * updates are gathered and drawn once they pause for CATCH_UP_MS (a drag's frames do no work for it);
   * as it comes on screen it catches up at once, before that frame is painted.
   */
  drawsInto?: Element;
}

/** How long the changes must pause before a view off screen catches up. */
export const CATCH_UP_MS = 250;

export interface ModelSource {
  get(): Model;
  subscribe(listener: ModelListener, opts?: SubscribeOptions): () => void;
  /** How many times each derived value has been computed (tests). */
  counts: Readonly<Record<ModelKey, number>>;
  dispose(): void;
}

export function createModelSource(store: Store): ModelSource {
  const derive = createDerive();
  let model = derive.update(store.get(), null).model;
  const listeners = new Set<ModelListener>();
  const off = store.subscribe((state, changedKeys) => {
    const r = derive.update(state, changedKeys);
    model = r.model;
    for (const l of [...listeners]) l(model, r.changed);
  });
  return {
    get: () => model,
    subscribe(listener, opts = {}) {
      const wrapped = opts.drawsInto ? whileOnScreen(opts.drawsInto, listener, () => model) : { listener, stop: () => {} };
      listeners.add(wrapped.listener);
      return () => { listeners.delete(wrapped.listener); wrapped.stop(); };
    },
    counts: derive.counts,
    dispose: () => { off(); listeners.clear(); },
  };
}

/**
 * A listener that runs at once while `target` is on screen, and otherwise, with the union of what changed
 * meanwhile, once the changes pause for CATCH_UP_MS or the target scrolls into view. Without
 * IntersectionObserver (old browsers, jsdom) every update is drawn at once.
 */
function whileOnScreen(target: Element, listener: ModelListener, current: () => Model): { listener: ModelListener; stop(): void } {
  if (typeof IntersectionObserver !== 'function') return { listener, stop: () => {} };
  let onScreen = true; // until the observer's first report, which comes with the next frame
  let pending: Set<Parameters<Changed['has']>[0]> | null = null;
  const catchUp = () => {
    later.cancel();
    if (!pending) return;
    const changed = pending;
    pending = null;
    listener(current(), changed);
  };
  // debounced: while the reader drags, a view nobody sees does no work at all (drawn in idle time it still
  // cost the next frame a layout of the whole page); it catches up once the changes pause
  const later = debounced(catchUp, CATCH_UP_MS);
  // an element that only touches the viewport's edge (the lesson just below the stage) is not on screen:
  // the second threshold reports the first visible pixel
  const io = new IntersectionObserver((entries) => {
    const e = entries[entries.length - 1]!;
    onScreen = e.isIntersecting && e.intersectionRatio > 0;
    if (onScreen) catchUp();
  }, { threshold: [0, 1e-6] });
  io.observe(target);
  // The observer reports after a frame is painted: a view scrolled into view with updates pending would
  // show its old numbers for one frame. While updates are pending, each scroll checks before the paint.
  let frame = 0;
  const check = () => {
    frame = 0;
    const r = target.getBoundingClientRect();
    if (pending && r.bottom > 0 && r.right > 0 && r.top < innerHeight && r.left < innerWidth && r.width > 0 && r.height > 0) catchUp();
  };
  const onScroll = () => { if (pending && !frame) frame = requestAnimationFrame(check); };
  addEventListener('scroll', onScroll, { capture: true, passive: true });
  return {
    listener: (m, changed) => {
      if (onScreen && !pending) { listener(m, changed); return; }
      pending ??= new Set();
      for (const k of changed) pending.add(k);
      if (onScreen) catchUp();
      else later.poke();
    },
    stop: () => {
      io.disconnect();
      removeEventListener('scroll', onScroll, { capture: true });
      later.cancel();
      if (frame) cancelAnimationFrame(frame);
      frame = 0;
      pending = null;
    },
  };
}

/** True when a flush changed any of `keys` (null means the first render: always true). */
export function changedAny(changed: Changed | null, keys: ReadonlyArray<Parameters<Changed['has']>[0]>): boolean {
  return !changed || keys.some((k) => changed.has(k));
}
