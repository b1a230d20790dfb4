/**
 * The strip above the stage (issue 12): the guided tour's current step (`tour=`), or the exercise being
 * worked in the figure (`ex=` naming a state exercise). A step sets its whole scene through tourPatch; the
 * reader may take over at any time (drag, play, change anything) and "Back to the tour" sets the scene
 * again. The elements a step points at carry `data-tour-highlight`. Handlers only call store.set.
 */
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import type { Lang } from '../state/schema';
import type { Store } from '../state/store';
import { el, on, setAttr, setText } from '../ui/dom';
import { EXERCISES, exerciseById, type Exercise } from './exercises';
import { fill, type ExercisesView } from './exerciseView';
import { TOUR, sceneOf, takenOver, tourPatch } from './tour';
import type { LessonText } from './text.en';

const HIGHLIGHT = 'data-tour-highlight';

export function mountTour(
  host: HTMLElement, store: Store, model: ModelSource, texts: Record<Lang, LessonText>, exercises: Pick<ExercisesView, 'open' | 'checkFigure'>,
): () => void {
  const strip = el('section', { class: 'tour', hidden: '' }); // named by aria-label: the tour, or the exercise
  const count = el('p', { class: 'tour-count', 'data-tour-count': '' });
  const title = el('h2', { id: 'tour-title', class: 'tour-title', tabindex: '-1' });
  const body = el('p', { class: 'tour-body', 'data-tour-body': '' });
  const exploring = el('p', { class: 'tour-exploring', 'data-tour-exploring': '', hidden: '' });
  const exploringText = el('span');
  const resume = el('button', { type: 'button', class: 'btn primary', 'data-action': 'tour-resume' });
  exploring.append(exploringText, document.createTextNode(' '), resume);
  const live = el('p', { class: 'tour-live', 'data-tour-live': '' });
  const feedback = el('p', { class: 'ex-feedback', 'aria-live': 'polite' });
  const nav = el('div', { class: 'tour-nav' });
  const back = el('button', { type: 'button', class: 'btn', 'data-action': 'tour-back' });
  const next = el('button', { type: 'button', class: 'btn primary', 'data-action': 'tour-next' });
  const checkBtn = el('button', { type: 'button', class: 'btn primary', 'data-action': 'ex-check-figure' });
  const toExercise = el('button', { type: 'button', class: 'btn', 'data-action': 'ex-open' });
  const close = el('button', { type: 'button', class: 'btn icon tour-close', 'data-action': 'tour-close' }, '×');
  const dots = el('ol', { class: 'tour-dots' });
  const dotButtons = TOUR.map((_, i) => {
    const li = el('li');
    const b = el('button', { type: 'button', class: 'tour-dot', 'data-tour-dot': String(i + 1) }, String(i + 1));
    li.append(b);
    dots.append(li);
    return b;
  });
  nav.append(dots, back, next, checkBtn, toExercise, close);
  const main = el('div', { class: 'tour-main' });
  main.append(count, title, body, exploring, live, feedback);
  strip.append(main, nav);
  host.append(strip);

  let applied = 0; // the step whose scene was last set
  let highlighted: Element[] = [];
  let wanted: readonly string[] = [];
  let mode: 'off' | 'tour' | 'exercise' = 'off';
  let exercise: Exercise | undefined;

  const applyHighlights = () => {
    const stage = document.getElementById('stage');
    const now = stage && wanted.length ? wanted.flatMap((sel) => [...stage.querySelectorAll(sel)]) : [];
    for (const e of highlighted) if (!now.includes(e)) e.removeAttribute(HIGHLIGHT);
    for (const e of now) if (!e.hasAttribute(HIGHLIGHT)) setAttr(e, HIGHLIGHT, '');
    highlighted = now;
  };
  // views mount lazily (3-D) and rebuild parts of their DOM: highlight whatever matches once they settle
  let raf = 0;
  const observer = typeof MutationObserver === 'function'
    ? new MutationObserver(() => { if (wanted.length && !raf) raf = requestAnimationFrame(() => { raf = 0; applyHighlights(); }); })
    : null;
  // observed only while a step points at something: every text a view rewrites is a childList mutation,
  // and recording those while the reader drags would cost every frame for nothing
  let watching = false;
  const setWanted = (list: readonly string[]) => {
    wanted = list;
    const stageEl = document.getElementById('stage');
    if (list.length && !watching && stageEl && observer) { observer.observe(stageEl, { childList: true, subtree: true }); watching = true; }
    if (!list.length && watching) { observer?.disconnect(); watching = false; }
  };

  // the stage makes room for the strip (lesson.css reads --tour-h while the page has the class `touring`)
  const root = document.documentElement;
  const sizer = typeof ResizeObserver === 'function'
    ? new ResizeObserver(() => root.style.setProperty('--tour-h', `${Math.ceil(strip.getBoundingClientRect().height)}px`))
    : null;
  sizer?.observe(strip);
  const showStrip = (show: boolean) => {
    strip.hidden = !show;
    root.classList.toggle('touring', show);
    if (!show) root.style.removeProperty('--tour-h');
  };

  const go = (n: number) => {
    applied = n;
    store.set(tourPatch(n));
  };

  const render = (m: Model) => {
    const s = m.state;
    const T = texts[s.lang];
    exercise = s.tour === 0 && s.ex ? exerciseById(s.ex) : undefined;
    mode = s.tour > 0 ? 'tour' : exercise?.kind === 'state' ? 'exercise' : 'off';
    showStrip(mode !== 'off');
    strip.dataset.mode = mode;
    setAttr(close, 'aria-label', mode === 'tour' ? T.tour.close : T.exercises.close);
    setAttr(close, 'title', close.getAttribute('aria-label')!);
    if (mode === 'off') {
      setWanted([]);
      applyHighlights();
      delete strip.dataset.tourStep;
      return;
    }
    if (mode === 'exercise' && exercise) {
      const item = T.exercises.items[exercise.id];
      const values = exercise.values(s.lang);
      setAttr(strip, 'aria-label', T.exercises.title);
      setText(count, fill(T.exercises.one, { n: String(EXERCISES.indexOf(exercise) + 1), total: String(EXERCISES.length) }));
      setText(title, item.title);
      setText(body, fill(item.question, values));
      exploring.hidden = true;
      live.hidden = false;
      if (exercise.kind === 'state') setText(live, `${T.exercises.now}: ${fill(item.live, exercise.live(m, s.lang))}`);
      back.hidden = next.hidden = true;
      dots.hidden = true;
      checkBtn.hidden = toExercise.hidden = false;
      setText(checkBtn, T.exercises.checkFigure);
      setText(toExercise, T.exercises.backToExercise);
      setWanted([]);
      applyHighlights();
      delete strip.dataset.tourStep;
      return;
    }
    const n = Math.min(s.tour, TOUR.length);
    const step = TOUR[n - 1]!;
    const words = T.tour.steps[step.id];
    const values = step.values?.(s.lang) ?? {};
    if (strip.dataset.tourStep !== String(n)) setText(feedback, '');
    strip.dataset.tourStep = String(n);
    setAttr(strip, 'aria-label', T.tour.label);
    setText(count, fill(T.tour.stepOf, { n: String(n), total: String(TOUR.length) }));
    setText(title, fill(words.title, values));
    setText(body, fill(words.body, values));
    const over = applied === n && takenOver(s, n);
    strip.classList.toggle('taken-over', over);
    exploring.hidden = !over;
    setText(exploringText, fill(T.tour.exploring, { n: String(n) }));
    setText(resume, T.tour.resume);
    live.hidden = true;
    setText(feedback, '');
    back.hidden = next.hidden = false;
    dots.hidden = false;
    checkBtn.hidden = toExercise.hidden = true;
    setText(back, T.tour.back);
    back.disabled = n <= 1;
    setText(next, n >= TOUR.length ? T.tour.finish : T.tour.next);
    dotButtons.forEach((b, i) => {
      setAttr(b, 'aria-label', fill(T.tour.stepOf, { n: String(i + 1), total: String(TOUR.length) }) + ': ' + fill(T.tour.steps[TOUR[i]!.id].title, TOUR[i]!.values?.(s.lang) ?? {}));
      if (i + 1 === n) setAttr(b, 'aria-current', 'step');
      else b.removeAttribute('aria-current');
    });
    setWanted(over ? [] : step.highlight);
    applyHighlights();
    // a link or the address bar moved the tour: set that step's scene, once the flush is over
    if (applied !== n) {
      applied = n;
      setTimeout(() => { if (store.get().tour === n) store.set(sceneOf(n)); }, 0);
    }
  };

  const offs = [
    on(strip, 'click', (e) => {
      const target = (e.target as HTMLElement).closest<HTMLElement>('[data-action], [data-tour-dot]');
      if (!target) return;
      const s = store.get();
      const dot = target.dataset.tourDot;
      if (dot) { go(Number(dot)); return; }
      switch (target.dataset.action) {
        case 'tour-next': if (s.tour >= TOUR.length) store.set({ tour: 0 }); else go(s.tour + 1); break;
        case 'tour-back': if (s.tour > 1) go(s.tour - 1); break;
        case 'tour-resume': go(s.tour); break;
        case 'tour-close': store.set(s.tour > 0 ? { tour: 0, playing: false } : { ex: '' }); break;
        case 'ex-check-figure': if (exercise) {
          const v = exercises.checkFigure(exercise.id);
          setText(feedback, v.text);
          feedback.className = `ex-feedback ${v.status}`;
        } break;
        case 'ex-open': if (exercise) exercises.open(exercise.id, true); break;
      }
    }),
  ];
  const unsub = model.subscribe((m, changed) => {
    if (mode === 'off' && !changed.has('tour') && !changed.has('ex')) return;
    render(m);
  });
  const first = model.get();
  render(first);
  if (first.state.tour > 0) { applied = first.state.tour; store.set(sceneOf(first.state.tour)); }
  return () => {
    offs.forEach((o) => o());
    unsub();
    observer?.disconnect();
    sizer?.disconnect();
    showStrip(false);
    cancelAnimationFrame(raf);
    setWanted([]);
    applyHighlights();
    strip.remove();
  };
}
