/**
 * ε(Ω) (the paper's figure 3) as a function of data: the error of one nlerp over the whole arc, the error
 * after subdivision (a sawtooth), the tolerance τ, Ω_max(τ) and the current Ω.
 */
import { scaleLinear, scaleLog, type ScaleContinuousNumeric } from 'd3-scale';
import { line } from 'd3-shape';
import { createFrame, H, MARGIN, pathCache, W } from './frame';
import type { XY } from '../math/curves';
import { moveCircle, moveLine, moveRect, ownAttr, px, setAttr, setText, setTextWithSubscripts, svgEl, visibility } from '../ui/dom';

export interface ErrorPlotData {
  curve: XY[];
  stairs: XY[] | null;
  log: boolean;
  /** Tolerance line height, or null when the measure is not the one τ bounds. */
  tolerance: number | null;
  omegaMax: number | null;
  omegaDeg: number | null;
  current: number | null;
  currentAfter: number | null;
  xTitle: string;
  yTitle: string;
  tolLabel: string;
  omegaMaxLabel: string;
  fx: (v: number) => string;
  fy: (v: number) => string;
}

export interface ErrorPlot {
  update(d: ErrorPlotData): void;
}

/** Each error plot on the page gets its own clip id, numbered in creation order (stable for snapshots). */
let plots = 0;

export function createErrorPlot(svg: SVGSVGElement): ErrorPlot {
  const frame = createFrame(svg);
  const x = scaleLinear().domain([0, 180]).range([MARGIN.left, W - MARGIN.right]);
  const clip = svg.insertBefore(svgEl('clipPath', { id: `error-plot-clip-${++plots}` }), svg.firstChild);
  clip.append(svgEl('rect', {
    x: String(MARGIN.left), y: String(MARGIN.top), width: String(W - MARGIN.left - MARGIN.right),
    height: String(H - MARGIN.top - MARGIN.bottom),
  }));
  setAttr(frame.marks, 'clip-path', `url(#${clip.id})`);
  const curve = frame.marks.appendChild(svgEl('path', { class: 'curve-current nlerp-stroke', 'data-plot': 'epsilon' }));
  const stairs = frame.marks.appendChild(svgEl('path', { class: 'curve-stairs piecewise-stroke', 'data-plot': 'stairs' }));
  const tol = frame.over.appendChild(svgEl('line', { class: 'tol-line', 'data-plot': 'tolerance' }));
  const tolText = frame.over.appendChild(svgEl('text', { class: 'plot-note', 'text-anchor': 'end' }));
  const omax = frame.over.appendChild(svgEl('line', { class: 'guide', 'data-plot': 'omega-max' }));
  const omaxText = frame.over.appendChild(svgEl('text', { class: 'plot-note', 'text-anchor': 'start' }));
  const nowLine = frame.over.appendChild(svgEl('line', { class: 'now-line' }));
  const nowDot = frame.over.appendChild(svgEl('circle', { r: '6', class: 'plot-marker nlerp-fill', 'data-plot': 'epsilon-now' }));
  const nowAfter = frame.over.appendChild(svgEl('rect', { width: '11', height: '11', class: 'plot-marker piecewise-fill', 'data-plot': 'after-now' }));
  let key = '';
  let lastFrame = '';
  let paths = pathCache<XY[]>(() => '');
  let y: ScaleContinuousNumeric<number, number> = scaleLinear();
  // visibility and the curves' paths are written here alone: remembered, not read back every frame
  const vis = visibility(ownAttr('visibility'));
  const setPath = ownAttr('d');
  const extent = new WeakMap<XY[], { max: number; min: number }>();
  /** The curve's highest point and the lowest positive one (cached per data array: the curve changes with τ, not Ω). */
  const extentOf = (pts: XY[]) => {
    let e = extent.get(pts);
    if (!e) {
      let max = 0;
      let min = Infinity;
      for (const p of pts) { if (p.y > max) max = p.y; if (p.y > 0 && p.y < min) min = p.y; }
      e = { max, min };
      extent.set(pts, e);
    }
    return e;
  };

  return {
    update(d) {
      const max = extentOf(d.curve).max;
      let min = extentOf(d.stairs ?? d.curve).min;
      if (d.tolerance) min = Math.min(min, d.tolerance);
      const lo = d.log ? 10 ** Math.floor(Math.log10(Math.max(min * 0.5, 1e-14))) : 0;
      const k = `${d.log}:${lo}:${max}`;
      if (k !== key) {
        key = k;
        y = (d.log ? scaleLog() : scaleLinear()).domain([d.log ? lo : 0, max * 1.05]).range([H - MARGIN.bottom, MARGIN.top]);
        const safe = (v: number) => y(d.log ? Math.max(v, lo) : v);
        const gen = line<XY>().x((p) => x(p.x)).y((p) => safe(p.y));
        paths = pathCache<XY[]>((pts) => gen(pts) ?? '');
      }
      const Y = (v: number) => y(d.log ? Math.max(v, y.domain()[0]!) : v);
      // Axes and curves change with the scale, the language, the measure or τ, not with Ω: skip them otherwise.
      const frameKey = `${k}|${d.xTitle}|${d.yTitle}|${d.fx(30)}|${d.fy(max / 2)}`;
      if (frameKey !== lastFrame) {
        frame.setAxes(x, y, d.fx, d.fy, [0, 30, 60, 90, 120, 150, 180], d.log ? 4 : 5);
        frame.setTitles(d.xTitle, d.yTitle);
        lastFrame = frameKey;
      }
      // long path strings: written only when they change (the browser re-parses path data on every write)
      setPath(curve, paths(d.curve));
      setPath(stairs, d.stairs ? paths(d.stairs) : '');
      vis(tol, d.tolerance !== null);
      vis(tolText, d.tolerance !== null);
      if (d.tolerance !== null) {
        const ty = Y(d.tolerance);
        setAttr(tol, 'x1', px(x(0))); setAttr(tol, 'x2', px(x(180)));
        setAttr(tol, 'y1', px(ty)); setAttr(tol, 'y2', px(ty));
        setAttr(tolText, 'x', px(x(180) - 4));
        setAttr(tolText, 'y', px(ty - 6));
        setText(tolText, d.tolLabel);
      }
      const om = d.omegaMax !== null && d.omegaMax < 180;
      vis(omax, om);
      vis(omaxText, om);
      if (om) {
        setAttr(omax, 'x1', px(x(d.omegaMax!))); setAttr(omax, 'x2', px(x(d.omegaMax!)));
        setAttr(omax, 'y1', px(y.range()[0]!)); setAttr(omax, 'y2', px(MARGIN.top));
        // right of the line, or left of it when the label would run past the plot's right edge
        const left = x(d.omegaMax!) > MARGIN.left + 0.62 * (W - MARGIN.left - MARGIN.right);
        setAttr(omaxText, 'text-anchor', left ? 'end' : 'start');
        setAttr(omaxText, 'x', px(x(d.omegaMax!) + (left ? -5 : 5)));
        setAttr(omaxText, 'y', px(MARGIN.top + 14));
        setTextWithSubscripts(omaxText, d.omegaMaxLabel); // Ω with a real subscript “max”
      }
      const now = d.omegaDeg !== null && d.current !== null;
      for (const e of [nowLine, nowDot]) vis(e, now);
      vis(nowAfter, now && d.currentAfter !== null);
      if (now) {
        // these move on every frame of a drag: written through the SVG DOM
        const nx = x(d.omegaDeg!);
        moveLine(nowLine, nx, y.range()[0]!, nx, MARGIN.top);
        moveCircle(nowDot, nx, Y(d.current!));
        if (d.currentAfter !== null) moveRect(nowAfter, nx - 5.5, Y(d.currentAfter) - 5.5);
      }
    },
  };
}
