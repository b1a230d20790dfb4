/** Small DOM helpers shared by the views. */

/** A number for an SVG attribute: rounded to 0.01 px, and never NaN or Infinity (those become 0). */
export const px = (x: number): string => String(num(x));
/** The same rounding as a number, for the SVG DOM's lengths. */
export const num = (x: number): number => (Number.isFinite(x) ? Math.round(x * 100) / 100 : 0);

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K, attrs: Record<string, string> = {}, text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

export const SVG_NS = 'http://www.w3.org/2000/svg';

export function svgEl<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string> = {}): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}

/**
 * Set an element's text only when it differs: an unchanged text then costs no style or layout work. An
 * element holding one text node has that node's data compared and changed in place (no new node, and no
 * string built from the whole subtree to compare).
 */
export function setText(e: Node, text: string): void {
  const c = e.firstChild;
  if (c !== null && c === e.lastChild && c.nodeType === 3) {
    if ((c as Text).data !== text) {
      if (text === '') e.textContent = '';
      else (c as Text).data = text;
    }
    return;
  }
  if (e.textContent !== text) e.textContent = text;
}

/** An element's text, read cheaply when it is one text node. */
export function textOf(e: Node): string {
  const c = e.firstChild;
  return c !== null && c === e.lastChild && c.nodeType === 3 ? (c as Text).data : e.textContent ?? '';
}

/**
 * A writer for one attribute that a view alone writes: the value is compared with the one it wrote last,
 * never read back from the element (reading a long path string back costs more than the write it saves).
 * Visibility, path data: one writer per attribute, shared by all the view's elements.
 */
export const ownAttr = (name: string): ((e: Element, value: string) => void) => remembered((e, v) => e.setAttribute(name, v));

/** The same for an element's inline transform (a handle or a label placed on every frame of a drag). */
export const ownTransform = (): ((e: HTMLElement, value: string) => void) => remembered<HTMLElement>((e, v) => { e.style.transform = v; });

/** `write`, called only when the value differs from the one last written to that element. */
function remembered<E extends Element>(write: (e: E, value: string) => void): (e: E, value: string) => void {
  const last = new WeakMap<E, string>();
  return (e, value) => {
    if (last.get(e) === value) return;
    last.set(e, value);
    write(e, value);
  };
}

/** Show or hide an element through an ownAttr('visibility') writer. */
export const visibility = (write: (e: Element, value: string) => void) =>
  (e: Element, v: boolean): void => write(e, v ? 'visible' : 'hidden');

/** Set an attribute only when it differs. */
export function setAttr(e: Element, name: string, value: string): void {
  if (e.getAttribute(name) !== value) e.setAttribute(name, value);
}

/**
 * One SVG length, written only when it changes: a length is stored in single precision, so the rounded value
 * is compared as a float (reading it back is far cheaper than a write, which invalidates the element's
 * style, shape and layout). B's marker and label while A is dragged, O's, the lens's frame: no work.
 */
function setLength(len: SVGLength, v: number): void {
  const x = num(v);
  if (len.value !== Math.fround(x)) len.value = x;
}
/**
 * Move a point or a segment drawn in SVG. Per frame these write the elements' lengths directly: no number
 * to text and back, and no attribute read to compare (each costs more than the write it would save). The
 * attributes still reflect the values, so a serialised figure is the same. Values are rounded to 0.01 px
 * like px(); a non-finite value draws at 0. Falls back to attributes where the SVG DOM is partial (jsdom).
 */
export function moveCircle(c: SVGCircleElement, x: number, y: number): void {
  if (c.cx) { setLength(c.cx.baseVal, x); setLength(c.cy.baseVal, y); } else { c.setAttribute('cx', px(x)); c.setAttribute('cy', px(y)); }
}
export function moveLine(l: SVGLineElement, x1: number, y1: number, x2: number, y2: number): void {
  if (l.x1) {
    setLength(l.x1.baseVal, x1); setLength(l.y1.baseVal, y1);
    setLength(l.x2.baseVal, x2); setLength(l.y2.baseVal, y2);
  } else {
    l.setAttribute('x1', px(x1)); l.setAttribute('y1', px(y1)); l.setAttribute('x2', px(x2)); l.setAttribute('y2', px(y2));
  }
}
/** Move an SVG rect's corner, as moveCircle does for circles. */
export function moveRect(r: SVGRectElement, x: number, y: number): void {
  if (r.x) { setLength(r.x.baseVal, x); setLength(r.y.baseVal, y); } else { r.setAttribute('x', px(x)); r.setAttribute('y', px(y)); }
}
/** Move an SVG text's anchor (its first x and y), as moveCircle does for circles. */
export function moveText(t: SVGTextElement, x: number, y: number): void {
  const xs = t.x?.baseVal;
  const ys = t.y?.baseVal;
  if (xs && ys && xs.numberOfItems === 1 && ys.numberOfItems === 1) { setLength(xs.getItem(0), x); setLength(ys.getItem(0), y); }
  else { t.setAttribute('x', px(x)); t.setAttribute('y', px(y)); }
}
/** Listen, and return the function that stops listening. */
export function on<E extends Event = Event>(
  target: EventTarget, type: string, handler: (e: E) => void, opts?: AddEventListenerOptions,
): () => void {
  target.addEventListener(type, handler as EventListener, opts);
  return () => target.removeEventListener(type, handler as EventListener, opts);
}

/** Screen (client) coordinates to the user coordinates of an SVG element, via getScreenCTM().inverse(). */
export function clientToSvg(svg: SVGSVGElement, clientX: number, clientY: number): [number, number] {
  const m = svg.getScreenCTM();
  if (!m) return [Number.NaN, Number.NaN];
  const p = new DOMPoint(clientX, clientY).matrixTransform(m.inverse());
  return [p.x, p.y];
}

/**
 * Pointer dragging with capture, for mouse, pen and touch alike: start(e) returns true to take the drag;
 * move gets every pointermove until pointerup or pointercancel.
 */
export function draggable(
  target: Element, start: (e: PointerEvent) => boolean, move: (e: PointerEvent) => void, end: () => void = () => {},
): () => void {
  let id: number | null = null;
  const offs = [
    on<PointerEvent>(target, 'pointerdown', (e) => {
      if (e.button !== 0 || !start(e)) return;
      id = e.pointerId;
      (target as Element).setPointerCapture?.(e.pointerId);
      e.preventDefault();
      move(e);
    }),
    on<PointerEvent>(target, 'pointermove', (e) => {
      if (e.pointerId === id) move(e);
    }),
    ...['pointerup', 'pointercancel', 'lostpointercapture'].map((type) =>
      on<PointerEvent>(target, type, (e) => {
        if (e.pointerId !== id) return;
        id = null;
        end();
      })),
  ];
  return () => offs.forEach((off) => off());
}

/** Save a blob as a file through a temporary link. */
export function download(name: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * Pieces of text with subscripts marked as in TeX: "Ω_max(τ)" → ["Ω", {sub: "max"}, "(τ)"]. A subscript is a
 * run of letters or digits, or anything in braces ("x_{i+1}").
 */
export function subscriptParts(text: string): Array<string | { sub: string }> {
  const out: Array<string | { sub: string }> = [];
  const re = /_(\{[^}]*\}|[A-Za-z0-9]+)/g;
  let last = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    if (m.index > last) out.push(text.slice(last, m.index));
    out.push({ sub: m[1]!.replace(/^\{|\}$/g, '') });
    last = m.index + m[0].length;
  }
  if (last < text.length) out.push(text.slice(last));
  return out;
}

const typeset = new WeakMap<Element, string>();

/**
 * Set text with real subscripts: "Ω_max(τ)" shows Ω with "max" set lower and smaller (HTML <sub>, or in
 * SVG a <tspan> shifted down and back, which every SVG reader draws). The text is inserted as text only.
 */
export function setTextWithSubscripts(e: Element, text: string): void {
  if (typeset.get(e) === text) return;
  typeset.set(e, text);
  const parts = subscriptParts(text);
  if (!(e instanceof SVGElement)) {
    e.replaceChildren(...parts.map((p) => (typeof p === 'string' ? document.createTextNode(p) : Object.assign(document.createElement('sub'), { textContent: p.sub }))));
    return;
  }
  let lowered = false;
  e.replaceChildren(...parts.map((p) => {
    const t = svgEl('tspan');
    if (typeof p === 'string') {
      if (lowered) t.setAttribute('dy', '-0.3em');
      lowered = false;
      t.textContent = p;
    } else {
      t.setAttribute('dy', '0.3em');
      t.setAttribute('font-size', '75%');
      t.textContent = p.sub;
      lowered = true;
    }
    return t;
  }));
}
