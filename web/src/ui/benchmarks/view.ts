// The Benchmarks view: the latest results of `npm run bench` (fetched from
// ./bench/latest.json, which the benchmark copies to web/public/bench/), their
// plots, and a button that runs the quick set live in the visitor's own browser,
// through window.easel, with the same measurement and plots as the benchmark.
import './benchmarks.css';
import { h } from '../dom';
import { registerBaselines } from './app-baseline';
import * as f from './format.js';
import { measureRow, type Row } from './measure.js';
import { PLANS, planRows, rendererNames } from './plan.js';
import { speedErrorPlot, timeTrianglesPlot } from './plots.js';
import type { BenchResult, HardCase } from './report';
import { ResultsTable } from './results-table';

type Source = 'latest' | 'live';

/** The plan a live run measures: the quick set, or one named in the page's address
 * (?bench-plan=tiny runs two rows, for checking the view itself). */
function livePlanName(): keyof typeof PLANS {
  const asked = new URLSearchParams(location.search).get('bench-plan');
  return asked && asked in PLANS ? (asked as keyof typeof PLANS) : 'quick';
}

async function fetchLatest(): Promise<BenchResult | null> {
  try {
    const response = await fetch(new URL('bench/latest.json', document.baseURI));
    return response.ok ? ((await response.json()) as BenchResult) : null;
  } catch {
    return null;
  }
}

function hardCaseSummary(cases: HardCase[] | undefined): HTMLElement | null {
  if (!cases?.length) return null;
  const rasters = [...new Set(cases.map((c) => c.raster))];
  return h(
    'p',
    { class: 'hard-cases' },
    'Hard cases: ',
    ...rasters.map((raster) => {
      const mine = cases.filter((c) => c.raster === raster);
      const measured = mine.filter((c) => c.holds !== null);
      const held = measured.filter((c) => c.holds).length;
      const failed = measured
        .filter((c) => !c.holds)
        .map((c) => c.case)
        .join(', ');
      const title =
        (failed ? `fails: ${failed}` : 'every measured case holds') +
        (measured.length < mine.length ? `; ${mine.length - measured.length} not measured` : '');
      return h('span', { class: failed ? 'chip failing' : 'chip', title }, `${raster} ${held}/${measured.length}`);
    }),
  );
}

/** Where results come from: "measured on Chromium 156 (headless), 2 cores, 17 Dec 2026,
 * commit abc1234, not in this browser · the full set, 100 rows". */
export function provenance(result: BenchResult): string {
  const parts = [`${f.browserName(result.browser, result.browserVersion)}`, `${result.cores} cores`];
  if (result.date)
    parts.push(new Date(result.date).toLocaleDateString('en-GB', { day: 'numeric', month: 'short', year: 'numeric' }));
  if (result.commit) parts.push(`commit ${result.commit.slice(0, 7)}${result.dirty ? ' with changes' : ''}`);
  const set = result.plan ? `the ${result.plan} set, ` : '';
  return `measured on ${parts.join(', ')}, not in this browser · ${set}${result.rows.length} rows`;
}

export class BenchmarksView {
  /** The dialog; put it anywhere in the page. */
  readonly element: HTMLDialogElement;
  /** The panel section with the button that opens the view. */
  readonly opener: HTMLElement;
  private readonly saveScene: () => () => Promise<void>;
  private readonly tabs = new Map<Source, HTMLButtonElement>();
  private readonly summary = h('div', { class: 'summary' });
  private readonly plots = h('div', { class: 'plots' });
  private readonly table = new ResultsTable();
  private readonly runButton: HTMLButtonElement;
  private readonly status = h('span', { class: 'status', role: 'status' });
  private readonly progress = h('progress', { max: 1, value: 0, hidden: true });
  private source: Source = 'latest';
  private latest: Promise<BenchResult | null> | null = null;
  private live: { rows: Row[]; planned: number; renderers: string[]; missing: string[]; note: string } | null = null;

  /** `saveScene()` remembers what the page shows, and returns a way back to it. */
  constructor(saveScene: () => () => Promise<void>) {
    this.saveScene = saveScene;
    registerBaselines();
    const close = h('button', { type: 'button', class: 'close', 'aria-label': 'Close the benchmarks' }, '×');
    close.addEventListener('click', () => this.element.close());
    const tabs = h('div', { class: 'tabs', role: 'tablist' });
    for (const [source, label] of [
      ['latest', 'Latest results'],
      ['live', 'In this browser'],
    ] as const) {
      const tab = h('button', { type: 'button', role: 'tab', class: 'tab', id: `bench-tab-${source}` }, label);
      tab.addEventListener('click', () => this.show(source));
      this.tabs.set(source, tab);
      tabs.append(tab);
    }
    this.runButton = h(
      'button',
      { type: 'button', class: 'run', id: 'bench-run' },
      `Run the ${livePlanName()} set here`,
    );
    this.runButton.addEventListener('click', () => void this.runLive());
    this.element = h(
      'dialog',
      { class: 'benchmarks', id: 'benchmarks', 'aria-labelledby': 'benchmarks-title' },
      h(
        'header',
        {},
        h(
          'div',
          { class: 'title' },
          h('h2', { id: 'benchmarks-title' }, 'Benchmarks'),
          h('p', {}, 'Speed against error: every renderer on the paper’s models, at 800 × 600'),
        ),
        tabs,
        h('div', { class: 'actions' }, this.status, this.progress, this.runButton),
        close,
      ),
      h('div', { class: 'body' }, h('div', { class: 'side' }, this.summary, this.plots), this.table.element),
    );
    const open = h('button', { type: 'button', class: 'button', id: 'open-benchmarks' }, 'Speed and error…');
    open.addEventListener('click', () => this.open());
    this.opener = h('section', {}, h('h2', {}, 'Benchmarks'), h('div', { class: 'row' }, open));
  }

  open(): void {
    this.element.showModal();
    void this.show(this.source);
  }

  private async show(source: Source): Promise<void> {
    this.source = source;
    for (const [name, tab] of this.tabs) tab.setAttribute('aria-selected', String(name === source));
    if (source === 'live') return this.showLive();
    this.latest ??= fetchLatest();
    const result = await this.latest;
    if (this.source !== 'latest') return;
    if (!result) return this.showEmpty();
    this.showResults(result.rows, provenance(result), hardCaseSummary(result.hardCases), true);
  }

  private showEmpty(): void {
    this.summary.replaceChildren(
      h(
        'div',
        { class: 'empty' },
        h('strong', {}, 'No results here yet.'),
        h(
          'p',
          {},
          'Measure on your machine with ',
          h('code', {}, 'npm run bench'),
          ' (the full set, several minutes) or ',
          h('code', {}, 'npm run bench -- --quick'),
          ' (about a minute). The results land in ',
          h('code', {}, 'bench/results/'),
          ' and, for this view, in ',
          h('code', {}, 'web/public/bench/'),
          '.',
        ),
        h('p', {}, 'Or measure this browser now: ', h('em', {}, 'In this browser'), ' runs the quick set here.'),
      ),
    );
    this.showPlots([], false);
    this.table.show([]);
  }

  private showResults(
    rows: Row[],
    caption: string,
    extra: HTMLElement | null,
    links: boolean,
    renderers?: string[],
  ): void {
    this.showSummary(caption, extra);
    this.showPlots(rows, links);
    this.table.show(rows, renderers);
  }

  private showSummary(caption: string, extra: HTMLElement | null): void {
    this.summary.replaceChildren(h('p', { class: 'caption' }, caption), ...(extra ? [extra] : []));
  }

  /** The two plots, with links to the benchmark's own SVG files for the latest results. */
  private showPlots(rows: Row[], links: boolean): void {
    if (!rows.length) {
      this.plots.replaceChildren();
      return;
    }
    this.plots.replaceChildren(
      plot(speedErrorPlot(rows), links && 'bench/speed-error.svg'),
      plot(timeTrianglesPlot(rows), links && 'bench/time-triangles.svg'),
    );
  }

  // A live run shows its rows as they arrive, and its plots fill in with them.
  private showLive(): void {
    const live = this.live;
    if (!live) {
      const caption = `The ${livePlanName()} set, measured in this browser through window.easel: press Run. The demo behind shows each scene while it is measured, and is given back after.`;
      this.showResults([], caption, null, false);
      return;
    }
    this.showResults(live.rows, this.liveCaption(), this.liveNote(), false, live.renderers);
  }

  private liveCaption(): string {
    const live = this.live!;
    return `${f.browserName(navigator.userAgent)}, ${navigator.hardwareConcurrency} cores · ${live.rows.length} of ${live.planned} rows`;
  }

  private liveNote(): HTMLElement | null {
    const live = this.live!;
    const notes = [live.note, ...live.missing.map((m) => `${m} is not in this deployment`)].filter(Boolean);
    return notes.length ? h('p', { class: 'note' }, notes.join(' · ')) : null;
  }

  private liveRow(row: Row): void {
    const live = this.live!;
    live.rows.push(row);
    if (this.source !== 'live') return;
    this.table.add(row);
    this.showSummary(this.liveCaption(), this.liveNote());
    this.showPlots(live.rows, false);
  }

  private async runLive(): Promise<void> {
    const easel = window.easel;
    const renderers = rendererNames(
      easel.variants('raster'),
      Object.keys(window.easelBaselines ?? {}),
      easel.availableThreads(),
    );
    const { rows: specs, missing } = planRows(PLANS[livePlanName()], { renderers, models: easel.models() });
    const student = easel.student.active();
    const note = student.length ? `your ${student.join(', ')} code is running: these rows measure it` : '';
    this.live = { rows: [], planned: specs.length, renderers, missing, note };
    this.runButton.disabled = true;
    this.progress.hidden = false;
    this.progress.max = specs.length;
    await this.show('live');
    const restore = this.saveScene();
    try {
      for (const [i, spec] of specs.entries()) {
        this.progress.value = i;
        this.status.textContent = `${i + 1} of ${specs.length}: ${spec.model}, ${spec.mode}, ${spec.renderer}`;
        this.liveRow(await measureRow(spec));
      }
      this.status.textContent = `${specs.length} rows measured`;
    } catch (error) {
      this.status.textContent = `Stopped: ${error instanceof Error ? error.message : String(error)}`;
    } finally {
      this.progress.hidden = true;
      this.runButton.disabled = false;
      await restore();
    }
  }
}

function plot(svg: string, link: string | false): HTMLElement {
  const figure = h('figure', { class: 'plot' });
  figure.innerHTML = svg; // our own SVG text (plots.js escapes what it writes)
  if (link) figure.append(h('a', { href: link, download: '', class: 'download' }, 'SVG'));
  return figure;
}
