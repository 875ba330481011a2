import type { CameraOptions } from '../../web/src/engine/options';

export interface Triangles {
  points: number[][];
  indices: number[];
  uvs?: number[][];
}

/** Triangles in world coordinates, the target's size and the camera. */
export interface Scene extends Triangles {
  width: number;
  height: number;
  camera: CameraOptions;
}

export function seeded(seed: number): () => number;
export function screenCamera(w: number, h: number): CameraOptions;
export const VIEW_CAMERA: CameraOptions;
export function screenScene(triangles: Triangles, w?: number, h?: number): Scene;
export function viewScene(triangles: Triangles, camera?: Partial<CameraOptions>, w?: number, h?: number): Scene;

export function fan(n: number, cx: number, cy: number, r: number): Triangles;
export const FAN: { centre: number[]; radius: number; scene: Scene };
export function jitteredGrid(seed: number, n: number, cell: number): Triangles;
export const GRIDS: Record<string, Scene>;

export const NEAR_PLANE: Record<string, number[][]>;
export function nearPlaneTogether(): Scene;
export const FAR_OFF_SCREEN: Record<string, Scene>;

export const DEGENERATE: { screen: Scene; view: Scene };
export const SLIVER_PAIRS: { centres: number; scene: Scene }[];
export function randomSubpixel(seed: number): Scene;
export function perspectiveSubpixel(seed: number): Scene;

export const COPLANAR: Record<string, { exact: boolean; scene: Scene }>;
export function planesApart(nearFirst: boolean): Scene;

export function grazingPlane(): Scene;
export function shiftedQuad(shift: number): Scene;
export function brokenGrid(): Scene;
