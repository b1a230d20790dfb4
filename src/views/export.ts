import { download, setAttr } from '../ui/dom';
/** Export a figure as SVG or PNG (styles inlined, so the file looks the same outside the page) and data as CSV. */
import { el } from '../ui/dom';

const STYLE_PROPS = [
  'fill', 'fill-opacity', 'stroke', 'stroke-width', 'stroke-dasharray', 'stroke-opacity', 'stroke-linecap', 'stroke-linejoin',
  'opacity', 'font-family', 'font-size', 'font-weight', 'font-style', 'paint-order', 'visibility', 'text-anchor',
  'dominant-baseline',
] as const;

/** A copy of svg with each element's computed style written inline (no classes), and its size. */
function inlineStyled(svg: SVGSVGElement): { clone: SVGSVGElement; width: number; height: number } {
  const clone = svg.cloneNode(true) as SVGSVGElement;
  const src = [svg, ...svg.querySelectorAll('*')];
  const dst = [clone, ...clone.querySelectorAll('*')];
  src.forEach((node, i) => {
    const cs = getComputedStyle(node);
    const out = dst[i] as SVGElement;
    const style = STYLE_PROPS.map((p) => `${p}:${cs.getPropertyValue(p)}`).join(';');
    out.setAttribute('style', style);
    out.removeAttribute('class');
  });
  const vb = svg.viewBox.baseVal;
  const width = vb && vb.width ? vb.width : svg.clientWidth;
  const height = vb && vb.height ? vb.height : svg.clientHeight;
  clone.setAttribute('width', String(width));
  clone.setAttribute('height', String(height));
  return { clone, width, height };
}

/** A standalone SVG document of svg, each element's computed style written inline, on a solid background. */
export function standaloneSvg(svg: SVGSVGElement): { text: string; width: number; height: number } {
  const { clone, width, height } = inlineStyled(svg);
  clone.setAttribute('xmlns', 'http://www.w3.org/2000/svg');
  const bg = document.createElementNS('http://www.w3.org/2000/svg', 'rect');
  bg.setAttribute('width', '100%');
  bg.setAttribute('height', '100%');
  bg.setAttribute('fill', getComputedStyle(document.body).backgroundColor || '#fff');
  clone.insertBefore(bg, clone.firstChild);
  return { text: new XMLSerializer().serializeToString(clone), width, height };
}

export { download };

export function exportSvg(svg: SVGSVGElement, name: string): void {
  download(`${name}.svg`, new Blob([standaloneSvg(svg).text], { type: 'image/svg+xml' }));
}

/** PNG at twice the figure's size, drawn from the standalone SVG. */
export async function exportPng(svg: SVGSVGElement, name: string): Promise<void> {
  const { text, width, height } = standaloneSvg(svg);
  const img = new Image();
  img.src = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
  await img.decode();
  const canvas = el('canvas', { width: String(width * 2), height: String(height * 2) });
  const g = canvas.getContext('2d')!;
  g.drawImage(img, 0, 0, width * 2, height * 2);
  URL.revokeObjectURL(img.src);
  const blob = await new Promise<Blob | null>((ok) => canvas.toBlob(ok, 'image/png'));
  if (blob) download(`${name}.png`, blob);
}

/** CSV text: a header row, then one row per record; numbers at full precision. */
export function toCsv(header: string[], rows: number[][]): string {
  return [header.join(','), ...rows.map((r) => r.map((v) => (Number.isFinite(v) ? String(v) : '')).join(','))].join('\n') + '\n';
}

export function exportText(name: string, text: string, type: string): void {
  download(name, new Blob([text], { type }));
}

export function exportCsv(name: string, header: string[], rows: number[][]): void {
  download(`${name}.csv`, new Blob([toCsv(header, rows)], { type: 'text/csv' }));
}

/** A small row of export buttons; labels come from the caller (translated). */
export function exportButtons(kinds: Array<'svg' | 'png' | 'csv'>, run: (k: 'svg' | 'png' | 'csv') => void): { box: HTMLElement; label(f: (k: string) => string): void } {
  const box = el('div', { class: 'export-buttons' });
  const buttons = kinds.map((k) => {
    const b = el('button', { type: 'button', class: 'btn small', 'data-export': k }, k.toUpperCase());
    b.addEventListener('click', () => run(k));
    box.append(b);
    return b;
  });
  return { box, label: (f) => buttons.forEach((b, i) => { b.setAttribute('aria-label', f(kinds[i]!)); setAttr(b, 'title', f(kinds[i]!)); }) };
}

// issue 11: exports a teacher can paste into slides — the plot with its title, legend, state and link

const NS = 'http://www.w3.org/2000/svg';

/** What a slide-ready export says about its figure, all in the reader's language. */
export interface Slide {
  title: string;
  /** The state shown, e.g. "Ω = 120°, t = 0.25, τ = 2 %, nodes: halve with MID". */
  state: string;
  /** "Open this state: {url}", already filled in, and the bare link (made a hyperlink in the SVG). */
  linkText: string;
  link: string;
  legend: Array<{ label: string; color: string; dash?: boolean }>;
}

/** A figure to put on the slide: an SVG element, or a bitmap (a WebGL snapshot) as a data URL. */
export type SlideBody = { svg: SVGSVGElement } | { image: string; width: number; height: number };

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, "Noto Sans", sans-serif';

/** Split text into lines of at most n characters, at spaces where possible (a long link anywhere). */
function wrap(text: string, n: number): string[] {
  const out: string[] = [];
  let line = '';
  for (const word of text.split(' ')) {
    let w = word;
    while (w.length > n) { // a link or any unbroken run
      if (line) { out.push(line); line = ''; }
      out.push(w.slice(0, n));
      w = w.slice(n);
    }
    if (!line) line = w;
    else if (line.length + 1 + w.length <= n) line += ` ${w}`;
    else { out.push(line); line = w; }
  }
  if (line) out.push(line);
  return out;
}

function text(parent: Element, x: number, y: number, value: string, attrs: Record<string, string>): SVGTextElement {
  const t = document.createElementNS(NS, 'text');
  t.setAttribute('x', String(x));
  t.setAttribute('y', String(y));
  for (const [k, v] of Object.entries(attrs)) t.setAttribute(k, v);
  t.textContent = value;
  parent.append(t);
  return t;
}

/**
 * slideSvg(body, slide): one SVG document with the title on top, the state under it, the figure, its
 * legend, and the link to the state at the bottom, every word as text (selectable, searchable, and
 * readable when pasted into a slide). Colours are the page's, written inline.
 */
export function slideSvg(body: SlideBody, slide: Slide): { text: string; width: number; height: number } {
  const root = document.createElementNS(NS, 'svg');
  const ink = getComputedStyle(document.body).color || '#1b1f24';
  const bgColor = getComputedStyle(document.body).backgroundColor || '#ffffff';
  const fig = 'svg' in body ? inlineStyled(body.svg) : null;
  const bw = fig ? fig.width : 'width' in body ? body.width : 0;
  const bh = fig ? fig.height : 'height' in body ? body.height : 0;
  const W = Math.max(560, Math.ceil(bw));
  const pad = 16;
  const chars = (size: number) => Math.max(20, Math.floor((W - 2 * pad) / (size * 0.56)));
  const bg = document.createElementNS(NS, 'rect');
  bg.setAttribute('width', '100%');
  bg.setAttribute('height', '100%');
  bg.setAttribute('fill', bgColor);
  root.append(bg);
  let y = pad;
  const base = { 'font-family': FONT, fill: ink };
  for (const line of wrap(slide.title, chars(18))) { y += 22; text(root, pad, y, line, { ...base, 'font-size': '18', 'font-weight': '700', 'data-slide': 'title' }); }
  for (const line of wrap(slide.state, chars(13))) { y += 18; text(root, pad, y, line, { ...base, 'font-size': '13', 'data-slide': 'state' }); }
  y += 10;
  const x0 = (W - bw) / 2;
  if (fig) {
    fig.clone.setAttribute('x', String(x0));
    fig.clone.setAttribute('y', String(y));
    root.append(fig.clone);
  } else if ('image' in body) {
    const img = document.createElementNS(NS, 'image');
    for (const [k, v] of Object.entries({ x: x0, y, width: bw, height: bh })) img.setAttribute(k, String(v));
    img.setAttribute('href', body.image);
    root.append(img);
  }
  y += bh + 8;
  // legend: swatch and label, flowing into rows
  let lx = pad;
  let row = y + 16;
  const g = document.createElementNS(NS, 'g');
  g.setAttribute('data-slide', 'legend');
  for (const item of slide.legend) {
    const w = 30 + item.label.length * 6.8;
    if (lx + w > W - pad && lx > pad) { lx = pad; row += 20; }
    const sw = document.createElementNS(NS, 'line');
    for (const [k, v] of Object.entries({ x1: lx, x2: lx + 22, y1: row - 4, y2: row - 4 })) sw.setAttribute(k, String(v));
    sw.setAttribute('stroke', item.color);
    sw.setAttribute('stroke-width', '3');
    if (item.dash) sw.setAttribute('stroke-dasharray', '5 3');
    g.append(sw);
    text(g, lx + 28, row, item.label, { ...base, 'font-size': '12' });
    lx += w + 14;
  }
  root.append(g);
  y = row + 10;
  const a = document.createElementNS(NS, 'a');
  a.setAttribute('href', slide.link);
  a.setAttribute('data-slide', 'link');
  for (const line of wrap(slide.linkText, chars(11))) { y += 14; text(a, pad, y, line, { ...base, 'font-size': '11', fill: ink, 'fill-opacity': '0.75' }); }
  root.append(a);
  const H = Math.ceil(y + pad);
  root.setAttribute('xmlns', NS);
  root.setAttribute('width', String(W));
  root.setAttribute('height', String(H));
  root.setAttribute('viewBox', `0 0 ${W} ${H}`);
  return { text: new XMLSerializer().serializeToString(root), width: W, height: H };
}

/** Rasterise an SVG document at `scale` (2 by default: sharp on a projector) to a PNG blob. */
export async function svgToPng(svgText: string, width: number, height: number, scale = 2): Promise<Blob | null> {
  const img = new Image();
  const url = URL.createObjectURL(new Blob([svgText], { type: 'image/svg+xml' }));
  try {
    img.src = url;
    await img.decode();
    const canvas = el('canvas', { width: String(Math.round(width * scale)), height: String(Math.round(height * scale)) });
    canvas.getContext('2d')!.drawImage(img, 0, 0, width * scale, height * scale);
    return await new Promise<Blob | null>((ok) => canvas.toBlob(ok, 'image/png'));
  } finally {
    URL.revokeObjectURL(url);
  }
}

/** Download a slide as SVG or PNG. */
export async function exportSlide(kind: 'svg' | 'png', name: string, body: SlideBody, slide: Slide): Promise<void> {
  const doc = slideSvg(body, slide);
  if (kind === 'svg') { download(`${name}.svg`, new Blob([doc.text], { type: 'image/svg+xml' })); return; }
  const blob = await svgToPng(doc.text, doc.width, doc.height);
  if (blob) download(`${name}.png`, blob);
}

/** CSV with comment lines first ("# …": the title, the state, the columns' units, the link), then the table. */
export function toCsvWithNotes(notes: string[], header: string[], rows: number[][]): string {
  return notes.map((n) => `# ${n.replace(/[\r\n]+/g, ' ')}\n`).join('') + toCsv(header, rows);
}

/**
 * A snapshot of a WebGL view with its HTML labels drawn in: the view renders now (so the drawing buffer
 * still holds the frame), and the labels are painted at their positions in their own colour and font.
 */
/** A WebGL snapshot is drawn at this pixel ratio: as sharp as the PNG's scale. */
const SNAPSHOT_RATIO = 2;

export function glSnapshot(canvas: HTMLCanvasElement, overlay: HTMLElement | null): { image: string; width: number; height: number } {
  canvas.dispatchEvent(new CustomEvent('render-now', { detail: { pixelRatio: SNAPSHOT_RATIO } }));
  const w = canvas.clientWidth;
  const h = canvas.clientHeight;
  const scale = canvas.width / Math.max(1, w);
  const out = el('canvas', { width: String(canvas.width), height: String(canvas.height) });
  const g = out.getContext('2d')!;
  g.drawImage(canvas, 0, 0);
  const base = canvas.getBoundingClientRect();
  for (const l of overlay ? [...overlay.querySelectorAll<HTMLElement>('*')] : []) {
    if (l.hidden || !l.textContent || l.children.length) continue;
    const cs = getComputedStyle(l);
    if (cs.display === 'none' || cs.visibility === 'hidden') continue;
    const r = l.getBoundingClientRect();
    g.font = `${cs.fontWeight} ${parseFloat(cs.fontSize) * scale}px ${cs.fontFamily}`;
    g.fillStyle = cs.color;
    g.textBaseline = 'middle';
    g.fillText(l.textContent, (r.left - base.left) * scale, (r.top + r.height / 2 - base.top) * scale);
  }
  const image = out.toDataURL('image/png');
  canvas.dispatchEvent(new CustomEvent('render-now', { detail: { pixelRatio: 0 } })); // back to the screen's ratio
  return { image, width: w, height: h };
}
