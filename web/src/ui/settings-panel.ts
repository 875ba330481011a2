// The settings panel: what to draw and how. It shows the demo's state and reports what
// the user picks; the demo decides what that means (ui/demo.ts).
import { DEBUG_VIEWS, SHADINGS, type DebugView, type Shading } from '../engine/options';
import { isolationNote } from '../isolation';
import { formatCount, h } from './dom';

export interface SettingsState {
  model: string;
  shading: Shading;
  raster: string;
  zbuffer: boolean;
  reversed: boolean; // window depth 1 at the near plane and 0 at the far one (depth: 'reversed')
  cull: boolean;
  threads: number;
  debug: DebugView;
  size: string; // 'WxH' or 'fit'
  continuous: boolean;
}

export interface PanelHandlers {
  model(name: string): void;
  file(file: File): void;
  change(state: Partial<SettingsState>): void;
}

export interface SettingsModel {
  name: string;
  triangles: number;
  group: 'Shapes' | 'Models';
}

export const SIZES = ['640x480', '800x600', '1024x768', '1280x720', 'fit'];

const SHADING_LABELS: Record<Shading, string> = {
  wireframe: 'Wireframe',
  flat: 'Flat',
  gouraud: 'Gouraud',
  phong: 'Phong',
  textured: 'Textured',
  bump: 'Bump',
};
const RASTER_LABELS: Record<string, string> = {
  dda: 'DDA',
  halfspace: 'Half-space',
  canvas2d: 'Canvas 2D',
  webgl2: 'WebGL2',
};
const DEBUG_LABELS: Record<DebugView, string> = {
  none: 'None',
  overdraw: 'Overdraw',
  depth: 'Depth',
  normals: 'Normals',
  triangles: 'Triangles',
};

export class SettingsPanel {
  readonly element: HTMLElement;
  private readonly handlers: PanelHandlers;
  private readonly modelSelect: HTMLSelectElement;
  private readonly customOption: HTMLOptionElement;
  private readonly modelInfo: HTMLElement;
  private readonly modelNote: HTMLElement;
  private readonly sizeSelect: HTMLSelectElement;
  private readonly customSize: HTMLOptionElement;
  private readonly debugSelect: HTMLSelectElement;
  private readonly threadsSelect: HTMLSelectElement;
  private readonly fileInput: HTMLInputElement;
  private readonly radios = new Map<string, HTMLInputElement[]>();
  private readonly toggles = new Map<string, HTMLInputElement>();
  private readonly zbufferNote: HTMLElement;
  private zbuffer = true;
  private painter = false;

  constructor(models: SettingsModel[], rasters: string[], path: string, threads: number, handlers: PanelHandlers) {
    this.handlers = handlers;

    this.modelSelect = h('select', { id: 'model', 'aria-label': 'Model' });
    for (const group of ['Shapes', 'Models'] as const) {
      const list = models.filter((m) => m.group === group);
      if (!list.length) continue;
      const optgroup = h('optgroup', { label: group });
      for (const m of list) {
        const count = m.triangles ? `  ·  ${formatCount(m.triangles)}` : '';
        optgroup.append(h('option', { value: m.name }, m.name + count));
      }
      this.modelSelect.append(optgroup);
    }
    this.customOption = h('option', { value: '', hidden: true }, '');
    this.modelSelect.append(this.customOption);
    this.modelSelect.addEventListener('change', () => {
      if (this.modelSelect.value) handlers.model(this.modelSelect.value);
    });

    this.fileInput = h('input', { type: 'file', id: 'file', accept: '.obj,.ply,.gz,.obj.gz,.ply.gz', hidden: true });
    this.fileInput.addEventListener('change', () => {
      const file = this.fileInput.files?.[0];
      if (file) handlers.file(file);
      this.fileInput.value = '';
    });
    const openButton = h('button', { type: 'button', class: 'button', id: 'open-file' }, 'Open OBJ/PLY…');
    openButton.addEventListener('click', () => this.fileInput.click());
    this.modelInfo = h('div', { class: 'hint', id: 'model-info' }, '');
    this.modelNote = h('div', { class: 'hint model-note', id: 'model-note', role: 'status', hidden: true }, '');

    this.debugSelect = h('select', { id: 'debug', 'aria-label': 'Debug view' });
    for (const d of DEBUG_VIEWS) this.debugSelect.append(h('option', { value: d }, DEBUG_LABELS[d]));
    this.debugSelect.addEventListener('change', () => handlers.change({ debug: this.debugSelect.value as DebugView }));

    // One thread without shared memory: the choice is shown, and why there is none.
    this.threadsSelect = h('select', { id: 'threads', 'aria-label': 'Threads', disabled: threads < 2 });
    for (let n = 1; n <= threads; n++)
      this.threadsSelect.append(h('option', { value: String(n) }, n === 1 ? '1 thread' : `${n} threads`));
    this.threadsSelect.addEventListener('change', () => handlers.change({ threads: Number(this.threadsSelect.value) }));
    const threadsNote = h(
      'div',
      { class: 'hint', hidden: threads > 1 },
      'One thread: the page is not cross-origin isolated, so it has no shared memory.',
    );

    this.sizeSelect = h('select', { id: 'size', 'aria-label': 'Canvas size' });
    for (const s of SIZES)
      this.sizeSelect.append(h('option', { value: s }, s === 'fit' ? 'Fit window' : s.replace('x', ' × ')));
    this.customSize = h('option', { value: '', hidden: true }, '');
    this.sizeSelect.append(this.customSize);
    this.sizeSelect.addEventListener('change', () => {
      if (this.sizeSelect.value) handlers.change({ size: this.sizeSelect.value });
    });

    this.zbufferNote = h(
      'div',
      { class: 'hint', hidden: true },
      'Canvas 2D paints back to front (painter’s algorithm): no depth buffer.',
    );

    this.element = h(
      'aside',
      { class: 'settings-panel' },
      h(
        'header',
        { class: 'brand' },
        h('h1', {}, 'Easel'),
        h('p', {}, 'A 3D pipeline, stage by stage'),
        h('a', { class: 'labs-link', href: './labs.html' }, 'The labs: build it yourself →'),
      ),
      section(
        'Model',
        h('div', { class: 'row' }, this.modelSelect),
        h('div', { class: 'row' }, openButton, this.fileInput),
        this.modelInfo,
        this.modelNote,
      ),
      section(
        'Shading',
        this.radioGroup(
          'shading',
          SHADINGS.map((s) => [s, SHADING_LABELS[s]]),
          3,
        ),
      ),
      // At most three a row, the rows as even as they go: four make two by two.
      section(
        'Raster',
        this.radioGroup(
          'raster',
          rasters.map((r) => [r, RASTER_LABELS[r] ?? r]),
          Math.ceil(rasters.length / Math.ceil(rasters.length / 3)),
        ),
      ),
      section(
        'Pipeline',
        this.toggle('zbuffer', 'Depth buffer'),
        this.zbufferNote,
        this.toggle('reversed', 'Reversed depth (1 near, 0 far)'),
        this.toggle('cull', 'Back-face culling'),
        h('div', { class: 'row' }, this.threadsSelect),
        threadsNote,
      ),
      section('Debug view', h('div', { class: 'row' }, this.debugSelect)),
      section('Canvas', h('div', { class: 'row' }, this.sizeSelect), this.toggle('continuous', 'Render continuously')),
      h(
        'footer',
        {
          class: 'path',
          id: 'path',
          title: `How finished frames reach the page${isolationNote() ? `; not isolated: ${isolationNote()}` : ''}`,
        },
        path === 'shared' ? 'Shared memory · double-buffered' : 'Frames by transfer · page not isolated',
      ),
    );
  }

  /** Shows state (after a user pick, or a call from window.easel). */
  update(state: Partial<SettingsState>): void {
    if (state.model !== undefined) {
      const known = [...this.modelSelect.options].some((o) => o.value === state.model && o !== this.customOption);
      if (known) {
        this.customOption.hidden = true;
        this.modelSelect.value = state.model;
      } else {
        this.customOption.textContent = state.model;
        this.customOption.value = '';
        this.customOption.hidden = false;
        this.customOption.selected = true;
      }
    }
    for (const key of ['shading', 'raster'] as const) {
      const value = state[key];
      if (value !== undefined) for (const input of this.radios.get(key) ?? []) input.checked = input.value === value;
    }
    if (state.zbuffer !== undefined) this.zbuffer = state.zbuffer;
    if (state.raster !== undefined) this.painter = state.raster === 'canvas2d';
    for (const key of ['reversed', 'cull', 'continuous'] as const) {
      const value = state[key];
      if (value !== undefined) this.toggles.get(key)!.checked = value;
    }
    // Canvas 2D has no depth buffer: the switch shows it off, and keeps the user's
    // choice for when another variant is picked.
    const zbuffer = this.toggles.get('zbuffer')!;
    zbuffer.checked = this.zbuffer && !this.painter;
    zbuffer.disabled = this.painter;
    this.toggles.get('reversed')!.disabled = !zbuffer.checked; // a form of the z-buffer's
    this.zbufferNote.hidden = !this.painter;
    if (state.debug !== undefined) this.debugSelect.value = state.debug;
    if (state.threads !== undefined) this.threadsSelect.value = String(state.threads);
    if (state.size !== undefined) {
      const known = SIZES.includes(state.size);
      this.customSize.hidden = known;
      if (known) this.sizeSelect.value = state.size;
      else {
        this.customSize.textContent = state.size.replace('x', ' × ');
        this.customSize.selected = true;
      }
    }
  }

  /** The model's counts, and notes about how it was read, one a line (none: no notes). */
  setModelInfo(text: string, notes: string[] = []): void {
    this.modelInfo.textContent = text;
    this.modelNote.replaceChildren(...notes.map((note) => h('div', {}, note)));
    this.modelNote.hidden = notes.length === 0;
  }

  private radioGroup(name: 'shading' | 'raster', items: Array<[string, string]>, columns: number): HTMLElement {
    const inputs: HTMLInputElement[] = [];
    const group = h('div', {
      class: 'segmented',
      role: 'radiogroup',
      'aria-label': name,
      style: `--columns: ${columns}`,
    });
    for (const [value, label] of items) {
      const input = h('input', { type: 'radio', name, value, id: `${name}-${value}` });
      input.addEventListener('change', () => {
        if (input.checked) this.handlers.change({ [name]: value } as Partial<SettingsState>);
      });
      inputs.push(input);
      group.append(input, h('label', { for: input.id }, label));
    }
    this.radios.set(name, inputs);
    return group;
  }

  private toggle(name: 'zbuffer' | 'reversed' | 'cull' | 'continuous', label: string): HTMLElement {
    const input = h('input', { type: 'checkbox', id: name, role: 'switch' });
    input.addEventListener('change', () => this.handlers.change({ [name]: input.checked } as Partial<SettingsState>));
    this.toggles.set(name, input);
    return h('label', { class: 'toggle', for: name }, input, h('span', { class: 'track' }), h('span', {}, label));
  }
}

function section(title: string, ...children: Node[]): HTMLElement {
  return h('section', {}, h('h2', {}, title), ...children);
}
