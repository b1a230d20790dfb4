/**
 * The projector layout (issue 10): in presentation mode the figure and one chosen plot stand side by
 * side, with the readouts (names included) and the legend; text is large enough for the back of a
 * classroom; and the palette is either the bright-room one (dark ink on white) or the dark-room one.
 * This view adds the plot chooser and the palette switch, and marks the document for the stylesheet.
 */
import { PLOTS, type Plot, type State } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import { tr } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';

export function mountPresentation(plotHost: HTMLElement, toolbar: HTMLElement, store: Store): () => void {
  const chooser = el('div', { class: 'plot-chooser', role: 'group' });
  const buttons = PLOTS.map((p) => {
    const b = el('button', { type: 'button', class: 'btn', 'data-action': `plot-${p}`, 'data-plot-choice': p });
    chooser.append(b);
    return b;
  });
  plotHost.prepend(chooser);
  const palette = el('button', { type: 'button', class: 'btn projector-switch', 'data-action': 'projector' });
  toolbar.prepend(palette);
  const root = document.documentElement;
  const offs = [
    ...buttons.map((b, i) => on(b, 'click', () => store.set({ plot: PLOTS[i] as Plot }))),
    on(palette, 'click', () => store.set({ projector: store.get().projector === 'light' ? 'dark' : 'light' })),
  ];
  const render = (s: Readonly<State>) => {
    const L = s.lang;
    setAttr(chooser, 'aria-label', tr(L, 'present.plot'));
    buttons.forEach((b, i) => {
      setText(b, tr(L, PLOTS[i] === 'delta' ? 'present.plotDelta' : 'present.plotError'));
      setAttr(b, 'aria-pressed', String(s.plot === PLOTS[i]));
    });
    setText(palette, tr(L, s.projector === 'light' ? 'present.darkRoom' : 'present.brightRoom'));
    setAttr(palette, 'title', tr(L, 'present.paletteTitle'));
    // the root's attributes restyle the whole page when written, even to the same value: write changes only
    if (root.dataset.plot !== s.plot) root.dataset.plot = s.plot;
    const dark = s.presenting && s.projector === 'dark';
    if (root.classList.contains('projector-dark') !== dark) root.classList.toggle('projector-dark', dark);
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang', 'plot', 'projector', 'presenting'], render)));
  return () => {
    offs.forEach((o) => o());
    chooser.remove();
    palette.remove();
    root.classList.remove('projector-dark');
    delete root.dataset.plot;
  };
}
