/**
 * The lesson in the real app (issue 12): tour= and ex= links, Next/Back and the link, taking over and
 * "Back to the tour", exercises answered right and wrong (data-exercise-status), progress kept in
 * localStorage across a reload and cleared, a state exercise checked from the figure, and the teacher's notes
 * printing on their own.
 */
import { describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { chromiumAvailable, openPage } from './harness';
import { browserSuite } from './suite';
import { PROGRESS_KEY } from '../../src/lesson/progress';
import { EXERCISES } from '../../src/lesson/exercises';
import { LESSONS } from '../../src/lesson/lesson';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

function pdftotextAvailable(): boolean {
  try { execFileSync('pdftotext', ['-v'], { stdio: 'ignore' }); return true; } catch { return false; }
}

const run = chromiumAvailable();
const suite = browserSuite(run);

type W = { __app: { store: { get(): Record<string, unknown>; set(p: Record<string, unknown>): void } } };
const state = (page: Page) => page.evaluate(() => (window as unknown as W).__app.store.get());
const lessonReady = (page: Page) => page.waitForSelector('#app[data-lesson="ready"]');
const status = (page: Page, id: string) => page.getAttribute(`[data-exercise="${id}"]`, 'data-exercise-status');
const answer = async (page: Page, id: string, text: string) => {
  await page.fill(`#ex-${id}-input`, text);
  await page.click(`[data-exercise="${id}"] [data-action="ex-check"]`);
};

describe.runIf(run)('guided tour', () => {
  it('tour=4 opens step 4 with its scene; Next and Back move the step and the link', async () => {
    // wide enough for the row of step numbers (hidden below 1500 px)
    const { page, errors } = await openPage(suite.browser, `${suite.base}#tour=4&b=30&t=0.9`, { width: 1600, height: 900 });
    await lessonReady(page);
    await page.waitForSelector('.tour[data-tour-step="4"]');
    expect(await page.locator('.tour-count').textContent()).toBe('Tour, step 4 of 9');
    expect(await page.locator('#tour-title').textContent()).toBe('The lag δ(t) (Fig. 2)');
    await page.waitForFunction(() => (window as unknown as W).__app.store.get().b === 120);
    expect(await state(page)).toMatchObject({ tour: 4, b: 120, t: 0.25, view: 'circle' });
    expect(await page.locator('#delta-plot[data-tour-highlight]').count()).toBe(1);
    expect(await page.locator('.tour-exploring').isHidden()).toBe(true);
    await page.click('[data-action="tour-next"]');
    await page.waitForSelector('.tour[data-tour-step="5"]');
    await page.waitForFunction(() => location.hash.includes('tour=5'));
    expect(await page.locator('#error-plot[data-tour-highlight]').count()).toBe(1);
    expect(await page.locator('#delta-plot[data-tour-highlight]').count()).toBe(0);
    await page.click('[data-action="tour-back"]');
    await page.waitForSelector('.tour[data-tour-step="4"]');
    await page.click('[data-tour-dot="7"]');
    await page.waitForSelector('.tour[data-tour-step="7"]');
    expect(await state(page)).toMatchObject({ tour: 7, a: 0, b: 120, tol: 2, method: 'bisect', subdivision: true });
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the reader takes over by dragging, and "Back to the tour" sets the scene again', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#tour=5`);
    await lessonReady(page);
    await page.waitForSelector('.tour[data-tour-step="5"]');
    const b = (await page.locator('[data-point="B"]').boundingBox())!;
    await page.mouse.move(b.x + b.width / 2, b.y + b.height / 2);
    await page.mouse.down();
    await page.mouse.move(b.x - 50, b.y + 60, { steps: 6 });
    await page.mouse.up();
    await page.waitForSelector('.tour-exploring:not([hidden])');
    expect((await state(page)).b).not.toBe(120);
    expect(await page.locator('[data-tour-highlight]').count()).toBe(0);
    await page.click('[data-action="tour-resume"]');
    await page.waitForSelector('.tour-exploring[hidden]', { state: 'attached' });
    expect(await state(page)).toMatchObject({ tour: 5, b: 120 });
    await page.click('[data-action="tour-close"]');
    await page.waitForSelector('.tour[hidden]', { state: 'attached' });
    expect((await state(page)).tour).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('starts from the header and speaks Ukrainian', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=uk&b=60`);
    await page.click('[data-action="tour-start"]');
    await page.waitForSelector('.tour[data-tour-step="1"]');
    expect(await page.locator('.tour-count').textContent()).toBe('Пояснення, крок 1 з 9');
    expect((await state(page)).b).toBe(120);
    await page.click('[data-action="tour-next"]');
    await page.waitForSelector('.tour[data-tour-step="2"]');
    expect(await page.locator('#tour-title').textContent()).toBe('Побудова (рис. 1)');
    expect(errors).toEqual([]);
    await page.context().close();
  });
});

describe.runIf(run)('exercises', () => {
  it('ex= opens one exercise; a wrong and a right answer set data-exercise-status; progress survives a reload and is cleared', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#ex=halvings`);
    await lessonReady(page);
    const card = page.locator('[data-exercise="halvings"]');
    await page.waitForFunction(() => {
      const r = document.querySelector('[data-exercise="halvings"]')!.getBoundingClientRect();
      return r.top >= 0 && r.top < innerHeight;
    });
    expect(await status(page, 'halvings')).toBe(null);
    await answer(page, 'halvings', '4');
    expect(await status(page, 'halvings')).toBe('incorrect');
    expect(await card.locator('.ex-feedback').textContent()).toContain('number of pieces');
    await answer(page, 'halvings', 'two');
    expect(await status(page, 'halvings')).toBe('incorrect'); // an unreadable answer is not an attempt
    expect(await card.locator('.ex-feedback').textContent()).toContain('not a number');
    await answer(page, 'halvings', '2');
    expect(await status(page, 'halvings')).toBe('correct');
    await answer(page, 'delta-quarter', '0,0833');
    expect(await status(page, 'delta-quarter')).toBe('correct');
    await page.click('#ex-ahead-behind');
    await page.click('[data-exercise="ahead"] [data-action="ex-check"]');
    expect(await status(page, 'ahead')).toBe('incorrect');
    expect(await page.locator('[data-exercise-summary]').textContent()).toBe('Solved: 2 of 10');
    const stored = JSON.parse((await page.evaluate((k) => localStorage.getItem(k), PROGRESS_KEY))!);
    expect(stored).toEqual({ halvings: { status: 'correct', answer: '2' }, 'delta-quarter': { status: 'correct', answer: '0,0833' }, ahead: { status: 'incorrect', answer: 'behind' } });

    await page.reload();
    await lessonReady(page);
    expect(await status(page, 'halvings')).toBe('correct');
    expect(await status(page, 'ahead')).toBe('incorrect');
    expect(await page.inputValue('#ex-delta-quarter-input')).toBe('0,0833');
    expect(await page.isChecked('#ex-ahead-behind')).toBe(true);
    // the language changes: the same verdicts, in Ukrainian
    await page.selectOption('#lang', 'uk');
    await page.waitForFunction(() => document.querySelector('[data-exercise-summary]')?.textContent === 'Розв’язано: 2 з 10');
    expect(await status(page, 'halvings')).toBe('correct');
    expect(await page.locator('[data-exercise="halvings"] .ex-feedback').textContent()).toContain('поділи');

    await page.click('[data-action="ex-clear"]');
    expect(await page.locator('[data-exercise-status]').count()).toBe(0);
    expect(await page.evaluate((k) => localStorage.getItem(k), PROGRESS_KEY)).toBe(null);
    await page.reload();
    await lessonReady(page);
    expect(await page.locator('[data-exercise-status]').count()).toBe(0);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('a state exercise: set up the figure, reach ε = 1 % and check it from the strip', async () => {
    const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=uk`);
    await lessonReady(page);
    await page.click('[data-exercise="eps-one"] [data-action="ex-setup"]');
    await page.waitForSelector('.tour[data-mode="exercise"]');
    expect(await state(page)).toMatchObject({ ex: 'eps-one', b: 90, tour: 0 });
    await page.click('.tour [data-action="ex-check-figure"]');
    expect(await status(page, 'eps-one')).toBe('incorrect');
    expect(await page.locator('.tour .ex-feedback').textContent()).toContain('завеликий');
    // move B with the keyboard, 10° a press with Shift, 1° without, from 90° to 45°: within ±0.5° of 44.55°
    await page.focus('[data-handle="B"]');
    for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowLeft');
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowLeft');
    await page.waitForFunction(() => (window as unknown as W).__app.store.get().b === 45);
    await page.waitForFunction(() => document.querySelector('[data-tour-live]')?.textContent?.includes('45,0°'));
    await page.click('.tour [data-action="ex-check-figure"]');
    expect(await status(page, 'eps-one')).toBe('correct');
    expect(await page.locator('.tour .ex-feedback').textContent()).toContain('44,6°');
    await page.click('.tour [data-action="tour-close"]');
    expect((await state(page)).ex).toBe('');
    expect(errors).toEqual([]);
    await page.context().close();
  });

  it('the teacher’s notes list every answer and print on their own', async () => {
    const { page, errors } = await openPage(suite.browser, suite.base);
    await lessonReady(page);
    expect(await page.locator('.teacher-answers [data-answer]').count()).toBe(10);
    expect(await page.locator('[data-answer="halvings"] .teacher-answer').textContent()).toBe('2');
    expect(await page.locator('[data-answer="delta-quarter"] .teacher-answer').textContent()).toBe('0.0833');
    await page.evaluate(() => document.documentElement.classList.add('print-teacher'));
    await page.emulateMedia({ media: 'print' });
    expect(await page.locator('#stage').isVisible()).toBe(false);
    expect(await page.locator('#lesson-exercises').isVisible()).toBe(false);
    expect(await page.locator('#lesson-teacher').isVisible()).toBe(true);
    expect(await page.locator('#lesson-teacher [data-action="print-teacher"]').isVisible()).toBe(false);
    expect(errors).toEqual([]);
    await page.context().close();
  });

  for (const lang of ['en', 'uk'] as const) {
    it(`the answers are collapsed on screen and open on paper (${lang})`, async () => {
      const { page, errors } = await openPage(suite.browser, `${suite.base}#lang=${lang}`);
      await lessonReady(page);
      const T = LESSONS[lang].teacher;
      const key = page.locator('#lesson-teacher details[data-teacher-key]');
      const answer = page.locator('[data-answer="halvings"] .teacher-answer');
      const summary = key.locator('summary');
      /** Rendered and painted: checkVisibility() also sees a closed <details>' content-visibility: hidden. */
      const shown = async (l: typeof answer) => (await l.isVisible()) && (await l.evaluate((e) => e.checkVisibility()));
      // on screen: only the summary shows; a student scrolling the lesson sees no answer
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      expect(await summary.textContent()).toBe(T.answersShow);
      await summary.scrollIntoViewIfNeeded();
      expect(await summary.isVisible()).toBe(true);
      expect(await shown(answer)).toBe(false);
      expect(await page.locator('.teacher-answers').evaluate((e) => e.getBoundingClientRect().height)).toBe(0);
      // print media (no beforeprint: the stylesheet alone opens them), in the teacher's print
      await page.evaluate(() => document.documentElement.classList.add('print-teacher'));
      await page.emulateMedia({ media: 'print' });
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      expect(await shown(answer)).toBe(true);
      expect(await page.locator('.teacher-answers [data-answer]').evaluateAll((li) => li.filter((e) => e.checkVisibility() && e.getBoundingClientRect().height > 0).length)).toBe(10);
      expect(await summary.isVisible()).toBe(false);
      await page.emulateMedia({ media: 'screen' });
      await page.evaluate(() => document.documentElement.classList.remove('print-teacher'));
      expect(await shown(answer)).toBe(false);
      // the teacher's Print button: the answers are open while the page prints, and closed again after
      await page.evaluate(() => {
        const w = window as unknown as { print(): void; __printed?: { open: boolean; teacher: boolean } };
        w.print = () => {
          w.__printed = { open: (document.querySelector('details[data-teacher-key]') as HTMLDetailsElement).open, teacher: document.documentElement.classList.contains('print-teacher') };
        };
      });
      await page.locator('#lesson-teacher [data-action="print-teacher"]').click();
      expect(await page.evaluate(() => (window as unknown as { __printed?: unknown }).__printed)).toEqual({ open: true, teacher: true });
      await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      // the browser's own Print (beforeprint) opens them too; one the reader opened stays open afterwards
      await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(true);
      await page.evaluate(() => window.dispatchEvent(new Event('afterprint')));
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      await summary.click();
      expect(await shown(answer)).toBe(true);
      await page.evaluate(() => { window.dispatchEvent(new Event('beforeprint')); window.dispatchEvent(new Event('afterprint')); });
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(true);
      // and the PDF of the teacher's print has every answer in it
      await page.locator('#lesson-teacher [data-action="print-teacher"]').click(); // adds print-teacher; print is stubbed
      await summary.click(); // closed again: the PDF must open it by itself
      expect(await key.evaluate((d) => (d as HTMLDetailsElement).open)).toBe(false);
      await page.emulateMedia({ media: null }); // page.pdf prints with the print media unless told otherwise
      const pdf = await page.pdf({ format: 'A4' });
      if (pdftotextAvailable()) {
        const dir = mkdtempSync(join(tmpdir(), 'teacher-'));
        writeFileSync(join(dir, 't.pdf'), pdf);
        const text = execFileSync('pdftotext', [join(dir, 't.pdf'), '-']).toString().replace(/\s+/g, ' ');
        rmSync(dir, { recursive: true, force: true });
        expect(text).toContain(T.answersTitle);
        expect(text).not.toContain(T.answersShow);
        const flat = (x: string) => x.replace(/\s+/g, ' ').trim();
        for (const ex of EXERCISES) expect(text, ex.id).toContain(flat(LESSONS[lang].exercises.items[ex.id].title));
        const answers = await page.locator('.teacher-answer').allTextContents();
        expect(answers).toHaveLength(EXERCISES.length);
        for (const a of answers) expect(text).toContain(flat(a).slice(0, 20));
      }
      expect(errors).toEqual([]);
      await page.context().close();
    });
  }
});
