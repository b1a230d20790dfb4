/**
 * The figure's tabs: circle (in the first bundle), sphere and rotation (loaded on first use, since three.js
 * is the largest part of the app). Switching disposes the old view before mounting the new one.
 */
import type { State, View } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import type { ModelSource } from '../state/model';
import { switchView } from '../state/intents';
import { tr } from '../i18n';
import { mountCircle } from './circle';
import { el, on, setAttr, setText } from '../ui/dom';
import type { Notices } from './notices';

type Memory = { geometries: number; textures: number; programs?: number };
type Mounted = { dispose(): void; info?: () => Memory | null; afterDispose?: () => Memory | null };

async function load(view: View, host: HTMLElement, store: Store, model: ModelSource, notices: Notices): Promise<Mounted> {
  if (view === 'sphere') {
    const [m, gl] = await Promise.all([import('./sphere'), import('./gl')]);
    const v = m.mountSphere(host, store, model);
    return { dispose: v.dispose, info: v.debug.info, afterDispose: () => gl.glStats.afterDispose };
  }
  if (view === 'rotation') {
    const m = await import('./rotation');
    return { dispose: m.mountRotation(host, store, model, notices) };
  }
  return { dispose: mountCircle(host, store, model) };
}

export function mountViewTabs(host: HTMLElement, store: Store, model: ModelSource, notices: Notices) {
  const element = el('div', { class: 'view-tabs', role: 'tablist' });
  const views: View[] = ['circle', 'sphere', 'rotation'];
  const buttons = views.map((v) => {
    const b = el('button', { type: 'button', role: 'tab', id: `tab-${v}`, 'aria-controls': 'figure-panel', 'data-view': v, class: 'tab' });
    element.append(b);
    return b;
  });
  host.id = 'figure-panel';
  setAttr(host, 'role', 'tabpanel');
  let current: Mounted | null = null;
  let shown: View | null = null;
  let token = 0;
  const show = async (v: View) => {
    if (v === shown) return;
    shown = v;
    const my = ++token;
    current?.dispose();
    current = null;
    host.replaceChildren();
    host.dataset.view = v;
    const loading = el('p', { class: 'hint loading' }, tr(store.get().lang, 'view.loading'));
    if (v !== 'circle') host.append(loading);
    const m = await load(v, host, store, model, notices);
    loading.remove();
    if (my !== token) { m.dispose(); return; }
    current = m;
    host.dataset.loaded = v;
  };
  const offs = buttons.map((b, i) => on(b, 'click', () => store.set(switchView(store.get(), views[i]!))));
  // a tab clicked with the mouse does not keep the focus, so the arrow keys then step t instead of
  // switching tabs; from the keyboard the tabs behave as tabs (arrows move between them)
  offs.push(...buttons.map((b) => on<PointerEvent>(b, 'pointerdown', (e) => { if (e.pointerType === 'mouse') e.preventDefault(); })));
  offs.push(on<KeyboardEvent>(element, 'keydown', (e) => {
    const i = views.indexOf(store.get().view);
    const d = e.key === 'ArrowRight' ? 1 : e.key === 'ArrowLeft' ? -1 : 0;
    if (!d) return;
    e.preventDefault();
    const next = views[(i + d + views.length) % views.length]!;
    store.set(switchView(store.get(), next));
    buttons[views.indexOf(next)]!.focus();
  }));
  const render = (s: Readonly<State>) => {
    setAttr(element, 'aria-label', tr(s.lang, 'view.tabs'));
    buttons.forEach((b, i) => {
      setText(b, tr(s.lang, `view.${views[i]!}`));
      const sel = s.view === views[i];
      setAttr(b, 'aria-selected', String(sel));
      b.tabIndex = sel ? 0 : -1;
    });
    setAttr(host, 'aria-labelledby', `tab-${s.view}`);
    void show(s.view);
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang', 'view'], render)));
  return {
    element,
    dispose: () => { offs.forEach((o) => o()); current?.dispose(); token++; },
    debug: {
      /** Mount and dispose the current view n times; returns its renderer memory after each mount (3-D views). */
      async cycle(n: number) {
        const v = store.get().view;
        const out: Array<{ mounted: Memory | null; afterDispose: Memory | null }> = [];
        for (let i = 0; i < n; i++) {
          const before = current;
          shown = null;
          await show(v);
          out.push({ mounted: null, afterDispose: before?.afterDispose?.() ?? null });
          await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
          out[out.length - 1]!.mounted = current?.info?.() ?? null;
        }
        return out;
      },
      info: () => current?.info?.() ?? null,
    },
  };
}
