/** Keyed strings and number formatting for English and Ukrainian; the language is a store key like any other. */
import { en, type MessageKey } from './en';
import { uk } from './uk';
import { LANGS, readTyped, type Lang, type NumberRead } from '../state/schema';

export type { MessageKey };
export const LOCALES: Record<Lang, Record<MessageKey, string>> = { en, uk };

/**
 * Everything else a language needs, in one record per language (the compiler refuses a language that is
 * missing here): its own name for the language menu, the Intl locale for numbers and plurals, its decimal
 * mark, the space between a number and the % sign (Ukrainian typesetting keeps "9,12 %" on one line with a
 * no-break space), and the browser language tags that choose it.
 */
export const LANGUAGES: Record<Lang, { name: string; intl: string; decimal: '.' | ','; percentSpace: ' ' | '\u00a0'; match: RegExp }> = {
  en: { name: 'English', intl: 'en-GB', decimal: '.', percentSpace: ' ', match: /^en\b/i },
  uk: { name: 'Українська', intl: 'uk-UA', decimal: ',', percentSpace: '\u00a0', match: /^uk\b/i },
};

/** n followed by the % sign, spaced as the language sets it. */
export const withPercent = (lang: Lang, n: string): string => `${n}${LANGUAGES[lang].percentSpace}%`;


/** Each message split once into literal text and {placeholder} names: [text, name, text, name, text…]. */
const compiled = new Map<string, string[]>();

/** Translate key in lang, filling {name} placeholders from vars (values are inserted as plain text). */
export function tr(lang: Lang, key: MessageKey, vars: Record<string, string | number> = {}): string {
  const s = LOCALES[lang][key] ?? en[key];
  let parts = compiled.get(s);
  if (!parts) { parts = s.split(/\{(\w+)\}/); compiled.set(s, parts); }
  let out = parts[0]!;
  for (let i = 1; i < parts.length; i += 2) {
    const name = parts[i]!;
    out += (name in vars ? String(vars[name]) : `{${name}}`) + parts[i + 1]!;
  }
  return out;
}

const formatters = new Map<string, Intl.NumberFormat>();

/** A number with fixed fraction digits in the language's style (decimal comma in Ukrainian); never "NaN". */
export function fmt(lang: Lang, x: number, digits = 2): string {
  if (!Number.isFinite(x)) return '—';
  const id = `${lang}:${digits}`;
  let f = formatters.get(id);
  if (!f) {
    f = new Intl.NumberFormat(LANGUAGES[lang].intl, {
      minimumFractionDigits: digits, maximumFractionDigits: digits, useGrouping: false,
    });
    formatters.set(id, f);
  }
  if (x > 0) return f.format(x); // no sign to typeset, and it cannot read −0
  const s = f.format(x === 0 ? 0 : x).replace('-', '−');
  return s === '−0' || /^−0[.,]0*$/.test(s) ? s.slice(1) : s;
}

/** A fraction as a percentage, "9.12 %"; tiny values switch to scientific notation so they never read 0.00 %. */
export function pct(lang: Lang, x: number, digits = 2): string {
  if (!Number.isFinite(x)) return '—';
  const p = x * 100;
  if (p !== 0 && Math.abs(p) < 10 ** -digits) return withPercent(lang, sci(lang, p));
  return withPercent(lang, fmt(lang, p, digits));
}

/** Scientific notation with a real superscript exponent: 3.2·10⁻⁵. */
export function sci(lang: Lang, x: number, digits = 2): string {
  if (!Number.isFinite(x)) return '—';
  if (x === 0) return fmt(lang, 0, digits);
  let e = Math.floor(Math.log10(Math.abs(x)));
  let m = x / 10 ** e;
  // 9.96·10⁻⁵ rounds to 10.0·10⁻⁵: carry into the exponent instead
  if (Math.abs(Number(m.toFixed(Math.max(0, digits - 1)))) >= 10) { e += 1; m = x / 10 ** e; }
  return `${fmt(lang, m, digits - 1)}·${pow10(e)}`;
}

/** 10 to an integer power with a real superscript exponent: 10⁻⁴. */
export function pow10(e: number): string {
  return `10${String(Math.round(e)).replace('-', '⁻').replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!)}`;
}

/** An angle in degrees, switching to scientific notation below 0.001° so it never reads 0.000°. */
export function angleText(lang: Lang, deg: number, digits = 3): string {
  if (!Number.isFinite(deg)) return '—';
  return deg !== 0 && Math.abs(deg) < 10 ** -digits ? `${sci(lang, deg)}°` : degs(lang, deg, digits);
}

/** Degrees with a degree sign. */
export const degs = (lang: Lang, x: number, digits = 1): string => `${fmt(lang, x, digits)}°`;

/** The browser's preferred language among ours. */
export function browserLang(): Lang {
  const list = typeof navigator !== 'undefined' ? navigator.languages ?? [navigator.language] : [];
  for (const l of list) for (const lang of LANGS) if (LANGUAGES[lang].match.test(l)) return lang;
  return 'en';
}

// issue 11: typed numbers, plurals, angles that never round to a wrong value, subscripts

/**
 * Read a number as typed in `lang` (see readTyped: decimal comma or point, spaces, a trailing % or °).
 * "1,000" is refused as ambiguous in English; in Ukrainian the comma is the decimal mark and a space groups
 * thousands, so "1,000" there is one.
 */
export function readTypedIn(lang: Lang, text: string): NumberRead {
  const s = text.trim().replace(/^−/, '-');
  if (lang === 'uk' && /^[+-]?\d{1,3},\d{3}\s*[%°]?$/.test(s)) return readTyped(s.replace(',', '.'));
  return readTyped(s);
}

const pluralRules = new Map<Lang, Intl.PluralRules>();
export type PluralForm = 'one' | 'few' | 'many' | 'other';

/** The plural category of n in lang (Intl.PluralRules): en one/other; uk one/few/many/other. */
export function pluralForm(lang: Lang, n: number): PluralForm {
  let r = pluralRules.get(lang);
  if (!r) { r = new Intl.PluralRules(lang === 'uk' ? 'uk-UA' : 'en-GB'); pluralRules.set(lang, r); }
  const c = r.select(n);
  return c === 'one' || c === 'few' || c === 'many' ? c : 'other';
}

/** "1 piece", "2 pieces"; "1 частина", "2 частини", "5 частин": a count with its noun in the right form. */
export function countText(lang: Lang, noun: 'pieces' | 'halvings', n: number): string {
  return tr(lang, `count.${noun}.${pluralForm(lang, n)}` as MessageKey, { n: Number.isInteger(n) ? String(n) : fmt(lang, n, 1) });
}

/**
 * An angle Ω in degrees with enough digits that it never reads as a wrong special value: a non-zero angle
 * never reads 0°, one below 180° never reads 180° (and one below 360° never 360°). `digits` decimals
 * normally; more, up to 12, only when needed; trailing zeros beyond `digits` dropped.
 */
export function omegaText(lang: Lang, deg: number, digits = 2): string {
  if (!Number.isFinite(deg)) return '—';
  const special = [0, 180, 360];
  let d = digits;
  // only an angle within 10^−digits of a special value can read as it (rounding moves it by half that):
  // the others, nearly every Ω a drag passes, skip the formatting loop
  if (special.some((v) => Math.abs(deg - v) <= 10 ** -digits)) {
    const reads = (k: number) => Number(fmt('en', deg, k));
    while (d < 12 && special.some((v) => deg !== v && reads(d) === v)) d++;
  }
  let s = fmt(lang, deg, d);
  if (d > digits) s = s.replace(/0+$/, '');
  return `${s}°`;
}
