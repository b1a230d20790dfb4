/**
 * The paper's figure 1, live: the unit circle with A, B, the chord, the arc, Ω at O, and the construction
 * points E, F, M, K, K′, E′ (and the subdivision's P, the corrected point). The figure fills its box: one
 * SVG user unit is one CSS pixel, so labels keep their size whatever the figure's. Labels are placed by a
 * small deterministic placer on their measured boxes (never over another label or a marker), with leader
 * lines when they must move away; when the construction is too small to see, a lens shows M's
 * neighbourhood magnified by powers of ten. `step` reveals the construction in the paper's order.
 * A and B are dragged with pointer events (constrained by projectToCircle) or moved with the arrow keys.
 */
import { projectToCircle, type Point2 } from '../math';
import type { Changed, Model } from '../state/derive';
import type { ModelSource } from '../state/model';
import { revealed, type StagePart } from '../state/stage';
import type { Lang, State } from '../state/schema';
import type { Store } from '../state/store';
import { angleText, degs, omegaText, pow10, fmt, tr } from '../i18n';
import { clientToSvg, el, moveCircle, moveLine, moveRect, moveText, num, on, ownAttr, ownTransform, px, setAttr, setText, svgEl, textOf, visibility } from '../ui/dom';
import { dragPoints } from '../ui/drag';
import { leaderLine, markerBox, overlaps, placeLabels, type Box, type LabelRequest } from './placer';

/** The circle's radius is min(width, height) / (2·EXTENT): room for the ticks and the labels around it. */
const EXTENT = 1.1;
const RAD = Math.PI / 180;
/** Above this many pieces the nodes are not drawn one by one (they would merge into the arc). */
const MAX_NODE_MARKERS = 512;
/** Below this many pixels the construction is too small to read: the lens takes over. */
export const LENS_TRIGGER_PX = 12;

/**
 * The lens's side in a W×H figure: 0.42 of the shorter side, 150–300 px; in a small figure (an embed
 * from 320×240) the floor drops with the figure's area, so the lens covers at most a third of it
 * (down to 120 px, where F, M, K, E and the factor still read apart), and it always fits the figure.
 */
export function lensSide(W: number, H: number): number {
  const floor = Math.min(150, Math.max(120, Math.sqrt(W * H / 3)));
  return Math.round(Math.max(0, Math.min(Math.max(0.42 * Math.min(W, H), floor), 300, Math.min(W, H) - 8)));
}

type Name = 'O' | 'A' | 'B' | 'E' | "E'" | 'K' | "K'" | 'F' | 'M' | 'P' | 'corrected';
const LABEL_TEXT: Record<Name, string> = {
  O: 'O', A: 'A', B: 'B', E: 'E', "E'": 'E′', K: 'K', "K'": 'K′', F: 'F', M: 'M', P: 'P', corrected: '',
};
const PART: Record<Name, StagePart> = {
  O: 'base', A: 'base', B: 'base', E: 'E', "E'": 'K', K: 'K', "K'": 'K', F: 'F', M: 'M', P: 'nodes', corrected: 'K',
};
const MARKER_CLASS: Record<Name, string> = {
  O: 'pt pt-ink', A: 'pt pt-end', B: 'pt pt-end', E: 'pt pt-nlerp-hollow', "E'": 'pt pt-small', K: 'pt pt-slerp-hollow',
  "K'": 'pt pt-small', F: 'pt pt-nlerp', M: 'pt pt-slerp', P: 'pt-piecewise', corrected: 'pt-corrected',
};
const LABEL_CLASS: Record<Name, string> = {
  O: 'label', A: 'label', B: 'label', E: 'label label-nlerp', "E'": 'label label-small', K: 'label label-slerp',
  "K'": 'label label-small', F: 'label label-nlerp', M: 'label label-slerp', P: 'label label-piecewise', corrected: 'label label-corrected',
};
const RADIUS: Record<Name, number> = { O: 5, A: 9, B: 9, E: 6, "E'": 4, K: 6, "K'": 4, F: 6, M: 6, P: 6, corrected: 8 };
/** Placement order: the most important labels take the nearest spots. */
const ORDER: Name[] = ['A', 'B', 'M', 'F', 'O', 'E', 'K', 'P', 'corrected', "K'", "E'"];

interface Measured { w: number; h: number; dx: number; dy: number }

export function mountCircle(host: HTMLElement, store: Store, model: ModelSource): () => void {
  const wrap = el('div', { class: 'figure circle-figure' });
  const notice = el('div', { class: 'figure-notice', role: 'status', hidden: '' });
  const box = el('div', { class: 'circle-box' });
  const svg = svgEl('svg', { class: 'circle-svg', role: 'group', 'aria-labelledby': 'circle-title' });
  const title = svgEl('title', { id: 'circle-title' });
  svg.append(title);
  const g = (cls: string) => svg.appendChild(svgEl('g', { class: cls }));
  const gBase = g('base');
  const gTicks = g('ticks');
  const gCons = g('construction');
  const gNodes = g('nodes');
  const gPoints = g('points');
  const gLeaders = g('leaders');
  const gLabels = g('labels');
  const gLens = g('lens');
  box.append(svg);
  wrap.append(notice, box);
  host.append(wrap);

  const axisX = gBase.appendChild(svgEl('line', { class: 'axis-line' }));
  const axisY = gBase.appendChild(svgEl('line', { class: 'axis-line' }));
  const unitCircle = gBase.appendChild(svgEl('circle', { class: 'unit-circle' }));
  const arc = gCons.appendChild(svgEl('path', { class: 'arc slerp-stroke' }));
  const chord = gCons.appendChild(svgEl('line', { class: 'chord', 'data-part': 'chord' }));
  const omegaArc = gCons.appendChild(svgEl('path', { class: 'omega-arc' }));
  const rayF = gCons.appendChild(svgEl('line', { class: 'ray nlerp-stroke' }));
  const rayM = gCons.appendChild(svgEl('line', { class: 'ray slerp-stroke' }));
  const dropK = gCons.appendChild(svgEl('line', { class: 'drop' }));
  const dropE = gCons.appendChild(svgEl('line', { class: 'drop' }));
  const rayA = gCons.appendChild(svgEl('line', { class: 'radius' }));
  const rayB = gCons.appendChild(svgEl('line', { class: 'radius' }));
  const pieceLine = gCons.appendChild(svgEl('polyline', { class: 'piece-chords piecewise-stroke' }));
  // All ticks of one method are one path: two attribute writes per change instead of 84.
  const slerpTicks = gTicks.appendChild(svgEl('path', { class: 'tick slerp-stroke', 'data-ticks': 'slerp' }));
  const nlerpTicks = gTicks.appendChild(svgEl('path', { class: 'tick nlerp-stroke', 'data-ticks': 'nlerp' }));

  const names = Object.keys(LABEL_TEXT) as Name[];
  const markers = {} as Record<Name, SVGCircleElement>;
  const labels = {} as Record<Name, SVGTextElement>;
  const leaders = {} as Record<Name, SVGLineElement>;
  for (const n of names) {
    markers[n] = gPoints.appendChild(svgEl('circle', { r: String(RADIUS[n] - (n === 'corrected' ? 2 : 0)), class: MARKER_CLASS[n], 'data-point': n }));
    labels[n] = gLabels.appendChild(svgEl('text', { class: LABEL_CLASS[n], 'data-label': LABEL_TEXT[n] || n }));
    leaders[n] = gLeaders.appendChild(svgEl('line', { class: 'leader', visibility: 'hidden' }));
    setText(labels[n], LABEL_TEXT[n]);
  }
  // the corrected point sits on M: drawn under it as a ring
  gPoints.prepend(markers.corrected);
  const omegaLabel = gLabels.appendChild(svgEl('text', { class: 'label omega-label', 'data-omega-label': '' }));
  const omegaMark = gLabels.appendChild(svgEl('text', { class: 'label omega-mark', 'text-anchor': 'middle' }));
  setText(omegaMark, 'Ω');

  // The lens: a framed inset drawing M's neighbourhood from the exact local offsets (src/math/lens.ts).
  const clipId = `lens-clip-${Math.random().toString(36).slice(2, 8)}`;
  const lensClip = gLens.appendChild(svgEl('clipPath', { id: clipId }));
  const lensClipRect = lensClip.appendChild(svgEl('rect', { rx: '10' }));
  const lensSource = gLens.appendChild(svgEl('circle', { class: 'lens-source', r: '14' }));
  const lensLink = gLens.appendChild(svgEl('line', { class: 'lens-link' }));
  const lensFrame = gLens.appendChild(svgEl('rect', { class: 'lens-frame', rx: '10', 'data-lens': '' }));
  const lensInner = gLens.appendChild(svgEl('g', { 'clip-path': `url(#${clipId})` }));
  const lensArc = lensInner.appendChild(svgEl('path', { class: 'arc slerp-stroke lens-arc' }));
  const lensChord = lensInner.appendChild(svgEl('line', { class: 'chord' }));
  const lensRayF = lensInner.appendChild(svgEl('line', { class: 'ray nlerp-stroke' }));
  const lensRayM = lensInner.appendChild(svgEl('line', { class: 'ray slerp-stroke' }));
  const lensNames = ['M', 'F', 'E', 'K', 'P'] as const;
  type LensName = (typeof lensNames)[number];
  const lensPts = {} as Record<LensName, SVGCircleElement>;
  const lensLabels = {} as Record<LensName, SVGTextElement>;
  for (const n of lensNames) {
    lensPts[n] = lensInner.appendChild(svgEl('circle', { r: String(RADIUS[n]), class: MARKER_CLASS[n], 'data-lens-point': n }));
    lensLabels[n] = lensInner.appendChild(svgEl('text', { class: LABEL_CLASS[n], 'data-lens-label': n }));
    setText(lensLabels[n], n);
  }
  const lensZoom = gLens.appendChild(svgEl('text', { class: 'lens-zoom', 'data-lens-zoom': '' }));
  // which way the lens's x axis runs: towards B (the lens is drawn upright, M at the top, O below)
  const lensEnds = ['← A', 'B →'].map((text) => {
    const t = gLens.appendChild(svgEl('text', { class: 'lens-end' }));
    setText(t, text);
    return t;
  });

  // Large invisible hit targets for A and B (48 px), focusable and keyboard-operable, on top of everything:
  // the element at A's centre is A's handle, whatever else is drawn there. They are HTML elements, since
  // only they take `touch-action: none` (Chromium ignores it on SVG shapes): a swipe that starts anywhere
  // else on the figure scrolls the page.
  const handleLayer = el('div', { class: 'handle-layer' });
  box.append(handleLayer);
  const handles = (['A', 'B'] as const).map((n) => handleLayer.appendChild(el('div', {
    class: 'handle', tabindex: '0', role: 'slider', 'aria-valuemin': '0', 'aria-valuemax': '360', 'data-handle': n,
  })));

  // Geometry: the figure fills its box; x, y map circle units to SVG user units (CSS pixels).
  let W = 0;
  let H = 0;
  let cx = 0;
  let cy = 0;
  let r = 1;
  const X = (p: Point2 | readonly number[]) => cx + r * p[0]!;
  const Y = (p: Point2 | readonly number[]) => cy - r * p[1]!;

  const key = (n: 'A' | 'B'): 'a' | 'b' => (n === 'A' ? 'a' : 'b');
  let dragging: 'A' | 'B' | null = null;
  const place = ownTransform(); // each handle's transform, written when it moves
  const said = ['', '']; // what each handle's value text last said
  /** Handle i's value for assistive technology, written when it changed. */
  const speak = (i: number, s: Readonly<State>) => {
    const deg = i === 0 ? s.a : s.b;
    const k = `${s.lang}|${deg}`;
    if (said[i] === k) return; // B's value while A is dragged: nothing to rewrite
    said[i] = k;
    const h = handles[i]!;
    setAttr(h, 'aria-valuenow', fmt('en', deg, 1));
    setAttr(h, 'aria-valuetext', tr(s.lang, 'circle.handleValue', { name: i === 0 ? 'A' : 'B', angle: degs(s.lang, deg) }));
  };
  const offs: Array<() => void> = [];
  handles.forEach((h, i) => {
    const n = i === 0 ? 'A' : 'B';
    offs.push(
      dragPoints(h, {
        pick: () => key(n),
        locate: (e) => {
          const [sx, sy] = clientToSvg(svg, e.clientX, e.clientY);
          return Number.isFinite(sx) ? [(sx - cx) / r, (cy - sy) / r] as Point2 : null;
        },
        // onto the circle; 0.1° steps: below a pixel on any screen, and they keep readouts and links clean
        constrain: (p, k) => Math.round((projectToCircle(p[0], p[1], store.get()[k] * RAD) / RAD) * 10) / 10,
        commit: (k, v) => store.set({ [k]: v } as Partial<State>),
        // while the pointer drags a handle its value is announced once, when it is let go (a slider's value
        // rewritten 60 times a second is noise to a screen reader, and work in every frame of the drag)
        onStart: () => { dragging = n; },
        onEnd: () => { dragging = null; speak(i, store.get()); },
      }),
      on<KeyboardEvent>(h, 'keydown', (e) => {
        const step = e.shiftKey || e.key === 'PageUp' || e.key === 'PageDown' ? 10 : 1;
        const dir = { ArrowRight: 1, ArrowUp: 1, PageUp: 1, ArrowLeft: -1, ArrowDown: -1, PageDown: -1 }[e.key];
        if (!dir) return;
        e.preventDefault();
        e.stopPropagation();
        const s = store.get();
        store.set({ [key(n)]: Math.round(s[key(n)] + dir * step) } as Partial<State>);
      }),
    );
  });

  // Label boxes are measured from the rendered text once per text shape, class and font size: getBBox
  // forces a layout, which costs more than the whole figure's update. The figure's digits are tabular
  // (styles.css), so "Ω = 37.4°" and "Ω = 120.0°" share one measurement while A is dragged, and the
  // lens's factors ×10⁴ … ×10²⁴ share one per number of exponent digits (superscript digits are one width).
  const shapes = new Map<string, Measured>();
  const classOf = new WeakMap<SVGTextElement, string>();
  let fontKey = '';
  const lastText = new WeakMap<SVGTextElement, [string, string, Measured]>(); // font, text, box
  const measure = (t: SVGTextElement): Measured => {
    const text = textOf(t);
    const seen = lastText.get(t);
    if (seen && seen[0] === fontKey && seen[1] === text) return seen[2];
    const got = measureShape(t, text);
    lastText.set(t, [fontKey, text, got]);
    return got;
  };
  const measureShape = (t: SVGTextElement, text: string): Measured => {
    let cls = classOf.get(t);
    if (cls === undefined) { cls = t.getAttribute('class') ?? ''; classOf.set(t, cls); }
    const k = `${fontKey}|${cls}|${text.replace(/\d/g, '0').replace(/[⁰¹²³⁴⁵⁶⁷⁸⁹]/g, '⁰')}`;
    const m = shapes.get(k);
    if (m) return m;
    // read only (the box relative to the text's anchor): measuring every label in a row costs one layout
    const xs = t.x.baseVal;
    const ys = t.y.baseVal;
    const x0 = xs.numberOfItems ? xs.getItem(0).value : 0;
    const y0 = ys.numberOfItems ? ys.getItem(0).value : 0;
    const b = t.getBBox();
    const out = { w: b.width, h: b.height, dx: b.x - x0, dy: b.y - y0 };
    shapes.set(k, out);
    return out;
  };
  const putText = (t: SVGTextElement, b: Box) => {
    const m = measure(t);
    moveText(t, b.x - m.dx, b.y - m.dy);
  };

  // visibility is written by show() alone: remember it here rather than read the attribute back each frame
  const show = visibility(ownAttr('visibility'));
  // path data is written by setPath() alone: compared with what was written, not read back (a long string)
  const setPath = ownAttr('d');
  const line = (l: SVGLineElement, p: readonly number[], q: readonly number[]) => {
    moveLine(l, X(p), Y(p), X(q), Y(q));
  };
  const arcPath = (from: number, sweep: number, radius: number): string => {
    const p0: Point2 = [radius * Math.cos(from), radius * Math.sin(from)];
    const p1: Point2 = [radius * Math.cos(from + sweep), radius * Math.sin(from + sweep)];
    const rr = px(radius * r);
    // SVG's y axis points down, so a counter-clockwise sweep in maths is sweep-flag 0.
    return `M${px(X(p0))},${px(Y(p0))}A${rr},${rr} 0 ${Math.abs(sweep) > Math.PI ? 1 : 0} ${sweep > 0 ? 0 : 1} ${px(X(p1))},${px(Y(p1))}`;
  };
  function render(d: Model, changed: Changed | null): void {
    if (W < 2 || H < 2) return;
    const s = d.state;
    const c = d.circle;
    const lang = s.lang;
    const step = s.step;
    if (changed?.has('lang')) warmUp(lang);
    if (!changed || changed.has('lang')) {
      setText(title, tr(lang, 'circle.title'));
      setAttr(handles[0]!, 'aria-label', tr(lang, 'circle.pointA'));
      setAttr(handles[1]!, 'aria-label', tr(lang, 'circle.pointB'));
      setText(labels.corrected, tr(lang, 'legend.correctedShort'));
      }
    // every label's box in one layout, before this render writes anything (a no-op once they are known)
    for (const n of names) measure(labels[n]);
    measure(omegaLabel);
    const ok = c.status === 'ok';
    const O: Point2 = [0, 0];
    const pos: Record<Name, readonly number[]> = {
      O, A: c.A, B: c.B, E: c.E, "E'": c.E1, K: c.K, "K'": c.K1, F: c.F, M: c.M,
      P: d.piecewise?.point ?? c.M, corrected: c.corrected,
    };
    const nodes = ok && revealed('nodes', step) && s.subdivision && d.plan.plan && d.plan.plan.pieces > 1 && d.plan.plan.pieces <= MAX_NODE_MARKERS ? d.nodes : [];
    const visible: Record<Name, boolean> = {
      O: true, A: true, B: true,
      // E is on the chord even for opposite points (on the diameter through O)
      E: c.status !== 'coincident' && revealed('E', step),
      F: ok && revealed('F', step), M: ok && revealed('M', step),
      K: ok && revealed('K', step), "K'": ok && revealed('K', step), "E'": ok && revealed('K', step),
      P: nodes.length > 0 && d.piecewise !== null,
      corrected: ok && s.corrected && revealed('K', step),
    };
    for (const n of names) {
      const m = markers[n];
      moveCircle(m, X(pos[n]), Y(pos[n]));
      show(m, visible[n]);
      show(labels[n], visible[n]);
    }
    handles.forEach((h, i) => {
      const p = i === 0 ? c.A : c.B;
      place(h, `translate(${px(X(p))}px, ${px(Y(p))}px)`);
      if (dragging !== (i === 0 ? 'A' : 'B')) speak(i, s);
    });
    line(rayA, O, c.A);
    line(rayB, O, c.B);
    line(chord, c.A, c.B);
    show(chord, revealed('chord', step));
    const alpha = s.a * RAD;
    const sweep = c.orientation * c.omega;
    setPath(arc, ok ? arcPath(alpha, sweep, 1) : '');
    setPath(omegaArc, ok ? arcPath(alpha, sweep, 0.2) : '');
    const mid = alpha + sweep / 2;
    const lr = c.omega < 40 * RAD ? 0.34 : 0.27;
    const omx = X([lr * Math.cos(mid), 0]);
    const omy = Y([0, lr * Math.sin(mid)]) + 7;
    moveText(omegaMark, omx, omy);
    setText(omegaLabel, `Ω = ${omegaText(lang, c.omega / RAD, 1)}`);
    show(omegaArc, ok);
    show(omegaMark, ok);
    show(rayF, visible.F);
    show(rayM, visible.M);
    show(dropK, visible.K);
    show(dropE, visible.K);
    line(rayF, O, c.F);
    line(rayM, O, c.M);
    line(dropK, c.K, c.K1);
    line(dropE, c.E, c.E1);

    // Equal-t ticks: slerp's are evenly spaced outside the circle, nlerp's bunch up inside it.
    if (!changed || changed.has('circleArc')) {
      const tick = (p: ReadonlyArray<number>, r0: number, r1: number) =>
        `M${px(cx + r * p[0]! * r0)},${px(cy - r * p[1]! * r0)}L${px(cx + r * p[0]! * r1)},${px(cy - r * p[1]! * r1)}`;
      setPath(slerpTicks, d.circleArc.slerpTicks.map((p) => tick(p, 1, 1.07)).join(''));
      setPath(nlerpTicks, d.circleArc.nlerpTicks.map((p) => tick(p, 0.93, 1)).join(''));
    }
    show(gTicks, ok && revealed('ticks', step));

    // Subdivision nodes and their chords.
    while (gNodes.childElementCount > nodes.length) gNodes.lastElementChild!.remove();
    while (gNodes.childElementCount < nodes.length) {
      gNodes.append(svgEl('rect', { width: '9', height: '9', class: 'node piecewise-fill', 'data-node': '' }));
    }
    nodes.forEach((p, i) => {
      const n = gNodes.children[i] as SVGRectElement;
      const nx = X(p);
      const ny = Y(p);
      moveRect(n, nx - 4.5, ny - 4.5);
      // a diamond: the square turned 45° about its centre (through the SVG DOM where there is one)
      const tl = n.transform?.baseVal;
      if (tl && tl.numberOfItems === 1) tl.getItem(0).setRotate(45, num(nx), num(ny));
      else setAttr(n, 'transform', `rotate(45 ${px(nx)} ${px(ny)})`);
    });
    setAttr(pieceLine, 'points', nodes.map((p) => `${px(X(p))},${px(Y(p))}`).join(' '));

    // The lens, when the construction is too small to read (it is placed before the labels: they avoid it).
    const lensBox = drawLens(d, visible, pos);

    // Labels, placed on their measured boxes.
    const markerBoxes: Box[] = [];
    for (const n of names) if (visible[n]) markerBoxes.push(markerBox(X(pos[n]), Y(pos[n]), RADIUS[n] + 1));
    if (nodes.length <= 64) for (const p of nodes) markerBoxes.push(markerBox(X(p), Y(p), 7));
    const obstacles: Box[] = [];
    const om = measure(omegaLabel);
    putText(omegaLabel, { x: 10, y: 8, w: om.w, h: om.h });
    obstacles.push({ x: 10, y: 8, w: om.w, h: om.h });
    if (ok) {
      const mm = measure(omegaMark);
      obstacles.push({ x: omx + mm.dx, y: omy + mm.dy, w: mm.w, h: mm.h });
    }
    if (lensBox) obstacles.push(lensBox);
    const cm: Point2 = [(c.A[0] + c.B[0]) / 2, (c.A[1] + c.B[1]) / 2];
    const cn = Math.hypot(cm[0], cm[1]);
    const bis: Point2 = cn > 1e-9 ? [cm[0] / cn, cm[1] / cn] : [-c.A[1], c.A[0]];
    // Preferred directions in screen coordinates (y down): outward for points on the circle, F and M
    // turned apart along the arc, E beyond the chord, K towards O, the feet away from the construction.
    const along = c.orientation; // +1: the arc runs counter-clockwise from A to B
    const turn = (p: readonly number[], k: number): [number, number] => {
      const n0 = Math.hypot(p[0]!, p[1]!) || 1;
      const ux = p[0]! / n0;
      const uy = p[1]! / n0;
      return [ux - k * along * uy, -(uy + k * along * ux)];
    };
    const below = c.K[1] >= 0 ? 1 : -1;
    const prefer: Record<Name, [number, number]> = {
      A: turn(c.A, 0), B: turn(c.B, 0), M: turn(c.M, 0.6), F: turn(c.F, -0.6), P: turn(pos.P, -0.3).map((v) => -v) as [number, number],
      O: [-bis[0], bis[1]], E: [bis[0], -bis[1]], K: [-bis[0], bis[1]], corrected: turn(c.M, 1.4),
      "K'": [0, below], "E'": [0, below],
    };
    const reqs: LabelRequest[] = [];
    for (const n of ORDER) {
      if (!visible[n]) continue;
      const m = measure(labels[n]);
      reqs.push({ id: n, x: X(pos[n]), y: Y(pos[n]), r: RADIUS[n] + 1, w: m.w, h: m.h, dx: prefer[n][0], dy: prefer[n][1] });
    }
    const placed = placeLabels(reqs, markerBoxes, obstacles, { x: 2, y: 2, w: W - 4, h: H - 4 }, { step: Math.max(8, r * 0.045) });
    const done = new Set<Name>();
    for (const p of placed) {
      const n = p.id as Name;
      done.add(n);
      putText(labels[n], p.box);
      const ll = p.leader ? leaderLine(X(pos[n]), Y(pos[n]), RADIUS[n], p.box) : null;
      show(leaders[n], ll !== null);
      if (ll) {
        moveLine(leaders[n], ll[0], ll[1], ll[2], ll[3]);
      }
    }
    for (const n of names) if (!done.has(n)) show(leaders[n], false);

    if (notice.hidden !== ok) notice.hidden = ok;
    setText(notice, ok ? '' : tr(lang, c.status === 'antipodal' ? 'notice.antipodal' : 'notice.coincident'));
    setAttr(wrap, 'data-status', c.status);
    setAttr(wrap, 'data-step', String(step));
  }

  /**
   * Candidate spots for the lens: the figure's corners and eight spots inside the circle. A spot that
   * covers a marker, M's own neighbourhood or the Ω readout is refused; among the rest, the one that
   * covers the fewest samples of the chord, the arc and the rays wins, the nearest to M breaking ties.
   */
  function lensSpot(d: Model, side: number, visible: Record<Name, boolean>, pos: Record<Name, readonly number[]>, mx: number, my: number): { lx: number; ly: number } {
    const c = d.circle;
    const hard: Box[] = [markerBox(mx, my, 30), { x: 0, y: 0, w: 200, h: 44 }];
    for (const n of names) if (visible[n]) hard.push(markerBox(X(pos[n]), Y(pos[n]), 16));
    // the drawing the lens should not hide: 17 samples each along the chord, the ray OM and the arc
    // (scalars in one reused array: this runs every frame while the lens is shown)
    const SAMPLES = 17;
    let k = 0;
    for (let i = 0; i < SAMPLES; i++) {
      const u = i / (SAMPLES - 1);
      soft[k++] = X(c.A) + u * (X(c.B) - X(c.A)); soft[k++] = Y(c.A) + u * (Y(c.B) - Y(c.A));
      soft[k++] = cx + u * (mx - cx); soft[k++] = cy + u * (my - cy);
      const a = d.state.a * RAD + c.orientation * c.omega * u;
      soft[k++] = cx + r * Math.cos(a); soft[k++] = cy - r * Math.sin(a);
    }
    let bestX = 0;
    let bestY = 0;
    let bestCost = Infinity;
    const consider = (x0: number, y0: number) => {
      const x = Math.min(Math.max(x0, 4), W - side - 4);
      const y = Math.min(Math.max(y0, 4), H - side - 4);
      let cost = 0;
      for (const h of hard) if (x < h.x + h.w + 4 && h.x < x + side + 4 && y < h.y + h.h + 4 && h.y < y + side + 4) cost += 1000;
      for (let i = 0; i < k; i += 2) if (soft[i]! > x && soft[i]! < x + side && soft[i + 1]! > y && soft[i + 1]! < y + side) cost += 1;
      cost += Math.hypot(x + side / 2 - mx, y + side / 2 - my) / (4 * side);
      if (cost < bestCost) { bestCost = cost; bestX = x; bestY = y; }
    };
    // the figure's corners, then eight spots halfway out from O
    consider(4, 48); consider(W - side - 4, 4); consider(4, H - side - 4); consider(W - side - 4, H - side - 4);
    for (let q = 0; q < 8; q++) {
      const a = (q * Math.PI) / 4;
      consider(cx + Math.cos(a) * r * 0.5 - side / 2, cy - Math.sin(a) * r * 0.5 - side / 2);
    }
    return { lx: bestX, ly: bestY };
  }
  const soft = new Float64Array(17 * 6);

  /**
   * Measure, once per font size and language, the shapes a drag runs into: the Ω readout with one, two and
   * three digits before the decimal mark, the lens's factors (×10 … ×10²⁴, alone and as ↔/↕ pairs), its
   * ends and its labels. Measuring later, in the middle of a drag, would force a layout of the whole page
   * in that frame (the views off screen write in idle time); here the page is laid out anyway.
   */
  function warmUp(lang: Lang): void {
    const keep = (t: SVGTextElement, texts: string[]) => {
      const was = t.textContent ?? '';
      for (const x of texts) { t.textContent = x; measure(t); }
      t.textContent = was;
    };
    keep(omegaLabel, [5, 50, 120].map((v) => `Ω = ${omegaText(lang, v, 1)}`));
    const zooms = [10, 100, 1000, 1e4, 1e10].map(factor);
    keep(lensZoom, [...zooms, ...zooms.flatMap((a) => zooms.map((b) => `↔ ${a}  ↕ ${b}`))]);
    for (const t of [...lensEnds, ...lensNames.map((n) => lensLabels[n]), ...names.map((n) => labels[n])]) measure(t);
  }

  /** Factor text: ×10, ×100, ×1000, then powers of ten. */
  const factor = (z: number) => (z <= 1000 ? `×${z}` : `×${pow10(Math.log10(z))}`);

  /**
   * The lens. Shown when a construction point lies within LENS_TRIGGER_PX of M on screen without being
   * on it, or the largest F–M (or P–M) gap over t is below that: then the points near M are drawn in M's
   * own frame (x along the arc, y along the radius), each axis magnified by a power of ten chosen so they
   * spread over the lens. The offsets come exact from localConstruction, far below double spacing near 1.
   */
  function drawLens(d: Model, visible: Record<Name, boolean>, pos: Record<Name, readonly number[]>): Box | null {
    const c = d.circle;
    const s = d.state;
    const lens = visible.F ? d.circleLens : null;
    const loc = lens?.local ?? null;
    // The decision depends on Ω, τ and how close t is to an end, never on t passing ½ or a piece's middle
    // (where F or P meets M for any Ω): the lens does not flicker while t plays.
    let want = false;
    const near: Array<[LensName, readonly number[]]> = [];
    if (loc) {
      const cand: Array<[LensName, readonly number[], boolean]> = [
        ['F', loc.F, visible.F], ['E', loc.E, visible.E], ['K', loc.K, visible.K], ['P', loc.P ?? [0, 0], visible.P && loc.P !== null],
      ];
      let span = 0; // the cluster E, F, M, K: all within a few pixels near t = 0 and t = 1
      for (const [n, p, v] of cand) if (v && n !== 'P') span = Math.max(span, Math.hypot(p[0]!, p[1]!) * r);
      const smallAngle = lens!.gapF * r < LENS_TRIGGER_PX;
      const fine = visible.P && lens!.gapP * r < 3;
      want = smallAngle || fine || (span > 0 && span < LENS_TRIGGER_PX);
      // the points the lens is for: those too close to M to be seen apart in the figure (and not on it)
      for (const [n, p, v] of cand) {
        const dpx = Math.hypot(p[0]!, p[1]!) * r;
        if (v && dpx > 0 && dpx < LENS_TRIGGER_PX) near.push([n, p]);
      }
      want = want && near.length > 0;
    }
    show(gLens, want);
    if (!want || !loc) { setAttr(lensFrame, 'data-zoom', ''); return null; }
    const side = lensSide(W, H);
    // the near points spread over (inner/10, inner]: at least 101 px inside, so even a small lens shows them
    // more than 10 px apart
    const inner = Math.max(side * 0.7, Math.min(101, side - 30));
    // each axis by the power of ten that spreads the near points over the lens; across the arc only the
    // chord's points count (points on the arc are off it by their offset squared), else the lens is isotropic
    const ext = (i: 0 | 1, only?: ReadonlySet<LensName>) => {
      let lo = 0;
      let hi = 0;
      for (const [n, p] of near) if (!only || only.has(n)) { lo = Math.min(lo, p[i]!); hi = Math.max(hi, p[i]!); }
      return hi - lo;
    };
    const zoomFor = (e: number) => (e > 0 ? 10 ** Math.max(1, Math.floor(Math.log10(inner / (e * r)))) : 0);
    let zx = zoomFor(ext(0));
    let zy = zoomFor(ext(1, new Set<LensName>(['E', 'K'])));
    if (!zx) zx = zy;
    if (!zy) zy = zx;
    // Where the lens goes: the spot nearest M that covers no marker and as little of the drawing as can be.
    const mx = X(c.M);
    const my = Y(c.M);
    const { lx, ly } = lensSpot(d, side, visible, pos, mx, my);
    const frame: Box = { x: lx, y: ly, w: side, h: side };
    for (const e of [lensFrame, lensClipRect]) {
      setAttr(e, 'x', px(lx)); setAttr(e, 'y', px(ly));
      setAttr(e, 'width', px(side)); setAttr(e, 'height', px(side));
    }
    setAttr(lensFrame, 'data-zoom', String(Math.min(zx, zy)));
    setAttr(lensFrame, 'data-zoom-along', String(zx));
    setAttr(lensFrame, 'data-zoom-across', String(zy));
    moveCircle(lensSource, mx, my);
    const ll = leaderLine(mx, my, 14, frame);
    if (ll) moveLine(lensLink, ll[0], ll[1], ll[2], ll[3]);
    // the local frame on the lens: centre the near points, x to the right towards B, y up (outward)
    let x0 = 0; let x1 = 0; let y0 = 0; let y1 = 0;
    for (const [, p] of near) { x0 = Math.min(x0, p[0]!); x1 = Math.max(x1, p[0]!); y0 = Math.min(y0, p[1]!); y1 = Math.max(y1, p[1]!); }
    const kx = zx * r;
    const ky = zy * r;
    const ocx = lx + side / 2 - ((x0 + x1) / 2) * kx;
    const ocy = ly + side / 2 + ((y0 + y1) / 2) * ky + side * 0.04;
    const LX = (x: number) => ocx + x * kx;
    const LY = (y: number) => ocy - y * ky;
    // the arc through M: points (sin θ, −2 sin²(θ/2)) for θ across the lens
    const span = side / kx;
    let dArc = '';
    for (let i = 0; i <= 24; i++) {
      const th = (x0 + x1) / 2 + span * (i / 24 - 0.5);
      const sh = Math.sin(th / 2);
      dArc += `${i ? 'L' : 'M'}${px(LX(Math.sin(th)))},${px(LY(-2 * sh * sh))}`;
    }
    setPath(lensArc, dArc);
    const xa = (x0 + x1) / 2 - span;
    const xb = (x0 + x1) / 2 + span;
    show(lensChord, visible.E);
    moveLine(lensChord, LX(xa), LY(loc.chordY0 + xa * loc.chordSlope), LX(xb), LY(loc.chordY0 + xb * loc.chordSlope));
    // rays from O (at (0, −1), far below): OM is x = 0; OF is x = (1 + y)·tan φ_F
    const ya = 2 * side / ky;
    const tanF = Math.tan(loc.phiF);
    moveLine(lensRayM, LX(0), LY(-ya), LX(0), LY(ya));
    moveLine(lensRayF, LX((1 - ya) * tanF), LY(-ya), LX((1 + ya) * tanF), LY(ya));
    const lensPos: Record<LensName, readonly number[]> = { M: [0, 0], F: loc.F, E: loc.E, K: loc.K, P: loc.P ?? [0, 0] };
    const lensVis: Record<LensName, boolean> = { M: visible.M, F: visible.F, E: visible.E, K: visible.K, P: visible.P && loc.P !== null };
    const lm: Box[] = [];
    for (const n of lensNames) {
      const e = lensPts[n];
      const sx = LX(lensPos[n][0]!);
      const sy = LY(lensPos[n][1]!);
      moveCircle(e, sx, sy);
      const inLens = sx > lx && sx < lx + side && sy > ly && sy < ly + side;
      show(e, lensVis[n]);
      show(lensLabels[n], lensVis[n] && inLens);
      if (lensVis[n]) lm.push(markerBox(sx, sy, RADIUS[n] + 1));
    }
    // factor and orientation texts along the lens's top and bottom edges
    setText(lensZoom, zx === zy ? factor(zx) : `↔ ${factor(zx)}  ↕ ${factor(zy)}`);
    setAttr(lensZoom, 'aria-label', zx === zy ? factor(zx) : tr(s.lang, 'lens.zoom2', { along: factor(zx), across: factor(zy) }));
    // in a small lens a long factor text ("↔ ×1000  ↕ ×100") is narrowed to the lens's width, never cut
    if (lensZoom.hasAttribute('textLength')) { lensZoom.removeAttribute('textLength'); lensZoom.removeAttribute('lengthAdjust'); }
    const zm = measure(lensZoom);
    const zw = Math.min(zm.w, side - 16);
    if (zw < zm.w) { lensZoom.setAttribute('textLength', px(zw)); lensZoom.setAttribute('lengthAdjust', 'spacingAndGlyphs'); }
    putText(lensZoom, { x: lx + 8, y: ly + 6, w: zw, h: zm.h });
    const ends = lensEnds.map((t) => measure(t));
    putText(lensEnds[0]!, { x: lx + 8, y: ly + side - 6 - ends[0]!.h, w: ends[0]!.w, h: ends[0]!.h });
    putText(lensEnds[1]!, { x: lx + side - 8 - ends[1]!.w, y: ly + side - 6 - ends[1]!.h, w: ends[1]!.w, h: ends[1]!.h });
    const lensObst: Box[] = [
      { x: lx + 8, y: ly + 6, w: zw, h: zm.h },
      { x: lx + 8, y: ly + side - 6 - ends[0]!.h, w: ends[0]!.w, h: ends[0]!.h },
      { x: lx + side - 8 - ends[1]!.w, y: ly + side - 6 - ends[1]!.h, w: ends[1]!.w, h: ends[1]!.h },
    ];
    const reqs: LabelRequest[] = [];
    const lensPrefer: Record<LensName, [number, number]> = { M: [0.4, -1], F: [-0.4, -1], E: [-0.6, 1], K: [0.6, 1], P: [0, -1] };
    for (const n of ['M', 'F', 'E', 'K', 'P'] as const) {
      if (!lensVis[n]) continue;
      const m = measure(lensLabels[n]);
      reqs.push({ id: n, x: LX(lensPos[n][0]!), y: LY(lensPos[n][1]!), r: RADIUS[n] + 1, w: m.w, h: m.h, dx: lensPrefer[n][0], dy: lensPrefer[n][1] });
    }
    for (const p of placeLabels(reqs, lm, lensObst, { x: lx + 2, y: ly + 2, w: side - 4, h: side - 4 }, { step: 8, rings: 8 })) {
      putText(lensLabels[p.id as LensName], p.box);
    }
    return { x: lx - 4, y: ly - 4, w: side + 8, h: side + 8 };
  }

  const resize = () => {
    const w = box.clientWidth;
    const h = box.clientHeight;
    if (w === W && h === H) return;
    W = w;
    H = h;
    setAttr(svg, 'viewBox', `0 0 ${W} ${H}`);
    r = Math.max(1, Math.min(W, H) / (2 * EXTENT));
    cx = W / 2;
    cy = H / 2;
    setAttr(axisX, 'x1', px(cx - r * EXTENT)); setAttr(axisX, 'x2', px(cx + r * EXTENT));
    setAttr(axisX, 'y1', px(cy)); setAttr(axisX, 'y2', px(cy));
    setAttr(axisY, 'x1', px(cx)); setAttr(axisY, 'x2', px(cx));
    setAttr(axisY, 'y1', px(cy - r * EXTENT)); setAttr(axisY, 'y2', px(cy + r * EXTENT));
    setAttr(unitCircle, 'cx', px(cx)); setAttr(unitCircle, 'cy', px(cy)); setAttr(unitCircle, 'r', px(r));
    // Labels grow with the figure (a tenth of the radius, 17–34 px), and a little more on a projector.
    const fs = Math.round(Math.min(34, Math.max(17, r * 0.1)) * (store.get().presenting ? 1.15 : 1));
    svg.style.setProperty('--label-fs', `${fs}px`);
    fontKey = `${fs}`;
    warmUp(store.get().lang);
    render(model.get(), null);
  };
  const ro = new ResizeObserver(resize);
  ro.observe(box);
  resize();
  offs.push(model.subscribe((d, changed) => {
    if (changed.has('presenting')) { W = 0; resize(); return; }
    render(d, changed);
  }));
  return () => {
    ro.disconnect();
    offs.forEach((off) => off());
    wrap.remove();
  };
}
