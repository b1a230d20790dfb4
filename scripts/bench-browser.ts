/**
 * npm run bench:browser: interaction and load budgets in Chromium (numbers, not a test).
 * - Drags A around the circle for 5 s with a mouse moving at 60 Hz, then plays the animation for 5 s,
 *   every view of the first screen live, recording the main-thread time of each store update (?perf) and
 *   every long task.
 * - The same on the sphere view (A dragged on the canvas from its marker round a loop).
 * - Time from navigation to the first drawn figure on loopback.
 * - Lighthouse (performance, accessibility, best practices), mobile and desktop presets.
 * `npm run bench:browser -- --quick` measures the interaction only (no load times, no Lighthouse); `--runs N`
 * repeats each interaction scenario N times (3 by default) and pools the updates.
 */
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import type { Page } from 'playwright-core';
import { BROWSER_ARGS, CHROMIUM, launch, serve } from '../tests/browser/harness';

const { url, server } = await serve(process.env.BENCH_DIST ?? 'dist'); // BENCH_DIST: measure another build
const browser = await launch();

const stats = (xs: number[]) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p: number) => s[Math.min(s.length - 1, Math.floor(p * s.length))] ?? Number.NaN;
  return { n: s.length, p50: q(0.5), p95: q(0.95), max: s[s.length - 1] ?? Number.NaN };
};

async function open(hash: string): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  await context.addInitScript('globalThis.__name = globalThis.__name || ((f) => f);');
  const page = await context.newPage();
  await page.addInitScript(() => {
    const w = window as unknown as { __long: number[] };
    w.__long = [];
    new PerformanceObserver((list) => { for (const e of list.getEntries()) w.__long.push(e.duration); }).observe({ type: 'longtask', buffered: true });
  });
  await page.goto(`${url}?perf${hash}`);
  await page.waitForSelector('#app[data-lesson="ready"]');
  return page;
}

const take = (page: Page) => page.evaluate(() => {
  const w = window as unknown as { __perf: number[]; __long: number[] };
  const out = { updates: w.__perf.splice(0), long: w.__long.splice(0) };
  return out;
});

/**
 * A drag as a mouse makes it: button down on the point, then a move every 1/60 s for `seconds` (trusted
 * events through CDP, sent at the display's rate without waiting for each to be acknowledged, as a real
 * pointer does; awaiting Playwright's round trip for every move gave only ~20 moves per second).
 */
async function drag(page: Page, from: { x: number; y: number }, at: (s: number) => { x: number; y: number }, seconds: number) {
  const cdp = await page.context().newCDPSession(page);
  const mouse = (type: 'mousePressed' | 'mouseMoved' | 'mouseReleased', p: { x: number; y: number }) =>
    cdp.send('Input.dispatchMouseEvent', { type, x: p.x, y: p.y, button: 'left', buttons: type === 'mouseReleased' ? 0 : 1, clickCount: 1 });
  await mouse('mouseMoved', from);
  await mouse('mousePressed', from);
  const sent: Array<Promise<unknown>> = [];
  const start = Date.now();
  for (let k = 1; Date.now() - start < seconds * 1000; k++) {
    sent.push(mouse('mouseMoved', at((Date.now() - start) / 1000)));
    const wait = start + (k * 1000) / 60 - Date.now();
    if (wait > 0) await new Promise((r) => setTimeout(r, wait));
  }
  await Promise.all(sent);
  await mouse('mouseReleased', at(seconds));
  await cdp.detach();
}

async function dragCircle(page: Page, seconds: number) {
  const c = (await page.locator('.unit-circle').boundingBox())!;
  const cx = c.x + c.width / 2;
  const cy = c.y + c.height / 2;
  const r = c.width / 2;
  // A starts at 0° and goes once around the circle (past B, through small Ω where the lens shows)
  await drag(page, { x: cx + r, y: cy }, (t) => {
    const a = (2 * Math.PI * t) / seconds;
    return { x: cx + r * Math.cos(a), y: cy - r * Math.sin(a) };
  }, seconds);
}

async function dragSphere(page: Page, seconds: number) {
  const a = (await page.locator('[data-handle3d="A"]').boundingBox())!;
  const c = (await page.locator('.figure-host canvas').boundingBox())!;
  const from = { x: a.x + a.width / 2, y: a.y + a.height / 2 };
  const mid = { x: c.x + c.width / 2, y: c.y + c.height / 2 };
  // from A's marker round a loop over the front of the sphere, a fifth of the canvas across
  const rad = Math.min(c.width, c.height) / 5;
  await drag(page, from, (t) => {
    const u = Math.min(1, t / 0.5); // first half a second: from A to the loop
    const ang = (2 * Math.PI * t) / seconds;
    const lx = mid.x + rad * Math.cos(ang);
    const ly = mid.y - rad * Math.sin(ang);
    return { x: from.x + (lx - from.x) * u, y: from.y + (ly - from.y) * u };
  }, seconds);
}

async function play(page: Page, seconds: number) {
  await page.evaluate(() => (window as unknown as { __app: { store: { set(p: object): void } } }).__app.store.set({ t: 0, speed: 0.25 }));
  await page.click('[data-action="play"]');
  await page.waitForTimeout(seconds * 1000);
  await page.click('[data-action="play"]');
}

const quick = process.argv.includes('--quick');
// Each scenario runs RUNS times on a fresh page; the table pools the updates of all runs (one 5-second drag
// on a 2-core machine is a few hundred updates, and where the scheduler happens to pause the main thread
// moves its p95 by a millisecond or more from run to run), and lists each run's p95 after it.
const runsArg = process.argv.indexOf('--runs');
const RUNS = runsArg > 0 ? Math.max(1, Number(process.argv[runsArg + 1]) || 1) : 3;
type Sample = { updates: number[]; long: number[] };
const pooled = new Map<string, Sample[]>();
const add = (what: string, d: Sample) => { const l = pooled.get(what) ?? []; l.push(d); pooled.set(what, l); };

const SCENES = [
  { name: 'circle', hash: '#a=0&b=120&t=0.25', ready: null, drag: dragCircle },
  { name: 'sphere', hash: '#view=sphere&t=0', ready: '.figure-host[data-loaded="sphere"]', drag: dragSphere },
] as const;
for (let run = 0; run < RUNS; run++) {
  for (const scene of SCENES) {
    const page = await open(scene.hash);
    if (scene.ready) await page.waitForSelector(scene.ready);
    await page.waitForTimeout(500);
    await take(page);
    await scene.drag(page, 5);
    add(`${scene.name}: drag A for 5 s`, await take(page));
    await play(page, 5);
    add(`${scene.name}: play for 5 s`, await take(page));
    await page.context().close();
  }
}
// Where a slow update's time goes: one more circle drag under a trace, comparing each animation frame's
// wall time with the CPU time its thread actually ran (a frame whose wall time is far above its CPU time was
// paused by the scheduler for other threads: raster, compositor, GPU process, on two cores).
let sched = '';
{
  const page = await open('#a=0&b=120&t=0.25');
  await page.waitForTimeout(500);
  await browser.startTracing(page, { categories: ['devtools.timeline'] });
  await dragCircle(page, 5);
  const buf = await browser.stopTracing();
  await page.context().close();
  const events = (JSON.parse(buf.toString()) as { traceEvents: Array<{ name: string; ph: string; dur?: number; tdur?: number }> }).traceEvents;
  const frames = events.filter((e) => e.name === 'FireAnimationFrame' && e.ph === 'X' && e.dur !== undefined && e.tdur !== undefined);
  const wall = stats(frames.map((f) => f.dur! / 1000));
  const cpu = stats(frames.map((f) => f.tdur! / 1000));
  const ran = frames.reduce((a, f) => a + f.tdur!, 0) / frames.reduce((a, f) => a + f.dur!, 0);
  const paused = frames.filter((f) => f.dur! - f.tdur! > 1000).length;
  sched = `\nCircle drag under a trace (${frames.length} animation frames): wall p50 ${wall.p50.toFixed(2)} / p95 ${wall.p95.toFixed(2)} ms, CPU p50 ${cpu.p50.toFixed(2)} / p95 ${cpu.p95.toFixed(2)} ms; the main thread ran ${(ran * 100).toFixed(0)} % of the frames' wall time, ${paused} frames were paused over 1 ms by the scheduler`;
}
const rows: string[] = [];
for (const [what, runs] of pooled) {
  const s = stats(runs.flatMap((r) => r.updates));
  const long = runs.flatMap((r) => r.long);
  const each = runs.map((r) => stats(r.updates).p95.toFixed(1)).join(' · ');
  rows.push(`| ${what.padEnd(34)} | ${String(s.n).padStart(7)} | ${s.p50.toFixed(2).padStart(6)} | ${s.p95.toFixed(2).padStart(6)} | ${s.max.toFixed(2).padStart(6)} | ${String(long.length).padStart(10)} | ${(long.length ? Math.max(...long) : 0).toFixed(0).padStart(12)} | ${each.padEnd(17)} |`);
}
// Time to the first drawn figure, over 10 loads.
const firsts: number[] = [];
const fcps: number[] = [];
for (let i = 0; i < (quick ? 0 : 10); i++) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  await page.goto(`${url}#a=0&b=120`);
  await page.waitForSelector('#app[data-ready="true"]');
  await page.waitForTimeout(100);
  const [fig, fcp] = await page.evaluate(() => [performance.getEntriesByName('figure-drawn')[0]?.startTime ?? Number.NaN,
    performance.getEntriesByName('first-contentful-paint')[0]?.startTime ?? Number.NaN]);
  firsts.push(fig!);
  fcps.push(fcp!);
  await context.close();
}
await browser.close();

// Lighthouse, against the same loopback server.
const chrome = quick ? null : await chromeLauncher.launch({ chromePath: CHROMIUM, chromeFlags: ['--headless=new', ...BROWSER_ARGS] });
const lh: string[] = [];
for (const preset of quick ? [] : ['mobile', 'desktop'] as const) {
  const result = await lighthouse(url, { port: chrome!.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility', 'best-practices'] },
    preset === 'desktop' ? (desktopConfig as never) : undefined);
  const c = result!.lhr.categories;
  const score = (k: string) => Math.round((c[k]?.score ?? 0) * 100);
  const audits = result!.lhr.audits;
  lh.push(`| Lighthouse ${preset.padEnd(7)} | ${String(score('performance')).padStart(11)} | ${String(score('accessibility')).padStart(13)} | ${String(score('best-practices')).padStart(14)} | ${audits['first-contentful-paint']?.displayValue ?? ''} | ${audits['largest-contentful-paint']?.displayValue ?? ''} | ${audits['total-blocking-time']?.displayValue ?? ''} |`);
  for (const k of ['performance', 'accessibility', 'best-practices']) {
    if (score(k) < 100) {
      const failing = Object.values(audits).filter((a) => a.score !== null && a.score < 0.9 && c[k]!.auditRefs.some((r) => r.id === a.id && r.weight > 0)).map((a) => a.id);
      if (failing.length) lh.push(`  (${preset} ${k} below 100: ${failing.join(', ')})`);
    }
  }
}
await chrome?.kill();
server.close();

console.log(`\nMain-thread time per store update (ms), ${RUNS} runs pooled; long tasks (> 50 ms)`);
console.log('| scenario                           | updates |    p50 |    p95 |    max | long tasks | longest (ms) | p95 of each run   |');
console.log('|------------------------------------|---------|--------|--------|--------|------------|--------------|-------------------|');
for (const r of rows) console.log(r);
console.log(sched);
const f = stats(firsts);
const p = stats(fcps);
if (!quick) console.log(`\nNavigation to first drawn figure (10 loads, loopback): median ${f.p50.toFixed(0)} ms, max ${f.max.toFixed(0)} ms (goal ≤ 1000 ms); first contentful paint median ${p.p50.toFixed(0)} ms`);
if (!quick) console.log('\n| run                | performance | accessibility | best practices | FCP | LCP | TBT |');
if (!quick) console.log('|--------------------|-------------|---------------|----------------|-----|-----|-----|');
for (const l of lh) console.log(l);
