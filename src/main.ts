/**
 * Entry point: read the link, create the one store, mount every view. Data flows one way:
 * intent (pointer, key, slider, clock) → store.set → derive → views.
 */
import './styles.css';
import { installPalette } from './methods/palette';
import { browserLang, tr } from './i18n';
import { DEFAULTS, decodeHash, type Lang, type State } from './state/schema';
import { createStore, type Store } from './state/store';
import { createModelSource, type ModelSource } from './state/model';
import { pinsFromLink } from './state/intents';
import { mountViewTabs } from './views/tabs';
import { mountClassroom } from './views/classroom';
import { mountControls, mountPlayer } from './views/controls';
import { el } from './ui/dom';
import { mountNotices } from './views/notices';
import { mountSteps } from './views/steps';
import { mountPresentation } from './views/presentation';
import { mountDeltaPlot, mountErrorPlot } from './views/plotViews';
import { mountReadouts } from './views/readouts';
import { mountSubdivision } from './views/subdivision';
import { mountUrlSync, reportRejections } from './views/urlSync';
import { mountLegend, mountHeader } from './views/header';
import { mountFigureExport } from './views/figureExport';
import { mountEmbedApi } from './embed/api';
import { embedView, mountEmbed } from './embed/embed';
import { mountPrint } from './embed/print';
import { mountShare } from './embed/share';
import './embed/embed.css';
import './embed/print.css';
import { mountTourLauncher } from './lesson/launcher';
import { mountA11y, type A11y } from './a11y';

export interface App { store: Store; model: ModelSource; dispose(): void; debug: ReturnType<typeof mountViewTabs>['debug']; a11y?: A11y }

/**
 * The stage takes the screen's height less the header's: the header's real height (a Ukrainian tagline or a
 * projector's larger type can wrap it onto a second row) goes into --header-now for the stage to subtract.
 */
function measureHeader(header: HTMLElement): () => void {
  if (typeof ResizeObserver !== 'function') return () => {};
  const ro = new ResizeObserver(() => {
    document.documentElement.style.setProperty('--header-now', `${Math.ceil(header.getBoundingClientRect().height)}px`);
  });
  ro.observe(header);
  return () => { ro.disconnect(); document.documentElement.style.removeProperty('--header-now'); };
}

export function startApp(root: HTMLElement): App {
  installPalette();
  const { patch, rejected } = decodeHash(location.hash);
  const opened: State = { ...DEFAULTS, lang: browserLang(), ...patch };
  // a hidden view whose pair the link sets at another Ω keeps that pair when first shown (intents.ts)
  // issue 15: an embed shows one figure; the sphere and rotation figures need their view
  const initial: State = { ...opened, pinned: pinsFromLink(patch, opened), view: embedView(opened.embed) ?? opened.view };
  // ?perf records how long each update takes on the main thread (npm run bench:browser reads it).
  const perf: number[] | null = /[?&]perf\b/.test(location.search) ? ((window as unknown as { __perf: number[] }).__perf = [] as number[]) : null;
  const store = createStore(initial, undefined, perf ? (ms) => { perf.push(ms); } : undefined);
  // the derive stage subscribes first: every view below draws the model it builds once per flush
  const model = createModelSource(store);

  const noticeHost = el('div', { class: 'notice-host' });
  const notices = mountNotices(noticeHost, store);
  reportRejections(notices, rejected);
  const reduced = () => matchMedia('(prefers-reduced-motion: reduce)').matches;
  // What both layouts share: the link, the clock, the page's language and title, the embedding API.
  const services = [
    mountUrlSync(store, notices),
    mountPlayer(store, reduced),
    store.subscribe((s, changed) => {
      if (changed.has('lang')) {
        document.documentElement.lang = s.lang;
        document.title = tr(s.lang, 'app.title');
      }
    }),
    mountEmbedApi(store),
  ];
  document.documentElement.lang = initial.lang;
  document.title = tr(initial.lang, 'app.title');
  const stopAll = (ds: Array<() => void>) => () => { ds.forEach((d) => d()); services.forEach((d) => d()); notices.dispose(); model.dispose(); };

  if (initial.embed !== 'none') {
    root.replaceChildren(noticeHost);
    const embed = mountEmbed(root, store, model, notices);
    root.dataset.ready = 'true';
    return { store, model, debug: embed.debug, dispose: stopAll([embed.dispose]) };
  }

  const header = el('header', { class: 'top' });
  const stage = el('main', { class: 'stage', id: 'stage' });
  const colFigure = el('section', { class: 'col col-figure' });
  const colPlots = el('section', { class: 'col col-plots' });
  // the landmarks' names follow the language like every other text
  const nameRegions = (lang: Lang) => {
    colFigure.setAttribute('aria-label', tr(lang, 'region.figure'));
    colPlots.setAttribute('aria-label', tr(lang, 'region.plots'));
    colPanel.setAttribute('aria-label', tr(lang, 'region.panel'));
  };
  const colPanel = el('aside', { class: 'col col-panel' });
  stage.append(colFigure, colPlots, colPanel);
  nameRegions(initial.lang);
  const lessonHost = el('div', { class: 'lesson-host' });
  // the guided tour's strip (issue 12), filled by the lesson once it has loaded
  const tourHost = el('div', { class: 'tour-host' });
  root.replaceChildren(header, noticeHost, tourHost, stage, lessonHost);

  const figureHost = el('div', { class: 'figure-host' });
  colFigure.append(figureHost);
  const tabs = mountViewTabs(figureHost, store, model, notices);
  const tabRow = el('div', { class: 'tab-row' });
  tabRow.append(tabs.element);
  colFigure.prepend(tabRow);
  let a11y: A11y | undefined;
  const disposers = [
    mountHeader(header, store),
    mountClassroom(header.querySelector('.tools')!, tabRow, store, notices),
    mountTourLauncher(header.querySelector('.tools')!, store),
    tabs.dispose,
    mountSteps(colFigure, store),
    mountPresentation(colPlots, header.querySelector('.tools')!, store),
    mountControls(colFigure, store),
    mountLegend(colFigure.appendChild(el('div', { class: 'figure-foot' })), store),
    mountFigureExport(colFigure.querySelector<HTMLElement>('.figure-foot')!, figureHost, model),
    mountDeltaPlot(colPlots, model),
    mountErrorPlot(colPlots, store, model),
    mountReadouts(colPanel, model),
    mountSubdivision(colPanel, store, model, notices),
    // issue 14: the skip link, the live sentence, Describe and listen (last in the panel, after the
    // subdivision: at 1280×720 the readouts and the whole subdivision panel stay on screen)
    (a11y = mountA11y({ root, panel: colPanel, figure: () => document.getElementById('figure-panel') }, store, model)).dispose,
    mountShare(header.querySelector('.tools')!, store, notices),
    mountPrint(root, store),
    store.subscribe((s, changed) => { if (changed.has('lang')) nameRegions(s.lang); }),
    measureHeader(header),
  ];
  root.dataset.ready = 'true';
  requestAnimationFrame(() => performance.mark('figure-drawn'));
  // The lesson (with KaTeX) is below the fold: load it after the figures are on screen.
  let disposeLesson: (() => void) | null = null;
  let stopped = false;
  let loading: Promise<void> | null = null;
  const loadLesson = () => (loading ??= Promise.all([import('./lesson/lesson'), import('./lab/lab')]).then(async ([m, lab]) => {
    if (stopped) return;
    const lesson = m.mountLesson(lessonHost, store, model, tourHost);
    const stopLab = lab.mountLab(lessonHost.querySelector('.lesson') ?? lessonHost, store);
    disposeLesson = () => { stopLab(); lesson.dispose(); };
    await lesson.typeset;
    if (!stopped) root.dataset.lesson = 'ready';
  }));
  // when the browser is idle (or after 1.5 s at the latest), so the first screen paints first; at once when a
  // link opens the tour or an exercise, or the reader starts the tour
  const wantsLesson = (s: Readonly<State>) => s.tour > 0 || s.ex !== '';
  if (wantsLesson(initial)) void loadLesson();
  else if (typeof requestIdleCallback === 'function') requestIdleCallback(() => void loadLesson(), { timeout: 1500 });
  else setTimeout(() => void loadLesson(), 200);
  const offLesson = store.subscribe((s) => { if (wantsLesson(s)) void loadLesson(); });
  disposers.push(offLesson);
  disposers.push(() => { stopped = true; disposeLesson?.(); });
  return { store, model, debug: tabs.debug, a11y, dispose: stopAll(disposers) };
}

const root = document.getElementById('app');
if (root) {
  const app = startApp(root);
  (window as unknown as { __app?: App }).__app = app;
}
