/**
 * Embed mode (`#embed=circle|delta|error|sphere|rotation|lab`): one figure alone, for an iframe in a course
 * page, a slide or a learning platform. It keeps that figure's own controls (t, play, dragging A and B, the
 * Ω presets where Ω means something) and drops the header, tabs, panels and lesson; the figure fills the
 * frame at any size from 320×240 up, without scrollbars. Every other link key applies as in the full app,
 * and the embedding page can drive it through the postMessage API (./api.ts).
 */
import type { Embed, State, View } from '../state/schema';
import { matchingPreset, preset, PRESETS, shareLink, stepT, togglePlay } from '../state/intents';
import type { Store } from '../state/store';
import type { ModelSource } from '../state/model';
import { tr } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';
import { mountControls } from '../views/controls';
import type { Notices } from '../views/notices';
import { mountDeltaPlot, mountErrorPlot } from '../views/plotViews';
import { mountViewTabs } from '../views/tabs';

/** What each embedded figure shows besides itself. */
const PARTS: Record<Exclude<Embed, 'none'>, { view: View; t: boolean; presets: boolean }> = {
  circle: { view: 'circle', t: true, presets: true },
  delta: { view: 'circle', t: true, presets: true },
  error: { view: 'circle', t: false, presets: true },
  sphere: { view: 'sphere', t: true, presets: true },
  rotation: { view: 'rotation', t: true, presets: false },
  lab: { view: 'circle', t: false, presets: false },
};

/** The view an embedded figure needs (the circle's, sphere's or rotation's Ω); null for the full app. */
export function embedView(embed: Embed): View | null {
  return embed === 'none' ? null : PARTS[embed].view;
}

/** The link to the same state in the full app (the embed key dropped), for "open in a new tab". */
export function fullAppLink(s: Readonly<State>, href?: string): string {
  return shareLink({ ...s, embed: 'none' }, href);
}

function mountPresets(host: HTMLElement, store: Store): () => void {
  const box = el('div', { class: 'presets embed-presets', role: 'group' });
  const label = el('span', { class: 'presets-label' }, 'Ω');
  box.append(label);
  const buttons = PRESETS.map((w) => box.appendChild(el('button', { type: 'button', class: 'btn preset', 'data-preset': String(w) }, `${w}°`)));
  host.append(box);
  const offs = buttons.map((b, i) => on(b, 'click', () => store.set(preset(store.get(), PRESETS[i]!))));
  const render = (s: Readonly<State>) => {
    box.setAttribute('aria-label', tr(s.lang, 'presets.label'));
    const on = matchingPreset(s);
    buttons.forEach((b, i) => {
      const w = PRESETS[i]!;
      setAttr(b, 'title', tr(s.lang, w === 120 ? 'presets.paper' : w === 180 ? 'presets.antipodal' : 'presets.angle', { w }));
      setAttr(b, 'aria-pressed', String(on === w));
    });
  };
  render(store.get());
  offs.push(store.subscribe(render));
  return () => { offs.forEach((o) => o()); box.remove(); };
}

/**
 * Mount embed mode in root for the store's `embed` figure. The caller has already made the store (with the
 * link's state) and the notices; this lays out the one figure and its controls.
 */
type Debug = ReturnType<typeof mountViewTabs>['debug'];
const NO_DEBUG: Debug = { cycle: async () => [], info: () => null };

export function mountEmbed(root: HTMLElement, store: Store, model: ModelSource, notices: Notices): { dispose(): void; debug: Debug } {
  const figure = store.get().embed as Exclude<Embed, 'none'>;
  const parts = PARTS[figure];
  document.documentElement.classList.add('embedded');
  const main = el('main', { class: 'embed', 'data-embed': figure });
  const stage = el('div', { class: 'embed-figure' });
  const bar = el('div', { class: 'embed-bar' });
  const open = el('a', { class: 'embed-open', target: '_blank', rel: 'noopener', 'data-action': 'open-full' });
  const openIcon = '<svg viewBox="0 0 24 24" width="16" height="16" aria-hidden="true"><path d="M14 4h6v6h-2V7.4l-7.3 7.3-1.4-1.4L16.6 6H14zM5 6h6v2H6v10h10v-5h2v7H4V6z" fill="currentColor"/></svg>';
  open.innerHTML = openIcon; // a constant, never user text
  const openText = open.appendChild(el('span', { class: 'embed-open-text' }));
  main.append(stage, bar);
  root.append(main);

  const disposers: Array<() => void> = [];
  let debug = NO_DEBUG;
  if (figure === 'circle' || figure === 'sphere' || figure === 'rotation') {
    // The figure tabs without their tab strip: the same lazy loading of the 3-D views as in the full app.
    const host = el('div', { class: 'figure-host' });
    stage.append(host);
    const tabs = mountViewTabs(host, store, model, notices);
    disposers.push(tabs.dispose);
    debug = tabs.debug;
  } else if (figure === 'delta') {
    disposers.push(mountDeltaPlot(stage, model));
  } else if (figure === 'error') {
    disposers.push(mountErrorPlot(stage, store, model));
  } else {
    let stopped = false;
    let stopLab: (() => void) | null = null;
    void import('../lab/lab').then((m) => { if (!stopped) { stopLab = m.mountLab(stage, store); main.dataset.loaded = 'lab'; } });
    disposers.push(() => { stopped = true; stopLab?.(); });
  }
  if (parts.t) {
    disposers.push(mountControls(bar, store));
    // the frame's keys, as in the full app: Space or K plays and pauses, ← → step t (a focused control keeps its own keys)
    disposers.push(on<KeyboardEvent>(window, 'keydown', (e) => {
      const tag = (e.target as HTMLElement | null)?.tagName ?? '';
      if (e.ctrlKey || e.metaKey || e.altKey || /^(INPUT|SELECT|TEXTAREA)$/.test(tag) || (e.target as HTMLElement | null)?.getAttribute?.('role') === 'slider') return;
      if (e.key === 'k' || e.key === 'K' || (e.key === ' ' && tag !== 'BUTTON' && tag !== 'A')) store.set(togglePlay(store.get()));
      else if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') store.set(stepT(store.get(), e.key === 'ArrowRight' ? 1 : -1));
      else return;
      e.preventDefault();
    }));
  }
  if (parts.presets) disposers.push(mountPresets(bar, store));
  bar.append(open);

  const render = (s: Readonly<State>) => {
    open.href = fullAppLink(s);
    setText(openText, tr(s.lang, 'embed.open'));
    setAttr(open, 'title', tr(s.lang, 'embed.openTitle'));
    main.setAttribute('aria-label', tr(s.lang, `embed.figure.${figure}`));
  };
  render(store.get());
  disposers.push(store.subscribe(render));
  return { debug, dispose: () => { disposers.forEach((d) => d()); main.remove(); document.documentElement.classList.remove('embedded'); } };
}
