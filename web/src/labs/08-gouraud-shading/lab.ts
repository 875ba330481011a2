// Lab 8, Gouraud shading (the paper's A8): the view stage works out a normal at
// every vertex from the faces around it and lights the vertex by the Phong model;
// the reference's raster stage blends those colours across each face,
// perspective-correctly. The checks load meshes without normals, so that the
// reference averages them from the faces too, and hide the normals the earlier
// stages turned: the student's stage must make its own.
import { closePicturesFinding, between, compareNumbers, numbersFinding, type Check, type Finding } from '../lab-check';
import { defineLab } from '../define-lab';
import { seeded } from '../seeded.js';
import type { LabRunner, Snapshot } from '../lab-runner';
import { LAB_BACKGROUND, pose, poseAt, type LabScene, type Pose } from '../../engine/lab-scene';
import type { Material, Options } from '../../engine/options';
import { firstFailing, loadWithoutNormals, shapeMesh, withMaterial, type MeshData } from '../shading-checks';
import { vec } from '../transform-checks';

const scene: LabScene = { shape: 'teapot', objects: [{ scale: [0.95, 0.95, 0.95], spin: [0, 28, 0] }] };

const view: Options = {
  shading: 'gouraud',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  camera: { eye: [0, 0.95, 2.3], target: [0, 0.05, 0] },
};

const GOURAUD: Options = {
  shading: 'gouraud',
  raster: 'halfspace',
  zbuffer: true,
  cull: true,
  debug: 'none',
  width: 240,
  height: 150,
  background: LAB_BACKGROUND,
};
const CAMERA = { eye: [0.8, 1.4, 5.2], target: [0, 0, 0] };
const BEHIND = { eye: [-1.5, 0.9, -5.2], target: [0, 0, 0] };
// From behind the objects the lights are in front of them: there the side the
// eye sees is lit only at its rim, and a light behind the surface must add nothing.
// With culling off every vertex shows, and an orthographic camera still has its
// eye direction V = -p / |p|, as the instructions define it.
const VIEWS: { name: string; options: Options }[] = [
  { name: 'from behind', options: { camera: BEHIND, cull: true } },
  { name: 'from the front', options: { camera: CAMERA, cull: true } },
  {
    name: 'from above, orthographic, culling off',
    options: { camera: { eye: [0.5, 5.6, 1.1], target: [0, 0, 0], projection: 'orthographic' }, cull: false },
  },
];
// Normals from view-space faces and the reference's (averaged in object space,
// then turned) agree to float rounding of unit vectors: a few 1e-6. Unweighted
// averages on the lumpy ball are off by 1e-2 and more.
const NORMAL_TOLERANCE = 1e-4;
// Colours 0 to 1: a quarter of one 8-bit level.
const COLOUR_TOLERANCE = 1e-3;
const SHINY: Material = { ambient: 0.05, diffuse: 0.4, specular: 0.9, shininess: 12 };

/** Seeded poses: turned every way, scaled unevenly, side by side. */
function poses(seed: number, count: number): Pose[] {
  const random = seeded(seed);
  return Array.from({ length: count }, (_, i) => {
    const s = () => between(random, 0.6, 1.3);
    const r = () => between(random, -180, 180);
    return pose({
      scale: [s(), s(), s()],
      rotate: [r(), r(), r()],
      translate: [2.4 * (i - (count - 1) / 2), between(random, -0.3, 0.3), between(random, -0.5, 0.5)],
    });
  });
}

/**
 * A ball with lumps and uneven faces: each vertex of the sphere moved out or in,
 * and along the surface, by amounts hashed from where it is (so the seam's twin
 * vertices move alike). Around a vertex the faces then differ in area, which is
 * what tells an area-weighted average from an unweighted one.
 */
function lumpyBall(runner: LabRunner): MeshData {
  const { positions, indices } = shapeMesh(runner, 'sphere', 14);
  const hash = (x: number, y: number, z: number, k: number) => {
    const h = Math.sin(12.9898 * x + 78.233 * y + 37.719 * z + 4.1 * k) * 43758.5453;
    return h - Math.floor(h) - 0.5;
  };
  const moved = positions.slice();
  for (let v = 0; v < moved.length; v += 3) {
    const [x, y, z] = [positions[v], positions[v + 1], positions[v + 2]].map((c) => Math.round(c * 1e4) / 1e4);
    const out = 1 + 0.18 * hash(x, y, z, 0);
    for (let k = 0; k < 3; k++) moved[v + k] = out * positions[v + k] + 0.07 * hash(x, y, z, k + 1);
  }
  return { positions: moved, indices };
}

/** The teapot's surface without its own normals. */
function teapot(runner: LabRunner): MeshData {
  return shapeMesh(runner, 'teapot');
}

const poseText = (p: Pose) => `scale ${vec(p.scale)}, rotate ${vec(p.rotate)}`;

/** The vertices the reference's kept triangles use: those whose colour shows. */
function shownVertices(s: Snapshot): number[] {
  const used = new Set<number>();
  for (const t of s.visible) for (let k = 0; k < 3; k++) used.add(s.indices[3 * t + k]);
  return [...used].sort((x, y) => x - y);
}

function pick(stream: Float32Array, vertices: number[]): Float32Array {
  return Float32Array.from(vertices.flatMap((v) => [stream[3 * v], stream[3 * v + 1], stream[3 * v + 2]]));
}

/** Vertex v and the object it belongs to. */
function whereIs(perObject: number, v: number): string {
  return `vertex ${v} (object ${Math.floor(v / perObject)})`;
}

function vertexNormals(runner: LabRunner): Finding {
  runner.set({ ...GOURAUD, camera: CAMERA });
  const mesh = lumpyBall(runner);
  const ps = poses(801, 3);
  loadWithoutNormals(runner, mesh, ps);
  const yours = runner.run(true, 'view'),
    reference = runner.run(false, 'view');
  const perObject = mesh.positions.length / 3;
  const m = compareNumbers(yours.normals, reference.normals, NORMAL_TOLERANCE);
  const compared = `the view-space normal of every vertex after your view stage against the reference's (averaged from the faces, weighted by area), on 3 lumpy balls of ${mesh.indices.length / 3} faces each, turned and unevenly scaled by seeded poses`;
  return numbersFinding(
    compared,
    m,
    NORMAL_TOLERANCE,
    (i) => {
      const v = Math.floor(i / 3);
      return `${whereIs(perObject, v)} ${'xyz'[i % 3]}, ${poseText(ps[Math.floor(v / perObject)])}`;
    },
    [yours.normals.length, reference.normals.length],
  );
}

/**
 * The lit colour of every vertex a kept triangle of the reference's uses: the
 * teapot posed three ways, under `material`, seen from each of VIEWS. One
 * comparison over all views, so the numbers compared are the same for every
 * stage: r, g and b of each shown vertex, view by view.
 */
function vertexColours(what: string, seed: number, material: Material) {
  return (runner: LabRunner): Finding => {
    runner.set(GOURAUD);
    return withMaterial(runner, material, () => {
      const mesh = teapot(runner);
      const ps = poses(seed, 3);
      loadWithoutNormals(runner, mesh, ps);
      const perObject = mesh.positions.length / 3;
      const yours: number[] = [],
        reference: number[] = [],
        names: ((channel: number) => string)[] = [];
      const counts: string[] = [];
      for (const { name, options } of VIEWS) {
        runner.set(options);
        const mine = runner.run(true, 'view'),
          theirs = runner.run(false, 'view');
        const shown = shownVertices(theirs);
        yours.push(...pick(mine.colors, shown));
        reference.push(...pick(theirs.colors, shown));
        for (const v of shown)
          names.push(
            (k) => `${whereIs(perObject, v)} ${'rgb'[k]} seen ${name}, ${poseText(ps[Math.floor(v / perObject)])}`,
          );
        counts.push(`${shown.length} seen ${name}`);
      }
      const m = compareNumbers(yours, reference, COLOUR_TOLERANCE);
      const compared =
        `r, g and b (0 to 1) your view stage gave every vertex of the reference's kept faces, against the reference's: 3 teapots in seeded poses, ${what}, ` +
        `lit by a directional light and a point light; the vertices shown: ${counts.join('; ')}; ${m.count} numbers in all`;
      return numbersFinding(compared, m, COLOUR_TOLERANCE, (i) => names[Math.floor(i / 3)](i % 3));
    });
  };
}

// The pictures of the picture check: the lab's own, and the teapot shiny from the
// lab's camera (highlights brighter than 1 before the cap) and from behind (the
// lights behind most of what the eye sees).
const PICTURES: { name: string; camera?: Options['camera']; material?: Material }[] = [
  { name: 'as the lab shows it' },
  { name: 'shiny', material: SHINY },
  { name: 'shiny, from behind', camera: { eye: [-1.2, 0.8, -2.6], target: [0, 0.05, 0] }, material: SHINY },
];

/** The lab's teapot (its normals averaged from its faces) drawn to the end in each of PICTURES; the first that fails stands for all. */
function picture(runner: LabRunner): Finding {
  loadWithoutNormals(runner, teapot(runner), [poseAt(scene.objects[0], 1.9)]);
  const findings = PICTURES.map(({ name, camera, material }) => {
    runner.set({ ...GOURAUD, ...view, ...(camera && { camera }) });
    return withMaterial(runner, material ?? {}, () => {
      const yours = runner.run(true, 'raster'),
        reference = runner.run(false, 'raster');
      return {
        name,
        finding: closePicturesFinding('', yours.width, yours.height, yours.pixels, reference.pixels, 1, 12),
      };
    });
  });
  return firstFailing(
    `the lab's teapot (its normals averaged from its faces), Gouraud shaded, ${PICTURES.map((p) => p.name).join('; ')}: each picture drawn to the end after your view stage against the reference's`,
    findings,
  );
}

const checks: Check[] = [
  { id: 'vertex-normals', title: 'Vertex normals from the faces', run: vertexNormals },
  {
    id: 'diffuse',
    title: 'Ambient and diffuse light',
    run: vertexColours('with no specular highlight (ks = 0)', 802, { specular: 0 }),
  },
  {
    id: 'specular',
    title: 'Specular highlights',
    run: vertexColours(
      `shiny (ka ${SHINY.ambient}, kd ${SHINY.diffuse}, ks ${SHINY.specular}, n ${SHINY.shininess})`,
      803,
      SHINY,
    ),
  },
  { id: 'picture', title: 'The picture', run: picture },
];

export default defineLab({
  number: 8,
  title: 'Gouraud shading',
  paper: 'A8',
  summary:
    'The view stage lights every vertex: normals averaged from the faces, the Phong model; the colours blended across each face.',
  scene,
  view,
  stages: ['view'],
  // The normals the object and world stages turned are half the answer: the checks give the stage zeros in their place.
  hide: (frame) => frame.normals.fill(0),
  checks,
});
