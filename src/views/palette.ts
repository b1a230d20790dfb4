/**
 * The colours views draw with, from the one palette source (src/methods/palette.ts): CSS values for SVG and
 * HTML, numbers for three.js materials, both from the same definitions.
 */
import { COLOR_TOKENS, cssColor, prefersDark, sceneHex, schemeOf, type ColorToken, type Scheme, type SceneToken } from '../methods/palette';
import type { ModelSource } from '../state/model';

export const COLORS = Object.fromEntries(COLOR_TOKENS.map((k) => [k, cssColor(k)])) as Record<ColorToken, string>;

export type SceneColors = Record<SceneToken, number>;

/**
 * For the 3-D views: calls apply(colours, scheme) now and again whenever the scheme in force changes
 * (presentation mode on or off, the projector's dark or bright palette, the system's dark preference),
 * so a scene recolours its materials in place (no new renderer, no new WebGL context). Returns a stop.
 */
export function followScheme(model: ModelSource, apply: (colors: SceneColors, scheme: Scheme) => void): () => void {
  const query = typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: dark)') : null;
  let current: Scheme | null = null;
  const update = () => {
    const s = model.get().state;
    const scheme = schemeOf(s.presenting, s.projector, query ? query.matches : prefersDark());
    if (scheme === current) return;
    current = scheme;
    apply(sceneHex(scheme), scheme);
  };
  update();
  const off = model.subscribe((_, changed) => { if (changed.has('presenting') || changed.has('projector')) update(); });
  query?.addEventListener('change', update);
  return () => { off(); query?.removeEventListener('change', update); };
}
