/**
 * A debounce with one timer (no DOM, so the state layer uses it too): run `fn` once `ms` have passed since
 * the last poke(). The timer is moved on by looking at the time of the last poke when it fires, rather than
 * cleared and set again on every poke: a drag pokes 60 times a second.
 */
export function debounced(fn: () => void, ms: number): { poke(): void; cancel(): void } {
  let handle: ReturnType<typeof setTimeout> | undefined;
  let last = 0;
  const due = () => {
    const rest = last + ms - performance.now();
    if (rest > 1) { handle = setTimeout(due, rest); return; }
    handle = undefined;
    fn();
  };
  return {
    poke() {
      last = performance.now();
      handle ??= setTimeout(due, ms);
    },
    cancel() {
      clearTimeout(handle);
      handle = undefined;
    },
  };
}
