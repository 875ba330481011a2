// An orbit camera: the eye moves on a sphere around a target point.
//   drag            rotate (azimuth about the up axis, elevation above the ground)
//   wheel           zoom (move the eye nearer or farther)
//   right-drag, shift-drag, middle-drag   pan (move the target in the view plane)
//   arrow keys rotate, + and - zoom, R resets to the model's fitted view.
// It produces the camera options the pipeline takes; near and far are left out, so
// the core fits them to the scene.
import type { Bounds } from '../engine/protocol';
import type { CameraOptions } from '../engine/options';

const DEG = Math.PI / 180;
const TURN_PER_PIXEL = 0.5 * DEG; // radians, for a pixel of drag
const MAX_ELEVATION = 89 * DEG;
const HOME_AZIMUTH = 0;
const HOME_ELEVATION = 15 * DEG;
const FILL = 0.84; // how much of the view a fitted model's bounding box may take

export class OrbitControls {
  target = [0, 0, 0];
  distance = 3;
  azimuth = HOME_AZIMUTH; // radians about +y; 0 looks from +z towards -z
  elevation = HOME_ELEVATION;
  fovY = 45; // degrees
  projection: 'perspective' | 'orthographic' = 'perspective';
  near: number | undefined;
  far: number | undefined;
  /** Called whenever the camera moved, at most once per animation frame. */
  onChange: (camera: CameraOptions) => void = () => {};
  /** Turns the camera for a drag of (dx, dy) pixels instead of `rotate` (lab 5: the
   * student's own orbit); the arrow keys count as a drag of ten pixels. */
  turnBy: ((dx: number, dy: number) => void) | null = null;

  /** Off while the picture is inspected (inspector.ts): the camera holds still. */
  enabled = true;

  private element: HTMLElement;
  private home = { target: [0, 0, 0], distance: 3 };
  private drag: { id: number; x: number; y: number; pan: boolean } | null = null;
  private pending = false;

  constructor(element: HTMLElement) {
    this.element = element;
    element.addEventListener('pointerdown', this.pointerDown);
    element.addEventListener('pointermove', this.pointerMove);
    element.addEventListener('pointerup', this.pointerUp);
    element.addEventListener('pointercancel', this.pointerUp);
    element.addEventListener('wheel', this.wheel, { passive: false });
    element.addEventListener('contextmenu', (e) => e.preventDefault());
    window.addEventListener('keydown', this.keyDown);
  }

  /** Frames a bounding box as seen from the home direction: the target at its
   * centre, the eye as near as it can be with all eight corners inside FILL of the
   * view, across and up. */
  fit(bounds: Bounds | undefined): void {
    const min = bounds?.min ?? [-1, -1, -1];
    const max = bounds?.max ?? [1, 1, 1];
    const center = [0, 1, 2].map((i) => 0.5 * (min[i] + max[i]));
    const box = this.element.getBoundingClientRect();
    const aspect = box.width > 0 && box.height > 0 ? box.width / box.height : 1;
    const tanY = FILL * Math.tan(0.5 * this.fovY * DEG);
    const tanX = tanY * aspect;
    // The home camera's axes: right, up, and back towards the eye.
    const sa = Math.sin(HOME_AZIMUTH),
      ca = Math.cos(HOME_AZIMUTH);
    const se = Math.sin(HOME_ELEVATION),
      ce = Math.cos(HOME_ELEVATION);
    let distance = 0;
    for (let i = 0; i < 8; i++) {
      const px = (i & 1 ? max[0] : min[0]) - center[0];
      const py = (i & 2 ? max[1] : min[1]) - center[1];
      const pz = (i & 4 ? max[2] : min[2]) - center[2];
      const x = px * ca - pz * sa;
      const y = -px * se * sa + py * ce - pz * se * ca;
      const z = px * ce * sa + py * se + pz * ce * ca;
      // A corner at (x, y) in the view plane, z nearer the eye, is inside when
      // |x| <= (distance - z) tanX and |y| <= (distance - z) tanY.
      distance = Math.max(distance, z + Math.abs(x) / tanX, z + Math.abs(y) / tanY);
    }
    this.home = { target: center, distance: distance > 0 ? distance : 3 };
    this.reset();
  }

  reset(): void {
    this.target = [...this.home.target];
    this.distance = this.home.distance;
    this.azimuth = HOME_AZIMUTH;
    this.elevation = HOME_ELEVATION;
    this.changed();
  }

  /** Takes over a camera given from outside (window.easel.set), so dragging
   * continues from where it is. */
  setCamera(camera: CameraOptions): void {
    const [ex, ey, ez] = camera.eye;
    const [tx, ty, tz] = camera.target;
    const dx = ex - tx,
      dy = ey - ty,
      dz = ez - tz;
    this.target = [tx, ty, tz];
    this.distance = Math.hypot(dx, dy, dz) || 1e-6;
    this.elevation = Math.asin(Math.max(-1, Math.min(1, dy / this.distance)));
    this.azimuth = Math.atan2(dx, dz);
    if (camera.fovY !== undefined) this.fovY = camera.fovY;
    if (camera.projection !== undefined) this.projection = camera.projection;
    this.near = camera.near;
    this.far = camera.far;
  }

  camera(): CameraOptions {
    const ce = Math.cos(this.elevation);
    const eye = [
      this.target[0] + this.distance * ce * Math.sin(this.azimuth),
      this.target[1] + this.distance * Math.sin(this.elevation),
      this.target[2] + this.distance * ce * Math.cos(this.azimuth),
    ];
    const camera: CameraOptions = { eye, target: [...this.target], up: [0, 1, 0], fovY: this.fovY };
    if (this.projection !== 'perspective') camera.projection = this.projection;
    if (this.near !== undefined) camera.near = this.near;
    if (this.far !== undefined) camera.far = this.far;
    return camera;
  }

  /** A drag of (dx, dy) pixels, by `turnBy` when it is set. */
  turn(dx: number, dy: number): void {
    if (this.turnBy) this.turnBy(dx, dy);
    else this.dragTurn(dx, dy);
  }

  /** This page's turn for a drag: half a degree a pixel; right turns the eye left round the target, down raises it. */
  dragTurn(dx: number, dy: number): void {
    this.rotate(dx * TURN_PER_PIXEL, dy * TURN_PER_PIXEL);
  }

  rotate(dAzimuth: number, dElevation: number): void {
    this.azimuth -= dAzimuth;
    this.elevation = Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, this.elevation + dElevation));
    this.changed();
  }

  zoom(factor: number): void {
    this.distance = Math.max(1e-4, this.distance * factor);
    this.changed();
  }

  /** Moves the target by a drag of (dx, dy) pixels in the view plane. */
  pan(dx: number, dy: number): void {
    const height = this.element.getBoundingClientRect().height || 600;
    const worldPerPixel = (2 * this.distance * Math.tan(0.5 * this.fovY * DEG)) / height;
    // The camera's right and up axes, from the azimuth and elevation.
    const sa = Math.sin(this.azimuth),
      ca = Math.cos(this.azimuth);
    const se = Math.sin(this.elevation),
      ce = Math.cos(this.elevation);
    const right = [ca, 0, -sa];
    const up = [-se * sa, ce, -se * ca];
    for (let i = 0; i < 3; i++) this.target[i] += worldPerPixel * (-dx * right[i] + dy * up[i]);
    this.changed();
  }

  /** Reports a change now rather than on the next animation frame. */
  flush(): void {
    if (!this.pending) return;
    this.pending = false;
    this.onChange(this.camera());
  }

  private changed(): void {
    if (this.pending) return;
    this.pending = true;
    requestAnimationFrame(this.flushOnFrame);
  }

  private flushOnFrame = (): void => this.flush();

  private pointerDown = (e: PointerEvent): void => {
    if (this.drag || !this.enabled) return;
    const pan = e.button === 2 || e.button === 1 || e.shiftKey;
    this.drag = { id: e.pointerId, x: e.clientX, y: e.clientY, pan };
    this.element.setPointerCapture(e.pointerId);
    this.element.focus({ preventScroll: true });
    e.preventDefault();
  };

  private pointerMove = (e: PointerEvent): void => {
    const drag = this.drag;
    if (!drag || drag.id !== e.pointerId) return;
    const dx = e.clientX - drag.x,
      dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    if (drag.pan) this.pan(dx, dy);
    else this.turn(dx, dy);
  };

  private pointerUp = (e: PointerEvent): void => {
    if (this.drag?.id !== e.pointerId) return;
    this.drag = null;
    if (this.element.hasPointerCapture(e.pointerId)) this.element.releasePointerCapture(e.pointerId);
  };

  private wheel = (e: WheelEvent): void => {
    e.preventDefault();
    if (!this.enabled) return;
    const lines = e.deltaMode === 1 ? 33 : e.deltaMode === 2 ? 400 : 1;
    this.zoom(Math.exp(e.deltaY * lines * 0.0015));
  };

  private keyDown = (e: KeyboardEvent): void => {
    const t = e.target as HTMLElement | null;
    if (t && (t.tagName === 'INPUT' || t.tagName === 'SELECT' || t.tagName === 'TEXTAREA' || t.isContentEditable))
      return;
    if (e.ctrlKey || e.metaKey || e.altKey || !this.enabled) return;
    const step = 10; // pixels of drag: 5 degrees
    switch (e.key) {
      case 'ArrowLeft':
        this.turn(-step, 0);
        break;
      case 'ArrowRight':
        this.turn(step, 0);
        break;
      case 'ArrowUp':
        this.turn(0, step);
        break;
      case 'ArrowDown':
        this.turn(0, -step);
        break;
      case '+':
      case '=':
        this.zoom(1 / 1.1);
        break;
      case '-':
      case '_':
        this.zoom(1.1);
        break;
      case 'r':
      case 'R':
        this.reset();
        break;
      default:
        return;
    }
    e.preventDefault();
  };
}
