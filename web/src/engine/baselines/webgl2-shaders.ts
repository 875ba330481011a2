// The WebGL2 baseline's shaders: the pipeline's lighting model (wasm/src/pipeline/
// lighting.h) and shading modes (view.cpp, raster/fragment.h) in GLSL ES 3.00, so
// that the picture differs from ours only where the GPU's own rules differ: its
// rasterization, its float precision, its texture units.
//
// One vertex and one fragment source, specialised per mode by a #define:
//   FLAT       lit once per face, at its centroid, from the eye's side (faces layout)
//   GOURAUD    lit per vertex, colours interpolated; TEXTURED multiplies a texel in
//   PHONG      lit per pixel with the interpolated normal; BUMP (no height map
//              here) is Phong with the texture as albedo
//   WIRE       the triangle's edges, about one pixel wide (faces layout)
//   TRIANGLES  each triangle in the colour the 'triangles' debug view hashes
//   DEPTH, NORMALS  the debug views of the same names
//   OVERDRAW   one count per fragment (added up by blending, with no depth test)
// Everything is lit in view space: the eye at the origin looking down -z.
//
// The application-style baseline (webgl2-app.ts) has a program of its own,
// appShaderSources(): Gouraud alone, with the same lighting model and nothing else
// in its vertices or fragments.

export const MODES = [
  'FLAT',
  'GOURAUD',
  'TEXTURED',
  'PHONG',
  'BUMP',
  'WIRE',
  'TRIANGLES',
  'DEPTH',
  'NORMALS',
  'OVERDRAW',
] as const;
export type Mode = (typeof MODES)[number];

/** Modes drawn from the faces layout: three vertices of its own per triangle. */
export const FACE_MODES: readonly Mode[] = ['FLAT', 'WIRE', 'TRIANGLES'];

/** Attribute locations, shared by both layouts. */
export const ATTRIBUTE = { position: 0, centroid: 1, normal: 2, albedo: 3, uv: 4 } as const;

export const MAX_LIGHTS = 4;

const LIGHTING = `
uniform int uLightCount;
uniform int uLightKind[${MAX_LIGHTS}];      // 0 directional, 1 point
uniform vec3 uLightVector[${MAX_LIGHTS}];   // direction towards it, or its position
uniform vec3 uLightColor[${MAX_LIGHTS}];
uniform vec4 uMaterial;                     // ambient, diffuse, specular, shininess

// A unit vector along d, or 'otherwise' when d has no length.
vec3 directionOr(vec3 d, vec3 otherwise) {
  float len2 = dot(d, d);
  return len2 > 0.0 ? d * inversesqrt(len2) : otherwise;
}

// I = ka*albedo + sum of (kd*max(N.L,0)*albedo + ks*max(R.V,0)^n) * light colour.
vec3 phong(vec3 p, vec3 n, vec3 albedo) {
  vec3 v = directionOr(-p, vec3(0, 0, 1));
  vec3 c = uMaterial.x * albedo;
  for (int i = 0; i < ${MAX_LIGHTS}; ++i) {
    if (i >= uLightCount) break;
    vec3 L = uLightKind[i] == 0 ? uLightVector[i] : directionOr(uLightVector[i] - p, n);
    float nl = dot(n, L);
    if (nl <= 0.0) continue;
    vec3 r = 2.0 * nl * n - L;
    c += (uMaterial.y * nl * albedo + uMaterial.z * pow(max(dot(r, v), 0.0), uMaterial.w)) * uLightColor[i];
  }
  return min(c, vec3(1));
}
`;

const VERTEX = `
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aCentroid;   // faces layout: the face's centroid
layout(location = 2) in vec3 aNormal;     // the vertex normal, or (faces) the face's
layout(location = 3) in vec3 aAlbedo;
layout(location = 4) in vec2 aUV;

uniform mat4 uModelView;    // view * world * object
uniform mat4 uProjection;   // flipped in y: row 0 of the read-back is the top
uniform mat3 uNormalMatrix; // the rotation of view * world, times the object's signed cofactor
uniform bool uOrthographic;

out vec3 vPosition;
out vec3 vNormal;
out vec3 vAlbedo;
out vec3 vCorner;
out vec2 vUV;
out vec3 vColor;
flat out vec3 vFaceColor;
flat out uint vId;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1);
  gl_Position = uProjection * p;
  vPosition = p.xyz;
  vNormal = directionOr(uNormalMatrix * aNormal, vec3(0));
  vAlbedo = aAlbedo;
  vUV = aUV;
  // Faces layout: vertex 3t + k is corner k of list triangle t.
  int corner = gl_VertexID % 3;
  vCorner = vec3(corner == 0, corner == 1, corner == 2);
  vId = uint(gl_VertexID / 3);
#if defined(FLAT)
  // The face is lit from the side the eye sees (culling off shows back faces).
  vec3 c = (uModelView * vec4(aCentroid, 1)).xyz;
  vec3 n = vNormal;
  if (uOrthographic ? n.z < 0.0 : dot(n, c) > 0.0) n = -n;
  vFaceColor = dot(n, n) > 0.0 ? phong(c, n, aAlbedo) : uMaterial.x * aAlbedo;
#elif defined(GOURAUD) || defined(TEXTURED)
  vColor = phong(p.xyz, vNormal, aAlbedo);
#endif
}
`;

const FRAGMENT = `
in vec3 vPosition;
in vec3 vNormal;
in vec3 vAlbedo;
in vec3 vCorner;
in vec2 vUV;
in vec3 vColor;
flat in vec3 vFaceColor;
flat in uint vId;

uniform sampler2D uTexture;
uniform bool uHasTexture;
uniform vec3 uLineColor;

out vec4 fragColor;

vec3 texel() {
  return uHasTexture ? texture(uTexture, vUV).rgb : vec3(1);
}

// The 'triangles' view's colour of triangle id (raster/fragment.h, hash_color).
vec3 hashColor(uint id) {
  uint h = id * 0x9e3779b1u;
  h ^= h >> 15;
  h *= 0x85ebca77u;
  h ^= h >> 13;
  uint c = 0x303030u | (h & 0xcfcfcfu);
  return vec3(float(c & 255u), float((c >> 8) & 255u), float((c >> 16) & 255u)) / 255.0;
}

void main() {
  vec3 c;
#if defined(FLAT)
  c = vFaceColor;
#elif defined(GOURAUD)
  c = vColor;
#elif defined(TEXTURED)
  c = texel() * vColor;
#elif defined(PHONG)
  c = phong(vPosition, directionOr(vNormal, vec3(0)), vAlbedo);
#elif defined(BUMP)
  c = phong(vPosition, directionOr(vNormal, vec3(0)), texel());
#elif defined(WIRE)
  // Within about half a pixel of an edge: where a corner weight nears 0.
  vec3 d = vCorner / fwidth(vCorner);
  if (min(d.x, min(d.y, d.z)) > 0.5) discard;
  c = uLineColor;
#elif defined(TRIANGLES)
  c = hashColor(vId);
#elif defined(DEPTH)
  c = vec3(1.0 - gl_FragCoord.z);
#elif defined(NORMALS)
  c = directionOr(vNormal, vec3(0)) * 0.5 + 0.5;
#elif defined(OVERDRAW)
  c = vec3(1.0 / 255.0, 0, 0); // one step of red: blending adds the steps up, exactly
#endif
  fragColor = vec4(c, 1);
}
`;

const HEAD = '#version 300 es\nprecision highp float;\nprecision highp int;\n';

/** The vertex and fragment sources for one mode. */
export function shaderSources(mode: Mode): { vertex: string; fragment: string } {
  const head = `${HEAD}#define ${mode}\n`;
  return { vertex: head + LIGHTING + VERTEX, fragment: head + LIGHTING + FRAGMENT };
}

// Gouraud as an application writes it: the vertex lit in view space with the
// pipeline's Phong model, one colour interpolated across the triangle.
const APP_VERTEX = `
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec3 aNormal;
layout(location = 3) in vec3 aAlbedo;

uniform mat4 uModelView;    // view * world * object
uniform mat4 uProjection;   // flipped in y: row 0 of the read-back is the top
uniform mat3 uNormalMatrix; // the rotation of view * world, times the object's signed cofactor

out vec3 vColor;

void main() {
  vec4 p = uModelView * vec4(aPosition, 1);
  gl_Position = uProjection * p;
  vColor = phong(p.xyz, directionOr(uNormalMatrix * aNormal, vec3(0)), aAlbedo);
}
`;

const APP_FRAGMENT = `
in vec3 vColor;
out vec4 fragColor;

void main() {
  fragColor = vec4(vColor, 1);
}
`;

/** The application-style baseline's program (webgl2-app.ts): Gouraud only. */
export function appShaderSources(): { vertex: string; fragment: string } {
  return { vertex: HEAD + LIGHTING + APP_VERTEX, fragment: HEAD + APP_FRAGMENT };
}
