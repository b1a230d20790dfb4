// i18n hygiene: every English message key is used somewhere in src/, either by name or through one of the
// dynamic templates listed below (each with the exact set of keys the code can produce), and the Ukrainian
// locale has exactly the English keys. bench/ is read as well: the Node benchmark's report names the method
// families with en[`family.${f}`], the one use of message keys outside src/.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { en } from '../../src/i18n/en';
import { uk } from '../../src/i18n/uk';
import type { countText, PluralForm } from '../../src/i18n';
import { CONSTRUCTION_STEPS, MEASURES, VIEWS } from '../../src/state/schema';
import { FIGURES } from '../../src/embed/share';
import type { SlideKind, csvNotes } from '../../src/views/slides';
import { FAMILIES } from '../../src/methods/registry';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const SRC = join(ROOT, 'src');
const BENCH = join(ROOT, 'bench');

function walk(dir: string): string[] {
  return readdirSync(dir).flatMap((f) => {
    const p = join(dir, f);
    return statSync(p).isDirectory() ? walk(p) : /\.(ts|html)$/.test(f) ? [p] : [];
  });
}
/** Every source file (and the benchmark) except the two locales themselves, which define the keys, not use them. */
const files = [...walk(SRC), ...walk(BENCH)]
  .map((p) => relative(ROOT, p).replace(/\\/g, '/'))
  .filter((p) => p !== 'src/i18n/en.ts' && p !== 'src/i18n/uk.ts');
const text = new Map(files.map((f) => [f, readFileSync(join(ROOT, f), 'utf8')]));
const allSource = [...text.values()].join('\n');

// The value sets the dynamic templates take. Each is a Record over the code's own type, so the compiler
// (npx tsc --noEmit covers tests/) refuses a list that misses a value or adds one.
const keysOf = <T extends string>(r: Record<T, true>): T[] => Object.keys(r) as T[];
const PLURAL: PluralForm[] = keysOf<PluralForm>({ one: true, few: true, many: true, other: true });
const SLIDES: SlideKind[] = keysOf<SlideKind>({ circle: true, sphere: true, rotation: true, delta: true, error: true });
const CSV: Array<Parameters<typeof csvNotes>[0]> = keysOf<Parameters<typeof csvNotes>[0]>({ delta: true, error: true });
const NOUNS: Array<Parameters<typeof countText>[1]> = keysOf<Parameters<typeof countText>[1]>({ pieces: true, halvings: true });
/** plotViews.ts labels exportButtons(['svg', 'png', 'csv']); figureExport.ts uses its own static keys. */
const PLOT_EXPORTS = ['svg', 'png', 'csv'] as const;
/** The precision view's three preset buttons (src/lab/precision.ts, type Preset). */
const PREC_PRESETS = ['acos', 'tiny', 'flip'] as const;
const STEPS = Array.from({ length: CONSTRUCTION_STEPS }, (_, i) => i + 1);

/** The documented dynamic prefixes: the template as written in the file, and every key it can produce. */
const DYNAMIC: Array<{ file: string; template: string; prefix: string; keys: string[] }> = [
  { file: 'src/views/slides.ts', template: '`export.title.${kind}`', prefix: 'export.title.', keys: SLIDES.map((k) => `export.title.${k}`) },
  { file: 'src/views/slides.ts', template: '`csv.units.${kind}`', prefix: 'csv.units.', keys: CSV.map((k) => `csv.units.${k}`) },
  { file: 'src/views/steps.ts', template: '`step.caption${step}`', prefix: 'step.caption', keys: STEPS.map((k) => `step.caption${k}`) },
  { file: 'src/views/steps.ts', template: '`step.sphereCaption${step}`', prefix: 'step.sphereCaption', keys: STEPS.map((k) => `step.sphereCaption${k}`) },
  { file: 'src/views/plotViews.ts', template: "`export.${k as 'svg' | 'png' | 'csv'}`", prefix: 'export.', keys: PLOT_EXPORTS.map((k) => `export.${k}`) },
  { file: 'src/views/plotViews.ts', template: '`measure.${k}`', prefix: 'measure.', keys: MEASURES.map((k) => `measure.${k}`) },
  { file: 'src/a11y/describe.ts', template: '`measure.${m}`', prefix: 'measure.', keys: MEASURES.map((k) => `measure.${k}`) },
  { file: 'src/views/plotViews.ts', template: '`error.y.${m}`', prefix: 'error.y.', keys: MEASURES.map((k) => `error.y.${k}`) },
  { file: 'src/views/tabs.ts', template: '`view.${views[i]!}`', prefix: 'view.', keys: VIEWS.map((k) => `view.${k}`) },
  { file: 'src/lab/precision.ts', template: '`prec.preset.${p}`', prefix: 'prec.preset.', keys: PREC_PRESETS.map((k) => `prec.preset.${k}`) },
  { file: 'src/embed/share.ts', template: '`embed.figure.${f}`', prefix: 'embed.figure.', keys: FIGURES.map((k) => `embed.figure.${k}`) },
  { file: 'src/embed/share.ts', template: '`embed.figure.${figure}`', prefix: 'embed.figure.', keys: FIGURES.map((k) => `embed.figure.${k}`) },
  { file: 'src/embed/embed.ts', template: '`embed.figure.${figure}`', prefix: 'embed.figure.', keys: FIGURES.map((k) => `embed.figure.${k}`) },
  { file: 'src/a11y/describe.ts', template: "`a11y.n.${acc ? 'piecesAcc' : 'pieces'}.${pluralOf(lang, n)}`", prefix: 'a11y.n.',
    keys: ['pieces', 'piecesAcc'].flatMap((n) => PLURAL.map((p) => `a11y.n.${n}.${p}`)) },
  { file: 'src/a11y/describe.ts', template: '`a11y.live.pieces.${pluralOf(lang, f.pieces)}`', prefix: 'a11y.live.pieces.', keys: PLURAL.map((p) => `a11y.live.pieces.${p}`) },
  { file: 'bench/node.ts', template: '`family.${f}`', prefix: 'family.', keys: FAMILIES.map((k) => `family.${k}`) },
  { file: 'src/i18n/index.ts', template: '`count.${noun}.${pluralForm(lang, n)}`', prefix: 'count.', keys: NOUNS.flatMap((n) => PLURAL.map((p) => `count.${n}.${p}`)) },
];
/** Template literals that look like a key but are not message keys (with the reason). */
const NOT_MESSAGES: Array<{ file: string; prefix: string; why: string }> = [
  { file: 'src/lesson/exercises.ts', prefix: 'option.', why: 'an exercise feedback id, looked up in the lesson text, not in LOCALES' },
];

const enKeys = Object.keys(en);
const usedByName = (k: string) => allSource.includes(`'${k}'`) || allSource.includes(`"${k}"`);
const produced = new Set(DYNAMIC.flatMap((d) => d.keys));

describe('message keys', () => {
  it('the Ukrainian locale has exactly the English keys', () => {
    expect(Object.keys(uk).filter((k) => !(k in en)), 'keys only in uk').toEqual([]);
    expect(enKeys.filter((k) => !(k in uk)), 'keys missing from uk').toEqual([]);
  });

  it('every documented dynamic template is in its file as written', () => {
    for (const d of DYNAMIC) expect(text.get(d.file), `${d.file}: ${d.template}`).toContain(d.template);
    for (const n of NOT_MESSAGES) expect(text.get(n.file), `${n.file}: \`${n.prefix}`).toContain(`\`${n.prefix}\${`);
  });

  it('no key-shaped template literal in src/ or bench/ is left undocumented', () => {
    const found: string[] = [];
    for (const [f, s] of text) {
      for (const m of s.matchAll(/`([a-z][a-z0-9]*\.[A-Za-z0-9.]*)\$\{/g)) {
        const prefix = m[1]!;
        const known = DYNAMIC.some((d) => d.file === f && d.prefix === prefix) || NOT_MESSAGES.some((n) => n.file === f && n.prefix === prefix);
        if (!known) found.push(`${f}: \`${prefix}\${…}`);
      }
    }
    expect(found).toEqual([]);
  });

  it('every key a dynamic template can produce exists, and the keys under its prefix are exactly those it produces (or used by name)', () => {
    for (const d of DYNAMIC) {
      expect(d.keys.filter((k) => !(k in en)), `${d.template} produces a missing key`).toEqual([]);
      const under = enKeys.filter((k) => k.startsWith(d.prefix));
      // keys that share the prefix but no template produces are only allowed if the code names them
      const extra = under.filter((k) => !produced.has(k) && !usedByName(k));
      expect(extra, `keys under ${d.prefix} that no code produces`).toEqual([]);
    }
    // the prefixes no static key shares: exactly the template's keys
    for (const prefix of ['export.title.', 'csv.units.', 'step.caption', 'step.sphereCaption', 'measure.', 'error.y.', 'prec.preset.', 'embed.figure.', 'a11y.n.', 'a11y.live.pieces.', 'count.', 'family.']) {
      const want = [...new Set(DYNAMIC.filter((d) => d.prefix === prefix).flatMap((d) => d.keys))].sort();
      expect(enKeys.filter((k) => k.startsWith(prefix)).sort(), prefix).toEqual(want);
    }
  });

  it('every English key is used in src/, by name or through a documented template', () => {
    const unused = enKeys.filter((k) => !usedByName(k) && !produced.has(k));
    expect(unused).toEqual([]);
  });
});
