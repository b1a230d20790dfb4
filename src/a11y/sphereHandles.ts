/**
 * The sphere's A and B as keyboard sliders: focusable, role=slider, with aria-valuetext stating the point's
 * longitude and latitude in degrees and its angle to the other point. ←/→ change the longitude, ↑/↓ the
 * latitude (1°, 10° with Shift). The sphere view places them over the drawn points (place), so the focus
 * ring circles the point; without WebGL they sit in a row above the coordinates.
 */
import type { Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import type { Store } from '../state/store';
import { tr } from '../i18n';
import { el, on, ownTransform, setAttr, setText } from '../ui/dom';
import { lonLat, spherePointPatch, sphereValueText } from './describe';

export interface SphereHandles {
  element: HTMLElement;
  /** Put the handle of A (sa) or B (sb) at (x, y) px in the stage. */
  place(key: 'sa' | 'sb', x: number, y: number): void;
  /**
   * While a pointer drags a point, its values are not rewritten every frame (nothing a screen reader reads
   * out mid-drag, and work in every frame); `hold(false)` at the release writes them. Keys change them at once.
   */
  hold(dragging: boolean): void;
  dispose(): void;
}

export function mountSphereHandles(host: HTMLElement, store: Store, model: ModelSource, positioned: boolean): SphereHandles {
  const box = el('div', { class: `sphere-handles${positioned ? '' : ' static'}` });
  const help = el('p', { id: 'sphere-keys', class: 'sr-only' });
  const handles = (['sa', 'sb'] as const).map((key) => el('div', {
    class: 'sphere-handle', tabindex: '0', role: 'slider', 'aria-valuemin': '0', 'aria-valuemax': '360',
    'aria-describedby': 'sphere-keys', 'data-handle3d': key === 'sa' ? 'A' : 'B',
  }));
  box.append(help, ...handles);
  host.append(box);
  const offs = handles.map((h, i) => on<KeyboardEvent>(h, 'keydown', (e) => {
    const key = i === 0 ? 'sa' : 'sb';
    const patch = spherePointPatch(store.get(), key, e.key, e.shiftKey || e.key.startsWith('Page') ? 10 : 1);
    if (!patch) return;
    e.preventDefault();
    e.stopPropagation();
    store.set(patch);
  }));
  let held = false;
  const place = ownTransform();
  const render = (m: Model) => {
    const s = m.state;
    const L = s.lang;
    const omega = (m.sphere.omega * 180) / Math.PI;
    setAttr(help, 'data-lang', L);
    setText(help, tr(L, 'a11y.sphereKeys'));
    handles.forEach((h, i) => {
      const name = i === 0 ? 'A' : 'B';
      const p = i === 0 ? s.sa : s.sb;
      setAttr(h, 'aria-label', tr(L, 'a11y.sphereHandle', { name }));
      if (!held) {
        setAttr(h, 'aria-valuenow', String(Math.round(lonLat(p).lon * 10) / 10));
        setAttr(h, 'aria-valuetext', sphereValueText(L, name, p, omega));
      }
      if (!positioned) setText(h, name);
    });
  };
  render(model.get());
  offs.push(model.subscribe((m, changed) => { if (changed.has('sphere') || changed.has('lang')) render(m); }));
  return {
    element: box,
    place(key, x, y) {
      place(handles[key === 'sa' ? 0 : 1]!, `translate(${x.toFixed(1)}px, ${y.toFixed(1)}px)`);
    },
    hold(dragging) {
      if (held === dragging) return;
      held = dragging;
      if (!held) render(model.get());
    },
    dispose() { offs.forEach((o) => o()); box.remove(); },
  };
}
