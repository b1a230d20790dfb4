/**
 * The classroom: angle presets, presentation mode (Fullscreen API, large type, high contrast), keyboard
 * shortcuts with a help dialog, and "copy link". Every handler only calls store.set (or the browser API).
 */
import type { State } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import { tr, type MessageKey } from '../i18n';
import { matchingPreset, nudgeOmega, omegaOf, preset, PRESETS, reset, setOmega, shareLink, stepT, toggleLang, togglePlay } from '../state/intents';
import { fieldNumber, mountNumberField } from './fields';
import { el, on, setAttr, setText } from '../ui/dom';
import type { Notices } from './notices';
import { revealsSteps, revealStepPatch } from './steps';
import { A11Y_SHORTCUTS } from '../a11y';
import { ownsKey } from '../ui/keys';

export interface ShortcutContext {
  store: Store;
  openHelp(): void;
  setPresenting(on: boolean): void;
}

/**
 * The keyboard shortcuts, one record each: the keys, what the help list shows, and the one thing it does.
 * Add a shortcut by adding a record here (the help dialog lists every record).
 */
export interface Shortcut { keys: readonly string[]; show: string | MessageKey; text: MessageKey; run(ctx: ShortcutContext, e: KeyboardEvent): boolean | void }
// run returns false when the key means nothing here (then the browser keeps its default, e.g. Page Down scrolls)

const act = (f: (s: Readonly<State>) => Partial<State>) => (ctx: ShortcutContext) => { ctx.store.set(f(ctx.store.get())); };

export const SHORTCUTS: Shortcut[] = [
  { keys: ['k', 'K'], show: 'K', text: 'keys.k', run: act(togglePlay) },
  { keys: [' ', 'Spacebar'], show: 'keys.space', text: 'keys.playSpace', run: act(togglePlay) },
  { keys: ['ArrowLeft', 'ArrowRight'], show: '← →', text: 'keys.stepArrows', run: (ctx, e) => act((s) => stepT(s, e.key === 'ArrowRight' ? 1 : -1))(ctx) },
  { keys: ['[', ']'], show: '[ ]', text: 'keys.omegaView', run: (ctx, e) => act((s) => nudgeOmega(s, e.key === ']' ? 1 : -1))(ctx) },
  { keys: ['1', '2', '3', '4', '5', '6'], show: '1 – 6', text: 'keys.presetsView', run: (ctx, e) => act((s) => preset(s, PRESETS[Number(e.key) - 1]!))(ctx) },
  {
    // issue 10: the construction step by step on the circle and the sphere (a presenter's remote sends Page Down / Page Up)
    keys: [',', '.', 'PageUp', 'PageDown'], show: ', .', text: 'keys.construction',
    run: (ctx, e) => {
      const s = ctx.store.get();
      if (!revealsSteps(s.view)) return false;
      ctx.store.set(revealStepPatch(s, e.key === '.' || e.key === 'PageDown' ? 1 : -1));
      return true;
    },
  },
  { keys: ['p', 'P'], show: 'P', text: 'keys.present', run: (ctx) => ctx.setPresenting(!ctx.store.get().presenting) },
  { keys: ['l', 'L'], show: 'L', text: 'keys.lang', run: act(toggleLang) },
  { keys: ['?'], show: '?', text: 'keys.help', run: (ctx) => ctx.openHelp() },
  { keys: ['Escape'], show: 'Esc', text: 'keys.close', run: (ctx) => { if (ctx.store.get().presenting) ctx.setPresenting(false); } },
];

/** The shortcut a key press runs, or null: none with Ctrl, Alt or Meta, none for a key the focused control uses. */
export function shortcutFor(e: KeyboardEvent): Shortcut | null {
  if (e.defaultPrevented || e.ctrlKey || e.metaKey || e.altKey || e.isComposing) return null;
  if (ownsKey(e.target, e.key)) return null;
  return SHORTCUTS.find((sc) => sc.keys.includes(e.key)) ?? null;
}

export function mountClassroom(toolbar: HTMLElement, presetHost: HTMLElement, store: Store, notices: Notices): () => void {
  // Presets
  const presets = el('div', { class: 'presets', role: 'group' });
  // Ω typed in: it acts on the view on screen, like the presets and [ ]
  const omegaField = mountNumberField(store, {
    id: 'omega-field', label: (L) => tr(L, 'field.omega'), name: (L) => tr(L, 'field.omegaName'), unit: '°', min: 0, max: 180,
    example: (L) => fieldNumber(L, 42.5), value: (s) => omegaOf(s), format: (L, v) => fieldNumber(L, v, 4),
    commit: (s, v) => setOmega(s, v), keys: ['a', 'b', 'sa', 'sb', 'qa', 'qb', 'view'], size: 5,
  });
  omegaField.row.classList.add('omega-field');
  presets.append(omegaField.row);
  const presetButtons = PRESETS.map((w, i) => {
    const b = el('button', { type: 'button', class: 'btn preset', 'data-preset': String(w), 'aria-keyshortcuts': String(i + 1) }, `${w}°`);
    presets.append(b);
    return b;
  });
  presetHost.append(presets, omegaField.error);

  // Toolbar: copy link, presentation, help
  const resetBtn = el('button', { type: 'button', class: 'btn', 'data-action': 'reset' });
  const copy = el('button', { type: 'button', class: 'btn', 'data-action': 'copy-link' });
  const present = el('button', { type: 'button', class: 'btn', 'data-action': 'present', 'aria-keyshortcuts': 'p' });
  const help = el('button', { type: 'button', class: 'btn', 'data-action': 'help', 'aria-keyshortcuts': 'Shift+?', 'aria-haspopup': 'dialog' }, '?');
  toolbar.prepend(resetBtn, copy, present, help);

  const dialog = el('dialog', { class: 'help-dialog', 'aria-labelledby': 'help-title' });
  const dTitle = el('h2', { id: 'help-title' });
  const dList = el('dl', { class: 'shortcut-list' });
  const dClose = el('button', { type: 'button', class: 'btn', 'data-action': 'close-help' });
  const dNote = el('p', { class: 'hint' });
  const dSound = el('p', { class: 'hint' });
  const dTyping = el('p', { class: 'hint' });
  dialog.append(dTitle, dList, dNote, dSound, dTyping, dClose);
  document.body.append(dialog);

  const openHelp = () => { if (!dialog.open) dialog.showModal(); };
  const setPresenting = async (on: boolean) => {
    store.set({ presenting: on });
    try {
      if (on && !document.fullscreenElement && document.documentElement.requestFullscreen) await document.documentElement.requestFullscreen();
      if (!on && document.fullscreenElement) await document.exitFullscreen();
    } catch {
      // Fullscreen can be refused (iframes, some browsers): the presentation styles still apply.
    }
  };

  const copyLink = async () => {
    // the link of the store as it is now, not the debounced hash (which lags a change by 250 ms)
    const url = shareLink(store.get());
    try {
      await navigator.clipboard.writeText(url);
      notices.push({ key: 'share.copied' });
    } catch {
      notices.push({ key: 'share.copyFailed', vars: { url } });
    }
  };

  const ctx: ShortcutContext = { store, openHelp, setPresenting: (v) => { void setPresenting(v); } };
  // A preset clicked with the mouse does not keep the focus, so Space then plays instead of pressing it again
  // (from the keyboard, Tab still reaches every preset and Space or Enter presses it).
  const noMouseFocus = (b: HTMLElement) => on<PointerEvent>(b, 'pointerdown', (e) => { if (e.pointerType === 'mouse') e.preventDefault(); });

  const offs = [
    ...presetButtons.map((b, i) => on(b, 'click', () => store.set(preset(store.get(), PRESETS[i]!)))),
    ...presetButtons.map(noMouseFocus),
    on(resetBtn, 'click', () => store.set(reset(store.get()))),
    omegaField.dispose,
    on(copy, 'click', () => { void copyLink(); }),
    on(present, 'click', () => { void setPresenting(!store.get().presenting); }),
    on(help, 'click', openHelp),
    on(dClose, 'click', () => dialog.close()),
    // a click outside the dialog's box (on its backdrop) closes it
    on<MouseEvent>(dialog, 'click', (e) => {
      if (e.target !== dialog) return;
      const r = dialog.getBoundingClientRect();
      const inside = e.clientX >= r.left && e.clientX <= r.right && e.clientY >= r.top && e.clientY <= r.bottom;
      if (!inside) dialog.close();
    }),
    on(document, 'fullscreenchange', () => { if (!document.fullscreenElement && store.get().presenting) store.set({ presenting: false }); }),
    on<KeyboardEvent>(window, 'keydown', (e) => {
      if (dialog.open) return; // the modal dialog has the keyboard (Esc closes it)
      const sc = shortcutFor(e);
      if (!sc) return;
      if (sc.run(ctx, e) !== false) e.preventDefault();
    }),
  ];

  // the preset matching the current Ω is pressed: checked on every change (a drag changes Ω each frame),
  // written only when the match changes
  let matched: number | null | undefined;
  const pressed = (s: Readonly<State>) => {
    const m = matchingPreset(s);
    if (m === matched) return;
    matched = m;
    presetButtons.forEach((b, i) => setAttr(b, 'aria-pressed', String(m === PRESETS[i])));
  };
  const render = (s: Readonly<State>) => {
    const L = s.lang;
    setAttr(presets, 'aria-label', tr(L, 'presets.label'));
    // in the rotation view the presets, [ ] and this field set the turn between the orientations
    setText(omegaField.row.querySelector('label')!, tr(L, s.view === 'rotation' ? 'field.turn' : 'field.omega'));
    setText(resetBtn, tr(L, 'reset.button'));
    setAttr(resetBtn, 'title', tr(L, 'reset.title'));
    presetButtons.forEach((b, i) => {
      const w = PRESETS[i]!;
      setAttr(b, 'title', tr(L, w === 120 ? 'presets.paper' : w === 180 ? 'presets.antipodal' : 'presets.angle', { w }));
    });
    pressed(s);
    setText(copy, tr(L, 'share.copy'));
    setText(present, tr(L, s.presenting ? 'present.exit' : 'present.enter'));
    setAttr(present, 'aria-pressed', String(s.presenting));
    setAttr(help, 'aria-label', tr(L, 'keys.title'));
    setAttr(help, 'title', tr(L, 'keys.title'));
    setText(dTitle, tr(L, 'keys.title'));
    if (dList.dataset.lang !== L) {
      // the global shortcuts, then those src/a11y handles itself (listen, describe), before help and Esc
      const rows: Array<[string, MessageKey]> = SHORTCUTS.map((sc) => [sc.show.startsWith('keys.') ? tr(L, sc.show as MessageKey) : sc.show, sc.text]);
      rows.splice(rows.findIndex(([k]) => k === '?'), 0, ...A11Y_SHORTCUTS);
      dList.replaceChildren(...rows.flatMap(([key, text]) => [el('dt', {}, key), el('dd', {}, tr(L, text))]));
      dList.dataset.lang = L;
    }
    setText(dNote, tr(L, 'keys.note'));
    setText(dSound, tr(L, 'keys.soundNote'));
    setText(dTyping, tr(L, 'keys.typing'));
    setText(dClose, tr(L, 'keys.closeButton'));
    document.documentElement.classList.toggle('presenting', s.presenting);
  };
  render(store.get());
  // the words follow the language, the view and presenting alone
  offs.push(store.subscribe(onKeys(['lang', 'view', 'presenting'], render)), store.subscribe(pressed));
  return () => { offs.forEach((o) => o()); presets.remove(); resetBtn.remove(); copy.remove(); present.remove(); help.remove(); dialog.remove(); };
}
