// Lab 13: Performance. This raster stage is right (it draws exactly
// what the reference draws: half-space edge functions, the top-left
// rule, the z-buffer) and slow: every pixel of every triangle's box
// makes a point, an array and two closures and calls bias() with a
// spread; every centre inside divides by the area twice, and every
// pixel drawn calls two accessors.
// Make it fast without changing one pixel it draws.
//
// Open the profiler under the code: the raster bar is this function.
// Time the whole frame against the reference with Check.

export default function raster(frame) {
  for (let i = 0; i < frame.drawCount; i++) drawTriangle(frame, i);
}

// A drawn triangle's corners, wound so that inside is E > 0: x and y in
// 1/256 pixel, z the window depth.
function corners(frame, i) {
  const t = new Float32Array(12);
  frame.getScreenTriangle(i, t);
  const [a, b, c] = [0, 1, 2].map((k) => ({
    x: frame.screenXY[2 * frame.drawTris[3 * i + k]],
    y: frame.screenXY[2 * frame.drawTris[3 * i + k] + 1],
    z: t[4 * k + 2],
  }));
  return edge(a, b, c) < 0 ? [a, c, b] : [a, b, c];
}

// The edge function of a -> b at p: twice the signed area of (a, b, p).
function edge(a, b, p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// A centre exactly on an edge belongs to the triangle only when the
// edge is a top edge or a left edge.
function bias(a, b) {
  return (a.y === b.y && b.x > a.x) || b.y < a.y ? 0 : -1;
}

function drawTriangle(frame, i) {
  const [a, b, c] = corners(frame, i);
  const area = edge(a, b, c);
  if (area === 0) return;
  const xs = [a.x, b.x, c.x], ys = [a.y, b.y, c.y];
  // The centres in the triangle's box.
  const minX = Math.max(0, (Math.min(...xs) + 127) >> 8), maxX = Math.min(frame.width - 1, (Math.max(...xs) - 128) >> 8);
  const minY = Math.max(0, (Math.min(...ys) + 127) >> 8), maxY = Math.min(frame.height - 1, (Math.max(...ys) - 128) >> 8);
  const edges = [[b, c], [c, a], [a, b]]; // each opposite the corner it weighs

  for (let y = minY; y <= maxY; y++) {
    for (let x = minX; x <= maxX; x++) {
      const centre = { x: 256 * x + 128, y: 256 * y + 128 };
      const e = edges.map(([p, q]) => edge(p, q, centre));
      if (!e.every((v, k) => v + bias(...edges[k]) >= 0)) continue;
      const z = depthAt(a, b, c, e, area);
      if (!(z < frame.depth[y * frame.width + x])) continue; // a tie stays with the one drawn first
      frame.depth[y * frame.width + x] = z;
      frame.setPixel(x, y, colourOf(frame, i));
    }
  }
}

// z = za + (E1 (zb - za) + E2 (zc - za)) / area, rounded once to a float.
function depthAt(a, b, c, e, area) {
  return Math.fround(a.z + (e[1] * ((b.z - a.z) / area) + e[2] * ((c.z - a.z) / area)));
}

function colourOf(frame, i) {
  const f = frame.faceColors, id = 3 * frame.drawIds[i];
  return frame.rgba(f[id], f[id + 1], f[id + 2]);
}
