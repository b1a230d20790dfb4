/**
 * The construction step by step, as the paper builds it: previous/next buttons, "step k of n" and one
 * sentence saying what the step added. The step is a store key (`step=` in the link), so a teacher can
 * open the lesson at step 1 and build the figure in front of the class. Shown with the circle and the
 * sphere (they reveal the same parts in the same order; the sphere's captions say sphere and great circle).
 */
import { CONSTRUCTION_STEPS, type State } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import { tr, type MessageKey } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';

/** The patch for one step forwards (dir = 1) or backwards (dir = −1), kept within 1…CONSTRUCTION_STEPS. */
export function revealStepPatch(s: Readonly<State>, dir: number): Partial<State> {
  return { step: Math.min(CONSTRUCTION_STEPS, Math.max(1, Math.round(s.step + dir))) };
}

export const stepCaptionKey = (step: number, view: State['view'] = 'circle'): MessageKey =>
  (view === 'sphere' ? `step.sphereCaption${step}` : `step.caption${step}`) as MessageKey;

/** The views that reveal their construction step by step. */
export const revealsSteps = (view: State['view']): boolean => view === 'circle' || view === 'sphere';

export function mountSteps(host: HTMLElement, store: Store): () => void {
  const bar = el('div', { class: 'steps', role: 'group' });
  const prev = el('button', { type: 'button', class: 'btn icon-small', 'data-action': 'step-prev', 'aria-keyshortcuts': ', PageUp' }, '◀');
  const count = el('span', { class: 'step-count', 'data-step-count': '' });
  const next = el('button', { type: 'button', class: 'btn icon-small', 'data-action': 'step-next', 'aria-keyshortcuts': '. PageDown' }, '▶');
  const caption = el('p', { class: 'step-caption', 'aria-live': 'polite', 'data-step-caption': '' });
  bar.append(prev, count, next, caption);
  host.append(bar);
  const offs = [
    on(prev, 'click', () => store.set(revealStepPatch(store.get(), -1))),
    on(next, 'click', () => store.set(revealStepPatch(store.get(), 1))),
  ];
  const render = (s: Readonly<State>) => {
    const L = s.lang;
    bar.hidden = !revealsSteps(s.view);
    setAttr(bar, 'aria-label', tr(L, 'step.group'));
    setAttr(prev, 'aria-label', tr(L, 'step.prev'));
    setAttr(prev, 'title', tr(L, 'step.prev'));
    setAttr(next, 'aria-label', tr(L, 'step.next'));
    setAttr(next, 'title', tr(L, 'step.next'));
    setAttr(prev, 'aria-disabled', String(s.step <= 1));
    setAttr(next, 'aria-disabled', String(s.step >= CONSTRUCTION_STEPS));
    setText(count, tr(L, 'step.count', { k: s.step, n: CONSTRUCTION_STEPS }));
    setText(caption, tr(L, stepCaptionKey(s.step, s.view)));
    bar.dataset.step = String(s.step);
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang', 'view', 'step'], render)));
  return () => { offs.forEach((o) => o()); bar.remove(); };
}
