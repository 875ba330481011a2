// The "API" raster variant: instead of our own rasterizer, let the browser's Canvas
// 2D fill each screen triangle as a path, the way a program would draw with a
// graphics library's fillPolygon. It is the baseline the C++ variants are measured
// against, in speed and in error.
//
// What it can and cannot do, and why:
// - No z-buffer. Triangles are painted in the order the view stage leaves them;
//   with the z-buffer off that stage sorts them back to front (the painter's
//   algorithm), so the worker turns the z-buffer off while this variant is active.
// - One colour per triangle: the face colour (flat), or for smoother modes the
//   average of the three lit vertex colours. No per-pixel shading or textures: the
//   worker has the core light Phong, textured and bump scenes per vertex instead.
// - Canvas 2D antialiases path edges and has no fill rule for shared edges, so
//   thin seams of background show between neighbouring triangles. That is the
//   error this variant is measured for.
// - Reading the picture back (getImageData) allocates a new image every frame:
//   Canvas 2D has no way to read into a buffer we own.
import type { EaselCore } from '../core';

const SUBPIXEL = 1 / 256; // screen coordinates arrive in 24.8 fixed point
const MAX_STYLES = 1 << 16;

export class Canvas2DRaster {
  private canvas: OffscreenCanvas | null = null;
  private context: OffscreenCanvasRenderingContext2D | null = null;
  // fillStyle must be a string; build each colour's string once and keep it, so a
  // steady scene makes no new strings from frame to frame.
  private styles = new Map<number, string>();

  /** Rasterizes the screen stage's output into colour buffer `target`.
   * Returns the number of triangles painted. */
  draw(core: EaselCore, target: 0 | 1, shading: string, background: number): number {
    const context = this.contextFor(core.width, core.height);
    const width = core.width,
      height = core.height;
    context.fillStyle = this.style(background & 0xff, (background >>> 8) & 0xff, (background >>> 16) & 0xff);
    context.fillRect(0, 0, width, height);

    const { count, tris, ids, xy, faceColors, vertexColors } = core.screenOutput();
    const perVertex = shading !== 'flat' && vertexColors != null && vertexColors.length > 0;
    const perFace = faceColors != null && faceColors.length > 0;
    const wire = shading === 'wireframe';
    if (wire) context.lineWidth = 1;

    for (let i = 0; i < count; i++) {
      const a = tris[3 * i],
        b = tris[3 * i + 1],
        c = tris[3 * i + 2];
      let r = 1,
        g = 1,
        bl = 1;
      if (perVertex) {
        r = (vertexColors![3 * a] + vertexColors![3 * b] + vertexColors![3 * c]) / 3;
        g = (vertexColors![3 * a + 1] + vertexColors![3 * b + 1] + vertexColors![3 * c + 1]) / 3;
        bl = (vertexColors![3 * a + 2] + vertexColors![3 * b + 2] + vertexColors![3 * c + 2]) / 3;
      } else if (perFace) {
        const f = 3 * ids[i];
        r = faceColors![f];
        g = faceColors![f + 1];
        bl = faceColors![f + 2];
      }
      const style = this.style(to8(r), to8(g), to8(bl));
      context.beginPath();
      context.moveTo(xy[2 * a] * SUBPIXEL, xy[2 * a + 1] * SUBPIXEL);
      context.lineTo(xy[2 * b] * SUBPIXEL, xy[2 * b + 1] * SUBPIXEL);
      context.lineTo(xy[2 * c] * SUBPIXEL, xy[2 * c + 1] * SUBPIXEL);
      context.closePath();
      if (wire) {
        context.strokeStyle = style;
        context.stroke();
      } else {
        context.fillStyle = style;
        context.fill();
      }
    }

    // Copy the picture into the pipeline's colour buffer, so presenting, pixels()
    // and the debug views see it like any other variant's output. The view is taken
    // after screenOutput(): nothing here can grow memory in between.
    const image = context.getImageData(0, 0, width, height);
    core.colorView(target).set(image.data);
    return count;
  }

  private contextFor(width: number, height: number): OffscreenCanvasRenderingContext2D {
    if (!this.canvas || !this.context) {
      this.canvas = new OffscreenCanvas(width, height);
      // A CPU-side canvas: we read every frame back.
      this.context = this.canvas.getContext('2d', { willReadFrequently: true, alpha: false })!;
    } else if (this.canvas.width !== width || this.canvas.height !== height) {
      this.canvas.width = width; // resizing resets the context's state, which we set per frame anyway
      this.canvas.height = height;
    }
    return this.context;
  }

  private style(r: number, g: number, b: number): string {
    const key = (r << 16) | (g << 8) | b;
    let s = this.styles.get(key);
    if (s === undefined) {
      if (this.styles.size >= MAX_STYLES) this.styles.clear();
      s = `rgb(${r},${g},${b})`;
      this.styles.set(key, s);
    }
    return s;
  }
}

function to8(v: number): number {
  return v <= 0 ? 0 : v >= 1 ? 255 : Math.round(v * 255);
}
