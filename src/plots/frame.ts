/** The frame both plots share: fixed user units, margins, d3 axes and axis titles. */
import { axisBottom, axisLeft } from 'd3-axis';
import type { ScaleContinuousNumeric } from 'd3-scale';
import { select } from 'd3-selection';
import { setAttr, setText, svgEl } from '../ui/dom';

export const W = 480;
export const H = 300;
export const MARGIN = { top: 14, right: 16, bottom: 46, left: 64 };

export interface Frame {
  svg: SVGSVGElement;
  /** Layers in drawing order. */
  grid: SVGGElement;
  marks: SVGGElement;
  over: SVGGElement;
  setAxes(x: ScaleContinuousNumeric<number, number>, y: ScaleContinuousNumeric<number, number>,
    fx: (v: number) => string, fy: (v: number) => string, xTicks?: number[] | number, yTicks?: number): void;
  setTitles(x: string, y: string): void;
}

export function createFrame(svg: SVGSVGElement): Frame {
  setAttr(svg, 'viewBox', `0 0 ${W} ${H}`);
  const grid = svg.appendChild(svgEl('g', { class: 'grid' }));
  const gx = svg.appendChild(svgEl('g', { class: 'axis axis-x', transform: `translate(0,${H - MARGIN.bottom})` }));
  const gy = svg.appendChild(svgEl('g', { class: 'axis axis-y', transform: `translate(${MARGIN.left},0)` }));
  const marks = svg.appendChild(svgEl('g', { class: 'marks' }));
  const over = svg.appendChild(svgEl('g', { class: 'over' }));
  const tx = svg.appendChild(svgEl('text', {
    class: 'axis-title', x: String((MARGIN.left + W - MARGIN.right) / 2), y: String(H - 6), 'text-anchor': 'middle',
  }));
  const ty = svg.appendChild(svgEl('text', {
    class: 'axis-title', transform: `translate(16,${(MARGIN.top + H - MARGIN.bottom) / 2}) rotate(-90)`, 'text-anchor': 'middle',
  }));
  return {
    svg, grid, marks, over,
    setAxes(x, y, fx, fy, xTicks = 6, yTicks = 5) {
      const ax = axisBottom(x).tickFormat((v) => fx(Number(v)));
      if (Array.isArray(xTicks)) ax.tickValues(xTicks); else ax.ticks(xTicks);
      select(gx).call(ax);
      select(gy).call(axisLeft(y).ticks(yTicks).tickFormat((v) => fy(Number(v))));
      // light horizontal grid at the y ticks
      const ticks = y.ticks(yTicks);
      while (grid.childElementCount > ticks.length) grid.lastElementChild!.remove();
      while (grid.childElementCount < ticks.length) grid.append(svgEl('line', { class: 'grid-line' }));
      ticks.forEach((v, i) => {
        const l = grid.children[i]!;
        setAttr(l, 'x1', String(MARGIN.left));
        setAttr(l, 'x2', String(W - MARGIN.right));
        setAttr(l, 'y1', String(Math.round(y(v) * 100) / 100));
        setAttr(l, 'y2', String(Math.round(y(v) * 100) / 100));
      });
    },
    setTitles(x, y) {
      setText(tx, x);
      setText(ty, y);
    },
  };
}

/** Cache a derived string per data array, so an unchanged curve never rebuilds its path. */
export function pathCache<T extends object>(build: (data: T) => string): (data: T) => string {
  const cache = new WeakMap<T, string>();
  return (data) => {
    let s = cache.get(data);
    if (s === undefined) {
      s = build(data);
      cache.set(data, s);
    }
    return s;
  };
}
