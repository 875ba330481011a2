// The demo page: canvas, frame-rate bar and settings panel around one render
// thread. Every change, whether from the settings, the mouse or window.easel, goes
// through here, so what the settings show is what the pipeline draws.
import type { Presenter } from '../engine/page/present';
import type { InitInfo, LoadResult } from '../engine/protocol';
import { SHAPES, type MeshInput } from '../engine/core';
import type { Renderer } from '../engine/page/renderer';
import { MAX_SIDE, type Options } from '../engine/options';
import { formatCount, h } from './dom';
import { ErrorBox } from './error-box';
import { BenchmarksView } from './benchmarks/view';
import { acceptFileDrops, acceptPageDrops } from './file-drop';
import { materialNote, modelFileProblem } from './model-file';
import { OrbitControls } from './orbit-controls';
import { FrameBar } from './frame-bar';
import { Inspector } from './inspector';
import { SettingsPanel, type SettingsModel, type SettingsState } from './settings-panel';

const MIN_SIZE = 64;

export class Demo {
  readonly renderer: Renderer;
  readonly presenter: Presenter;
  readonly orbit: OrbitControls;
  readonly settings: SettingsPanel;
  readonly frameBar: FrameBar;
  readonly errors: ErrorBox;
  readonly state: SettingsState;
  readonly inspector: Inspector;
  private readonly viewport: HTMLElement;
  private readonly modelNames: string[];
  private resizeTimer = 0;

  constructor(root: HTMLElement, canvas: HTMLCanvasElement, renderer: Renderer, presenter: Presenter, info: InitInfo) {
    this.renderer = renderer;
    this.presenter = presenter;
    const rasters = info.variants.raster ?? [];
    this.state = {
      model: '',
      shading: 'gouraud',
      raster: rasters.includes('halfspace') ? 'halfspace' : (rasters[0] ?? 'halfspace'),
      zbuffer: true,
      reversed: true, // the render thread's default (render-loop.ts, look.depth)
      cull: true,
      threads: info.threads, // every core (requests.ts)
      debug: 'none',
      size: `${info.width}x${info.height}`,
      continuous: true,
    };

    const models: SettingsModel[] = [
      ...SHAPES.map((name) => ({ name, triangles: info.shapes[name] ?? 0, group: 'Shapes' as const })),
      ...info.models.map((m) => ({ name: m.name, triangles: m.triangles, group: 'Models' as const })),
    ];
    this.modelNames = models.map((m) => m.name);
    this.settings = new SettingsPanel(models, rasters, info.path, info.threads, {
      model: (name) => void this.load(name).catch(() => {}),
      file: (file) => void this.loadFile(file).catch(() => {}),
      change: (change) => this.change(change),
    });
    this.frameBar = new FrameBar();
    this.errors = new ErrorBox();
    presenter.onPresent((frame, _ms, time) => this.frameBar.add(frame, time));
    renderer.onError = (message) => this.errors.show('Rendering failed', message);

    canvas.tabIndex = 0;
    canvas.setAttribute('aria-label', 'Rendered picture; drag to rotate the camera');
    const frame = h('div', { class: 'frame' }, canvas, h('div', { class: 'drop-hint' }, 'Drop an OBJ or PLY file'));
    const keys = h(
      'p',
      { class: 'camera-keys' },
      ...[
        ['Drag', 'rotate'],
        ['Right-drag', 'pan'],
        ['Wheel', 'zoom'],
        ['← → ↑ ↓', 'rotate'],
        ['+ −', 'zoom'],
        ['R', 'reset view'],
        ['I', 'inspect'],
      ].map(([key, what]) => h('span', {}, h('kbd', {}, key), ` ${what}`)),
    );
    this.viewport = h(
      'main',
      { class: 'viewport' },
      h('div', { class: 'stage' }, this.frameBar.element, frame, keys),
      this.errors.element,
    );
    const app = h('div', { class: 'app' }, this.viewport, this.settings.element);
    root.append(app);
    // The Benchmarks view (ui/benchmarks/), opened from the settings panel.
    const benchmarks = new BenchmarksView(() => this.restorer());
    this.settings.element.querySelector('footer')!.before(benchmarks.opener);
    root.append(benchmarks.element);
    acceptFileDrops(frame, (file) => void this.loadFile(file).catch(() => {}));
    acceptPageDrops((file) => void this.loadFile(file).catch(() => {}));

    this.orbit = new OrbitControls(canvas);
    this.orbit.onChange = (camera) => void this.send({ camera });
    this.inspector = new Inspector(canvas, frame, {
      renderer,
      orbit: this.orbit,
      continuous: () => this.state.continuous,
      setContinuous: (on) => this.setContinuous(on),
    });
    keys.append(this.inspector.button);
    presenter.onPresent(() => this.inspector.shown());
    app.append(this.inspector.panel);
    new ResizeObserver(() => this.fitLater()).observe(this.viewport);

    this.settings.update(this.state);
    void this.send({
      shading: this.state.shading,
      raster: this.state.raster,
      zbuffer: this.state.zbuffer,
      cull: this.state.cull,
      debug: this.state.debug,
    });
  }

  /** Loads a model by name; on failure the previous model stays. */
  async load(name: string, tessellation?: number): Promise<LoadResult> {
    return this.loaded(name, this.renderer.load(name, tessellation));
  }

  async loadMesh(mesh: MeshInput): Promise<LoadResult> {
    return this.loaded('mesh', this.renderer.loadMesh(mesh));
  }

  /** A file picked or dropped: refused here when the page can tell it is no model
   * (too big, an image, another format); otherwise the loaders read it. */
  async loadFile(file: File): Promise<LoadResult> {
    let note = '';
    const loading = async () => {
      const problem = await modelFileProblem(file);
      if (problem) throw new Error(problem);
      const bytes = new Uint8Array(await file.arrayBuffer());
      note = materialNote(bytes);
      return this.renderer.loadBytes(bytes, file.name);
    };
    return this.loaded(file.name, loading(), () => note);
  }

  /** Options from window.easel (checked there, before they are sent) or from the
   * panel; the render thread checks them again (engine/options.ts). */
  set(options: Options): Promise<void> {
    const panel: Partial<SettingsState> = {};
    if (options.shading !== undefined) panel.shading = this.state.shading = options.shading;
    if (options.raster !== undefined) panel.raster = this.state.raster = options.raster;
    if (options.zbuffer !== undefined) panel.zbuffer = this.state.zbuffer = options.zbuffer;
    if (options.cull !== undefined) panel.cull = this.state.cull = options.cull;
    if (options.depth !== undefined) panel.reversed = this.state.reversed = options.depth === 'reversed';
    if (options.threads !== undefined) panel.threads = this.state.threads = options.threads;
    if (options.debug !== undefined) panel.debug = this.state.debug = options.debug;
    if (options.width !== undefined || options.height !== undefined) {
      // An explicit size ends "fit window".
      const [w, hgt] = this.size();
      panel.size = this.state.size = `${options.width ?? w}x${options.height ?? hgt}`;
    }
    if (options.camera) this.orbit.setCamera(options.camera);
    this.settings.update(panel);
    return this.send(options);
  }

  /** A way back to what the page shows now: the model (if it has a name) and the
   * panel's choices. The Benchmarks view's live run changes both. */
  restorer(): () => Promise<void> {
    const { model, shading, raster, zbuffer, reversed, cull, threads, debug, size } = this.state;
    return async () => {
      if (this.modelNames.includes(model)) await this.load(model).catch(() => {});
      this.change({ shading, raster, zbuffer, reversed, cull, threads, debug, size });
    };
  }

  setContinuous(continuous: boolean): void {
    this.state.continuous = continuous;
    this.settings.update({ continuous });
    this.renderer.run(continuous);
  }

  private change(change: Partial<SettingsState>): void {
    if (change.continuous !== undefined) this.setContinuous(change.continuous);
    if (change.size !== undefined) {
      this.state.size = change.size;
      if (change.size === 'fit') this.fitNow();
      else {
        const [width, height] = change.size.split('x').map(Number);
        void this.set({ width, height });
      }
    }
    const { shading, raster, zbuffer, cull, threads, debug } = change;
    const depth = change.reversed === undefined ? undefined : change.reversed ? 'reversed' : 'standard';
    const options: Options = { shading, raster, zbuffer, depth, cull, threads, debug };
    for (const key of Object.keys(options) as Array<keyof Options>) if (options[key] === undefined) delete options[key];
    if (Object.keys(options).length) void this.set(options);
  }

  /** Shows a load's outcome: the model's counts and any note about it (the page's
   * own, then the loader's warnings), or the error (the previous model and its notes stay). */
  private async loaded(label: string, loading: Promise<LoadResult>, note = () => ''): Promise<LoadResult> {
    try {
      const result = await loading;
      this.state.model = label;
      this.settings.update({ model: label });
      this.settings.setModelInfo(
        `${formatCount(result.triangles)} triangles · ${formatCount(result.vertices)} vertices`,
        [note(), ...result.warnings].filter((line) => line !== ''),
      );
      this.errors.hide();
      this.orbit.fit(result.bounds);
      this.orbit.flush();
      return result;
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      this.errors.show(`Could not load ${label}`, message);
      this.settings.update({ model: this.state.model }); // the picker goes back to what is shown
      throw error;
    }
  }

  private send(options: Options): Promise<void> {
    const sent = this.renderer.set(options);
    sent.catch((error) =>
      this.errors.show('Option not applied', error instanceof Error ? error.message : String(error)),
    );
    return sent;
  }

  private size(): [number, number] {
    return [this.presenter.canvas.width, this.presenter.canvas.height];
  }

  // "Fit window": the canvas takes the viewport's size, once resizing settles.
  private fitLater(): void {
    if (this.state.size !== 'fit') return;
    clearTimeout(this.resizeTimer);
    this.resizeTimer = window.setTimeout(() => this.fitNow(), 120);
  }

  private fitNow(): void {
    const style = getComputedStyle(this.viewport);
    const padX = parseFloat(style.paddingLeft) + parseFloat(style.paddingRight);
    const padY = parseFloat(style.paddingTop) + parseFloat(style.paddingBottom);
    const clamp = (v: number) => Math.max(MIN_SIZE, Math.min(MAX_SIDE, Math.floor(v)));
    // The frame-rate bar above the picture and the camera keys below it, each with the stage's gap.
    const around = [...this.viewport.querySelectorAll<HTMLElement>('.stage > :not(.frame)')].reduce(
      (sum, e) => sum + e.offsetHeight + 12,
      0,
    );
    const width = clamp(this.viewport.clientWidth - padX);
    const height = clamp(this.viewport.clientHeight - padY - around);
    if (width === this.presenter.canvas.width && height === this.presenter.canvas.height) return;
    void this.send({ width, height });
  }
}
