/**
 * A small deterministic label placer. Each label wants to sit next to its point in a preferred direction;
 * it takes the first candidate position, nearest first, whose box overlaps neither another point's marker,
 * nor a label already placed, nor an obstacle, and stays inside the bounds. Candidates go round the point
 * in 16 directions (starting with the preferred one, alternating either side of it), ring after ring
 * further out; a label that ends up away from its point gets a leader line. Pure: boxes in, boxes out.
 */

export interface Box { x: number; y: number; w: number; h: number }

export interface LabelRequest {
  id: string;
  /** The point: its centre and the radius of its marker. */
  x: number;
  y: number;
  r: number;
  /** The label's box size (measured from the rendered text). */
  w: number;
  h: number;
  /** Preferred direction (need not be unit length; zero means "up"). */
  dx: number;
  dy: number;
}

export interface Placement {
  id: string;
  /** The box's top-left corner and size. */
  box: Box;
  /** True when the label sits away from its point and needs a leader line. */
  leader: boolean;
}

export interface PlacerOptions {
  /** Clear space between a marker and its label, and between boxes. */
  gap?: number;
  pad?: number;
  /** Distance between rings of candidates, and how many rings to try. */
  step?: number;
  rings?: number;
  /** Beyond this distance from its marker a label gets a leader line. */
  leaderAt?: number;
}

const DIRS = 16;

export const overlaps = (a: Box, b: Box, pad = 0): boolean =>
  a.x < b.x + b.w + pad && b.x < a.x + a.w + pad && a.y < b.y + b.h + pad && b.y < a.y + a.h + pad;

/** The square box around a round marker. */
export const markerBox = (x: number, y: number, r: number): Box => ({ x: x - r, y: y - r, w: 2 * r, h: 2 * r });

/**
 * placeLabels(labels, markers, obstacles, bounds): one placement per label, in the order given (put the
 * most important first: they get the nearest spots). `markers` are every point's marker boxes; a label
 * may not cover any of them, its own included.
 */
export function placeLabels(
  labels: readonly LabelRequest[], markers: readonly Box[], obstacles: readonly Box[], bounds: Box, opts: PlacerOptions = {},
): Placement[] {
  const gap = opts.gap ?? 3;
  const pad = opts.pad ?? 1.5;
  const step = opts.step ?? 10;
  const rings = opts.rings ?? 14;
  const leaderAt = opts.leaderAt ?? 14;
  const taken: Box[] = [...markers, ...obstacles];
  const out: Placement[] = [];
  // Per frame this runs for a dozen labels over up to 16 × 14 candidates: candidates are scalars, and
  // only the chosen box is allocated (a box per candidate made the placer the figure's largest allocator).
  for (const l of labels) {
    const n = Math.hypot(l.dx, l.dy);
    const a0 = n > 0 ? Math.atan2(l.dy, l.dx) : -Math.PI / 2;
    let found = false;
    let bx = 0;
    let by = 0;
    let bestCost = Infinity;
    let bestDist = 0;
    const w = l.w;
    const h = l.h;
    search: for (let k = 0; k < rings; k++) {
      const d = l.r + gap + k * step;
      for (let j = 0; j < DIRS; j++) {
        // 0, +1, −1, +2, −2, … steps of 22.5° either side of the preferred direction
        const m = j === 0 ? 0 : (j % 2 === 1 ? 1 : -1) * Math.ceil(j / 2);
        const a = a0 + (m * 2 * Math.PI) / DIRS;
        const ux = Math.cos(a);
        const uy = Math.sin(a);
        // the box's nearest edge (its support along u) sits at distance d from the point
        const reach = d + (Math.abs(ux) * w + Math.abs(uy) * h) / 2;
        const x = l.x + ux * reach - w / 2;
        const y = l.y + uy * reach - h / 2;
        if (x < bounds.x || y < bounds.y || x + w > bounds.x + bounds.w || y + h > bounds.y + bounds.h) continue;
        let cost = 0;
        for (const o of taken) {
          if (x < o.x + o.w + pad && o.x < x + w + pad && y < o.y + o.h + pad && o.y < y + h + pad) {
            cost += Math.max(0, Math.min(x + w, o.x + o.w) - Math.max(x, o.x)) * Math.max(0, Math.min(y + h, o.y + o.h) - Math.max(y, o.y)) + 1;
          }
        }
        // remember the least-bad spot in case every candidate collides (the nearest wins ties)
        if (cost < bestCost) { bestCost = cost; bx = x; by = y; bestDist = d - l.r; found = true; }
        if (cost === 0) break search;
      }
    }
    let best: Box;
    if (found) best = { x: bx, y: by, w, h };
    else {
      // nothing fits inside the bounds at all: clamp the preferred spot into them
      const cx = Math.min(Math.max(l.x - w / 2, bounds.x), bounds.x + bounds.w - w);
      const cy = Math.min(Math.max(l.y - l.r - gap - h, bounds.y), bounds.y + bounds.h - h);
      best = { x: cx, y: cy, w, h };
      bestDist = Math.hypot(cx + w / 2 - l.x, cy + h / 2 - l.y);
    }
    taken.push(best);
    out.push({ id: l.id, box: best, leader: bestDist > leaderAt });
  }
  return out;
}

/**
 * The leader line from a marker's edge to the nearest point of its label's box, or null when the box
 * touches the marker. Returned as [x1, y1, x2, y2].
 */
export function leaderLine(x: number, y: number, r: number, box: Box): [number, number, number, number] | null {
  const qx = Math.min(Math.max(x, box.x), box.x + box.w);
  const qy = Math.min(Math.max(y, box.y), box.y + box.h);
  const len = Math.hypot(qx - x, qy - y);
  if (len <= r + 1) return null;
  return [x + ((qx - x) / len) * (r + 1), y + ((qy - y) / len) * (r + 1), qx, qy];
}
