/** Live readouts of the current state, every number from the maths core (the live sentence is src/a11y's). */
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import { angleText, degs, fmt, omegaText, pct, sci, tr, type MessageKey } from '../i18n';
import { el, setText } from '../ui/dom';

const RAD = Math.PI / 180;

export function mountReadouts(host: HTMLElement, model: ModelSource): () => void {
  const box = el('section', { class: 'readouts', 'aria-labelledby': 'readouts-title' });
  const title = el('h2', { id: 'readouts-title', class: 'panel-title' });
  const dl = el('dl', { class: 'readout-list' });
  const rows: Array<[string, MessageKey, string]> = [
    ['omega', 'readout.omega', 'Ω'],
    ['t', 'readout.t', 't'],
    ['delta', 'readout.delta', 'δ(t)'],
    ['epsilon', 'readout.epsilon', 'ε(Ω)'],
    ['tstar', 'readout.tstar', 't*'],
    ['gap', 'readout.gap', '∠FOM'],
    ['gapmax', 'readout.gapmax', 'Ω·ε'],
    ['residual', 'readout.residual', '|F̃M|'],
  ];
  const values = new Map<string, HTMLElement>();
  const names = new Map<string, HTMLElement>();
  for (const [id, , sym] of rows) {
    const dt = el('dt');
    const symEl = el('span', { class: 'sym' }, sym);
    const name = el('span', { class: 'name' });
    dt.append(symEl, name);
    const dd = el('dd', { 'data-readout': id });
    dt.dataset.row = id;
    dd.dataset.row = id;
    dl.append(dt, dd);
    values.set(id, dd);
    names.set(id, name);
  }
  box.append(title, dl); // the live sentence is src/a11y's (it says behind or ahead by the sign of δ)
  host.append(box);

  const residualRows = [...dl.querySelectorAll<HTMLElement>('[data-row="residual"]')];
  let named = '';
  const render = (d: Model) => {
    const s = d.state;
    const L = s.lang;
    const c = d.active;
    const ok = c.status === 'ok';
    if (named !== `${L}|${s.view}`) {
      named = `${L}|${s.view}`;
      setText(title, tr(L, 'readout.title'));
      for (const [id, key] of rows) setText(names.get(id)!, tr(L, id === 'omega' && s.view === 'rotation' ? 'readout.omegaS3' : key));
    }
    const set = (id: string, v: string) => { setText(values.get(id)!, v); };
    set('omega', omegaText(L, d.omegaDeg, 2));
    set('t', fmt(L, c.t, 3));
    // δ is a fraction of the parameter range, like ε: both in percent (issue 12)
    set('delta', ok ? pct(L, c.delta) : '—');
    set('epsilon', ok || c.status === 'coincident' ? pct(L, c.epsilon) : '—');
    set('tstar', ok ? fmt(L, c.tStar, 4) : '—');
    set('gap', ok ? degs(L, c.gap / RAD, 3) : '—');
    set('gapmax', ok ? degs(L, (c.omega * c.epsilon) / RAD, 3) : '—');
    // The corrected nlerp lands on M: its distance to M is rounding only (shown for the circle figure).
    const showResidual = s.corrected && s.view === 'circle';
    for (const e of residualRows) if (e.hidden === showResidual) e.hidden = !showResidual;
    set('residual', ok ? sci(L, d.circle.correctedResidual, 2) : '—');
  };
  render(model.get());
  const off = model.subscribe(render, { drawsInto: box });
  return () => { off(); box.remove(); };
}
