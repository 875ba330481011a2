// The pixel inspector's panel: a pixel's story (engine/pixel-story.ts) as tables,
// under the very field names window.easel.inspect() answers with. Numbers are
// right-aligned in monospace with their units: vectors to 4 decimals, depths to 7
// (a float's worth near 1), fixed point as its integers and in 1/256 pixel steps,
// clipping's t to 6. The stream table shows one corner at a time, a column per stage.
import type {
  ClipVertexStory,
  CornerStory,
  PixelStory,
  ShadingStory,
  StreamTable,
  StreamTableCorner,
  Vec,
} from '../engine/pixel-story';
import { h } from './dom';

type Cell = string | Node;

const fixed = (v: number | null | undefined, digits: number): string =>
  v === null || v === undefined ? '—' : v.toFixed(digits).replace(/^-(0\.0*)$/, '$1');
const vec = (v: Vec | null | undefined, digits = 4): Cell[] => (v ? v.map((c) => fixed(c, digits)) : ['—']);
const depth = (v: number | null | undefined) => fixed(v, 7);
/** A 24.8 fixed-point coordinate in pixels and 1/256 steps: 400 + 114/256. */
const in256ths = (v: number): string => `${Math.floor(v / 256)} + ${((v % 256) + 256) % 256}/256`;

function section(title: string, ...children: (Node | null)[]): HTMLElement {
  return h('section', {}, h('h3', {}, title), ...children);
}

/** A table's row: its name, its values, a unit, and its value's path in the story
 * (story-difference.ts), by which the first difference from the reference is found. */
type Row = [string, Cell[], string?, string?];

/** Rows of a name, numbers and a unit; numbers right-aligned in their columns. */
function table(rows: Row[], head?: string[]): HTMLTableElement {
  const width = Math.max(head?.length ?? 0, ...rows.map(([, cells]) => cells.length));
  const headRow = head
    ? h('thead', {}, h('tr', {}, h('th', {}), ...head.map((x) => h('th', { class: 'num' }, x)), h('th', {})))
    : null;
  const body = rows.map(([name, cells, unit, path]) =>
    h(
      'tr',
      { 'data-path': path },
      h('th', { scope: 'row' }, name),
      // A row of one value spans the columns; the others keep a number a column.
      ...cells.map((c) =>
        h(
          'td',
          {
            class: typeof c === 'string' ? `num${cells.length === 1 ? ' one' : ''}` : '',
            colspan: cells.length === 1 ? width : undefined,
          },
          c,
        ),
      ),
      h('td', { class: 'unit' }, unit ?? ''),
    ),
  );
  return h('table', {}, headRow, h('tbody', {}, ...body));
}

function swatch(rgb: Vec): HTMLElement {
  return h('span', { class: 'swatch', style: `background: rgb(${rgb.join(' ')})` });
}

function coverage(story: PixelStory): HTMLElement {
  const { winner, candidates, culled } = story.coverage;
  const list = h(
    'table',
    { class: 'candidates', 'data-path': 'coverage.candidates' },
    h(
      'thead',
      {},
      h('tr', {}, ...['draw', 'triangle', 'object', 'outcome', 'depth', 'heldDepth', 'by'].map((x) => h('th', {}, x))),
    ),
    h(
      'tbody',
      {},
      ...candidates.map((c) =>
        h(
          'tr',
          { class: c.outcome === 'won' ? 'won' : '' },
          h('td', { class: 'num' }, String(c.draw)),
          h('td', { class: 'num' }, String(c.triangle)),
          h('td', { class: 'num' }, String(c.object)),
          h('td', {}, c.outcome),
          h('td', { class: 'num' }, depth(c.depth)),
          h('td', { class: 'num' }, depth(c.heldDepth)),
          h('td', { class: 'num' }, c.by === null ? '—' : String(c.by)),
        ),
      ),
    ),
  );
  const culledText =
    culled === null
      ? 'not known (a student screen stage)'
      : culled.length
        ? culled.map((c) => c.triangle).join(', ')
        : 'none';
  return section(
    'coverage',
    h(
      'p',
      { class: 'winner', 'data-path': 'coverage.winner' },
      winner
        ? `winner: draw ${winner.draw} · triangle ${winner.triangle} · object ${winner.object}`
        : 'winner: none (the background)',
    ),
    candidates.length ? list : null,
    h('p', { class: 'note' }, `culled (back faces over the centre): ${culledText}`),
  );
}

function edges(story: PixelStory): HTMLElement | null {
  const e = story.edges;
  if (!e) return null;
  // E is in (1/256 pixel)^2: 65,536 to a square pixel.
  const rows: Row[] = e.edges.map((edge) => [
    `E${edge.edge} (${edge.from}→${edge.to})`,
    [String(edge.value), fixed(edge.value / 65536, 3), edge.decision],
  ]);
  rows.push(['twiceArea', [String(e.twiceArea), fixed(e.twiceArea / 65536, 3), e.winding]]);
  const edgeTable = table(rows, ['value (1/256 px)²', 'px²', 'decision']);
  edgeTable.dataset.path = 'edges';
  return section('edges', edgeTable);
}

/** The vertices clipping made, by number. */
const clipMade = (story: PixelStory) => new Map((story.clipVertices ?? []).map((m) => [m.vertex, m]));

/** How clipping made a vertex: from + t (to - from), on its plane. */
const madeAs = (m: ClipVertexStory) => `${m.plane}, t ${fixed(m.t, 6)} on ${m.from}→${m.to}`;

function corner(c: CornerStory, i: number, made?: ClipVertexStory): HTMLElement {
  const s = c.screen;
  const at = `corners.${i}`;
  const rows: Row[] = [
    ['object', vec(c.object), '', `${at}.object`],
    ['world', vec(c.world), '', `${at}.world`],
    ['view', vec(c.view), '', `${at}.view`],
    ['clip', vec(c.clip), '', `${at}.clip`],
    ['fixed', s.fixed.map(String), '1/256 px', `${at}.screen.fixed`],
    ['pixels', s.fixed.map(in256ths), 'px'],
    ['depth', [depth(s.depth)], '', `${at}.screen.depth`],
    ['invW', [fixed(s.invW, 6)], '', `${at}.screen.invW`],
    ['outcodes', [c.outcodes === null ? 'made by clipping' : c.outcodes.join(', ') || 'inside'], '', `${at}.outcodes`],
  ];
  const how = made ? `: ${madeAs(made)}` : '';
  const title = `corner ${i} · vertex ${c.vertex}${c.madeByClipping ? ` (made by clipping${how})` : ''}`;
  return h('div', { class: 'corner' }, h('h4', {}, title), table(rows, ['x', 'y', 'z', 'w']));
}

/** Every vertex clipping made for the winner's triangle, with its t. */
function clipVertices(story: PixelStory): HTMLElement | null {
  const made = story.clipVertices;
  if (made === undefined) return null;
  if (made === null)
    return h('p', { class: 'note', 'data-path': 'clipVertices' }, 'clipVertices: not known (a student screen stage)');
  const list = h(
    'table',
    { class: 'clip-vertices', 'data-path': 'clipVertices' },
    h('thead', {}, h('tr', {}, ...['vertex', 'from', 'to', 'plane', 't'].map((x) => h('th', {}, x)))),
    h(
      'tbody',
      {},
      ...made.map((m) =>
        h(
          'tr',
          {},
          ...[m.vertex, m.from, m.to].map((v) => h('td', { class: 'num' }, String(v))),
          h('td', {}, m.plane),
          h('td', { class: 'num' }, fixed(m.t, 6)),
        ),
      ),
    ),
  );
  return h('div', {}, h('h4', {}, 'clipVertices · vertex = from + t (to − from)'), list);
}

function corners(story: PixelStory): HTMLElement | null {
  if (!story.corners) return null;
  const made = clipMade(story);
  return section(
    `corners${story.clipped ? ' · clipped' : ''}`,
    clipVertices(story),
    ...story.corners.map((c, i) => corner(c, i, made.get(c.vertex))),
  );
}

// ---- the stream table -----------------------------------------------------------

/** Each stream's components, and the digits its entries are shown with. */
const STREAM_LOOK: Record<string, { parts: string[]; cell: (v: number) => string }> = {
  position: { parts: ['x', 'y', 'z'], cell: (v) => fixed(v, 4) },
  normal: { parts: ['x', 'y', 'z'], cell: (v) => fixed(v, 4) },
  color: { parts: ['r', 'g', 'b'], cell: (v) => fixed(v, 4) },
  uv: { parts: ['u', 'v'], cell: (v) => fixed(v, 4) },
  tangent: { parts: ['x', 'y', 'z'], cell: (v) => fixed(v, 4) },
  screenXY: { parts: ['x', 'y'], cell: String },
  screenZ: { parts: [''], cell: depth },
  screenInvW: { parts: [''], cell: (v) => fixed(v, 6) },
};

type StreamCells = StreamTableCorner['rows'][string];

/** Component p of a row's entry in column k, and its shade: ' none' where there is no
 * entry, ' same' where it is the entry before it (the stage left it as it found it).
 * A row without a look holds plane names (the outcodes). */
function streamCell(cells: StreamCells, k: number, p: number, look?: (typeof STREAM_LOOK)[string]) {
  const cell = cells[k];
  if (!cell) return { text: '—', shade: ' none' };
  const before = cells
    .slice(0, k)
    .filter((x) => x !== null)
    .at(-1);
  const same = !!before && (look ? before[p] === cell[p] : before.join() === cell.join());
  const text = look ? look.cell(cell[p] as number) : cell.join(', ') || 'inside';
  return { text, shade: same ? ' same' : '' };
}

/** One corner's streams after each stage: a row per component, a column per stage; an
 * entry its stage left as it found it is dimmed, a column of the student's code marked. */
function streamRows(table: StreamTable, c: StreamTableCorner, i: number, made?: ClipVertexStory): HTMLElement {
  const student = table.columns.map((col) => (table.student as string[]).includes(col));
  const head = h(
    'tr',
    {},
    h('th', { colspan: 2 }),
    ...table.columns.map((col, k) =>
      h('th', { class: `num${student[k] ? ' student' : ''}` }, student[k] ? `${col} · yours` : col),
    ),
  );
  const body = Object.entries(c.rows).flatMap(([name, cells]) => {
    const path = `streamTable.corners.${i}.rows.${name}`;
    const look = STREAM_LOOK[name];
    const parts = look?.parts ?? [''];
    return parts.map((part, p) =>
      h(
        'tr',
        { 'data-path': p === 0 ? path : undefined },
        p === 0 ? h('th', { scope: 'row', rowspan: parts.length }, name) : null,
        h('th', { class: 'part' }, part),
        ...cells.map((_, k) => {
          const { text, shade } = streamCell(cells, k, p, look);
          const kind = look ? 'num' : 'text';
          return h(
            'td',
            { class: `${kind}${shade}${student[k] ? ' student' : ''}`, 'data-path': `${path}.${k}` },
            text,
          );
        }),
      ),
    );
  });
  return h(
    'div',
    { class: 'stream-table', 'data-corner': String(i) },
    h('table', {}, h('thead', {}, head), h('tbody', {}, ...body)),
    made
      ? h(
          'p',
          { class: 'note' },
          `Vertex ${c.vertex} is made by clipping (${madeAs(made)}): it exists only after the screen stage.`,
        )
      : null,
  );
}

/** The corner whose streams are shown; it stays chosen from pixel to pixel. */
let chosenCorner = 0;

/** The stream table of the winner's corners, one shown at a time, chosen by its buttons. */
function streamTable(story: PixelStory): HTMLElement | null {
  const table = story.streamTable;
  if (!table) return null;
  const made = clipMade(story);
  const tables = table.corners.map((c, i) => streamRows(table, c, i, made.get(c.vertex)));
  const buttons = table.corners.map((c, i) =>
    h('button', { type: 'button', class: 'corner-choice' }, `${i} · vertex ${c.vertex}`),
  );
  const choose = (chosen: number) => {
    chosenCorner = chosen;
    for (const [i, t] of tables.entries()) {
      t.hidden = i !== chosen;
      buttons[i].setAttribute('aria-pressed', String(i === chosen));
    }
  };
  for (const [i, b] of buttons.entries()) b.addEventListener('click', () => choose(i));
  choose(chosenCorner);
  const marked = table.student.length ? ` Your code ran in ${table.student.join(', ')}: marked.` : '';
  return section(
    'stream table',
    h('div', { class: 'corner-chooser', role: 'group', 'aria-label': 'Corner' }, h('span', {}, 'corner'), ...buttons),
    ...tables,
    h(
      'p',
      { class: 'note' },
      `Each stream's entries after each stage, dimmed where the stage left them as they were; screenXY in 1/256 px.${marked}`,
    ),
  );
}

function interpolation(story: PixelStory): HTMLElement | null {
  const i = story.interpolation;
  if (!i) return null;
  return section(
    'interpolation',
    table(
      [
        ['screen', vec(i.screen, 6), '', 'interpolation.screen'],
        ['perspective', vec(i.perspective, 6), '', 'interpolation.perspective'],
        ['depth', [depth(i.depth)], '', 'interpolation.depth'],
        ['zbuffer', [depth(i.zbuffer)], '', 'interpolation.zbuffer'],
        ['invW', [fixed(i.invW, 6)], '', 'interpolation.invW'],
      ],
      ['b0', 'b1', 'b2'],
    ),
  );
}

function shading(s: ShadingStory | undefined): HTMLElement | null {
  if (!s) return null;
  const rows: Row[] = [['mode', [s.mode], '', 'shading.mode']];
  const add = (name: keyof ShadingStory, digits = 4) => {
    const v = s[name];
    if (Array.isArray(v) && typeof v[0] === 'number') rows.push([name, vec(v as Vec, digits), '', `shading.${name}`]);
  };
  add('faceColor');
  for (const [k, c] of (s.cornerColors ?? []).entries())
    rows.push([`cornerColors[${k}]`, vec(c), '', `shading.cornerColors.${k}`]);
  add('weights', 6);
  add('uv');
  for (const [k, t] of (s.texels ?? []).entries())
    rows.push([
      `${s.filter} texel (${t.texel[0]}, ${t.texel[1]})`,
      vec(t.rgb),
      `× ${fixed(t.weight, 4)}`,
      `shading.texels.${k}`,
    ]);
  add('slope');
  add('light');
  add('point');
  add('normal');
  add('albedo');
  add('eye');
  add('ambient');
  if (s.exponent !== undefined) rows.push(['exponent', [fixed(s.exponent, 1)], '', 'shading.exponent']);
  const lights = (s.lights ?? []).map((l, k) =>
    h(
      'div',
      { class: 'corner', 'data-path': 'shading.lights' },
      h('h4', {}, `lights[${k}] · ${l.kind}${l.lit ? '' : ' · faces away'}`),
      table(
        [
          ['light', vec(l.light)],
          ['reflected', vec(l.reflected)],
          ['NdotL', [fixed(l.NdotL, 4)]],
          ['RdotV', [fixed(l.RdotV, 4)]],
          ['diffuse', [fixed(l.diffuse, 4)]],
          ['specular', [fixed(l.specular, 4)]],
          ['contribution', vec(l.contribution)],
        ],
        ['x', 'y', 'z'],
      ),
    ),
  );
  // The colour follows the lights' terms it is summed from, or the inputs it is blended from.
  const final: Row[] = s.lights ? [] : rows;
  if (s.color) final.push(['color', vec(s.color), '', 'shading.color']);
  final.push(['rgb', [h('span', {}, swatch(s.rgb), s.rgb.join(' '))], '0–255', 'shading.rgb']);
  return section('shading', table(rows, ['x', 'y', 'z']), ...lights, s.lights ? table(final, ['r', 'g', 'b']) : null);
}

function storyBody(story: PixelStory): HTMLElement {
  return h(
    'div',
    { class: 'story' },
    h(
      'p',
      { class: 'pixel-line', 'data-path': 'pixel' },
      swatch(story.pixel),
      h('strong', {}, `pixel (${story.x}, ${story.y})`),
      ` rgb ${story.pixel.join(' ')} · depth ${story.depthForm}`,
      story.ms !== undefined ? ` · ${fixed(story.ms, 1)} ms` : '',
    ),
    coverage(story),
    edges(story),
    interpolation(story),
    shading(story.shading),
    corners(story),
    streamTable(story),
  );
}

const short = (v: unknown): string =>
  JSON.stringify(v, (_, x) => (typeof x === 'number' && !Number.isInteger(x) ? Number(x.toPrecision(7)) : x)) ?? '—';

/** Yours beside the reference: every value of the frame as drawn with the
 * reference's under it, those that differ marked, the first of them (in pipeline
 * order) outlined and named with the stage that made it. Two stories of different
 * triangles do not line up value by value: then the reference's follows whole. */
function besideReference(story: PixelStory, reference: PixelStory): HTMLElement {
  const mine = storyBody(story),
    theirs = storyBody(reference);
  const a = [...mine.querySelectorAll('td:not(.unit)')],
    b = [...theirs.querySelectorAll('td:not(.unit)')];
  const paired = a.length === b.length && story.coverage.winner?.triangle === reference.coverage.winner?.triangle;
  if (paired)
    a.forEach((cell, i) => {
      const text = b[i].textContent ?? '';
      if (text !== cell.textContent) cell.classList.add('differs');
      cell.append(h('span', { class: 'reference-value' }, text));
    });
  const d = story.firstDifference;
  if (d) mine.querySelector(`[data-path="${d.path}"]`)?.classList.add('first-difference');
  const banner = h(
    'p',
    { class: 'beside-reference' },
    h('strong', {}, 'Yours beside the reference'),
    ' (each value: yours, then the reference’s). ',
    d
      ? `First difference: ${d.path}, made by the ${d.stage} stage: yours ${short(d.yours)}, the reference ${short(d.reference)}.`
      : 'No value differs.',
  );
  return h(
    'div',
    {},
    banner,
    mine,
    paired ? null : h('div', { class: 'reference-story' }, h('h3', {}, 'the reference'), theirs),
  );
}

/** The whole story of one pixel, as the panel shows it. */
export function renderStory(story: PixelStory): HTMLElement {
  return story.reference ? besideReference(story, story.reference) : storyBody(story);
}
