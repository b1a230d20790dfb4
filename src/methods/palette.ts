/**
 * The one palette source. Every colour the app draws with is defined here once per scheme (light, dark,
 * presentation, and print: the printed handout's ink on white paper, whatever the screen's scheme); the
 * stylesheet's custom properties (--c-slerp, …) are generated from these values at start (installPalette),
 * and three.js materials read the same values as numbers (hexOf). Method colours follow Okabe and Ito's
 * colour-blind-safe set, darkened where needed for contrast on white (print: at least 4.5:1 on paper).
 */
export const PALETTE = {
  slerp: { light: '#0072b2', dark: '#56b4e9', present: '#005a8e', presentDark: '#6cc4ff', print: '#0065a0' },
  nlerp: { light: '#d55e00', dark: '#f08a4b', present: '#b34700', presentDark: '#ff9e5e', print: '#c04f00' },
  corrected: { light: '#009e73', dark: '#3cc79c', present: '#007a59', presentDark: '#4fdcaa', print: '#008060' },
  piecewise: { light: '#b4488f', dark: '#e08ac2', present: '#8e2a6e', presentDark: '#f39bd6', print: '#a0367e' },
  cpiecewise: { light: '#6a3fb5', dark: '#b59cf2', present: '#4f2a91', presentDark: '#b59cf2', print: '#6a3fb5' },
  tcorr: { light: '#9a6a00', dark: '#e6a532', present: '#7d5600', presentDark: '#e6a532', print: '#9a6a00' },
  eberly: { light: '#1d7584', dark: '#5cc8d8', present: '#135a66', presentDark: '#5cc8d8', print: '#1d7584' },
  ink: { light: '#1b1f24', dark: '#e8eaed', present: '#000000', presentDark: '#f4f6f8', print: '#000000' },
  muted: { light: '#5b6472', dark: '#a9b1bc', present: '#222222', presentDark: '#c5ccd5', print: '#444b55' },
  grid: { light: '#e3e6ea', dark: '#2c3239', present: '#d9dde2', presentDark: '#2b323b', print: '#d6dae0' },
} as const;

export type ColorToken = keyof typeof PALETTE;

/**
 * Forced colours (Windows high contrast, issue 14): every token becomes one of the reader's system colours.
 * Colours then collapse to a few, so the methods keep apart by line style and marker shape (styles.css).
 */
export const FORCED: Record<ColorToken, string> = {
  slerp: 'LinkText', nlerp: 'CanvasText', corrected: 'CanvasText', piecewise: 'CanvasText', cpiecewise: 'CanvasText',
  tcorr: 'CanvasText', eberly: 'CanvasText', ink: 'CanvasText', muted: 'CanvasText', grid: 'GrayText',
};
/** The screen's schemes: 'present' is the bright-room projector palette, 'presentDark' the dark-room one (issue 10). */
export type Scheme = 'light' | 'dark' | 'present' | 'presentDark';
/** PALETTE's columns: the screen's schemes and 'print', the one @media print uses (src/embed/print.css keeps no colours of its own). */
export type PaletteScheme = Scheme | 'print';
export const COLOR_TOKENS = Object.keys(PALETTE) as ColorToken[];

/** The CSS value of a token (a custom property, so the scheme in force applies). */
export const cssColor = (token: ColorToken): string => `var(--c-${token})`;

/** The same colour as a number for three.js, in the given scheme. */
export const hexOf = (token: ColorToken, scheme: Scheme = 'light'): number => parseInt(PALETTE[token][scheme].slice(1), 16);

/** The stylesheet text that defines every token for the screen's schemes, for print, and for forced colours. */
export function paletteCss(): string {
  const block = (scheme: PaletteScheme) => COLOR_TOKENS.map((k) => `--c-${k}: ${PALETTE[k][scheme]};`).join(' ');
  const forced = COLOR_TOKENS.map((k) => `--c-${k}: ${FORCED[k]};`).join(' ');
  // print, then forced colours, with selectors as specific as the dark and presentation rules, so each wins
  // over all before it: paper is light even from a dark screen or the dark-room projector
  const all = ':root:not(.presenting), :root.presenting, :root.presenting.projector-dark';
  return `:root { ${block('light')} }\n@media (prefers-color-scheme: dark) { :root:not(.presenting) { ${block('dark')} } }\n:root.presenting { ${block('present')} }\n`
    + `:root.presenting.projector-dark { ${block('presentDark')} }\n`
    + `@media print { ${all} { ${block('print')} } }\n`
    + `@media (forced-colors: active) { ${all} { ${forced} } }\n`;
}

/**
 * The scheme for a state: presentation mode picks the projector palette (dark room or bright room), else the
 * system's dark preference, else light. The same rule as the stylesheet's selectors (:root.presenting, …).
 */
export function schemeOf(presenting: boolean, projector: 'light' | 'dark', prefersDark: boolean): Scheme {
  if (presenting) return projector === 'dark' ? 'presentDark' : 'present';
  return prefersDark ? 'dark' : 'light';
}

/** Whether the system asks for a dark scheme (false where matchMedia does not exist). */
export const prefersDark = (): boolean => typeof matchMedia === 'function' && matchMedia('(prefers-color-scheme: dark)').matches;

/** The scheme in force in a document: presentation mode, else the system's dark preference, else light. */
export function activeScheme(doc: Document = document): Scheme {
  const root = doc.documentElement.classList;
  return schemeOf(root.contains('presenting'), root.contains('projector-dark') ? 'dark' : 'light', prefersDark());
}

/**
 * Colours only the 3-D scenes use, per scheme: the translucent globe and its graticule, the aeroplane's
 * grey parts and the faint ghost of the end orientation. (The scene's background is the stage's CSS
 * gradient of --c-panel and --c-bg behind a transparent canvas, so it follows the scheme by itself.)
 * On a dark background they are lighter, so the sphere's outline and the ghost still read.
 */
export const SCENE_PALETTE = {
  globe: { light: '#9ab3cc', dark: '#7f9cbb', present: '#9ab3cc', presentDark: '#8eabc9' },
  graticule: { light: '#7b8794', dark: '#9aa6b4', present: '#5b6472', presentDark: '#aab5c2' },
  metal: { light: '#b8c0ca', dark: '#8d96a1', present: '#b8c0ca', presentDark: '#9aa3ad' },
  ghost: { light: '#cccccc', dark: '#b0b8c2', present: '#aaaaaa', presentDark: '#c5ccd5' },
} as const;

export type SceneToken = ColorToken | keyof typeof SCENE_PALETTE;

/** Every colour a 3-D scene draws with in a scheme, as numbers for three.js (method colours, ink, the scene's own). */
export function sceneHex(scheme: Scheme): Record<SceneToken, number> {
  const out = {} as Record<SceneToken, number>;
  for (const [k, v] of [...Object.entries(PALETTE), ...Object.entries(SCENE_PALETTE)]) out[k as SceneToken] = parseInt(v[scheme].slice(1), 16);
  return out;
}

/** Adds the generated custom properties to the document once (a <style> element first in <head>). */
export function installPalette(doc: Document = document): void {
  if (doc.getElementById('palette')) return;
  const style = doc.createElement('style');
  style.id = 'palette';
  style.textContent = paletteCss();
  doc.head.prepend(style);
}
