/**
 * The lesson below the figures: its sections in the current language, the formulas typeset by KaTeX
 * (bundled, no CDN; tg in Ukrainian), live numbers bound to the state, and demo buttons that only call
 * store.set; then the exercises, the teacher's notes, and the guided tour's strip above the stage (issue 12).
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import { LESSON_DEMOS } from '../state/intents';
import type { Lang, State } from '../state/schema';
import type { Store } from '../state/store';
import { angleText, countText, degs, fmt, pct, sci, tr } from '../i18n';
import { angularError } from '../math';
import { cpwPieceError, planCorrectedPieces, planPiecesForAngle } from '../math/cpiecewise';
import { el, on, setTextWithSubscripts } from '../ui/dom';
import { FORMULAS } from './formulas';
import { tourPatch } from './tour';
import { mountExercises } from './exerciseView';
import { exerciseById } from './exercises';
import { createProgress } from './progress';
import { paperComparison, PAPER_PRINTS } from './source';
import { buildTeacher, mountTeacherPrint } from './teacher';
import { mountTour } from './tourView';
import './lesson.css';
import { lessonEn, type LessonText } from './text.en';
import { lessonUk } from './text.uk';

const RAD = Math.PI / 180;
export const LESSONS: Record<Lang, LessonText> = { en: lessonEn, uk: lessonUk };

/** Formula n's TeX in lang: Ukrainian writes the tangent tg. */
export function formulaTex(n: number, lang: Lang): string {
  const tex = FORMULAS[n]!;
  return lang === 'uk' ? tex.replace(/\\tan\b/g, '\\tg') : tex;
}

const formulaCache = new Map<string, string>();
/** KaTeX output for formula n (HTML plus MathML for screen readers), typeset once per language. */
function formulaHtml(n: number, lang: Lang): string {
  const id = `${lang}:${n}`;
  let h = formulaCache.get(id);
  if (h === undefined) {
    h = katex.renderToString(formulaTex(n, lang), { displayMode: true, throwOnError: false, output: 'htmlAndMathml' });
    formulaCache.set(id, h);
  }
  return h;
}

/** The table of the paper's printed figures beside the exact values (all exact ones from src/math). */
function paperTable(text: LessonText, L: Lang): HTMLElement {
  const T = text.paperTable;
  const c = paperComparison();
  const table = el('table', { class: 'paper-table', 'data-paper-table': '' });
  table.append(el('caption', {}, T.caption));
  const head = el('tr');
  for (const h of [T.quantity, T.paper, T.exact]) head.append(el('th', { scope: 'col' }, h));
  table.append(head);
  const rows: Array<[string, string, string]> = [
    ['ε(30°)', `≈ ${pct(L, PAPER_PRINTS.e30, 1)}`, pct(L, c.e30, 4)],
    ['ε(60°)', T.notPrinted, pct(L, c.e60, 4)],
    ['ε(120°)', `≈ ${pct(L, PAPER_PRINTS.e120, 0)}`, pct(L, c.e120, 4)],
    [T.ratio, T.times, fmt(L, c.ratioPaper, 2)],
  ];
  for (const [q, p, e] of rows) {
    const tr = el('tr');
    tr.append(el('th', { scope: 'row' }, q), el('td', {}, p), el('td', { 'data-exact': '' }, e));
    table.append(tr);
  }
  return table;
}

/** cpwPieceError samples its piece (about 2 ms): while t plays the piece angle stays, so keep the last. */
let cpwLast: [number, number] = [Number.NaN, Number.NaN];
const lastCpw = (w: number): number => (Object.is(cpwLast[0], w) ? cpwLast[1] : (cpwLast = [w, cpwPieceError(w)])[1]);

/** The live values the prose refers to, all from the maths core through the model. */
export function liveValues(d: Model): Record<string, string> {
  const s = d.state;
  const L = s.lang;
  const c = d.active;
  const ok = c.status === 'ok';
  const p = d.plan.plan;
  const { e60, e120 } = d.figures;
  return {
    omega: degs(L, d.omegaDeg, 1),
    eps: ok || c.status === 'coincident' ? pct(L, c.epsilon) : '—',
    t: fmt(L, c.t, 2),
    // δ is a fraction of the parameter range, like ε: shown in percent too
    delta: ok ? `${fmt(L, c.delta, 4)} (${pct(L, c.delta)})` : '—',
    tstar0: fmt(L, d.figures.smallAngleTStar, 4),
    e30: pct(L, d.figures.e30),
    e60: pct(L, e60),
    e120: pct(L, e120),
    ratio: fmt(L, d.figures.ratio, 2),
    gapmax: ok ? degs(L, (c.omega * c.epsilon) / RAD, 2) : '—',
    tol: pct(L, s.tol / 100, s.tol < 0.01 ? 6 : 2),
    pieces: p ? String(p.pieces) : '—',
    plan: p ? (p.pieces === 1 ? tr(L, 'lesson.planOne', { before: pct(L, p.before.maxError) })
      : tr(L, 'lesson.planMany', { pieces: countText(L, 'pieces', p.pieces), piece: degs(L, p.pieceAngle / RAD, 2), before: pct(L, p.before.maxError), after: pct(L, p.maxError) })) : '—',
    piece: p ? degs(L, p.pieceAngle / RAD, 2) : '—',
    before: p ? pct(L, p.before.maxError) : '—',
    after: p ? pct(L, p.maxError) : '—',
    residual: d.circle.status === 'ok' ? sci(L, d.circle.correctedResidual, 2) : '—',
    // issue 13: corrected pieces on the same nodes, and the 90° example
    pwAfter: p && ok ? angleText(L, angularError(p.pieceAngle) / RAD) : '—',
    cpwAfter: p && ok ? angleText(L, lastCpw(p.pieceAngle) / RAD) : '—',
    ...sourceValues(L),
  };
}

/** The constant numbers of the worked example and of "About the source", per language. */
const sourceCache = new Map<Lang, Record<string, string>>();
function sourceValues(L: Lang): Record<string, string> {
  let v = sourceCache.get(L);
  if (!v) {
    const c = paperComparison();
    v = { d14: fmt(L, c.deltaQuarter120, 4), rPaper: fmt(L, c.ratioPaper, 2), rTime: fmt(L, c.ratioTime, 2), rAngle: fmt(L, c.ratioAngle, 2) };
    // issue 13: a 90° arc within 4.5·10⁻⁴° (the angle piecewise nlerp reaches at τ = 1e-4 on 90°): pieces by each planner
    const tol = 4.5e-4 * (Math.PI / 180);
    Object.assign(v, { cpwTol: angleText(L, 4.5e-4), cpw90: String(planCorrectedPieces(Math.PI / 2, tol).pieces), pw90: String(planPiecesForAngle(Math.PI / 2, tol).pieces) });
    sourceCache.set(L, v);
  }
  return v;
}

type Demo = keyof LessonText['demos'];
/** Each demo button runs one intent (src/state/intents.ts; the tour's from tour.ts). */
const DEMOS: Record<Demo, (s: Readonly<State>) => Partial<State>> = { ...LESSON_DEMOS, tour: () => tourPatch(1) };

/** Text, with TeX-style subscripts ("Ω_max") set as real subscripts. */
function typesetText(text: string): Node[] {
  if (!text.includes('_')) return [document.createTextNode(text)];
  const span = el('span');
  setTextWithSubscripts(span, text);
  return [...span.childNodes];
}

/**
 * Run `jobs` in the browser's idle time, a few per idle period, so that typesetting the lesson's formulas
 * (KaTeX, tens of milliseconds each on a slow phone) never blocks the page in one long task.
 */
function inIdleTime(jobs: Array<() => void>): Promise<void> {
  if (typeof requestIdleCallback !== 'function') { jobs.forEach((j) => j()); return Promise.resolve(); }
  return new Promise((done) => {
    const slice = (deadline: IdleDeadline) => {
      do jobs.shift()?.(); while (jobs.length && deadline.timeRemaining() > 8);
      if (jobs.length) requestIdleCallback(slice, { timeout: 500 });
      else done();
    };
    requestIdleCallback(slice, { timeout: 500 });
  });
}

export interface LessonMount {
  dispose(): void;
  /** Resolves when every formula is typeset (the first build typesets them in idle time). */
  typeset: Promise<void>;
}

export function mountLesson(host: HTMLElement, store: Store, model: ModelSource, tourHost?: HTMLElement): LessonMount {
  const article = el('article', { class: 'lesson', 'aria-labelledby': 'lesson-title' });
  host.append(article);
  const progress = createProgress();
  const exercises = mountExercises(store, model, progress);
  let live: Array<[HTMLElement, string]> = [];
  let builtFor: Lang | null = null;

  let typeset: Promise<void> = Promise.resolve();
  const build = (lang: Lang) => {
    const text = LESSONS[lang];
    // at the first build the formulas are typeset in idle time; a change of language typesets at once
    const later: Array<() => void> | null = builtFor === null ? [] : null;
    live = [];
    const h = el('h2', { id: 'lesson-title', class: 'lesson-title' }, text.heading);
    const intro = el('p', { class: 'lesson-intro' }, text.intro);
    const parts: HTMLElement[] = [h, intro];
    for (const sec of text.sections) {
      const section = el('section', { class: 'lesson-section', id: `lesson-${sec.id}`, 'aria-labelledby': `lesson-${sec.id}-h` });
      section.append(el('h3', { id: `lesson-${sec.id}-h` }, sec.title));
      let list: HTMLUListElement | null = null;
      for (const entry of sec.body) {
        if (entry.startsWith('$')) {
          list = null;
          const box = el('div', { class: 'formulas' });
          for (const n of entry.slice(1).split(',').map(Number)) {
            const f = el('div', { class: 'formula', 'data-formula': String(n), role: 'group', 'aria-label': `${text.formulaLabel} (${n})` });
            const tex = el('div', { class: 'formula-tex' });
            const put = () => { tex.innerHTML = formulaHtml(n, lang); }; // KaTeX output of our own constant TeX, never user text
            if (later) later.push(put);
            else put();
            f.append(tex, el('span', { class: 'formula-number' }, `(${n})`));
            const note = text.formulaNotes[n];
            if (note) f.append(el('p', { class: 'formula-note', 'data-formula-note': String(n) }, note));
            box.append(f);
          }
          section.append(box);
        } else if (entry === '#paperTable') {
          list = null;
          section.append(paperTable(text, lang));
        } else if (entry.startsWith('!')) {
          const id = entry.slice(1) as Demo;
          const b = el('button', { type: 'button', class: 'btn demo', 'data-demo': id }, text.demos[id]);
          (list ?? section).append(list ? (() => { const li = list.lastElementChild as HTMLElement; li.append(b); return li; })() : b);
        } else {
          const isItem = entry.startsWith('- ');
          const p = el(isItem ? 'li' : 'p');
          const body = isItem ? entry.slice(2) : entry;
          for (const [i, piece] of body.split(/\{(\w+)\}/).entries()) {
            if (i % 2 === 0) p.append(...typesetText(piece));
            else {
              const span = el('span', { class: 'live', 'data-live': piece });
              live.push([span, piece]);
              p.append(span);
            }
          }
          if (isItem) {
            if (!list) { list = el('ul', { class: 'properties' }); section.append(list); }
            list.append(p);
          } else {
            list = null;
            section.append(p);
          }
        }
      }
      parts.push(section);
      // the exercises come after the summary, before the notes on the source
      if (sec.id === 'summary') parts.push(exercises.element);
    }
    exercises.build(lang, text.exercises);
    parts.push(buildTeacher(text, lang));
    // the speed lab mounts its own section into the article: keep it across a change of language
    const lab = article.querySelector(':scope > .lab');
    article.replaceChildren(...parts, ...(lab ? [lab] : []));
    builtFor = lang;
    if (later) typeset = inIdleTime(later);
  };

  let openedEx: string | null = null;
  const update = (d: Model) => {
    const s = d.state;
    if (builtFor !== s.lang) build(s.lang);
    exercises.updateLive(d);
    if (s.ex !== openedEx) {
      // a link names an exercise: bring it into view, unless it is worked in the figure (the strip shows it)
      exercises.open(s.ex, s.tour === 0 && exerciseById(s.ex)?.kind !== 'state');
      openedEx = s.ex;
    }
    const v = liveValues(d);
    for (const [span, key] of live) {
      const text = v[key] ?? '—';
      if (span.textContent !== text) span.textContent = text;
    }
  };
  const off = on(article, 'click', (e) => {
    const b = (e.target as HTMLElement).closest<HTMLElement>('[data-demo]');
    if (!b) return;
    const id = b.dataset.demo as Demo;
    store.set(DEMOS[id](store.get()));
    document.getElementById('stage')?.scrollIntoView({ behavior: matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth', block: 'start' });
  });
  update(model.get());
  const stopTour = tourHost ? mountTour(tourHost, store, model, LESSONS, exercises) : () => {};
  const stopPrint = mountTeacherPrint(article);
  const unsub = model.subscribe((d, changed) => { if (!(changed.size <= 2 && [...changed].every((k) => k === 'playing' || k === 'speed'))) update(d); }, { drawsInto: article });
  return { typeset, dispose: () => { off(); unsub(); stopTour(); stopPrint(); exercises.dispose(); article.remove(); } };
}
