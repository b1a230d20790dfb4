/** The subdivision panel: tolerance τ, method, the before/after table, and the paper's worked example. */
import type { Changed, Model } from '../state/derive';
import { changedAny, type ModelSource } from '../state/model';
import { TOL_MAX, TOL_MIN, type Method, type State } from '../state/schema';
import { paperExample } from '../state/intents';
import type { Store } from '../state/store';
import { angleText, degs, fmt, LANGUAGES, pct, sci, tr, withPercent, type MessageKey } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';
import { checkTyped, fieldNumber } from './fields';
import type { Notices } from './notices';

const RAD = Math.PI / 180;


/** A tolerance in percent as the input shows it (up to 6 decimals; tiny values in full). */
export const formatTolerance = (lang: State['lang'], v: number): string => fieldNumber(lang, v, 6);

export function mountSubdivision(host: HTMLElement, store: Store, model: ModelSource, notices: Notices): () => void {
  const box = el('section', { class: 'subdivision', 'aria-labelledby': 'sub-title' });
  const title = el('h2', { id: 'sub-title', class: 'panel-title' });
  const row = el('div', { class: 'tol-row' });
  const tolLabel = el('label', { for: 'tolerance' });
  const tol = el('input', { id: 'tolerance', type: 'text', inputmode: 'decimal', autocomplete: 'off', class: 'control', 'aria-describedby': 'tol-help tol-error' });
  const help = el('p', { id: 'tol-help', class: 'hint' });
  const error = el('p', { id: 'tol-error', class: 'field-error', 'aria-live': 'assertive' });
  row.append(tolLabel, tol);
  const methods = el('fieldset', { class: 'methods' });
  const legend = el('legend');
  methods.append(legend);
  const radios = (['bisect', 'uniform'] as const).map((m) => {
    const input = el('input', { type: 'radio', name: 'method', value: m, id: `method-${m}` });
    const label = el('label', { for: `method-${m}`, class: 'check' });
    const text = document.createElement('span');
    label.append(input, text);
    methods.append(label);
    return { m, input, text };
  });
  const table = el('table', { class: 'sub-table' });
  const caption = el('caption', { class: 'sr-only' });
  const head = el('tr');
  const hs = [el('th', { scope: 'col' }), el('th', { scope: 'col' }), el('th', { scope: 'col' })];
  head.append(...hs);
  const thead = el('thead');
  thead.append(head);
  const tbody = el('tbody');
  const rowKeys: MessageKey[] = ['sub.pieces', 'sub.pieceAngle', 'measure.paper', 'measure.time', 'measure.angle'];
  const cells = rowKeys.map((k) => {
    const tr0 = el('tr', { 'data-row': k });
    const th = el('th', { scope: 'row' });
    const before = el('td', { 'data-col': 'before' });
    const after = el('td', { 'data-col': 'after' });
    tr0.append(th, before, after);
    tbody.append(tr0);
    return { k, th, before, after };
  });
  table.append(caption, thead, tbody);
  const example = el('button', { type: 'button', class: 'btn', 'data-action': 'paper-example' });
  const exampleNote = el('p', { class: 'hint example-note', 'data-example-note': '' });
  const planError = el('p', { class: 'field-error', 'data-plan-error': '' });
  box.append(title, row, help, error, methods, table, planError, example, exampleNote);
  host.append(box);

  let editing = false;
  let shown = '';
  const commit = () => {
    const L = store.get().lang;
    if (tol.value === shown) return; // the text shown is the state's value: nothing to write back
    const res = checkTyped(L, tol.value, {
      name: (l) => tr(l, 'field.tolName'), min: TOL_MIN, max: TOL_MAX, unit: '%', example: (l) => fieldNumber(l, 0.5),
      rangeText: (l) => ({ min: withPercent(l, sci(l, TOL_MIN, 1)), max: withPercent(l, fmt(l, TOL_MAX, 0)) }),
    });
    if (res.ok) {
      store.set({ tol: res.value });
      setText(error, '');
      tol.removeAttribute('aria-invalid');
      notices.resolve('tolerance');
    } else {
      setText(error, tr(L, res.problem.key, res.problem.vars));
      setAttr(tol, 'aria-invalid', 'true');
    }
  };
  const offs = [
    on(tol, 'focus', () => { editing = true; }),
    on(tol, 'change', commit),
    on<KeyboardEvent>(tol, 'keydown', (e) => { if (e.key === 'Enter') { commit(); } e.stopPropagation(); }),
    on(tol, 'blur', () => { editing = false; render(model.get(), null); }),
    ...radios.map((r) => on(r.input, 'change', () => { if (r.input.checked) store.set({ method: r.m as Method }); })),
    on(example, 'click', () => {
      store.set(paperExample(store.get()));
    }),
  ];

  function render(d: Model, changed: Changed | null = null): void {
    if (!changedAny(changed, ['plan', 'tol', 'method', 'lang'])) return; // the table does not depend on t
    const s = d.state;
    const L = s.lang;
    const p = d.plan.plan;
    // while B is dragged only the plan changes: the words are rewritten with the language alone
    if (changedAny(changed, ['lang'])) {
      setText(title, tr(L, 'sub.title'));
      setText(tolLabel, tr(L, 'sub.tol'));
      setText(help, tr(L, 'sub.tolHelp', { min: sci(L, TOL_MIN, 1), max: fmt(L, TOL_MAX, 0) }));
      setText(legend, tr(L, 'sub.method'));
      for (const r of radios) setText(r.text, tr(L, r.m === 'bisect' ? 'sub.bisect' : 'sub.uniform'));
      setText(caption, tr(L, 'sub.tableCaption'));
      setText(hs[0]!, '');
      setText(hs[1]!, tr(L, 'sub.before'));
      setText(hs[2]!, tr(L, 'sub.after'));
      for (const c of cells) setText(c.th, tr(L, c.k));
      setText(example, tr(L, 'sub.example'));
      const f = d.figures;
      setText(exampleNote, tr(L, 'sub.exampleNote', {
        e120: pct(L, f.e120), e60: pct(L, f.e60), ratio: fmt(L, f.ratio, 2), paper: fmt(L, 4.5, 1),
      }));
    }
    if (!editing && changedAny(changed, ['tol', 'lang'])) {
      tol.value = shown = formatTolerance(L, s.tol);
      setText(error, '');
      tol.removeAttribute('aria-invalid');
      notices.resolve('tolerance'); // the field shows a valid value again
    }
    if (changedAny(changed, ['method'])) for (const r of radios) r.input.checked = s.method === r.m;
    for (const c of cells) {
      if (!p) { setText(c.before, '—'); setText(c.after, '—'); continue; }
      const b = p.before;
      switch (c.k) {
        case 'sub.pieces': setText(c.before, '1'); setText(c.after, String(p.pieces)); break;
        case 'sub.pieceAngle': setText(c.before, degs(L, p.omega / RAD, 2)); setText(c.after, degs(L, p.pieceAngle / RAD, 2)); break;
        case 'measure.paper': setText(c.before, pct(L, b.maxError)); setText(c.after, pct(L, p.maxError)); break;
        case 'measure.time': setText(c.before, pct(L, b.globalTimeError)); setText(c.after, pct(L, p.globalTimeError)); break;
        default: setText(c.before, angleText(L, b.angularError / RAD)); setText(c.after, angleText(L, p.angularError / RAD));
      }
    }
    setText(planError, d.plan.error ? tr(L, d.plan.error === 'antipodal' ? 'notice.antipodal' : 'sub.tooMany') : '');
  }
  render(model.get());
  offs.push(model.subscribe(render, { drawsInto: box }));
  return () => { offs.forEach((o) => o()); box.remove(); };
}
