/** The title bar (title, language) and the legend. */
import { LANGS, type Lang, type State, type View } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import { LANGUAGES, tr, type MessageKey } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';

export function mountHeader(host: HTMLElement, store: Store): () => void {
  const h1 = el('h1', { class: 'title' });
  const tagline = el('p', { class: 'tagline' });
  const titles = el('div', { class: 'titles' });
  titles.append(h1, tagline);
  const tools = el('div', { class: 'tools' });
  const langLabel = el('label', { for: 'lang', class: 'sr-only' });
  const lang = el('select', { id: 'lang', class: 'control' });
  for (const l of LANGS) lang.append(el('option', { value: l, lang: l }, LANGUAGES[l].name));
  tools.append(langLabel, lang);
  host.append(titles, tools);
  const offs = [on(lang, 'change', () => store.set({ lang: lang.value as Lang }))];
  const render = (s: Readonly<State>) => {
    setText(h1, tr(s.lang, 'app.title'));
    setText(tagline, tr(s.lang, 'app.tagline'));
    setText(langLabel, tr(s.lang, 'app.lang'));
    lang.value = s.lang;
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang'], render)));
  return () => { offs.forEach((o) => o()); host.replaceChildren(); };
}

type LegendItem = { k: string; key: MessageKey; title?: MessageKey; toggle?: 'corrected' | 'subdivision' | 'cpw' };

/** Each view's own legend: what its colours mean there. The overlays' switches sit on their own entries. */
const LEGENDS: Record<View, LegendItem[]> = {
  circle: [
    { k: 'slerp', key: 'legend.short.slerp', title: 'legend.slerp' }, { k: 'nlerp', key: 'legend.short.nlerp', title: 'legend.nlerp' },
    { k: 'corrected', key: 'legend.short.corrected', title: 'legend.corrected', toggle: 'corrected' },
    { k: 'piecewise', key: 'legend.short.piecewise', title: 'legend.piecewise', toggle: 'subdivision' },
    { k: 'cpiecewise', key: 'legend.short.cpiecewise', title: 'legend.cpiecewise', toggle: 'cpw' },
  ],
  sphere: [
    { k: 'slerp', key: 'legend.sphereSlerp' }, { k: 'nlerp', key: 'legend.sphereNlerp' },
    { k: 'piecewise', key: 'legend.piecewise', toggle: 'subdivision' },
    { k: 'cpiecewise', key: 'legend.short.cpiecewise', title: 'legend.cpiecewise', toggle: 'cpw' },
  ],
  rotation: [
    { k: 'slerp', key: 'legend.rotSlerp' }, { k: 'nlerp', key: 'legend.rotNlerp' },
    { k: 'piecewise', key: 'legend.rotPiecewise', toggle: 'subdivision' },
    { k: 'cpiecewise', key: 'legend.short.cpiecewise', title: 'legend.cpiecewise', toggle: 'cpw' }, { k: 'ghost', key: 'legend.ghost' },
  ],
};

export function mountLegend(host: HTMLElement, store: Store): () => void {
  const box = el('ul', { class: 'legend' });
  host.append(box);
  // The two switches live for the whole session (their ids are stable); each view's legend shows its own.
  const toggles = {
    corrected: el('input', { type: 'checkbox', id: 'toggle-corrected' }),
    subdivision: el('input', { type: 'checkbox', id: 'toggle-subdivision' }),
    cpw: el('input', { type: 'checkbox', id: 'toggle-cpw', 'data-action': 'toggle-cpw' }),
  };
  const offs = (Object.keys(toggles) as Array<keyof typeof toggles>).map((k) =>
    on(toggles[k], 'change', () => store.set({ [k]: toggles[k].checked } as Partial<State>)));
  let shown: View | null = null;
  let texts: Array<{ text: HTMLElement; key: MessageKey; li: HTMLElement; title?: MessageKey }> = [];
  const build = (v: View) => {
    texts = [];
    box.replaceChildren(...LEGENDS[v].map(({ k, key, toggle, title }) => {
      const li = el('li', { class: `legend-item legend-${k}` });
      const sw = el('span', { class: `swatch swatch-${k}`, 'aria-hidden': 'true' });
      const text = el('span');
      texts.push({ text, key, li, title });
      if (toggle) {
        const label = el('label', { for: toggles[toggle].id, class: `check check-${toggle}` });
        label.append(toggles[toggle], sw, text);
        li.append(label);
      } else li.append(sw, text);
      return li;
    }));
    box.dataset.view = v;
    shown = v;
  };
  const render = (s: Readonly<State>) => {
    if (s.view !== shown) build(s.view);
    setAttr(box, 'aria-label', tr(s.lang, 'legend.title'));
    for (const { text, key, li, title } of texts) {
      setText(text, tr(s.lang, key));
      // the short entry names the colour; its title (and the lesson) says what the method does
      if (title) setAttr(li, 'title', tr(s.lang, title));
    }
    toggles.corrected.checked = s.corrected;
    toggles.subdivision.checked = s.subdivision;
    toggles.cpw.checked = s.cpw;
    toggles.cpw.disabled = !s.subdivision;
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang', 'view', 'corrected', 'subdivision', 'cpw'], render)));
  return () => { offs.forEach((o) => o()); box.remove(); };
}
