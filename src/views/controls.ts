/** The t bar: slider, play/pause, step, speed. Handlers only call store.set. (The overlays' switches are in the legend.) */
import type { State } from '../state/schema';
import { advance, advanceStep, setT, stepT, toggleLoop, togglePlay } from '../state/intents';
import { fieldNumber, mountNumberField } from './fields';
import { onKeys, type Store } from '../state/store';
import { fmt, tr } from '../i18n';
import { el, on, setAttr, setText } from '../ui/dom';

/** Icons as inline SVG, so they draw the same with any font. */
const ICON = {
  back: '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true"><path d="M6 5h2.5v14H6zM19 5v14L9 12z" fill="currentColor"/></svg>',
  forward: '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true"><path d="M15.5 5H18v14h-2.5zM5 5v14l10-7z" fill="currentColor"/></svg>',
  play: '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true"><path d="M7 4.5v15l12.5-7.5z" fill="currentColor"/></svg>',
  loop: '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true"><path d="M7 7h9.5V4.5L21 8.5l-4.5 4V10H7a2 2 0 0 0-2 2v1.5H2V12a5 5 0 0 1 5-5zm10 10H7.5v2.5L3 15.5l4.5-4V14H17a2 2 0 0 0 2-2v-1.5h3V12a5 5 0 0 1-5 5z" fill="currentColor"/></svg>',
  pause: '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true"><path d="M6 4.5h4.5v15H6zM13.5 4.5H18v15h-4.5z" fill="currentColor"/></svg>',
} as const;

function setIcon(button: HTMLElement, svg: string): void {
  if (button.dataset.icon === svg) return;
  button.dataset.icon = svg;
  button.innerHTML = svg; // a constant from this file, never user text
}

export function mountControls(host: HTMLElement, store: Store): () => void {
  const bar = el('div', { class: 'tbar', role: 'group' });
  const back = el('button', { class: 'btn icon', type: 'button', 'data-action': 'step-back' });
  setIcon(back, ICON.back);
  const play = el('button', { class: 'btn icon primary', type: 'button', 'data-action': 'play' });
  const fwd = el('button', { class: 'btn icon', type: 'button', 'data-action': 'step-forward' });
  setIcon(fwd, ICON.forward);
  const loop = el('button', { class: 'btn icon toggle', type: 'button', 'data-action': 'loop', 'aria-pressed': 'false' });
  setIcon(loop, ICON.loop);
  const sliderLabel = el('label', { for: 't-slider', class: 'tlabel' });
  const slider = el('input', { type: 'range', id: 't-slider', min: '0', max: '1', step: '0.001' });
  const tOut = el('output', { for: 't-slider', class: 'tvalue', 'data-readout': 't-bar' });
  const speedLabel = el('label', { for: 'speed', class: 'sr-only' });
  const speed = el('select', { id: 'speed', class: 'control' });
  for (const v of [0.25, 0.5, 1, 2]) speed.append(el('option', { value: String(v) }, `${v}×`));
  bar.append(back, play, fwd, loop, sliderLabel, slider, tOut, speedLabel, speed);
  // typed values: A and B in degrees (circle view), t
  const values = el('div', { class: 'typed-values', role: 'group' });
  const angleField = (k: 'a' | 'b') => mountNumberField(store, {
    id: `field-${k}`, label: (L) => tr(L, k === 'a' ? 'field.a' : 'field.b'), name: (L) => tr(L, k === 'a' ? 'field.aName' : 'field.bName'),
    unit: '°', min: -360, max: 360, example: (L) => fieldNumber(L, 37.5), value: (st) => st[k], format: (L, v) => fieldNumber(L, v, 4),
    commit: (st, v) => ({ [k]: v } as Partial<State>), keys: [k], size: 6,
  });
  const fa = angleField('a');
  const fb = angleField('b');
  const ft = mountNumberField(store, {
    id: 'field-t', label: (L) => tr(L, 'field.t'), name: (L) => tr(L, 'field.tName'), min: 0, max: 1,
    example: (L) => fieldNumber(L, 0.3), value: (st) => st.t, format: (L, v) => fieldNumber(L, v, 4), commit: (st, v) => setT(st, v), keys: ['t'], size: 5,
  });
  values.append(fa.row, fb.row, ft.row);
  const valueErrors = el('div', { class: 'typed-errors' });
  valueErrors.append(fa.error, fb.error, ft.error);
  host.append(bar, values, valueErrors);

  const stepBy = (dir: number) => store.set(stepT(store.get(), dir));
  const offs = [
    on(back, 'click', () => stepBy(-1)),
    on(fwd, 'click', () => stepBy(1)),
    on(play, 'click', () => store.set(togglePlay(store.get()))),
    on(loop, 'click', () => store.set(toggleLoop(store.get()))),
    fa.dispose, fb.dispose, ft.dispose,
    on(slider, 'input', () => store.set(setT(store.get(), Number(slider.value)))),
    on(speed, 'change', () => store.set({ speed: Number(speed.value) })),
  ];

  const render = (s: Readonly<State>) => {
    const L = s.lang;
    setAttr(bar, 'aria-label', tr(L, 'controls.group'));
    setAttr(back, 'aria-label', tr(L, 'controls.back'));
    setAttr(back, 'title', tr(L, 'controls.back'));
    setAttr(fwd, 'aria-label', tr(L, 'controls.forward'));
    setAttr(fwd, 'title', tr(L, 'controls.forward'));
    setIcon(play, s.playing ? ICON.pause : ICON.play);
    setAttr(play, 'aria-label', tr(L, s.playing ? 'controls.pause' : 'controls.play'));
    setAttr(play, 'title', tr(L, s.playing ? 'controls.pause' : 'controls.play'));
    setAttr(play, 'aria-pressed', String(s.playing));
    setAttr(loop, 'aria-pressed', String(s.loop));
    setAttr(loop, 'aria-label', tr(L, 'loop.title'));
    setAttr(loop, 'title', tr(L, 'loop.title'));
    setAttr(values, 'aria-label', tr(L, 'field.values'));
    fa.row.hidden = s.view !== 'circle';
    fb.row.hidden = s.view !== 'circle';
    setText(sliderLabel, 't');
    setAttr(slider, 'aria-label', tr(L, 'controls.t'));
    if (Number(slider.value) !== s.t) slider.value = String(s.t);
    setAttr(slider, 'aria-valuetext', `t = ${fmt(L, s.t, 3)}`);
    setText(tOut, fmt(L, s.t, 3));
    setText(speedLabel, tr(L, 'controls.speed'));
    setAttr(speed, 'title', tr(L, 'controls.speed'));
    speed.value = String(s.speed);
  };
  render(store.get());
  offs.push(store.subscribe(onKeys(['lang', 'view', 'playing', 'loop', 't', 'speed'], render)));
  return () => { offs.forEach((o) => o()); bar.remove(); values.remove(); valueErrors.remove(); };
}

/**
 * The clock: while `playing`, advance t so that one pass takes 4 s at speed 1 (the `advance` intent); with
 * reduced motion, jump in steps of 0.05 every 0.4 s instead of moving smoothly. A pass stops at t = 1, or
 * starts over when `loop` is on.
 */
export function mountPlayer(store: Store, reducedMotion: () => boolean): () => void {
  let frame = 0;
  let last = 0;
  let acc = 0;
  const tick = (now: number) => {
    frame = 0;
    const s = store.get();
    if (!s.playing) return;
    const dt = last ? Math.min(0.1, (now - last) / 1000) : 0;
    last = now;
    if (reducedMotion()) {
      acc += dt * s.speed;
      if (acc >= 0.4) { acc = 0; store.set(advanceStep(s)); }
    } else {
      store.set(advance(s, dt));
    }
    if (store.get().playing) frame = requestAnimationFrame(tick);
  };
  const off = store.subscribe((s, changed) => {
    if (changed.has('playing') && s.playing && !frame) { last = 0; acc = 0; frame = requestAnimationFrame(tick); }
  });
  if (store.get().playing) frame = requestAnimationFrame(tick);
  return () => { off(); cancelAnimationFrame(frame); };
}
