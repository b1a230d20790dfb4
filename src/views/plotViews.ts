/** Mount the δ(t) and ε(Ω) plots on the store: the plots are functions of data, this file feeds them. */
import { createDeltaPlot } from '../plots/deltaPlot';
import { createErrorPlot } from '../plots/errorPlot';
import type { Changed, Model } from '../state/derive';
import { CATCH_UP_MS, changedAny, type ModelSource } from '../state/model';
import { deltaTable, errorTable, type Table } from '../state/tables';
import { exportButtons, exportSlide, exportText, toCsvWithNotes } from './export';
import { csvNotes, slideFor } from './slides';
import type { Measure } from '../state/schema';
import type { Store } from '../state/store';
import { degs, fmt, omegaText, pct, pow10, tr, withPercent } from '../i18n';
import type { Lang } from '../state/schema';
import { debounced } from '../ui/debounce';
import { el, setAttr, setText, svgEl } from '../ui/dom';

function panel(host: HTMLElement, id: string, kind: 'delta' | 'error', model: ModelSource, csv: () => Table) {
  const box = el('figure', { class: 'plot', id });
  const svg = svgEl('svg', { class: 'plot-svg', role: 'img' });
  const head = el('div', { class: 'plot-head' });
  const caption = el('figcaption', { class: 'plot-caption' });
  const exp = exportButtons(['svg', 'png', 'csv'], (k) => {
    const d = model.get();
    if (k === 'csv') { const t = csv(); exportText(`${id}.csv`, toCsvWithNotes(csvNotes(kind, d), t.header, t.rows), 'text/csv'); }
    else void exportSlide(k, id, { svg }, slideFor(kind, d));
  });
  head.append(caption, exp.box);
  box.append(head, svg);
  host.append(box);
  const labelExports = (lang: Lang) => exp.label((k) => tr(lang, `export.${k as 'svg' | 'png' | 'csv'}`));
  return { box, svg, caption, labelExports };
}

export function mountDeltaPlot(host: HTMLElement, model: ModelSource): () => void {
  const { box, svg, caption, labelExports } = panel(host, 'delta-plot', 'delta', model, () => deltaTable(model.get()));
  const plot = createDeltaPlot(svg);
  const describe = plotLabel(svg, () => {
    const d = model.get();
    const L = d.state.lang;
    return tr(L, 'delta.aria', { omega: omegaText(L, d.omegaDeg, 1), eps: pct(L, d.active.epsilon), tstar: fmt(L, d.active.tStar, 3) });
  });
  const render = (d: Model, changed: Changed | null) => {
    if (!changedAny(changed, ['active', 'deltaPlot', 'lang'])) return;
    const s = d.state;
    const c = d.active;
    const ok = c.status === 'ok';
    const L = s.lang;
    if (changedAny(changed, ['lang'])) {
      setText(caption, tr(L, 'delta.caption'));
      labelExports(L);
    }
    describe.write(changed);
    plot.update({
      family: d.deltaPlot.family,
      current: d.deltaPlot.current,
      omegaDeg: d.omegaDeg,
      t: c.t,
      delta: c.delta,
      tStar: c.tStar,
      epsilon: c.epsilon,
      xTitle: tr(L, 'delta.x'),
      yTitle: tr(L, 'delta.y'),
      familyLabel: (w) => degs(L, w, 0),
      peakLabel: tr(L, 'delta.peak', { eps: pct(L, c.epsilon), tstar: fmt(L, c.tStar, 3) }),
      centreLabel: tr(L, 'delta.centre', { p: `(${fmt(L, 0.5, 1)}; 0)` }),
      fx: (v) => fmt(L, v, 2),
      fy: (v) => fmt(L, v, 2),
    });
  };
  render(model.get(), null);
  const off = model.subscribe(render, { drawsInto: box });
  return () => { off(); describe.cancel(); box.remove(); };
}

/**
 * A plot's accessible name, which says the current Ω and ε (nothing that follows t): written at once when the
 * plot is drawn first or the language changes, and once Ω's changes pause (a name rewritten 60 times a second
 * during a drag is work in every frame and nothing a screen reader would read out). Updates that move t only
 * (playing) neither write it nor push the pending write back.
 */
function plotLabel(svg: SVGSVGElement, text: () => string): { write(changed: Changed | null): void; cancel(): void } {
  const now = () => setAttr(svg, 'aria-label', text());
  const later = debounced(now, CATCH_UP_MS);
  return {
    write(changed) {
      if (!changed || changed.has('lang')) { later.cancel(); now(); } else if (changed.has('omegaDeg')) later.poke();
    },
    cancel: later.cancel,
  };
}

export function mountErrorPlot(host: HTMLElement, store: Store, model: ModelSource): () => void {
  const { box, svg, caption, labelExports } = panel(host, 'error-plot', 'error', model, () => errorTable(model.get()));
  const controls = el('div', { class: 'plot-controls', role: 'group' });
  const measureSel = el('select', { id: 'measure', class: 'control' });
  const measureLabel = el('label', { for: 'measure' });
  const logBox = el('input', { type: 'checkbox', id: 'log-scale' });
  const logLabel = el('label', { for: 'log-scale', class: 'check' });
  logLabel.prepend(logBox);
  const logText = logLabel.appendChild(document.createElement('span'));
  for (const m of ['paper', 'time', 'angle']) measureSel.append(el('option', { value: m }));
  controls.append(measureLabel, measureSel, logLabel);
  box.insertBefore(controls, svg);
  const plot = createErrorPlot(svg);
  const describe = plotLabel(svg, () => {
    const d = model.get();
    const L = d.state.lang;
    return tr(L, 'error.aria', { omega: omegaText(L, d.omegaDeg, 1), eps: pct(L, d.active.epsilon) });
  });
  measureSel.addEventListener('change', () => store.set({ measure: measureSel.value as Measure }));
  logBox.addEventListener('change', () => store.set({ logScale: logBox.checked }));

  const render = (d: Model, changed: Changed | null) => {
    // ε(Ω) does not depend on t: only a change of the pair, the plot's data or the language redraws it
    if (!changedAny(changed, ['omegaDeg', 'errorPlot', 'logScale', 'lang'])) return;
    const s = d.state;
    const L = s.lang;
    const m = s.measure;
    if (changedAny(changed, ['lang'])) {
      setText(caption, tr(L, 'error.caption'));
      labelExports(L);
      setText(measureLabel, tr(L, 'error.measure'));
      setText(logText, tr(L, 'error.log'));
      (['paper', 'time', 'angle'] as const).forEach((k, i) => { setText(measureSel.options[i]!, tr(L, `measure.${k}`)); });
    }
    if (measureSel.value !== m) measureSel.value = m;
    if (logBox.checked !== s.logScale) logBox.checked = s.logScale;
    const ok = d.active.status === 'ok';
    const e = d.errorPlot;
    const omaxDeg = e.omegaMax;
    describe.write(changed);
    plot.update({
      curve: e.curve,
      stairs: e.stairs,
      log: s.logScale,
      tolerance: m === 'paper' ? s.tol / 100 : null,
      omegaMax: omaxDeg,
      omegaDeg: ok ? d.omegaDeg : null,
      current: e.current,
      currentAfter: e.currentAfter,
      xTitle: tr(L, 'error.x'),
      yTitle: tr(L, `error.y.${m}`),
      tolLabel: tr(L, 'error.tol', { tol: pct(L, s.tol / 100, s.tol < 0.01 ? 6 : 2) }),
      omegaMaxLabel: tr(L, 'error.omegaMax', { omega: degs(L, omaxDeg, 2) }),
      fx: (v) => degs(L, v, 0),
      fy: (v) => (m === 'angle' ? (s.logScale ? `${pow10(Math.log10(v))}°` : degs(L, v, 0)) : withPercent(L, s.logScale ? pow10(Math.log10(v * 100)) : fmt(L, v * 100, 0))),
    });
  };
  render(model.get(), null);
  const off = model.subscribe(render, { drawsInto: box });
  return () => { off(); describe.cancel(); box.remove(); };
}
