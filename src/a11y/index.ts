/**
 * Accessibility on the store (issue 14): the skip link, the polite live region with the current-state
 * sentence (debounced), the Describe control, the audio trace of δ(t) and ε(Ω), the tone that follows δ(t)
 * while t moves, and voicing. Text comes from the pure functions of describe.ts, sound from audio.ts.
 * Sound and speech start only on a user action (a key, a button, a switch the user turned on).
 */
import type { Changed, Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import type { StateKey } from '../state/schema';
import type { Store } from '../state/store';
import { tr, type MessageKey } from '../i18n';
import { debounced } from '../ui/debounce';
import { el, on, setAttr, setText } from '../ui/dom';
import { ownsKey } from '../ui/keys';
import { createFollower, pitchOf, planTrace, scheduleTrace, PAN_WIDTH, type Follower, type Playing, type TracePlan } from './audio';
import { describeScene, liveFacts, liveSentence } from './describe';
import { createVoice, type Voice } from './voice';

export type TraceKind = 'delta' | 'error';

/** The keys this module answers, for the help dialog (one record each: the key and what it does). */
export const A11Y_SHORTCUTS: ReadonlyArray<[string, MessageKey]> = [
  ['H', 'keys.hearDelta'],
  ['E', 'keys.hearError'],
  ['D', 'keys.describe'],
  ['T', 'keys.tone'],
];

export interface A11y {
  dispose(): void;
  /** The trace of a curve for the current state, scheduled on ctx (the H and E keys use the page's context). */
  trace(kind: TraceKind, ctx: BaseAudioContext, opts?: { start?: number; tone?: boolean; events?: boolean }): { plan: TracePlan; playing: Playing } | null;
  /** The texts the live region has announced, oldest first (for tests and the keyboard walk's log). */
  announced: string[];
}

/** Keys whose change alters the live sentence. */
const SENTENCE_KEYS: ReadonlyArray<StateKey> = ['a', 'b', 't', 'tol', 'method', 'view', 'sa', 'sb', 'qa', 'qb', 'longWay', 'lang', 'playing'];

/** The trace plan of a plotted curve in the model (null when the pair has no δ(t) curve: A = −B). */
export function tracePlan(d: Model, kind: TraceKind): TracePlan | null {
  const s = d.state;
  if (kind === 'delta') {
    if (d.active.status !== 'ok' || !d.deltaPlot.current) return null;
    return planTrace(d.deltaPlot.current, { level: 0, mark: d.active.t, duration: 3 });
  }
  const m = s.measure;
  return planTrace(d.errorPlot.curve, {
    level: m === 'angle' ? undefined : s.tol / 100, log: s.logScale, duration: 3,
    mark: d.active.status === 'ok' ? d.omegaDeg : null,
  });
}

type AudioCtor = typeof AudioContext;

export interface A11yHosts {
  /** The page root: the skip link goes first in it. */
  root: HTMLElement;
  /** Where the Describe and listen panel goes (appended: last in the right-hand panel). */
  panel: HTMLElement;
  /** The element the skip link moves focus to. */
  figure: () => HTMLElement | null;
}

export function mountA11y(hosts: A11yHosts, store: Store, model: ModelSource, voice: Voice = createVoice()): A11y {
  const announced: string[] = [];
  // Skip link: first in the Tab order; moves focus to the figure without touching the URL hash (the hash is state).
  const skip = el('a', { class: 'skip-link', href: '#figure-panel', 'data-action': 'skip' });
  hosts.root.prepend(skip);

  const box = el('section', { class: 'a11y-tools' });
  const row = el('div', { class: 'a11y-row' });
  const describeBtn = el('button', { type: 'button', class: 'btn', 'data-action': 'describe', 'aria-keyshortcuts': 'd' });
  const hearDelta = el('button', { type: 'button', class: 'btn', 'data-action': 'hear-delta', 'aria-keyshortcuts': 'h', 'aria-describedby': 'a11y-hear-help' });
  const hearError = el('button', { type: 'button', class: 'btn', 'data-action': 'hear-error', 'aria-keyshortcuts': 'e', 'aria-describedby': 'a11y-hear-help' });
  row.append(describeBtn, hearDelta, hearError);
  const checks = row;
  const mkCheck = (key: 'tone' | 'voice') => {
    const input = el('input', { type: 'checkbox', id: `a11y-${key}`, 'data-a11y': key });
    const label = el('label', { for: `a11y-${key}`, class: 'check' });
    const text = el('span');
    label.append(input, text);
    checks.append(label);
    return { input, text, label };
  };
  const tone = mkCheck('tone');
  const speak = mkCheck('voice');
  if (!voice.available) speak.label.hidden = true;
  const hearHelp = el('p', { id: 'a11y-hear-help', class: 'sr-only' });
  const description = el('p', { class: 'a11y-description', 'data-describe': '', 'aria-live': 'polite', tabindex: '0', hidden: '' });
  const live = el('p', { class: 'sr-only', 'aria-live': 'polite', 'data-announce': '' });
  box.append(row, hearHelp, description, live);
  hosts.panel.append(box);

  // --- sound -------------------------------------------------------------------------------------------
  let audio: AudioContext | null = null;
  let current: Playing | null = null;
  let follower: Follower | null = null;
  const Ctor = (window.AudioContext ?? (window as unknown as { webkitAudioContext?: AudioCtor }).webkitAudioContext) as AudioCtor | undefined;
  /** The page's audio context, created on the first user action that asks for sound. */
  const ensureAudio = (): AudioContext | null => {
    if (!Ctor) return null;
    if (!audio) {
      try { audio = new Ctor(); } catch { return null; }
    }
    if (audio.state === 'suspended') void audio.resume().catch(() => {});
    return audio;
  };
  const stopSound = () => { current?.stop(); current = null; follower?.silence(); };

  const announce = (text: string, force = false) => {
    if (!force && live.textContent === text) return;
    announced.push(text);
    if (announced.length > 200) announced.shift();
    // re-set even an identical text so that it is read again when asked for
    live.textContent = '';
    requestAnimationFrame(() => { live.textContent = text; });
    if (store.get().voice) voice.speak(text, store.get().lang);
  };

  const trace: A11y['trace'] = (kind, ctx, opts = {}) => {
    const plan = tracePlan(model.get(), kind);
    if (!plan) return null;
    return { plan, playing: scheduleTrace(ctx, plan, opts) };
  };
  const hear = (kind: TraceKind) => {
    const ctx = ensureAudio();
    const L = store.get().lang;
    if (!ctx) { announce(tr(L, 'a11y.noAudio'), true); return; }
    stopSound();
    const r = trace(kind, ctx);
    if (!r) { announce(liveSentence(L, liveFacts(model.get())), true); return; }
    current = r.playing;
  };

  const describe = () => {
    const s = store.get();
    const text = describeScene(s.lang, model.get());
    description.hidden = false;
    description.textContent = '';
    requestAnimationFrame(() => { description.textContent = text; });
    announced.push(text);
    if (s.voice) voice.speak(text, s.lang);
  };

  const offs: Array<() => void> = [
    on<MouseEvent>(skip, 'click', (e) => {
      e.preventDefault();
      const target = hosts.figure();
      if (!target) return;
      if (!target.hasAttribute('tabindex')) setAttr(target, 'tabindex', '-1');
      target.focus();
      target.scrollIntoView({ block: 'nearest' });
    }),
    on(describeBtn, 'click', describe),
    on(hearDelta, 'click', () => hear('delta')),
    on(hearError, 'click', () => hear('error')),
    on(tone.input, 'change', () => { if (tone.input.checked) ensureAudio(); store.set({ tone: tone.input.checked }); }),
    on(speak.input, 'change', () => store.set({ voice: speak.input.checked })),
    on<KeyboardEvent>(window, 'keydown', (e) => {
      if (e.ctrlKey || e.metaKey || e.altKey || e.defaultPrevented || ownsKey(e.target, e.key)) return;
      if (document.querySelector('dialog[open]')) return;
      const k = e.key.toLowerCase();
      if (k === 'escape') { if (current) stopSound(); voice.cancel(); return; } // Esc keeps its other meanings
      if (e.repeat) return;
      if (k === 'h') hear('delta');
      else if (k === 'e') hear('error');
      else if (k === 'd') describe();
      else if (k === 't') { const on = !store.get().tone; if (on) ensureAudio(); store.set({ tone: on }); }
      else return;
      e.preventDefault();
    }),
  ];

  // --- the live sentence and the tone that follows δ(t) ---------------------------------------------
  const later = debounced(() => {
    const now = model.get();
    announce(liveSentence(now.state.lang, liveFacts(now)));
  }, 600);
  let lastT = store.get().t;
  const follow = (d: Model) => {
    const c = d.active;
    if (c.status !== 'ok') { follower?.silence(); return; }
    const ctx = ensureAudio();
    if (!ctx) return;
    follower ??= createFollower(ctx);
    const pan = PAN_WIDTH * (2 * c.t - 1);
    follower.update(pitchOf(c.delta, -c.epsilon, c.epsilon), pan);
    const passed = (x: number) => (lastT < x && c.t >= x) || (lastT > x && c.t <= x);
    if (passed(0.5)) follower.event('cross', pan);
    else if (passed(c.tStar)) follower.event('max', pan);
    else if (passed(1 - c.tStar)) follower.event('min', pan);
  };
  const render = (d: Model, changed: Changed | null) => {
    const s = d.state;
    const L = s.lang;
    if (!changed || changed.has('lang')) {
      setText(skip, tr(L, 'app.skip'));
      setAttr(box, 'aria-label', tr(L, 'a11y.tools'));
      setText(describeBtn, tr(L, 'a11y.describe'));
      setAttr(describeBtn, 'title', tr(L, 'a11y.describeTitle'));
      setText(hearDelta, '♪ δ(t)');
      setAttr(hearDelta, 'aria-label', tr(L, 'a11y.hearDelta'));
      setAttr(hearDelta, 'title', tr(L, 'a11y.hearDelta'));
      setText(hearError, '♪ ε(Ω)');
      setAttr(hearError, 'aria-label', tr(L, 'a11y.hearError'));
      setAttr(hearError, 'title', tr(L, 'a11y.hearError'));
      setText(tone.text, tr(L, 'a11y.tone'));
      setAttr(tone.label, 'title', tr(L, 'a11y.toneTitle'));
      setText(speak.text, tr(L, 'a11y.voice'));
      setText(hearHelp, tr(L, 'a11y.playing', { curve: 'δ(t) / ε(Ω)', level: `${tr(L, 'a11y.levelZero')} / ${tr(L, 'a11y.levelTol')}` }));
      if (!description.hidden && changed) setText(description, describeScene(L, d));
    }
    tone.input.checked = s.tone;
    speak.input.checked = s.voice;
    if (!changed) return;
    if (changed.has('voice') && !s.voice) voice.cancel();
    if (changed.has('tone') && !s.tone) follower?.silence();
    if (s.tone && changed.has('t')) follow(d);
    lastT = s.t;
    if (!SENTENCE_KEYS.some((k) => changed.has(k))) return;
    if (s.playing) { later.cancel(); return; } // while playing, the sentence would change faster than it can be read
    later.poke();
  };
  render(model.get(), null);
  // the first sentence is in place for a screen reader that reads the region, but not announced
  setText(live, liveSentence(model.get().state.lang, liveFacts(model.get())));
  offs.push(model.subscribe(render));

  return {
    announced,
    trace,
    dispose() {
      offs.forEach((o) => o());
      later.cancel();
      stopSound();
      follower?.dispose();
      voice.cancel();
      void audio?.close().catch(() => {});
      skip.remove();
      box.remove();
    },
  };
}
