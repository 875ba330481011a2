// Lab 11: Texture mapping. The raster stage looks up a texture at
// every pixel: texture coordinates interpolated perspective-correctly,
// the texture sampled nearest or bilinear, coordinates outside [0, 1]
// wrapped by repeat or clamp.
//
// The rasterizer and the depth test are given (Labs 6 and 7). Yours:
// the perspective-correct weights, wrap and index, nearest and
// bilinear, and the whole turns a repeating texture can lose.
//
// frame.texture is { texels, width, height, filter, wrap }: texels
// is one Uint32 per texel, RGBA8 with R in the low byte, row by row
// from v = 0; filter is 'nearest' or 'bilinear', wrap 'repeat' or
// 'clamp'. frame.uvs holds u v per vertex; frame.colors the light
// the view stage worked out at each vertex, which the texel is
// multiplied by.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// The edge function of a -> b at p: twice the signed area of (a, b, p).
function edge(ax, ay, bx, by, px, py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

// A centre exactly on an edge belongs to the triangle only when the
// edge is a top edge or a left edge.
function bias(ax, ay, bx, by) {
  return (ay === by && bx > ax) || by < ay ? 0 : -1;
}

const f32 = Math.fround;
const texel = [0, 0, 0];

function drawTriangle(frame, i) {
  const { screenXY: xy, drawTris, width, height, color, depth, uvs, colors: light, texture } = frame;
  let a = drawTris[3 * i], b = drawTris[3 * i + 1], c = drawTris[3 * i + 2];
  let ax = xy[2 * a], ay = xy[2 * a + 1], bx = xy[2 * b], by = xy[2 * b + 1], cx = xy[2 * c], cy = xy[2 * c + 1];
  let area = edge(ax, ay, bx, by, cx, cy);
  if (area === 0) return;
  if (area < 0) {
    // Wind it the other way round (swap b and c): inside is E > 0.
    [b, c, bx, cx, by, cy] = [c, b, cx, bx, cy, by];
    area = -area;
  }
  // The centres in the triangle's box (screenXY is in 1/256 pixel).
  const minX = Math.max(0, (Math.min(ax, bx, cx) + 127) >> 8), maxX = Math.min(width - 1, (Math.max(ax, bx, cx) - 128) >> 8);
  const minY = Math.max(0, (Math.min(ay, by, cy) + 127) >> 8), maxY = Math.min(height - 1, (Math.max(ay, by, cy) - 128) >> 8);
  const bias0 = bias(bx, by, cx, cy), bias1 = bias(cx, cy, ax, ay), bias2 = bias(ax, ay, bx, by);
  const za = frame.screenZ[a], dzb = (frame.screenZ[b] - za) / area, dzc = (frame.screenZ[c] - za) / area;
  const wa = frame.screenInvW[a], wb = frame.screenInvW[b], wc = frame.screenInvW[c];

  // The corners' texture coordinates. TODO: with a repeating texture,
  // take the same whole turns off all three first (see "Coordinates
  // near 10 000").
  const ua = uvs[2 * a], ub = uvs[2 * b], uc = uvs[2 * c];
  const va = uvs[2 * a + 1], vb = uvs[2 * b + 1], vc = uvs[2 * c + 1];
  const sample = texture.filter === 'nearest' ? nearest : bilinear;

  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const px = 256 * x + 128, py = 256 * y + 128;
      // e0 weighs corner a, e1 corner b, e2 corner c.
      const e0 = edge(bx, by, cx, cy, px, py), e1 = edge(cx, cy, ax, ay, px, py), e2 = edge(ax, ay, bx, by, px, py);
      if (e0 + bias0 < 0 || e1 + bias1 < 0 || e2 + bias2 < 0) continue;
      const p = y * width + x;
      const z = f32(za + (e1 * dzb + e2 * dzc));
      if (depth && !(z < depth[p])) continue;
      if (depth) depth[p] = z;
      // TODO: the perspective-correct weights of a, b and c at this
      // centre (they sum to 1). These are the screen-space ones.
      const k0 = e0 / area, k1 = e1 / area, k2 = e2 / area;
      sample(texture, k0 * ua + k1 * ub + k2 * uc, k0 * va + k1 * vb + k2 * vc, texel);
      color[p] = frame.rgba(
        texel[0] * (k0 * light[3 * a] + k1 * light[3 * b] + k2 * light[3 * c]),
        texel[1] * (k0 * light[3 * a + 1] + k1 * light[3 * b + 1] + k2 * light[3 * c + 1]),
        texel[2] * (k0 * light[3 * a + 2] + k1 * light[3 * b + 2] + k2 * light[3 * c + 2]),
      );
    }
  }
}

// A coordinate into [0, 1]. TODO: its fraction for 'repeat' (for
// negative u too), the nearer edge for 'clamp'.
function wrap(u, mode) {
  return u;
}

// A texel number back into 0 .. n-1. TODO: around for 'repeat', the
// edge texel for 'clamp'.
function index(i, n, mode) {
  return i;
}

// TODO: the texel that holds (u, v) into out (r, g, b in 0..1), with
// add(clear(out), texel, 1).
function nearest(t, u, v, out) {
  return clear(out);
}

// TODO: the four texels whose centres surround (u, v), each added to
// out with its bilinear weight.
function bilinear(t, u, v, out) {
  return clear(out);
}

function clear(out) {
  out[0] = out[1] = out[2] = 0;
  return out;
}

// Adds weight times an RGBA8 texel's colour (0..1, R in the low byte) to out.
function add(out, c, weight) {
  const k = weight / 255;
  out[0] += k * (c & 255);
  out[1] += k * ((c >>> 8) & 255);
  out[2] += k * ((c >>> 16) & 255);
  return out;
}
