/**
 * "For teachers" (issue 12): learning goals, prerequisites, a 15- and a 45-minute plan, common misconceptions
 * and the exercises' answers (computed, from exercises.ts). "Print" prints this section alone: the page gets
 * the class `print-teacher` for the duration of the print, and lesson.css hides everything else.
 */
import { degs, fmt, pct } from '../i18n';
import type { Lang } from '../state/schema';
import { el, on } from '../ui/dom';
import { EXERCISES } from './exercises';
import { fill } from './exerciseView';
import { paperComparison } from './source';
import type { LessonText } from './text.en';

/** The numbers the misconceptions quote. */
function teacherValues(L: Lang): Record<string, string> {
  const c = paperComparison();
  return { e120: pct(L, c.e120), e120num: fmt(L, 100 * c.e120, 2), gap120: degs(L, c.gap120Deg, 2), ratio: fmt(L, c.ratioPaper, 2) };
}

const list = (tag: 'ul' | 'ol', items: readonly string[], values: Record<string, string> = {}) => {
  const l = el(tag);
  for (const i of items) l.append(el('li', {}, fill(i, values)));
  return l;
};

export function buildTeacher(text: LessonText, lang: Lang): HTMLElement {
  const T = text.teacher;
  const E = text.exercises;
  const sec = el('section', { class: 'lesson-section teacher', id: 'lesson-teacher', 'aria-labelledby': 'lesson-teacher-h' });
  const print = el('button', { type: 'button', class: 'btn', 'data-action': 'print-teacher' }, T.print);
  const answers = el('ol', { class: 'teacher-answers' });
  // collapsed on screen, so a student scrolling the lesson does not read the answers before trying; open on
  // paper (lesson.css opens it in print, and mountTeacherPrint opens it for the print)
  const key = el('details', { class: 'teacher-key', 'data-teacher-key': '' });
  key.append(el('summary', { 'aria-describedby': 'lesson-teacher-answers-h' }, T.answersShow), answers);
  EXERCISES.forEach((ex) => {
    const item = E.items[ex.id];
    const values = ex.values(lang);
    const answer = ex.kind === 'choice' ? fill(item.options[ex.answer()] ?? ex.answer(), values) : values.answer ?? '';
    const li = el('li', { 'data-answer': ex.id });
    li.append(el('strong', {}, `${item.title}: `), el('span', { class: 'teacher-answer' }, answer), el('br'));
    li.append(document.createTextNode(item.solution.map((s) => fill(s, values)).join(' ')));
    answers.append(li);
  });
  sec.append(
    el('h3', { id: 'lesson-teacher-h' }, T.title),
    el('p', {}, T.intro),
    print,
    el('h4', {}, T.goalsTitle), el('p', {}, T.goalsLead), list('ul', T.goals),
    el('h4', {}, T.prereqTitle), list('ul', T.prereq),
    el('h4', {}, T.plan15Title), list('ol', T.plan15),
    el('h4', {}, T.plan45Title), list('ol', T.plan45),
    el('h4', {}, T.misTitle), list('ul', T.misconceptions, teacherValues(lang)),
    el('h4', { id: 'lesson-teacher-answers-h' }, T.answersTitle), key,
    el('h4', {}, T.a11yTitle), list('ul', T.a11y), // issue 14
  );
  return sec;
}

/**
 * Print the teacher's section on its own. The answers print open whichever way the print starts (this
 * button, or the browser's own Print, which fires beforeprint): the collapsed answer keys are opened for the
 * print and closed again afterwards, unless the reader had opened them. lesson.css opens them in print too,
 * for a browser that styles ::details-content.
 */
export function mountTeacherPrint(root: HTMLElement): () => void {
  let opened: HTMLDetailsElement[] = [];
  const openKeys = () => {
    for (const d of root.querySelectorAll<HTMLDetailsElement>('details[data-teacher-key]:not([open])')) { d.open = true; opened.push(d); }
  };
  const closeKeys = () => { opened.forEach((d) => { d.open = false; }); opened = []; };
  const done = () => { document.documentElement.classList.remove('print-teacher'); closeKeys(); };
  const offs = [
    on(root, 'click', (e) => {
      if (!(e.target as HTMLElement).closest('[data-action="print-teacher"]')) return;
      document.documentElement.classList.add('print-teacher');
      openKeys();
      window.print(); // the class is removed, and the keys closed, on afterprint
    }),
    on(window, 'beforeprint', openKeys),
    on(window, 'afterprint', done),
  ];
  return () => { offs.forEach((o) => o()); done(); };
}
