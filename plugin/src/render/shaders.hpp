#pragma once
// GLSL 3.30 core sources of the renderer's five programs.
//
// The underwater look (kWater): light is absorbed per colour channel with distance (red first,
// T = e^{-k d}) and replaced by the water's own colour, brighter looking up towards the surface
// and the sun. Computed per vertex, not per pixel: llvmpipe evaluates exp, pow and sin with long
// polynomial sequences, once per vertex instead of once per pixel. The floor is tessellated
// finely near the camera so per-vertex fog holds.

namespace castor::render::detail {

inline constexpr const char* kVersion = "#version 330 core\n";

// Shared by the vertex shaders of everything in the water.
inline constexpr const char* kWater = R"(
uniform vec3 u_eye;
uniform vec3 u_sun;   // unit vector towards the light
const vec3 kDeep = vec3(0.012, 0.060, 0.105);
const vec3 kShallow = vec3(0.10, 0.38, 0.47);
const vec3 kExtinction = vec3(0.40, 0.11, 0.085);  // 1/m: red light goes first
vec3 waterColour(vec3 dir) {
  float up = clamp(0.5 + 0.5 * dir.z, 0.0, 1.0);
  float g = max(dot(dir, u_sun), 0.0);
  float g2 = g * g, g4 = g2 * g2;
  return mix(kDeep, kShallow, up * up) + vec3(0.08, 0.14, 0.14) * (g4 * g4 * g2);
}
// Outputs for the fragment: colour = mix(water, surface, transmittance).
void fogAt(vec3 p_WQ, out vec3 water, out vec3 transmittance) {
  vec3 d = p_WQ - u_eye;
  float dist = length(d);
  water = waterColour(d / max(dist, 1e-6));
  transmittance = exp(-kExtinction * dist);
}
)";

// Shared by the fragment shaders of lit surfaces.
inline constexpr const char* kLight = R"(
uniform vec3 u_eye;
uniform vec3 u_sun;
uniform float u_time;
// Sunlight focused by surface ripples: a drifting network of bright lines where three triangle
// waves at 120 degrees all come close to their crests. Arithmetic only (texture fetches and sin
// cost llvmpipe several times more).
float wave(float x) { return abs(fract(x) - 0.5) * 2.0; }  // 0 at crests, 1 between
float caustics(vec3 p_WQ) {
  vec2 q = p_WQ.xy * 2.2;
  float a = wave(q.x + 0.11 * u_time);
  float b = wave(-0.5 * q.x + 0.866 * q.y + 0.07 * u_time);
  float c = wave(-0.5 * q.x - 0.866 * q.y - 0.09 * u_time);
  float m = 1.0 - max(a, max(b, c));   // near 1 only where all three are near their crests
  return 0.80 + 0.9 * m * m;
}
vec3 lit(vec3 albedo, vec3 n, vec3 p_WQ, bool shiny) {
  float diffuse = max(dot(n, u_sun), 0.0) * caustics(p_WQ);
  vec3 ambient = mix(vec3(0.12, 0.18, 0.20), vec3(0.40, 0.52, 0.56), 0.5 + 0.5 * n.z);
  vec3 c = albedo * (ambient + 1.1 * diffuse * vec3(1.0, 0.97, 0.90));
  if (shiny) {
    vec3 h = normalize(u_sun + normalize(u_eye - p_WQ));
    float s = max(dot(n, h), 0.0);
    float s2 = s * s, s4 = s2 * s2, s8 = s4 * s4, s16 = s8 * s8;
    c += 0.30 * s16 * s16;  // Blinn-Phong, exponent 32 by multiplication
  }
  return c;
}
)";

// Robot links, the ghost and the force arrows.
inline constexpr const char* kMeshVertex = R"(
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat3 u_normal_matrix;
out vec3 v_p_W;
out vec3 v_n_W;
out vec3 v_water;
out vec3 v_transmittance;
void main() {
  vec4 p = u_model * vec4(a_position, 1.0);
  v_p_W = p.xyz;
  v_n_W = u_normal_matrix * a_normal;
  fogAt(v_p_W, v_water, v_transmittance);
  gl_Position = u_view_proj * p;
}
)";

inline constexpr const char* kMeshFragment = R"(
in vec3 v_p_W;
in vec3 v_n_W;
in vec3 v_water;
in vec3 v_transmittance;
uniform vec4 u_colour;
uniform float u_rim;       // ghost: edges more opaque than faces, so its outline reads
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_n_W);
  vec3 c = mix(v_water, lit(u_colour.rgb, n, v_p_W, true), v_transmittance);
  float edge = 1.0 - abs(dot(n, normalize(u_eye - v_p_W)));
  o_colour = vec4(c, u_colour.a + (1.0 - u_colour.a) * u_rim * edge * edge);
}
)";

// The floor: a grid of vertices centred under the eye, denser near the centre. Fog
// and the (constant-normal) lighting per vertex; per pixel only the grid lines, anti-aliased
// with fwidth, and the caustics.
inline constexpr const char* kFloorVertex = R"(
layout(location = 0) in vec2 a_offset;   // m from the centre
uniform mat4 u_view_proj;
uniform vec3 u_centre;                   // x, y centre and z of the floor
out vec2 v_xy;
out vec3 v_water_part;                   // water colour x (1 - transmittance)
out vec3 v_lit_part;                     // lit sand x transmittance
void main() {
  vec3 p_WQ = vec3(u_centre.xy + a_offset, u_centre.z);
  vec3 water, transmittance;
  fogAt(p_WQ, water, transmittance);
  const vec3 sand = vec3(0.52, 0.47, 0.36);
  vec3 light = mix(vec3(0.12, 0.18, 0.20), vec3(0.40, 0.52, 0.56), 1.0) + 1.1 * max(u_sun.z, 0.0) * vec3(1.0, 0.97, 0.90);
  v_xy = p_WQ.xy;
  v_water_part = water * (1.0 - transmittance);
  v_lit_part = sand * light * transmittance;
  gl_Position = u_view_proj * vec4(p_WQ, 1.0);
}
)";

inline constexpr const char* kFloorFragment = R"(
in vec2 v_xy;
in vec3 v_water_part;
in vec3 v_lit_part;
out vec4 o_colour;
// Coverage of grid lines `width_px` wide every `spacing` m, given the footprint of a pixel.
float gridLine(vec2 q, vec2 q_per_px, float width_px) {
  vec2 d = abs(fract(q - 0.5) - 0.5) / q_per_px;
  return clamp(0.5 * width_px + 0.5 - min(d.x, d.y), 0.0, 1.0);
}
void main() {
  vec2 m_per_px = max(fwidth(v_xy), vec2(1e-6));
  float minor = gridLine(v_xy * 4.0, m_per_px * 4.0, 1.0);   // 0.25 m
  float major = gridLine(v_xy, m_per_px, 1.8);               // 1 m
  float shade = (1.0 - 0.28 * minor) * (1.0 - 0.60 * major) * caustics(vec3(v_xy, 0.0));
  o_colour = vec4(v_water_part + v_lit_part * shade, 1.0);
}
)";

// The open water behind everything: a coarse grid over the screen at the far plane, drawn where
// nothing else is; the water colour per vertex (it varies smoothly with the view direction).
inline constexpr const char* kBackgroundVertex = R"(
layout(location = 0) in vec2 a_ndc;
uniform mat4 u_inv_view_proj;
out vec3 v_colour;
void main() {
  vec4 far = u_inv_view_proj * vec4(a_ndc, 1.0, 1.0);
  v_colour = waterColour(normalize(far.xyz / far.w - u_eye));
  gl_Position = vec4(a_ndc, 1.0, 1.0);
}
)";

inline constexpr const char* kBackgroundFragment = R"(
in vec3 v_colour;
out vec4 o_colour;
void main() {
  o_colour = vec4(v_colour, 1.0);
}
)";

// Suspended particles on a world-fixed lattice of period u_cell, wrapped into the cube around
// the camera target: they stay put in the water, so the camera's travel shows against them.
inline constexpr const char* kParticleVertex = R"(
layout(location = 0) in vec3 a_seed;     // [0, 1)^3, the particle's place in its cell
uniform mat4 u_view_proj;
uniform vec3 u_centre;
uniform float u_cell;
uniform float u_point_scale;             // px at 1 m
out vec3 v_colour;
out float v_alpha;
void main() {
  vec3 offset = (fract(a_seed - u_centre / u_cell + 0.5) - 0.5) * u_cell;
  vec3 p_WQ = u_centre + offset;
  float edge = max(max(abs(offset.x), abs(offset.y)), abs(offset.z)) / (0.5 * u_cell);
  vec3 water, transmittance;
  fogAt(p_WQ, water, transmittance);
  v_colour = mix(water, vec3(0.80, 0.90, 0.88), transmittance);
  v_alpha = 0.5 * (1.0 - smoothstep(0.6, 1.0, edge));
  gl_Position = u_view_proj * vec4(p_WQ, 1.0);
  gl_PointSize = clamp(u_point_scale / max(distance(p_WQ, u_eye), 1e-3), 1.0, 6.0);
}
)";

inline constexpr const char* kParticleFragment = R"(
in vec3 v_colour;
in float v_alpha;
out vec4 o_colour;
void main() {
  vec2 c = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(c, c);
  if (r2 > 1.0) discard;
  o_colour = vec4(v_colour, v_alpha * (1.0 - r2));
}
)";

// Heads-up overlay: pixel coordinates, glyph coverage from the atlas or solid panels.
inline constexpr const char* kHudVertex = R"(
layout(location = 0) in vec2 a_px;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_rgba;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_rgba;
void main() {
  v_uv = a_uv;
  v_rgba = a_rgba;
  gl_Position = vec4(2.0 * a_px.x / u_viewport.x - 1.0, 1.0 - 2.0 * a_px.y / u_viewport.y, 0.0, 1.0);
}
)";

inline constexpr const char* kHudFragment = R"(
in vec2 v_uv;
in vec4 v_rgba;
uniform sampler2D u_atlas;
out vec4 o_colour;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texture(u_atlas, v_uv).r;
  o_colour = vec4(v_rgba.rgb, v_rgba.a * coverage);
}
)";

}  // namespace castor::render::detail
