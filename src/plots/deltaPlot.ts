/**
 * The lag function δ(t) (the paper's figure 2) as a function of data: the family for fixed angles, the
 * current Ω in bold, the marker at (t, δ(t)), the centre of symmetry and the maximum ε at t*.
 */
import { scaleLinear } from 'd3-scale';
import { pathRound } from 'd3-path';
import { createFrame, H, MARGIN, pathCache, W, type Frame } from './frame';
import type { Knot } from '../math/curves';
import { moveCircle, moveLine, ownAttr, px, setAttr, setText, svgEl, visibility } from '../ui/dom';

export interface DeltaPlotData {
  /** δ(t) as Hermite knots (math/curves deltaCurve): each pair of knots is drawn as one cubic Bézier. */
  family: Array<{ omega: number; points: Knot[] }>;
  current: Knot[] | null;
  omegaDeg: number;
  t: number;
  delta: number;
  tStar: number;
  epsilon: number;
  /** Text, already translated and formatted. */
  xTitle: string;
  yTitle: string;
  familyLabel: (omegaDeg: number) => string;
  peakLabel: string;
  centreLabel: string;
  fx: (v: number) => string;
  fy: (v: number) => string;
}

export interface DeltaPlot {
  update(d: DeltaPlotData): void;
}

/** The family labels' font size in the plot's user units (styles.css .family-label). */
const FAMILY_FONT = 12;
const maxCache = new WeakMap<object, number>();
/** The highest point of the family (cached per family array). */
function familyMax(family: DeltaPlotData['family']): number {
  let m = maxCache.get(family);
  if (m === undefined) {
    m = 0;
    for (const f of family) for (const p of f.points) if (p.y > m) m = p.y;
    maxCache.set(family, m);
  }
  return m;
}

/**
 * The path through Hermite knots: from each knot to the next, the cubic Bézier with its control points a
 * third of the interval along each knot's tangent. The scales are linear, so the Bézier drawn in pixels is
 * exactly the image of the Hermite segment in (t, δ). Coordinates are rounded to 0.01 px, like px().
 */
export function hermitePath(pts: ReadonlyArray<Knot>, x: (v: number) => number, y: (v: number) => number): string {
  const p = pathRound(2);
  pts.forEach((b, i) => {
    if (i === 0) { p.moveTo(x(b.x), y(b.y)); return; }
    const a = pts[i - 1]!;
    const h = (b.x - a.x) / 3;
    p.bezierCurveTo(x(a.x + h), y(a.y + h * a.dy), x(b.x - h), y(b.y - h * b.dy), x(b.x), y(b.y));
  });
  return String(p);
}

export function createDeltaPlot(svg: SVGSVGElement): DeltaPlot {
  const frame: Frame = createFrame(svg);
  const x = scaleLinear().domain([0, 1]).range([MARGIN.left, W - MARGIN.right]);
  const y = scaleLinear().range([H - MARGIN.bottom, MARGIN.top]);
  const zero = frame.grid.appendChild(svgEl('line', { class: 'zero-line' }));
  const familyG = frame.marks.appendChild(svgEl('g', { class: 'family' }));
  const current = frame.marks.appendChild(svgEl('path', { class: 'curve-current nlerp-stroke' }));
  const peakV = frame.over.appendChild(svgEl('line', { class: 'guide' }));
  const peakH = frame.over.appendChild(svgEl('line', { class: 'guide' }));
  const peakText = frame.over.appendChild(svgEl('text', { class: 'plot-note peak-note' }));
  const centre = frame.over.appendChild(svgEl('circle', { r: '5', class: 'centre-mark', 'data-plot': 'centre' }));
  // below-left of the centre: δ > 0 on the first half, so that quadrant is always empty
  const centreText = frame.over.appendChild(svgEl('text', { class: 'plot-note', 'text-anchor': 'end' }));
  const marker = frame.over.appendChild(svgEl('circle', { r: '6', class: 'plot-marker nlerp-fill', 'data-plot': 'delta-t' }));
  let lastDomain = Number.NaN;
  let lastFrameKey = '';
  let paths = pathCache<Knot[]>(() => '');
  // visibility and the current curve's path are written here alone: remembered, not read back every frame
  const vis = visibility(ownAttr('visibility'));
  const setPath = ownAttr('d');

  return {
    update(d) {
      // Beyond the family's largest curve (Ω past 170°) the range grows in steps of 0.025: redrawing the
      // axes and the family costs milliseconds, and a drag there would otherwise redraw them every frame.
      const fm = familyMax(d.family);
      const top = (d.epsilon > fm ? fm + Math.ceil((d.epsilon - fm) / 0.025) * 0.025 : fm) * 1.12 || 0.1;
      if (top !== lastDomain) {
        y.domain([-top, top]);
        lastDomain = top;
        paths = pathCache<Knot[]>((pts) => hermitePath(pts, x, y));
      }
      // Axes, zero line and the family change only with the domain or the language: skip them otherwise.
      const frameKey = `${top}|${d.xTitle}|${d.yTitle}|${d.fx(0.5)}|${d.familyLabel(30)}`;
      const frameChanged = frameKey !== lastFrameKey;
      lastFrameKey = frameKey;
      if (frameChanged) {
      frame.setAxes(x, y, d.fx, d.fy, [0, 0.25, 0.5, 0.75, 1], 6);
      frame.setTitles(d.xTitle, d.yTitle);
      setAttr(zero, 'x1', px(x(0))); setAttr(zero, 'x2', px(x(1)));
      setAttr(zero, 'y1', px(y(0))); setAttr(zero, 'y2', px(y(0)));
      // The annotation sits in the empty upper-right quadrant; the dashed guides point at the peak.
      setAttr(peakText, 'x', px(x(0.97)));
      setAttr(peakText, 'y', px(MARGIN.top + 14));
      setAttr(peakText, 'text-anchor', 'end');
      setAttr(centre, 'cx', px(x(0.5)));
      setAttr(centre, 'cy', px(y(0)));
      setAttr(centreText, 'x', px(x(0.5) - 8));
      setAttr(centreText, 'y', px(y(0) + 20));
      while (familyG.childElementCount < d.family.length * 2) {
        familyG.append(svgEl('path', { class: 'curve-family' }), svgEl('text', { class: 'family-label' }));
      }
      // Alternate labels between the peak (above) and the trough (below), so neighbours never collide; a
      // label that would still touch one placed before it on its side (30° and 90° peak a few px apart
      // near t = 0.2) moves further out, away from the curves, until it is clear.
      const placed: Array<{ x0: number; x1: number; y0: number; y1: number }> = [];
      d.family.forEach((f, i) => {
        const p = familyG.children[2 * i] as SVGPathElement;
        const t = familyG.children[2 * i + 1] as SVGTextElement;
        setAttr(p, 'd', paths(f.points));
        p.dataset.omega = String(f.omega);
        const up = i % 2 === 0;
        const ext = f.points.reduce((a, b) => ((up ? b.y > a.y : b.y < a.y) ? b : a));
        const text = d.familyLabel(f.omega);
        const lx = x(ext.x) + (up ? -3 : 3);
        let ly = y(ext.y) + (up ? -5 : 15);
        // the label's box from its font size (12 user units, styles.css): digits about 0.6 em wide
        const w = text.length * FAMILY_FONT * 0.6;
        const box = () => ({ x0: up ? lx - w : lx, x1: up ? lx : lx + w, y0: ly - FAMILY_FONT * 0.9, y1: ly + FAMILY_FONT * 0.3 });
        const hits = () => placed.some((q) => { const b = box(); return b.x0 < q.x1 + 2 && q.x0 < b.x1 + 2 && b.y0 < q.y1 + 2 && q.y0 < b.y1 + 2; });
        for (let k = 0; k < 40 && hits(); k++) ly += up ? -1 : 1;
        placed.push(box());
        setAttr(t, 'x', px(lx));
        setAttr(t, 'y', px(ly));
        setAttr(t, 'text-anchor', up ? 'end' : 'start');
        setText(t, text);
      });
      }
      // What moves with Ω and t, written every frame of a drag: through the SVG DOM, and only what changed.
      // The family label equal to the current Ω is hidden (the bold curve is labelled by the readouts).
      d.family.forEach((f, i) => vis(familyG.children[2 * i + 1]!, Math.abs(f.omega - d.omegaDeg) >= 0.5));
      setPath(current, d.current ? paths(d.current) : '');
      const ok = d.current !== null;
      for (const e of [peakV, peakH, peakText, marker]) vis(e, ok);
      moveCircle(marker, x(d.t), y(d.delta));
      moveLine(peakV, x(d.tStar), y(0), x(d.tStar), y(d.epsilon));
      moveLine(peakH, x(0), y(d.epsilon), x(d.tStar), y(d.epsilon));
      setText(peakText, d.peakLabel);
      setText(centreText, d.centreLabel);
    },
  };
}
