/**
 * The exercises on the page (issue 12): each one a section with `data-exercise` (its id) and, once answered,
 * `data-exercise-status` = correct | incorrect. Answers are checked by exercises.ts against the maths, kept
 * by progress.ts, and restored (with their feedback, in the current language) after a reload. Handlers only
 * call store.set for intents on the figure ("set up the figure").
 */
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import { linkFor, DEFAULTS, type Lang, type State } from '../state/schema';
import type { Store } from '../state/store';
import { el, on, setText } from '../ui/dom';
import { check, EXERCISES, type Exercise, type Verdict } from './exercises';
import type { ExerciseId } from './ids';
import type { ProgressStore } from './progress';
import type { LessonText } from './text.en';

type ExText = LessonText['exercises'];

/** Fill {name} placeholders from values (plain text; a missing value shows as —). */
export const fill = (s: string, values: Record<string, string>): string => s.replace(/\{(\w+)\}/g, (_, k: string) => values[k] ?? '—');

/** The words of a verdict: the exercise's own feedback for it when it has one, else the shared one. */
export function verdictText(ex: Exercise, v: Verdict, T: ExText, lang: Lang): string {
  const item = T.items[ex.id];
  const values = ex.values(lang);
  if (v.status === 'correct') return fill(item.correct, values);
  const key = v.feedback;
  if (key.startsWith('option.')) return fill(item.optionFeedback[key.slice(7)] ?? '', values);
  const own = item.feedback[key];
  if (own) return fill(own, values);
  return fill((T.feedback as Record<string, string>)[key] ?? '', values);
}

/** The link that opens exercise id with its figure set up, in lang. */
export function exerciseLink(ex: Exercise, lang: Lang): string {
  return linkFor({ ...DEFAULTS, ...ex.scene, lang, ex: ex.id, tour: 0 } as State);
}

interface Card {
  ex: Exercise;
  root: HTMLElement;
  input: HTMLInputElement | null;
  radios: HTMLInputElement[];
  feedback: HTMLElement;
  badge: HTMLElement;
  live: HTMLElement | null;
}

export function mountExercises(store: Store, model: ModelSource, progress: ProgressStore) {
  const section = el('section', { class: 'exercises', id: 'lesson-exercises', 'aria-labelledby': 'lesson-exercises-h' });
  let cards: Card[] = [];
  let lang: Lang = store.get().lang;
  let T: ExText;
  let summary: HTMLElement;
  let clearNote: HTMLElement;

  const setStatus = (c: Card, v: Verdict | null) => {
    if (!v) {
      delete c.root.dataset.exerciseStatus;
      setText(c.badge, '');
      setText(c.feedback, '');
      c.feedback.className = 'ex-feedback';
      return;
    }
    setText(c.feedback, verdictText(c.ex, v, T, lang));
    c.feedback.className = `ex-feedback ${v.status}`;
    if (v.status === 'invalid') return; // an unreadable answer is not an attempt
    c.root.dataset.exerciseStatus = v.status;
    setText(c.badge, T.status[v.status]);
  };

  const updateSummary = () => {
    const done = EXERCISES.filter((e) => progress.get(e.id)?.status === 'correct').length;
    setText(summary, fill(T.progress, { done: String(done), total: String(EXERCISES.length) }));
  };

  const submit = (c: Card): Verdict => {
    let v: Verdict;
    let answer: string;
    if (c.ex.kind === 'state') {
      v = check(c.ex, model.get());
      answer = v.status === 'invalid' ? '' : String(v.value);
    } else if (c.ex.kind === 'choice') {
      answer = c.radios.find((r) => r.checked)?.value ?? '';
      v = check(c.ex, answer);
    } else {
      answer = c.input!.value;
      v = check(c.ex, answer);
    }
    setStatus(c, v);
    if (v.status !== 'invalid') progress.record(c.ex.id, { status: v.status, answer });
    setText(clearNote, '');
    updateSummary();
    return v;
  };

  const card = (ex: Exercise, i: number): Card => {
    const item = T.items[ex.id];
    const values = ex.values(lang);
    const root = el('section', { class: 'exercise', id: `ex-${ex.id}`, 'data-exercise': ex.id, 'aria-labelledby': `ex-${ex.id}-h` });
    const badge = el('span', { class: 'ex-badge', 'data-exercise-badge': '' });
    const h = el('h4', { id: `ex-${ex.id}-h`, tabindex: '-1' }, `${i + 1}. ${item.title}`);
    const kind = el('span', { class: 'ex-kind' }, T.kindLabel[ex.kind]);
    const head = el('div', { class: 'ex-head' });
    head.append(h, kind, badge);
    const q = el('p', { class: 'ex-question', id: `ex-${ex.id}-q` }, fill(item.question, values));
    const feedback = el('p', { class: 'ex-feedback', 'aria-live': 'polite', 'data-exercise-feedback': '' });
    const form = el('form', { class: 'ex-form', 'data-exercise-form': ex.id, novalidate: '' });
    let input: HTMLInputElement | null = null;
    const radios: HTMLInputElement[] = [];
    let live: HTMLElement | null = null;
    if (ex.kind === 'number') {
      const id = `ex-${ex.id}-input`;
      const label = el('label', { for: id }, T.answerLabel);
      input = el('input', { id, type: 'text', inputmode: 'decimal', autocomplete: 'off', spellcheck: 'false', class: 'control ex-input', 'aria-describedby': `ex-${ex.id}-q` });
      form.append(label, input, el('button', { type: 'submit', class: 'btn primary', 'data-action': 'ex-check' }, T.check));
    } else if (ex.kind === 'choice') {
      const fs = el('fieldset', { class: 'ex-options' });
      fs.append(el('legend', { class: 'sr-only' }, fill(item.question, values)));
      for (const o of ex.options) {
        const id = `ex-${ex.id}-${o}`;
        const r = el('input', { type: 'radio', name: `ex-${ex.id}`, id, value: o });
        const label = el('label', { for: id, class: 'check' });
        label.append(r, document.createTextNode(' ' + fill(item.options[o] ?? o, values)));
        radios.push(r);
        fs.append(label);
      }
      form.append(fs, el('button', { type: 'submit', class: 'btn primary', 'data-action': 'ex-check' }, T.check));
    } else {
      live = el('p', { class: 'ex-live', 'data-exercise-live': '' });
      form.append(
        el('button', { type: 'button', class: 'btn', 'data-action': 'ex-setup' }, T.setUp),
        el('button', { type: 'submit', class: 'btn primary', 'data-action': 'ex-check' }, T.checkFigure),
        live,
      );
    }
    const hint = el('details', { class: 'ex-hint' });
    hint.append(el('summary', {}, T.hint), el('p', {}, fill(item.hint, values)));
    const sol = el('details', { class: 'ex-solution' });
    const ol = el('ol');
    for (const line of item.solution) ol.append(el('li', {}, fill(line, values)));
    sol.append(el('summary', {}, T.solution), ol);
    const link = el('a', { class: 'ex-link', href: exerciseLink(ex, lang) }, T.link);
    root.append(head, q, form, feedback, hint, sol, link);
    return { ex, root, input, radios, feedback, badge, live };
  };

  const build = (l: Lang, text: ExText) => {
    lang = l;
    T = text;
    const h = el('h3', { id: 'lesson-exercises-h' }, T.title);
    const intro = el('p', {}, T.intro);
    const bar = el('div', { class: 'ex-bar' });
    summary = el('p', { class: 'ex-summary', 'data-exercise-summary': '' });
    const clear = el('button', { type: 'button', class: 'btn', 'data-action': 'ex-clear' }, T.clear);
    clearNote = el('p', { class: 'ex-cleared', role: 'status' });
    bar.append(summary, clear, clearNote);
    cards = EXERCISES.map(card);
    section.replaceChildren(h, intro, bar, ...cards.map((c) => c.root));
    // restore what this browser remembers, judged again so the feedback is in the current language
    for (const c of cards) {
      const a = progress.get(c.ex.id);
      if (!a) continue;
      if (c.input) c.input.value = a.answer;
      for (const r of c.radios) r.checked = r.value === a.answer;
      setStatus(c, check(c.ex, a.answer));
      if (c.root.dataset.exerciseStatus !== a.status) setStatus(c, null); // the maths moved on: the old verdict no longer holds
    }
    updateSummary();
    updateLive(model.get());
  };

  const updateLive = (m: Model) => {
    for (const c of cards) {
      if (c.ex.kind !== 'state' || !c.live) continue;
      const text = `${T.now}: ${fill(T.items[c.ex.id].live, c.ex.live(m, lang))}`;
      if (c.live.textContent !== text) setText(c.live, text);
    }
  };

  const offs = [
    on<SubmitEvent>(section, 'submit', (e) => {
      e.preventDefault();
      const c = cards.find((k) => k.root.contains(e.target as Node));
      if (c) submit(c);
    }),
    on(section, 'click', (e) => {
      const b = (e.target as HTMLElement).closest<HTMLElement>('[data-action]');
      if (!b) return;
      if (b.dataset.action === 'ex-clear') {
        progress.clear();
        for (const c of cards) {
          setStatus(c, null);
          if (c.input) c.input.value = '';
          for (const r of c.radios) r.checked = false;
        }
        updateSummary();
        setText(clearNote, T.cleared);
      } else if (b.dataset.action === 'ex-setup') {
        const c = cards.find((k) => k.root.contains(b));
        if (!c) return;
        store.set({ ...c.ex.scene, ex: c.ex.id, tour: 0 });
        document.getElementById('stage')?.scrollIntoView({ block: 'start' });
      }
    }),
  ];

  /**
   * Mark exercise id as the current one and, when `scroll` (a link `ex=` opened it, or the reader asked),
   * bring it into view and give it focus.
   */
  const open = (id: ExerciseId | '', scroll: boolean) => {
    const c = cards.find((k) => k.ex.id === id);
    for (const k of cards) k.root.classList.toggle('ex-current', k === c);
    if (!c || !scroll) return;
    c.root.scrollIntoView({ block: 'start' });
    c.root.querySelector<HTMLElement>('h4')?.focus({ preventScroll: true });
  };

  return {
    element: section,
    build,
    updateLive,
    open,
    /** Check a state exercise from the strip above the stage: recorded like the exercise's own button. */
    checkFigure(id: ExerciseId): { status: Verdict['status'] | ''; text: string } {
      const c = cards.find((k) => k.ex.id === id);
      if (!c) return { status: '', text: '' };
      const v = submit(c);
      return { status: v.status, text: c.feedback.textContent ?? '' };
    },
    dispose: () => offs.forEach((o) => o()),
  };
}
export type ExercisesView = ReturnType<typeof mountExercises>;
