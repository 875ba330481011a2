// The hard cases for the benchmark (docs/design.md, Correctness and error): each a scene with the invariant it must
// keep, judged renderer by renderer. Rows: { case, raster, invariant, holds, ...figures }.
//
// The C++ variants are judged by the Vitest suites (tests/unit/hard-cases*.test.ts),
// run here with EASEL_HARD_CASES_OUT so that they write their findings as JSON. The
// renderers the page adds and we do not control (Canvas 2D, WebGL2) are judged in the
// page through window.easel, on the same scenes (web/src/labs/hard-case-scenes.js), with
// what the page can measure: the error against the exact reference (error()), the
// overdraw counts where the renderer keeps them, the covered pixels, and whether a
// second frame is the same.
// @ts-check
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import {
  COPLANAR,
  DEGENERATE,
  FAN,
  FAR_OFF_SCREEN,
  GRIDS,
  grazingPlane,
  NEAR_PLANE,
  nearPlaneTogether,
  perspectiveSubpixel,
  randomSubpixel,
  SLIVER_PAIRS,
  viewScene,
} from '../web/src/labs/hard-case-scenes.js';

/** @typedef {import('../web/src/labs/hard-case-scenes.js').Scene} Scene */
/** @typedef {import('../web/src/engine/options.js').Options} Options */

/**
 * One hard case judged for one renderer, with the figures it was judged on (holds
 * null: the renderer does not measure what the invariant needs).
 * @typedef {{
 *   case: string,
 *   raster: string,
 *   invariant: string,
 *   holds: boolean | null,
 *   [figure: string]: string | number | boolean | null,
 * }} HardCaseRow
 */

/**
 * What the page measures of one renderer on one case.
 * @typedef {object} PageFigures
 * @property {number} coverage
 * @property {number} maxDiff
 * @property {number} meanDiff
 * @property {number} psnr
 * @property {number} depthOrder
 * @property {number} covered
 * @property {number} pixels
 * @property {number} [maxCount]
 * @property {number} [doubles]
 * @property {boolean} [sameTwice]
 */

/**
 * A case run in the page: its scene, its invariant in words and its judge, with the
 * options it adds, the renderers it judges (all when absent) and whether it draws twice.
 * @typedef {object} PageCase
 * @property {string} name
 * @property {Scene} scene
 * @property {string} invariant
 * @property {(m: PageFigures) => boolean | null} holds
 * @property {Record<string, unknown>} [options]
 * @property {string[]} [rasters]
 * @property {boolean} [twice]
 */

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');

/** The renderers judged in the page; the C++ ones are the Vitest suites'.
 * @type {string[]} */
export const PAGE_RASTERS = ['canvas2d', 'webgl2'];
const SUITES = ['coverage', 'precision', 'texture']; // the <suite>.json each Vitest suite writes
const BACKGROUND = [0, 0, 0]; // every lit colour has some ambient: black is "not covered"

/**
 * Every hard-case row: the C++ variants' from Vitest, then the page renderers'.
 * @param {import('@playwright/test').Page} page
 * @returns {Promise<HardCaseRow[]>}
 */
export async function measureHardCases(page) {
  return [...coreFindings(), ...(await pageFindings(page))];
}

/** The findings of the Vitest hard-case suites matching `filter`, in case order. A failed
 * suite still writes its rows (a broken invariant is a finding); a suite that wrote
 * nothing could not measure, and throws.
 * @param {string} [filter]
 * @param {string[]} [suites]
 * @returns {HardCaseRow[]}
 */
export function coreFindings(filter = 'tests/unit/hard-cases', suites = SUITES) {
  const out = fs.mkdtempSync(path.join(os.tmpdir(), 'easel-hard-cases-'));
  try {
    const run = spawnSync(process.execPath, ['node_modules/vitest/vitest.mjs', 'run', filter], {
      cwd: root,
      env: { ...process.env, EASEL_HARD_CASES_OUT: out },
      encoding: 'utf8',
      maxBuffer: 64 << 20,
    });
    const missing = suites.filter((s) => !fs.existsSync(path.join(out, `${s}.json`)));
    if (missing.length)
      throw new Error(
        `hard cases: no findings from the ${missing.join(', ')} suite (vitest exit ${run.status}): ${(run.stderr || run.stdout || '').slice(-800)}`,
      );
    if (run.status !== 0)
      console.warn('hard cases: a Vitest hard case failed for the half-space variant; its row says which');
    return byCase(suites.flatMap((s) => JSON.parse(fs.readFileSync(path.join(out, `${s}.json`), 'utf8'))));
  } finally {
    fs.rmSync(out, { recursive: true, force: true });
  }
}

/**
 * Rows sorted by their case number ("7 coplanar, ..." is case 7), in order within a case.
 * @param {HardCaseRow[]} rows
 */
const byCase = (rows) =>
  rows
    .map((r, i) => /** @type {[number, number, HardCaseRow]} */ ([parseInt(r.case, 10), i, r]))
    .sort((a, b) => a[0] - b[0] || a[1] - b[1])
    .map(([, , r]) => r);

// ---- in the page -------------------------------------------------------------

/** The figures, as measured in the page: the error against the reference, plus `covered`
 * (pixels not the background), `maxCount` and `doubles` (overdraw, where the renderer
 * counts) and `sameTwice` (a second frame identical to the first).
 *
 * A part of an invariant is true, false, or undefined where the renderer does not
 * measure it (no overdraw counts; a depth order of -1: it cannot show which triangle
 * won a pixel). A case holds only when every part of it was measured and is true.
 * @param {PageFigures} m
 */
const exact = (m) => m.coverage === 0;
/** @param {PageFigures} m */
const once = (m) => (m.maxCount === undefined ? undefined : m.maxCount <= 1);
/** @param {PageFigures} m */
const ordered = (m) => (m.depthOrder < 0 ? undefined : m.depthOrder === 0);

/**
 * true, false, or null: not measured (some part undefined, none false).
 * @param {...(boolean | null | undefined)} parts
 * @returns {boolean | null}
 */
export function verdict(...parts) {
  if (parts.includes(false)) return false;
  return parts.some((p) => p === undefined || p === null) ? null : true;
}

const SAME_PICTURE = "the picture equals the reference's: its coverage and its depth order";
const COVERS = 'covers what the reference covers, no integer overflow';

/** The cases run in the page, each with the invariant its Vitest twin states, judged on
 * what the page measures.
 * @type {PageCase[]}
 */
export const PAGE_CASES = [
  {
    name: '1 fan 1000',
    scene: FAN.scene,
    invariant: "every pixel of the disc drawn exactly once: the reference's coverage",
    holds: (m) => verdict(exact(m), once(m)),
  },
  ...Object.entries(GRIDS).map(
    /** @returns {PageCase} */ ([name, scene]) => ({
      name: `2 ${name}`,
      scene,
      invariant: "every pixel inside the grid drawn exactly once: the reference's coverage",
      holds: (m) => verdict(exact(m), once(m)),
    }),
  ),
  ...Object.entries(NEAR_PLANE).map(
    /** @returns {PageCase} */ ([name, points]) => ({
      name: `3 ${name}`,
      scene: viewScene({ points, indices: [0, 1, 2] }),
      invariant: SAME_PICTURE,
      holds: (m) => verdict(exact(m), ordered(m)),
    }),
  ),
  {
    name: '3 together',
    scene: nearPlaneTogether(),
    invariant: SAME_PICTURE,
    holds: (m) => verdict(exact(m), ordered(m)),
  },
  ...Object.entries(FAR_OFF_SCREEN).map(
    /** @returns {PageCase} */ ([name, scene]) =>
      scene.indices.length > 3
        ? // Many triangles over the whole target: coverage alone cannot tell, the winners
          // can. Canvas 2D cannot show which triangle won a pixel, so it is not judged.
          {
            name: `4 ${name}`,
            scene,
            rasters: ['webgl2'],
            invariant: `${COVERS}; each pixel shows the triangle the reference shows`,
            holds: (m) => verdict(exact(m), ordered(m)),
          }
        : { name: `4 ${name}`, scene, invariant: COVERS, holds: exact },
  ),
  ...Object.entries(DEGENERATE).map(
    /** @returns {PageCase} */ ([where, scene]) => ({
      name: `5 ${where}, flat`,
      scene,
      invariant: 'no pixels, no NaN in any buffer',
      holds: (m) => m.covered === 0 && m.maxDiff === 0,
    }),
  ),
  ...SLIVER_PAIRS.map(
    /** @returns {PageCase} */ ({ scene }, k) => ({
      name: `6 sliver pair #${k} through centres`,
      scene,
      invariant: "the reference's coverage: each centre on the shared edge drawn once",
      holds: (m) => verdict(exact(m), once(m)),
    }),
  ),
  {
    name: '6 random subpixel and slivers',
    scene: randomSubpixel(99),
    invariant: "the reference's coverage",
    holds: exact,
  },
  {
    name: '6 perspective subpixel and slivers',
    scene: perspectiveSubpixel(2024),
    invariant: "coverage within 1% of the reference's (float transforms snap a vertex a subpixel apart)",
    holds: (m) => m.coverage * m.pixels <= 0.01 * m.covered,
  },
  ...Object.entries(COPLANAR).map(
    /** @returns {PageCase} */ ([name, { scene, exact: onePlane }]) => ({
      name: `7 coplanar, ${name}`,
      scene,
      twice: true,
      invariant: onePlane
        ? 'the same picture in every run, and the triangle drawn first keeps the overlap (no depth-order mistake)'
        : 'the same picture in every run (snapping moved the vertices off one plane: the nearer wins, as the reference decides)',
      holds: (m) => verdict(m.sameTwice, onePlane ? ordered(m) : true),
    }),
  ),
  {
    // The page's own checker texture (the Vitest suite's reads u off a coded one): a
    // mapping that is not perspective-correct puts whole checks in the wrong place. The
    // half-space variant is within 0.001 level of the reference here. Canvas 2D draws no
    // textures (it shades such a scene Gouraud), so it is not judged.
    name: '9 grazing plane',
    scene: grazingPlane(),
    rasters: ['webgl2'],
    options: { shading: 'textured', texture: { filter: 'nearest', wrap: 'repeat' } },
    invariant: 'texture perspective-correct: mean colour difference from the reference under 1 level of 255',
    holds: (m) => m.meanDiff < 1,
  },
];

/** A scene's mesh with two unused vertices at -R and +R (R a power of two beyond it), so
 * that the page's centring of a loaded mesh (the middle of its bounds) moves nothing.
 * @param {Scene} scene
 * @returns {{ positions: number[], indices: number[], uvs?: number[] }}
 */
export function anchored(scene) {
  const extent = Math.max(1, ...scene.points.flat().map(Math.abs));
  const R = 2 ** Math.ceil(Math.log2(extent) + 1);
  const uvs = scene.uvs && [...scene.uvs.flat(), 0, 0, 0, 0];
  return { positions: [...scene.points.flat(), -R, -R, -R, R, R, R], indices: scene.indices, ...(uvs ? { uvs } : {}) };
}

/**
 * @param {import('@playwright/test').Page} page
 * @returns {Promise<HardCaseRow[]>}
 */
async function pageFindings(page) {
  const offered = await page.evaluate(() => window.easel.variants('raster'));
  const rasters = PAGE_RASTERS.filter((r) => offered.includes(r));
  /** @type {HardCaseRow[]} */
  const rows = [];
  for (const c of PAGE_CASES) {
    /** @type {Options & { background: number[] }} */
    const options = {
      width: c.scene.width,
      height: c.scene.height,
      camera: c.scene.camera,
      shading: 'flat',
      cull: false,
      zbuffer: true,
      background: BACKGROUND,
      ...c.options,
    };
    const judged = rasters.filter((r) => !c.rasters || c.rasters.includes(r));
    const measured = await page.evaluate(drawCase, {
      mesh: anchored(c.scene),
      options,
      rasters: judged,
      twice: !!c.twice,
    });
    for (const raster of judged)
      rows.push({
        case: c.name,
        raster,
        invariant: c.invariant,
        holds: c.holds(measured[raster]),
        ...shown(measured[raster]),
      });
  }
  return rows;
}

/**
 * The row's figures, rounded as the Vitest rows are.
 * @param {PageFigures} m
 */
function shown(m) {
  const { pixels: _, ...figures } = m;
  return {
    ...figures,
    coverage: Number(m.coverage.toFixed(5)),
    meanDiff: Number(m.meanDiff.toFixed(3)),
    psnr: Number(m.psnr.toFixed(1)),
  };
}

/** In the page (self-contained: Playwright hands it over as source). Loads the mesh and
 * measures it with each renderer.
 * @param {{
 *   mesh: { positions: number[], indices: number[], uvs?: number[] },
 *   options: Options & { background: number[] },
 *   rasters: string[],
 *   twice: boolean,
 * }} what
 * @returns {Promise<Record<string, PageFigures>>}
 */
async function drawCase({ mesh, options, rasters, twice }) {
  const easel = window.easel;
  await easel.loadMesh({
    positions: new Float32Array(mesh.positions),
    indices: new Uint32Array(mesh.indices),
    ...(mesh.uvs ? { uvs: new Float32Array(mesh.uvs) } : {}),
  });
  /** @param {Options} o */
  const show = async (o) => {
    easel.set(o);
    await easel.frame();
  };
  const picture = async () => {
    const { rgba } = await easel.pixels();
    const [r, g, b] = options.background;
    let covered = 0,
      hash = 2166136261; // FNV-1a over the bytes
    for (let i = 0; i < rgba.length; i += 4) covered += +(rgba[i] !== r || rgba[i + 1] !== g || rgba[i + 2] !== b);
    for (let i = 0; i < rgba.length; i++) hash = Math.imul(hash ^ rgba[i], 16777619);
    return { covered, pixels: rgba.length / 4, hash: hash >>> 0 };
  };
  // Overdraw counts; none where the renderer keeps no counts (it throws, or counts
  // nothing on a picture that shows something).
  /**
   * @param {number} covered
   * @returns {Promise<{ maxCount?: number, doubles?: number }>}
   */
  const counts = async (covered) => {
    await show({ debug: 'overdraw' });
    try {
      const { counts } = await easel.overdraw();
      let maxCount = 0,
        doubles = 0;
      for (const c of counts) (maxCount = Math.max(maxCount, c)), (doubles += +(c > 1));
      return maxCount === 0 && covered > 0 ? {} : { maxCount, doubles };
    } catch {
      return {};
    } finally {
      await show({ debug: 'none' });
    }
  };
  /** @type {Record<string, PageFigures>} */
  const results = {};
  for (const raster of rasters) {
    await show({ ...options, raster, debug: 'none' });
    const first = await picture();
    // Never null: that is wireframe's, and no case is drawn in wireframe.
    const { coverage, maxDiff, meanDiff, psnr, depthOrder } =
      /** @type {import('../web/src/engine/protocol.js').ErrorFigures} */ (await easel.error());
    const overdraw = await counts(first.covered);
    const again = twice ? { sameTwice: (await picture()).hash === first.hash } : {};
    results[raster] = {
      coverage,
      maxDiff,
      meanDiff,
      psnr,
      depthOrder,
      covered: first.covered,
      pixels: first.pixels,
      ...overdraw,
      ...again,
    };
  }
  return results;
}
