/**
 * The printed handout. The stylesheet (./print.css) does the layout; this adds what only paper needs: a
 * heading with the exact link to the state printed (so a student can open it again), lines for a name and
 * the date, and a still image of a WebGL figure (a canvas may print blank), made just before printing.
 */
import type { State } from '../state/schema';
import { shareLink } from '../state/intents';
import type { Store } from '../state/store';
import { tr } from '../i18n';
import { el, on, setText } from '../ui/dom';

/** The printed figure's width (96 mm in print.css) in CSS pixels. */
const PRINT_FIGURE_PX = (96 / 25.4) * 96;

export function mountPrint(root: HTMLElement, store: Store): () => void {
  const head = el('header', { class: 'print-head', 'data-print': 'head' });
  const title = el('p', { class: 'print-title' }); // not a heading: the page's own h1 stays the only one
  const sub = el('p', { class: 'print-sub' });
  const link = el('p', { class: 'print-link' });
  const linkLabel = el('span', { class: 'print-link-label' });
  const linkText = el('span', { class: 'print-link-url' });
  link.append(linkLabel, ' ', linkText);
  const lines = el('p', { class: 'print-lines' });
  const name = el('span');
  const date = el('span');
  lines.append(name, date);
  head.append(title, sub, lines, link);
  root.prepend(head);

  const render = (s: Readonly<State>) => {
    const L = s.lang;
    setText(title, tr(L, 'print.title'));
    setText(sub, tr(L, 'app.tagline'));
    setText(linkLabel, tr(L, 'print.link'));
    setText(linkText, shareLink(s));
    setText(name, tr(L, 'print.name'));
    setText(date, tr(L, 'print.date'));
  };
  render(store.get());

  // A WebGL canvas keeps no picture after it has been shown (no preserved drawing buffer): copy each one
  // into an image for the printout, and drop the copies afterwards.
  let stills: HTMLImageElement[] = [];
  const before = () => {
    render(store.get());
    for (const c of root.querySelectorAll<HTMLCanvasElement>('canvas.gl-canvas')) {
      // paper keeps the screen's proportions, so the HTML labels over the figure land where they belong
      const stage = c.parentElement!;
      const w = stage.clientWidth;
      const h = stage.clientHeight;
      if (w > 0 && h > 0) {
        stage.style.setProperty('--print-aspect', `${w} / ${h}`);
        stage.style.setProperty('--print-w', `${w}px`);
        stage.style.setProperty('--print-h', `${h}px`);
        stage.style.setProperty('--print-scale', String(PRINT_FIGURE_PX / w));
      }
      c.dispatchEvent(new Event('render-now')); // gl.ts draws synchronously on this event
      try {
        const img = el('img', { class: 'print-still', alt: '', src: c.toDataURL('image/png') });
        c.after(img);
        stills.push(img);
      } catch {
        // a tainted or lost canvas: print without the still
      }
    }
  };
  const after = () => { stills.forEach((i) => i.remove()); stills = []; };
  let timer = 0;
  const schedule = () => { if (!timer) timer = window.setTimeout(() => { timer = 0; render(store.get()); }, 250); };
  const offs = [
    // the print header is not displayed on screen: its link is brought up to date a moment after a change
    // (and at once before printing), not in every frame of a drag
    store.subscribe((s, changed) => { if (changed.has('lang')) render(s); else schedule(); }),
    on(window, 'beforeprint', before),
    on(window, 'afterprint', after),
  ];
  return () => { offs.forEach((o) => o()); clearTimeout(timer); after(); head.remove(); };
}
