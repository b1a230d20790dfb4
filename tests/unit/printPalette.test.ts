// The printed handout's colours come from the one palette source (src/methods/palette.ts): paletteCss()
// generates them for @media print, and src/embed/print.css keeps no colours of the methods of its own.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { COLOR_TOKENS, PALETTE, paletteCss, type ColorToken } from '../../src/methods/palette';

/** WCAG relative luminance of #rrggbb. */
function luminance(hex: string): number {
  const c = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255).map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4));
  return 0.2126 * c[0]! + 0.7152 * c[1]! + 0.0722 * c[2]!;
}
const contrastOnWhite = (hex: string) => 1.05 / (luminance(hex) + 0.05);
/** The body of the first `@media <query> { … }` block of css (braces balanced). */
function mediaBlock(css: string, query: string): { body: string; at: number } | null {
  const at = css.indexOf(`@media ${query}`);
  if (at < 0) return null;
  let depth = 0;
  const open = css.indexOf('{', at);
  for (let i = open; i < css.length; i++) {
    if (css[i] === '{') depth++;
    else if (css[i] === '}' && --depth === 0) return { body: css.slice(open + 1, i), at };
  }
  return null;
}
const METHOD_TOKENS = COLOR_TOKENS.filter((k) => !['ink', 'muted', 'grid'].includes(k));
const hex6 = (h: string) => (h.length === 4 ? `#${[...h.slice(1)].map((c) => c + c).join('')}` : h).toLowerCase();

describe('print colours from the one palette', () => {
  const css = paletteCss();
  const print = mediaBlock(css, 'print');

  it('paletteCss() has an @media print block with every token at its print value', () => {
    expect(print).not.toBeNull();
    for (const k of COLOR_TOKENS) expect(print!.body, k).toContain(`--c-${k}: ${PALETTE[k].print};`);
  });

  it('the print block outranks every screen scheme (dark system scheme, both projector palettes) and yields to forced colours', () => {
    const selectors = print!.body.slice(0, print!.body.indexOf('{')).split(',').map((s) => s.trim());
    expect(selectors).toEqual(expect.arrayContaining([':root:not(.presenting)', ':root.presenting', ':root.presenting.projector-dark']));
    // same specificity as the screen rules, so the later rule wins: print after them, forced colours after print
    expect(print!.at).toBeGreaterThan(css.indexOf(':root.presenting.projector-dark {'));
    expect(print!.at).toBeGreaterThan(css.indexOf('@media (prefers-color-scheme: dark)'));
    expect(css.indexOf('@media (forced-colors: active)')).toBeGreaterThan(print!.at);
  });

  it('the print colours are ink for paper: every method colour at least 4.5:1 on white, ink and muted text too', () => {
    for (const k of [...METHOD_TOKENS, 'ink', 'muted'] as ColorToken[]) expect(contrastOnWhite(PALETTE[k].print), k).toBeGreaterThanOrEqual(4.5);
    // at least as dark as the screen's light scheme, which it replaces on paper
    for (const k of METHOD_TOKENS) expect(luminance(PALETTE[k].print), k).toBeLessThanOrEqual(luminance(PALETTE[k].light));
  });

  it('print.css defines no palette token and hard-codes no method colour', () => {
    const printCss = readFileSync('src/embed/print.css', 'utf8').replace(/\/\*[\s\S]*?\*\//g, '');
    for (const k of COLOR_TOKENS) expect(printCss, k).not.toMatch(new RegExp(`--c-${k}\\s*:`));
    const hexes = (printCss.match(/#[0-9a-fA-F]{3}(?:[0-9a-fA-F]{3})?\b/g) ?? []).map(hex6);
    const methodColours = new Set(METHOD_TOKENS.flatMap((k) => Object.values(PALETTE[k]).map(hex6)));
    expect(hexes.filter((h) => methodColours.has(h))).toEqual([]);
    // nor the darker copies it used to keep
    for (const old of ['#0065a0', '#c04f00', '#008060', '#a0367e']) expect(hexes).not.toContain(old);
  });
});
