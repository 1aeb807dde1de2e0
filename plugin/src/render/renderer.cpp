#include "castor/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <stdexcept>

#include "castor/core/errors.hpp"
#include "castor/mesh/primitives.hpp"
#include "castor/mesh/triangle_mesh.hpp"
#include "castor/robot/kinematics.hpp"
#include "gl_api.hpp"
#include "gl_context.hpp"
#include "glyph_atlas.hpp"
#include "mesh_geometry.hpp"
#include "shaders.hpp"
#include "stage_trace.hpp"

#if defined(__SANITIZE_ADDRESS__)
// Mesa's OSMesa keeps every buffer a context was made current on in a process-wide list that
// OSMesaDestroyContext does not free (about 200 bytes per Renderer): a leak in Mesa, not here.
// Mesa's EGL driver keeps its screen's allocations for the life of the process in the same way.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\nleak:libEGL_mesa.so\n"; }
#endif

namespace castor::render {

using detail::GpuVertex;
using detail::HudVertex;

namespace {

constexpr double kCreaseAngle_rad = 40.0 * M_PI / 180.0;
constexpr double kArrowShaftRadius_m = 0.004;
constexpr double kArrowHeadRadius_m = 0.011;
constexpr double kArrowHeadLength_m = 0.028;
constexpr double kArrowMinLength_m = 0.002;
constexpr int kParticles = 500;
constexpr float kParticleCell_m = 3.0f;
constexpr float kFloorHalfSize_m = 80.0f;
constexpr int kFloorCells = 16;
constexpr int kBackgroundColumns = 16, kBackgroundRows = 12;
const Vec3 kSun_W = Vec3(0.25, 0.15, 1.0).normalized();

using Mat4f = Eigen::Matrix4f;
using Mat3f = Eigen::Matrix3f;

struct Program {
  GLuint id = 0;
  GLint view_proj = -1, eye = -1, sun = -1, time = -1;
};

// One visual of one link, a range of the shared vertex buffer in the visual's own frame.
struct DrawItem {
  int link = 0;
  int web = -1;     // index into the webs, or -1
  GLint first = 0;  // in the index buffer
  GLsizei count = 0;
  Vec3 centre_V = Vec3::Zero();  // mean vertex, visual frame: for sorting the ghost's parts
  robot::Pose origin_L = robot::Pose::Identity();
  float rgba[4] = {0.7f, 0.7f, 0.7f, 1.0f};
};

// The robot's visuals and the arrows' shapes as one vertex and index buffer, built once and
// uploaded to every device.
struct Geometry {
  std::vector<GpuVertex> vertices;
  std::vector<unsigned> indices;
  std::vector<DrawItem> items;
  std::size_t robot_triangles = 0;
  GLint arrow_shaft_first = 0, arrow_head_first = 0;
  GLsizei arrow_shaft_count = 0, arrow_head_count = 0;
};

// One OpenGL context with everything a picture needs in it, drawing into framebuffer objects of
// its own (frame_fbo[j], through msaa_fbo when multisampling).
struct Device {
  detail::GlApi gl;
  const RenderOptions& opt;  // the renderer's (Renderer::setCamera changes them)
  robot::RobotModel model;
  std::vector<WebFoot> webs;
  std::unique_ptr<detail::GlContext> context;
  std::string renderer;  // GL_RENDERER
  // Software rasterisers (llvmpipe) read a frame back by copying it on the calling thread, after
  // waiting for everything queued on the context's screen (finishReadBack()); a GPU's driver
  // copies into a pixel-buffer object asynchronously (startReadBack()).
  bool software = false;
  bool pack_invert = false;  // GL_MESA_pack_invert: glReadPixels writes the top row first
  // GL_MESA_framebuffer_flip_y: the framebuffer objects are laid out top row first, as a
  // window-system framebuffer is. Mesa then rasterises into them exactly as into the window's, so
  // the pictures stay those castor drew into the window-system framebuffer before (without it,
  // edge pixels of coinciding surfaces change: up to 32 levels in 19 of 76,800 pixels).
  bool flip_y = false;
  GLuint frame_fbo[Renderer::kInFlight] = {}, frame_colour[Renderer::kInFlight] = {};
  GLuint frame_depth = 0;  // shared by the frames: a context draws them in order
  GLuint pbo[Renderer::kInFlight] = {};
  GLsync fence[Renderer::kInFlight] = {};

  Program mesh, floor, background, particles, hud;
  GLint mesh_model = -1, mesh_normal = -1, mesh_colour = -1, mesh_rim = -1;
  GLint floor_centre = -1;
  GLint bg_inv_view_proj = -1;
  GLint particle_centre = -1, particle_cell = -1, particle_scale = -1;
  GLint hud_viewport = -1, hud_atlas = -1;

  GLuint mesh_vao = 0, mesh_vbo = 0, mesh_ibo = 0, floor_vao = 0, floor_vbo = 0, floor_ibo = 0, background_vao = 0,
         background_vbo = 0;
  GLuint particle_vao = 0, particle_vbo = 0, hud_vao = 0, hud_vbo = 0, atlas_texture = 0;
  GLsizei floor_indices = 0;
  std::vector<float> background_ndc;  // reused every frame
  std::vector<char> covered;          // per background grid corner: its ray meets the floor
  GLuint msaa_fbo = 0, msaa_colour = 0, msaa_depth = 0;
  std::size_t hud_capacity = 0;
  std::vector<std::uint8_t> flipped;  // a frame bottom row first, where GL_MESA_pack_invert is missing

  std::vector<DrawItem> items;
  GLint arrow_shaft_first = 0, arrow_head_first = 0;
  GLsizei arrow_shaft_count = 0, arrow_head_count = 0;

  const detail::GlyphAtlas* font = nullptr;
  std::vector<HudVertex> hud_vertices;  // reused every frame
  std::vector<robot::Pose> poses;
  std::vector<Eigen::Affine3d> item_model;  // per draw item, reused every frame
  std::vector<std::size_t> order;
  std::vector<double> distance;

  /// `options` must outlive the device.
  Device(const robot::RobotModel& model, const std::vector<WebFoot>& webs, const RenderOptions& options,
         std::unique_ptr<detail::GlContext> context, const Geometry& geometry, const detail::GlyphAtlas& font);
  ~Device();
  void makeCurrent();
  GLuint compile(GLenum type, const char* prelude, const char* body);
  Program link(const char* vertex_prelude, const char* vertex, const char* fragment_prelude, const char* fragment);
  void createPrograms();
  void uploadGeometry(const Geometry& geometry);
  void createHud();
  /// A new vertex array, left bound, whose attribute 0 is `components` floats a vertex from a new
  /// buffer of `floats` floats (`data` nullptr: contents uploaded later).
  void floatVertexArray(GLuint& vao, GLuint& vbo, int components, const float* data, std::size_t floats, GLenum usage);
  void createMsaa();
  void createFrameBuffers();
  void createReadBack(std::size_t bytes);
  /// Draws the frame into frame_fbo[slot].
  void draw(const Frame& f, std::size_t slot);
  /// After draw(): a GPU's asynchronous copy of frame_fbo[slot] into pbo[slot]; nothing on a
  /// software rasteriser.
  void startReadBack(std::size_t slot);
  /// The frame's pixels, top row first, into rgba (width * height * 4 bytes), once its fence has
  /// been waited for.
  void finishReadBack(std::size_t slot, std::uint8_t* rgba);

  void setFrameUniforms(const Program& p, const Mat4f& view_proj, const Vec3& eye, double t_s);
  /// rgba: one colour for every link (the ghost), or nullptr for the URDF's colours. eye_W:
  /// draw the parts nearest first (the ghost), or nullptr for model order.
  void drawRobot(const RobotPose& pose, const float* rgba, const Vec3* eye_W);
  void drawArrow(const ForceArrow& a);
  /// Fills background_ndc with the background quads not entirely behind the floor.
  void backgroundQuads(const Eigen::Matrix4d& inv_view_proj, const Vec3& eye_W, bool floor);
  void buildHud(const Frame& f);
};

}  // namespace

// --- set-up ------------------------------------------------------------------------------------

Device::~Device() {
  if (!context) return;
  makeCurrent();
  for (GLsync f : fence)
    if (f) gl.DeleteSync(f);
  gl.DeleteBuffers(static_cast<GLsizei>(Renderer::kInFlight), pbo);
  gl.DeleteFramebuffers(static_cast<GLsizei>(Renderer::kInFlight), frame_fbo);
  gl.DeleteRenderbuffers(static_cast<GLsizei>(Renderer::kInFlight), frame_colour);
  if (frame_depth) gl.DeleteRenderbuffers(1, &frame_depth);
  for (GLuint vao : {mesh_vao, floor_vao, background_vao, particle_vao, hud_vao})
    if (vao) gl.DeleteVertexArrays(1, &vao);
  for (GLuint b : {mesh_vbo, mesh_ibo, floor_vbo, floor_ibo, background_vbo, particle_vbo, hud_vbo})
    if (b) gl.DeleteBuffers(1, &b);
  if (atlas_texture) gl.DeleteTextures(1, &atlas_texture);
  if (msaa_fbo) gl.DeleteFramebuffers(1, &msaa_fbo);
  for (GLuint rb : {msaa_colour, msaa_depth})
    if (rb) gl.DeleteRenderbuffers(1, &rb);
  for (const Program* p : {&mesh, &floor, &background, &particles, &hud})
    if (p->id) gl.DeleteProgram(p->id);
  context.reset();
}

void Device::makeCurrent() { context->makeCurrent(); }

GLuint Device::compile(GLenum type, const char* prelude, const char* body) {
  const GLuint s = gl.CreateShader(type);
  const char* parts[3] = {detail::kVersion, prelude, body};
  gl.ShaderSource(s, 3, parts, nullptr);
  gl.CompileShader(s);
  GLint ok = 0;
  gl.GetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl.GetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

Program Device::link(const char* vertex_prelude, const char* vertex, const char* fragment_prelude, const char* fragment) {
  Program p;
  p.id = gl.CreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_prelude, vertex);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_prelude, fragment);
  gl.AttachShader(p.id, vs);
  gl.AttachShader(p.id, fs);
  gl.LinkProgram(p.id);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl.GetProgramInfoLog(p.id, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: program does not link: ") + log);
  }
  p.view_proj = gl.GetUniformLocation(p.id, "u_view_proj");
  p.eye = gl.GetUniformLocation(p.id, "u_eye");
  p.sun = gl.GetUniformLocation(p.id, "u_sun");
  p.time = gl.GetUniformLocation(p.id, "u_time");
  return p;
}

void Device::createPrograms() {
  using detail::kLight;
  using detail::kWater;
  mesh = link(kWater, detail::kMeshVertex, kLight, detail::kMeshFragment);
  floor = link(kWater, detail::kFloorVertex, kLight, detail::kFloorFragment);
  background = link(kWater, detail::kBackgroundVertex, "", detail::kBackgroundFragment);
  particles = link(kWater, detail::kParticleVertex, "", detail::kParticleFragment);
  hud = link("", detail::kHudVertex, "", detail::kHudFragment);
  mesh_model = gl.GetUniformLocation(mesh.id, "u_model");
  mesh_normal = gl.GetUniformLocation(mesh.id, "u_normal_matrix");
  mesh_colour = gl.GetUniformLocation(mesh.id, "u_colour");
  mesh_rim = gl.GetUniformLocation(mesh.id, "u_rim");
  floor_centre = gl.GetUniformLocation(floor.id, "u_centre");
  bg_inv_view_proj = gl.GetUniformLocation(background.id, "u_inv_view_proj");
  particle_centre = gl.GetUniformLocation(particles.id, "u_centre");
  particle_cell = gl.GetUniformLocation(particles.id, "u_cell");
  particle_scale = gl.GetUniformLocation(particles.id, "u_point_scale");
  hud_viewport = gl.GetUniformLocation(hud.id, "u_viewport");
  hud_atlas = gl.GetUniformLocation(hud.id, "u_atlas");
}

namespace {

Geometry buildGeometry(const robot::RobotModel& model, const std::vector<WebFoot>& webs, const RenderOptions& opt) {
  Geometry g;
  std::vector<GpuVertex>& vertices = g.vertices;
  std::vector<unsigned>& indices = g.indices;
  const double pixel_m = 2.0 * opt.camera.distance_m * std::tan(0.5 * opt.camera.vertical_fov_rad) / opt.height;
  const double tol = opt.mesh_tolerance_m < 0.0 ? 0.5 * pixel_m : opt.mesh_tolerance_m;
  // Left and right limbs share their files: read each once (assimp's OBJ reader is slow).
  std::map<std::pair<std::string, std::array<double, 3>>, mesh::TriangleMesh> loaded;
  for (std::size_t li = 0; li < model.links.size(); ++li) {
    for (const robot::Visual& v : model.links[li].visuals) {
      DrawItem item;
      item.link = static_cast<int>(li);
      item.origin_L = v.origin_L;
      for (int k = 0; k < 4; ++k) item.rgba[k] = static_cast<float>(v.rgba[static_cast<std::size_t>(k)]);
      for (std::size_t w = 0; w < webs.size(); ++w)
        if (webs[w].link == static_cast<int>(li)) item.web = static_cast<int>(w);
      item.first = static_cast<GLint>(indices.size());
      mesh::TriangleMesh shape;
      switch (v.shape) {
        case robot::Visual::Shape::mesh: {
          const auto key =
              std::make_pair(v.mesh_path, std::array<double, 3>{v.mesh_scale.x(), v.mesh_scale.y(), v.mesh_scale.z()});
          auto it = loaded.find(key);
          if (it == loaded.end()) it = loaded.emplace(key, mesh::loadMesh(v.mesh_path, v.mesh_scale)).first;
          shape = it->second;
          break;
        }
        case robot::Visual::Shape::box: shape = mesh::boxMesh(v.size_m); break;
        case robot::Visual::Shape::sphere: shape = mesh::sphereMesh(v.radius_m, 16, 32); break;
        case robot::Visual::Shape::cylinder:
          shape = mesh::cylinderMesh(v.radius_m, -0.5 * v.length_m, 0.5 * v.length_m, 32);
          break;
      }
      detail::appendTriangles(detail::simplifiedForDisplay(shape, tol), kCreaseAngle_rad, vertices, indices);
      item.count = static_cast<GLsizei>(indices.size()) - item.first;
      Vec3 centre = Vec3::Zero();
      for (const Vec3& p : shape.vertices) centre += p;
      item.centre_V = centre / static_cast<double>(std::max<std::size_t>(shape.vertices.size(), 1));
      g.robot_triangles += static_cast<std::size_t>(item.count / 3);
      g.items.push_back(item);
    }
  }
  g.arrow_shaft_first = static_cast<GLint>(indices.size());
  detail::appendTriangles(mesh::cylinderMesh(1.0, 0.0, 1.0, 12), kCreaseAngle_rad, vertices, indices);
  g.arrow_shaft_count = static_cast<GLsizei>(indices.size()) - g.arrow_shaft_first;
  g.arrow_head_first = static_cast<GLint>(indices.size());
  detail::appendTriangles(mesh::coneMesh(1.0, 1.0, 12), kCreaseAngle_rad, vertices, indices);
  g.arrow_head_count = static_cast<GLsizei>(indices.size()) - g.arrow_head_first;
  return g;
}

}  // namespace

void Device::uploadGeometry(const Geometry& g) {
  const std::vector<GpuVertex>& vertices = g.vertices;
  const std::vector<unsigned>& indices = g.indices;
  items = g.items;
  arrow_shaft_first = g.arrow_shaft_first;
  arrow_shaft_count = g.arrow_shaft_count;
  arrow_head_first = g.arrow_head_first;
  arrow_head_count = g.arrow_head_count;
  gl.GenVertexArrays(1, &mesh_vao);
  gl.BindVertexArray(mesh_vao);
  gl.GenBuffers(1, &mesh_vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, mesh_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)), vertices.data(), GL_STATIC_DRAW);
  gl.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(GpuVertex), reinterpret_cast<void*>(offsetof(GpuVertex, position)));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(GpuVertex), reinterpret_cast<void*>(offsetof(GpuVertex, normal)));
  gl.EnableVertexAttribArray(1);
  gl.GenBuffers(1, &mesh_ibo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(unsigned)), indices.data(),
                GL_STATIC_DRAW);

  // Floor: (n+1)^2 vertices at offsets R u^3 for u in [-1, 1], so cells are small under the
  // camera (where per-vertex fog must be accurate) and large far away (where fog hides all).
  constexpr int n = kFloorCells;
  std::vector<float> offsets;
  offsets.reserve(2 * (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float u = -1.0f + 2.0f * i / n, v = -1.0f + 2.0f * j / n;
      offsets.push_back(kFloorHalfSize_m * u * u * u);
      offsets.push_back(kFloorHalfSize_m * v * v * v);
    }
  std::vector<GLuint> floor_idx;
  floor_idx.reserve(6 * n * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const GLuint a = static_cast<GLuint>(j * (n + 1) + i), b = a + 1, c = a + (n + 1), d = c + 1;
      floor_idx.insert(floor_idx.end(), {a, b, d, a, d, c});
    }
  floor_indices = static_cast<GLsizei>(floor_idx.size());
  floatVertexArray(floor_vao, floor_vbo, 2, offsets.data(), offsets.size(), GL_STATIC_DRAW);
  gl.GenBuffers(1, &floor_ibo);
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, floor_ibo);
  gl.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(floor_idx.size() * sizeof(GLuint)), floor_idx.data(),
                GL_STATIC_DRAW);

  // Fixed seed: the same particles in every run and every frame.
  std::mt19937 rng(20240601u);
  std::uniform_real_distribution<float> u01(0.0f, 1.0f);
  std::vector<float> seeds(3 * kParticles);
  for (float& s : seeds) s = u01(rng);
  floatVertexArray(particle_vao, particle_vbo, 3, seeds.data(), seeds.size(), GL_STATIC_DRAW);

  // Background: a coarse grid of screen quads at the far plane, uploaded per frame without the
  // quads the floor covers (background_quads()).
  background_ndc.reserve(2 * 6 * kBackgroundRows * kBackgroundColumns);
  covered.resize((kBackgroundRows + 1) * (kBackgroundColumns + 1));
  floatVertexArray(background_vao, background_vbo, 2, nullptr, background_ndc.capacity(), GL_DYNAMIC_DRAW);
}

void Device::floatVertexArray(GLuint& vao, GLuint& vbo, int components, const float* data, std::size_t floats, GLenum usage) {
  gl.GenVertexArrays(1, &vao);
  gl.BindVertexArray(vao);
  gl.GenBuffers(1, &vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(floats * sizeof(float)), data, usage);
  gl.VertexAttribPointer(0, components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(components * sizeof(float)), nullptr);
  gl.EnableVertexAttribArray(0);
}

void Device::createHud() {
  gl.GenTextures(1, &atlas_texture);
  gl.BindTexture(GL_TEXTURE_2D, atlas_texture);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font->atlasWidth(), font->atlasHeight(), 0, GL_RED, GL_UNSIGNED_BYTE,
                font->coverage().data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  hud_capacity = 6 * 600;  // characters and panels; grown if a long title needs more
  hud_vertices.reserve(hud_capacity);
  gl.GenVertexArrays(1, &hud_vao);
  gl.BindVertexArray(hud_vao);
  gl.GenBuffers(1, &hud_vbo);
  gl.BindBuffer(GL_ARRAY_BUFFER, hud_vbo);
  gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(hud_capacity * sizeof(HudVertex)), nullptr, GL_DYNAMIC_DRAW);
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(HudVertex), reinterpret_cast<void*>(offsetof(HudVertex, x)));
  gl.EnableVertexAttribArray(0);
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(HudVertex), reinterpret_cast<void*>(offsetof(HudVertex, u)));
  gl.EnableVertexAttribArray(1);
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(HudVertex), reinterpret_cast<void*>(offsetof(HudVertex, rgba)));
  gl.EnableVertexAttribArray(2);
}

void Device::createMsaa() {
  GLint max_samples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (opt.msaa_samples > max_samples)
    throw InputError("", "msaa", "this OpenGL supports at most " + std::to_string(max_samples) + " samples");
  gl.GenFramebuffers(1, &msaa_fbo);
  gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo);
  gl.GenRenderbuffers(1, &msaa_colour);
  gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_colour);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, opt.msaa_samples, GL_RGBA8, opt.width, opt.height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_colour);
  gl.GenRenderbuffers(1, &msaa_depth);
  gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_depth);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, opt.msaa_samples, GL_DEPTH_COMPONENT24, opt.width, opt.height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msaa_depth);
  if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: the multisample framebuffer is incomplete");
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Device::createFrameBuffers() {
  gl.GenRenderbuffers(1, &frame_depth);
  gl.BindRenderbuffer(GL_RENDERBUFFER, frame_depth);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, opt.width, opt.height);
  gl.GenRenderbuffers(static_cast<GLsizei>(Renderer::kInFlight), frame_colour);
  gl.GenFramebuffers(static_cast<GLsizei>(Renderer::kInFlight), frame_fbo);
  for (std::size_t j = 0; j < Renderer::kInFlight; ++j) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, frame_colour[j]);
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, opt.width, opt.height);
    gl.BindFramebuffer(GL_FRAMEBUFFER, frame_fbo[j]);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frame_colour[j]);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, frame_depth);
    if (flip_y) gl.FramebufferParameteri(GL_FRAMEBUFFER, GL_FRAMEBUFFER_FLIP_Y_MESA, GL_TRUE);
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("renderer: the frame's framebuffer object is incomplete");
  }
  gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Device::createReadBack(std::size_t bytes) {
  if (software) return;
  gl.GenBuffers(static_cast<GLsizei>(Renderer::kInFlight), pbo);
  for (GLuint b : pbo) {
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, b);
    gl.BufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STREAM_READ);
  }
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

namespace {

bool hasExtension(const detail::GlApi& gl, const char* name) {
  GLint n = 0;
  gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i)
    if (const auto* e = reinterpret_cast<const char*>(gl.GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
        e && std::strcmp(e, name) == 0)
      return true;
  return false;
}

}  // namespace

Device::Device(const robot::RobotModel& m, const std::vector<WebFoot>& w, const RenderOptions& options,
               std::unique_ptr<detail::GlContext> ctx, const Geometry& geometry, const detail::GlyphAtlas& atlas)
    : opt(options), model(m), webs(w), context(std::move(ctx)), font(&atlas) {
  makeCurrent();
  const char* backend = glBackendName(context->backend());
  gl.load([&](const char* name) { return context->proc(name); }, backend);
  renderer = reinterpret_cast<const char*>(gl.GetString(GL_RENDERER));
  software = renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
  pack_invert = hasExtension(gl, "GL_MESA_pack_invert");
  flip_y = gl.FramebufferParameteri && hasExtension(gl, "GL_MESA_framebuffer_flip_y");
  createFrameBuffers();
  createReadBack(static_cast<std::size_t>(opt.width) * static_cast<std::size_t>(opt.height) * 4);
  createPrograms();
  uploadGeometry(geometry);
  createHud();
  if (opt.msaa_samples > 0) createMsaa();
  poses.reserve(model.links.size());
  item_model.resize(items.size());
  order.resize(items.size());
  distance.resize(items.size());
}

// The devices, and which frame is where. Frame k is drawn by devices[k % n] into its framebuffer
// j = (k / n) % (kInFlight / n). On llvmpipe there are two devices, each an EGL display of its own
// (gl_context.hpp): Mesa then gives each a screen with its own rasteriser, so that while one
// rasterises frame k, the calling thread draws frame k + 1 on the other, and the read-back of
// frame k (which on llvmpipe copies on the calling thread after waiting for everything queued on
// that screen) waits for frame k alone. With one screen the read-back would wait for frame k + 1
// too, whatever the framebuffer or pixel-buffer object it reads: llvmpipe's map of a resource a
// scene may still name waits for the rasteriser's last fence (benchmarks/README.md).
struct Renderer::Impl {
  RenderOptions opt;
  std::unique_ptr<detail::GlyphAtlas> font;
  std::vector<std::unique_ptr<Device>> devices;
  std::vector<std::uint8_t> colour_buffer;  // render() reads back into this, top row first
  std::string description;
  std::size_t robot_triangles = 0;
  std::size_t submitted = 0, collected = 0;

  Device& deviceOf(std::size_t frame) { return *devices[frame % devices.size()]; }
  std::size_t slotOf(std::size_t frame) const {
    const std::size_t n = devices.size();
    return (frame / n) % (Renderer::kInFlight / n);
  }
};

Renderer::Renderer(const robot::RobotModel& model, std::vector<WebFoot> webs, const RenderOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = options;
  if (options.width < 16 || options.height < 16 || options.width > 8192 || options.height > 8192)
    throw InputError("", "size",
                     "width and height must be 16 to 8192 pixels, not " + std::to_string(options.width) + " x " +
                         std::to_string(options.height));
  if (options.msaa_samples < 0 || options.msaa_samples == 1)
    throw InputError("", "msaa", "samples must be 0 (off) or 2 or more, not " + std::to_string(options.msaa_samples));
  for (const WebFoot& w : webs)
    if (w.link < 0 || w.link >= static_cast<int>(model.links.size()) || !(w.area_extended_m2 > 0.0))
      throw std::invalid_argument("renderer: a web foot needs a valid link and a positive extended area");

  m.colour_buffer.assign(static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height) * 4, 0);
  const Geometry geometry = buildGeometry(model, webs, options);
  m.robot_triangles = geometry.robot_triangles;
  m.font =
      std::make_unique<detail::GlyphAtlas>(options.font_path, std::max(11, static_cast<int>(std::lround(options.height / 34.0))));
  constexpr int kContextFramebuffer = 16;  // pixels square: the contexts' own framebuffers are not drawn into
  m.devices.push_back(std::make_unique<Device>(
      model, webs, m.opt, detail::createGlContext(options.gl, kContextFramebuffer, kContextFramebuffer), geometry, *m.font));
  const Device& first = *m.devices[0];
  m.description = std::string(glBackendName(first.context->backend())) + ": " +
                  reinterpret_cast<const char*>(first.gl.GetString(GL_VERSION)) + ", " + first.renderer;
  if (first.software)
    if (auto second = detail::createSecondaryGlContext(*first.context, kContextFramebuffer, kContextFramebuffer)) {
      auto device = std::make_unique<Device>(model, webs, m.opt, std::move(second), geometry, *m.font);
      // The same rasteriser, or the pictures could differ.
      if (device->renderer == first.renderer) {
        m.devices.push_back(std::move(device));
        m.description += ", two screens";
      }
    }
}

Renderer::~Renderer() = default;

const RenderOptions& Renderer::options() const { return impl_->opt; }
void Renderer::setCamera(const CameraRig& camera) { impl_->opt.camera = camera; }
std::string Renderer::glDescription() const { return impl_->description; }
std::size_t Renderer::robotTriangles() const { return impl_->robot_triangles; }
GlBackend Renderer::backend() const { return impl_->devices[0]->context->backend(); }
std::size_t Renderer::pending() const { return impl_->submitted - impl_->collected; }

// --- per frame ---------------------------------------------------------------------------------

namespace {

Mat4f toFloat(const Eigen::Matrix4d& m) { return m.cast<float>(); }

}  // namespace

void Device::setFrameUniforms(const Program& p, const Mat4f& view_proj, const Vec3& eye, double t_s) {
  gl.UseProgram(p.id);
  if (p.view_proj >= 0) gl.UniformMatrix4fv(p.view_proj, 1, GL_FALSE, view_proj.data());
  if (p.eye >= 0) gl.Uniform3f(p.eye, float(eye.x()), float(eye.y()), float(eye.z()));
  if (p.sun >= 0) gl.Uniform3f(p.sun, float(kSun_W.x()), float(kSun_W.y()), float(kSun_W.z()));
  if (p.time >= 0) gl.Uniform1f(p.time, float(t_s));
}

void Device::drawRobot(const RobotPose& pose, const float* rgba, const Vec3* eye_W) {
  if (pose.q_rad.size() != static_cast<Eigen::Index>(model.numJoints()))
    throw std::invalid_argument("renderer: the pose has " + std::to_string(pose.q_rad.size()) + " joint angles, the robot " +
                                std::to_string(model.numJoints()) + " joints");
  poses = robot::linkPoses(model, pose.T_W_root, pose.q_rad);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const DrawItem& item = items[i];
    Eigen::Affine3d M = poses[static_cast<std::size_t>(item.link)];
    if (item.web >= 0 && static_cast<std::size_t>(item.web) < pose.web_area_m2.size()) {
      // Narrow the web along its width axis about its centre line (frame.hpp, WebFoot).
      const WebFoot& w = webs[static_cast<std::size_t>(item.web)];
      const double s = std::clamp(pose.web_area_m2[static_cast<std::size_t>(item.web)] / w.area_extended_m2, 0.05, 1.0);
      const Vec3 a = w.width_axis_L.normalized();
      Eigen::Affine3d S = Eigen::Affine3d::Identity();
      S.linear() = Mat3::Identity() + (s - 1.0) * a * a.transpose();
      S.translation() = w.centre_L - S.linear() * w.centre_L;
      M = M * S;
    }
    M = M * item.origin_L;
    item_model[i] = M;
    order[i] = i;
    distance[i] = eye_W ? (M * item.centre_V - *eye_W).squaredNorm() : 0.0;
  }
  // Nearest part first when asked: with depth writes on, a farther part of a translucent robot
  // then fails the depth test behind a nearer one instead of being blended twice.
  if (eye_W) std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  for (std::size_t i : order) {
    const DrawItem& item = items[i];
    const Eigen::Affine3d& M = item_model[i];
    const Mat3f normal = M.linear().inverse().transpose().cast<float>();
    const Mat4f model_f = M.matrix().cast<float>();
    const float* c = rgba ? rgba : item.rgba;
    gl.Uniform4f(mesh_colour, c[0], c[1], c[2], c[3]);
    gl.UniformMatrix4fv(mesh_model, 1, GL_FALSE, model_f.data());
    gl.UniformMatrix3fv(mesh_normal, 1, GL_FALSE, normal.data());
    gl.DrawElements(GL_TRIANGLES, item.count, GL_UNSIGNED_INT,
                    reinterpret_cast<void*>(sizeof(unsigned) * static_cast<std::size_t>(item.first)));
  }
}

void Device::backgroundQuads(const Eigen::Matrix4d& inv_vp, const Vec3& eye_W, bool with_floor) {
  // The floor square's picture is convex, so a quad whose four corner rays all meet the floor is
  // covered by it entirely: the background there would fail the depth test pixel by pixel.
  const int nx = kBackgroundColumns, ny = kBackgroundRows;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      bool hit = false;
      if (with_floor && eye_W.z() > opt.floor_z_m) {
        const Eigen::Vector4d far = inv_vp * Eigen::Vector4d(-1.0 + 2.0 * i / nx, -1.0 + 2.0 * j / ny, 1.0, 1.0);
        const Vec3 dir = far.head<3>() / far.w() - eye_W;
        if (dir.z() < 0.0) {
          const Vec3 p = eye_W + dir * ((opt.floor_z_m - eye_W.z()) / dir.z());
          hit = std::abs(p.x() - eye_W.x()) < kFloorHalfSize_m && std::abs(p.y() - eye_W.y()) < kFloorHalfSize_m;
        }
      }
      covered[static_cast<std::size_t>(j * (nx + 1) + i)] = hit;
    }
  background_ndc.clear();
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      auto c = [&](int di, int dj) { return covered[static_cast<std::size_t>((j + dj) * (nx + 1) + i + di)] != 0; };
      if (c(0, 0) && c(1, 0) && c(0, 1) && c(1, 1)) continue;
      for (const auto& [di, dj] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}}) {
        background_ndc.push_back(-1.0f + 2.0f * static_cast<float>(i + di) / nx);
        background_ndc.push_back(-1.0f + 2.0f * static_cast<float>(j + dj) / ny);
      }
    }
}

void Device::drawArrow(const ForceArrow& a) {
  const double length = a.force_W_N.norm() * opt.force_scale_m_per_N;
  if (!(length >= kArrowMinLength_m) || !std::isfinite(length)) return;
  const Vec3 dir = a.force_W_N.normalized();
  const Mat3 R = Quat::FromTwoVectors(Vec3::UnitZ(), dir).toRotationMatrix();
  const double head = std::min(kArrowHeadLength_m, length);
  const double shaft = length - head;
  const float* rgb = a.kind == ForceArrow::Kind::drag ? Palette::drag_rgb : Palette::lift_rgb;
  gl.Uniform4f(mesh_colour, rgb[0], rgb[1], rgb[2], 1.0f);
  auto draw = [&](const Vec3& base, double radius, double len, GLint first, GLsizei count) {
    Eigen::Affine3d M = Eigen::Affine3d::Identity();
    M.linear() = R * Eigen::Vector3d(radius, radius, len).asDiagonal();
    M.translation() = base;
    const Mat3f normal = M.linear().inverse().transpose().cast<float>();
    const Mat4f model_f = M.matrix().cast<float>();
    gl.UniformMatrix4fv(mesh_model, 1, GL_FALSE, model_f.data());
    gl.UniformMatrix3fv(mesh_normal, 1, GL_FALSE, normal.data());
    gl.DrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                    reinterpret_cast<void*>(sizeof(unsigned) * static_cast<std::size_t>(first)));
  };
  if (shaft > 1e-4) draw(a.origin_W, kArrowShaftRadius_m, shaft, arrow_shaft_first, arrow_shaft_count);
  draw(a.origin_W + shaft * dir, kArrowHeadRadius_m * head / kArrowHeadLength_m, head, arrow_head_first, arrow_head_count);
}

namespace {

constexpr double kDeg = 180.0 / M_PI;

void formatAngles(char* out, std::size_t n, const char* label, const EulerZYX& e) {
  std::snprintf(out, n, "%-10s%+8.1f°%+8.1f°%+8.1f°", label, e.roll_rad * kDeg, e.pitch_rad * kDeg, e.yaw_rad * kDeg);
}

}  // namespace

void Device::buildHud(const Frame& f) {
  hud_vertices.clear();
  const detail::GlyphAtlas& a = *font;
  const float lh = static_cast<float>(a.lineHeight());
  const float pad = std::round(0.5f * lh);
  const std::uint8_t panel[4] = {4, 16, 26, 150};
  const std::uint8_t white[4] = {235, 242, 245, 255};
  const std::uint8_t grey[4] = {160, 185, 195, 255};
  const std::uint8_t ref_colour[4] = {235, 196, 150, 255};
  const std::uint8_t ghost_colour[4] = {170, 235, 255, 255};

  char line[4][160];
  std::snprintf(line[0], sizeof line[0], "t %7.2f s   %s", f.t_s, f.hud.gait.c_str());
  std::snprintf(line[1], sizeof line[1], "%-10s%9s%9s%9s", "", "roll", "pitch", "yaw");
  formatAngles(line[2], sizeof line[2], "reference", f.hud.reference);
  if (f.hud.theory)
    formatAngles(line[3], sizeof line[3], "theory", *f.hud.theory);
  else
    std::snprintf(line[3], sizeof line[3], "%-10s%9s", "theory", "none");

  const bool has_title = !opt.title.empty();
  const int lines = 4 + (has_title ? 1 : 0);
  float width = 0.0f;
  for (auto& l : line) width = std::max(width, a.textWidth(l));
  if (has_title) width = std::max(width, a.textWidth(opt.title.c_str()));
  detail::appendRect(pad * 0.5f, pad * 0.5f, pad * 1.5f + width, pad * 1.5f + lines * lh, panel, hud_vertices);
  float y = pad + static_cast<float>(a.ascender());
  if (has_title) {
    a.appendText(pad, y, opt.title.c_str(), grey, hud_vertices);
    y += lh;
  }
  a.appendText(pad, y, line[0], white, hud_vertices);
  a.appendText(pad, y + lh, line[1], grey, hud_vertices);
  a.appendText(pad, y + 2 * lh, line[2], ref_colour, hud_vertices);
  a.appendText(pad, y + 3 * lh, line[3], ghost_colour, hud_vertices);

  // Legend, bottom left.
  const float by = static_cast<float>(opt.height) - pad;
  float x = pad;
  x = a.appendText(x, by, "solid: reference", ref_colour, hud_vertices);
  if (f.theory) x = a.appendText(x, by, "   ghost: theory", ghost_colour, hud_vertices);  // legend only for a drawn ghost
  if (opt.arrows && !f.arrows.empty()) {
    const std::uint8_t drag[4] = {std::uint8_t(255 * Palette::drag_rgb[0]), std::uint8_t(255 * Palette::drag_rgb[1]),
                                  std::uint8_t(255 * Palette::drag_rgb[2]), 255};
    const std::uint8_t lift[4] = {std::uint8_t(255 * Palette::lift_rgb[0]), std::uint8_t(255 * Palette::lift_rgb[1]),
                                  std::uint8_t(255 * Palette::lift_rgb[2]), 255};
    char scale[64];
    std::snprintf(scale, sizeof scale, "   (%.0f mm/N)", 1000.0 * opt.force_scale_m_per_N);
    x = a.appendText(x, by, "   drag", drag, hud_vertices);
    x = a.appendText(x, by, " lift", lift, hud_vertices);
    a.appendText(x, by, scale, grey, hud_vertices);
  }
}

ImageView Renderer::render(const Frame& f) {
  if (pending() > 0) throw std::logic_error("Renderer::render while submitted frames wait for collect()");
  submit(f);
  collect(impl_->colour_buffer.data());
  return ImageView{impl_->opt.width, impl_->opt.height, impl_->colour_buffer.data()};
}

void Renderer::submit(const Frame& f) {
  Impl& m = *impl_;
  if (pending() >= kInFlight)
    throw std::logic_error("Renderer::submit: " + std::to_string(kInFlight) + " frames already wait for collect()");
  Device& d = m.deviceOf(m.submitted);
  const std::size_t slot = m.slotOf(m.submitted);
  d.makeCurrent();
  detail::trace("draw_begin", m.submitted);
  d.draw(f, slot);
  detail::trace("draw_end", m.submitted);
  d.startReadBack(slot);
  d.fence[slot] = d.gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  d.gl.Flush();  // start rasterising now; collect() waits for it
  detail::trace("submitted", m.submitted);
  ++m.submitted;
}

void Renderer::collect(std::uint8_t* rgba) {
  Impl& m = *impl_;
  if (pending() == 0) throw std::logic_error("Renderer::collect: no frame submitted");
  Device& d = m.deviceOf(m.collected);
  const std::size_t slot = m.slotOf(m.collected);
  d.makeCurrent();
  detail::trace("fence_wait_begin", m.collected);
  while (d.gl.ClientWaitSync(d.fence[slot], GL_SYNC_FLUSH_COMMANDS_BIT, 1000000000ull) == GL_TIMEOUT_EXPIRED) {
  }
  detail::trace("fence_wait_end", m.collected);
  d.gl.DeleteSync(d.fence[slot]);
  d.fence[slot] = nullptr;
  detail::trace("read_begin", m.collected);
  d.finishReadBack(slot, rgba);
  detail::trace("collected", m.collected);
  ++m.collected;
}

void Device::startReadBack(std::size_t slot) {
  if (software) return;
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, frame_fbo[slot]);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, pbo[slot]);
  gl.ReadPixels(0, 0, opt.width, opt.height, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);  // into the buffer object
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void Device::finishReadBack(std::size_t slot, std::uint8_t* rgba) {
  const std::size_t row = static_cast<std::size_t>(opt.width) * 4;
  const auto h = static_cast<std::size_t>(opt.height);
  if (software) {
    // A copy on this thread (llvmpipe maps the framebuffer): frame_fbo[slot] is finished, and
    // nothing else queued on this device's screen remains to wait for.
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, frame_fbo[slot]);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    if (pack_invert) {
      gl.PixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);  // top row first
      gl.ReadPixels(0, 0, opt.width, opt.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
      gl.PixelStorei(GL_PACK_INVERT_MESA, GL_FALSE);
    } else {
      flipped.resize(row * h);
      gl.ReadPixels(0, 0, opt.width, opt.height, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
      for (std::size_t y = 0; y < h; ++y) std::copy_n(flipped.data() + (h - 1 - y) * row, row, rgba + y * row);
    }
    return;
  }
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, pbo[slot]);
  const auto* pixels = static_cast<const std::uint8_t*>(
      gl.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(row * h), GL_MAP_READ_BIT));
  if (!pixels) {
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    throw std::runtime_error("renderer: cannot map the read-back buffer");
  }
  // OpenGL's rows run bottom to top; the picture's top to bottom.
  for (std::size_t y = 0; y < h; ++y) std::copy_n(pixels + (h - 1 - y) * row, row, rgba + y * row);
  gl.UnmapBuffer(GL_PIXEL_PACK_BUFFER);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

void Device::draw(const Frame& f, std::size_t slot) {
  Device& m = *this;
  const RenderOptions& o = m.opt;
  const GLuint target_fbo = frame_fbo[slot];

  const Vec3 body_W = f.reference.T_W_root.translation();
  const Camera cam = placeCamera(o.camera, body_W, f.camera_heading_rad);
  const Eigen::Matrix4d VP = projectionMatrix(cam, static_cast<double>(o.width) / o.height) * viewMatrix(cam);
  const Mat4f vp = toFloat(VP);

  gl.BindFramebuffer(GL_FRAMEBUFFER, m.msaa_fbo ? m.msaa_fbo : target_fbo);
  gl.Viewport(0, 0, o.width, o.height);
  gl.ClearDepth(1.0);
  // Depth only: the background and the floor between them write every pixel.
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_LESS);
  gl.DepthMask(GL_TRUE);
  gl.Disable(GL_BLEND);
  gl.Enable(GL_CULL_FACE);
  gl.CullFace(GL_BACK);

  // Opaque first, nearest first: the robot hides most of what is behind it from the shaders.
  m.setFrameUniforms(m.mesh, vp, cam.eye_W, f.t_s);
  gl.BindVertexArray(m.mesh_vao);
  gl.Uniform1f(m.mesh_rim, 0.0f);
  m.drawRobot(f.reference, nullptr, nullptr);
  if (o.arrows)
    for (const ForceArrow& a : f.arrows) m.drawArrow(a);

  gl.Disable(GL_CULL_FACE);
  if (o.floor) {
    m.setFrameUniforms(m.floor, vp, cam.eye_W, f.t_s);
    gl.Uniform3f(m.floor_centre, float(cam.eye_W.x()), float(cam.eye_W.y()), float(o.floor_z_m));
    gl.BindVertexArray(m.floor_vao);
    gl.DrawElements(GL_TRIANGLES, m.floor_indices, GL_UNSIGNED_INT, nullptr);
  }
  gl.DepthFunc(GL_LEQUAL);
  m.setFrameUniforms(m.background, vp, cam.eye_W, f.t_s);
  const Eigen::Matrix4d inv_VP = VP.inverse();
  const Mat4f inv_vp = toFloat(inv_VP);
  gl.UniformMatrix4fv(m.bg_inv_view_proj, 1, GL_FALSE, inv_vp.data());
  m.backgroundQuads(inv_VP, cam.eye_W, o.floor);
  gl.BindVertexArray(m.background_vao);
  gl.BindBuffer(GL_ARRAY_BUFFER, m.background_vbo);
  gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.background_ndc.size() * sizeof(float)), m.background_ndc.data());
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.background_ndc.size() / 2));
  gl.DepthFunc(GL_LESS);

  // Translucent: keep the picture's alpha at 1 (the video and PNGs are opaque).
  gl.Enable(GL_BLEND);
  gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  if (o.particles) {
    gl.DepthMask(GL_FALSE);
    gl.Enable(GL_PROGRAM_POINT_SIZE);
    m.setFrameUniforms(m.particles, vp, cam.eye_W, f.t_s);
    gl.Uniform3f(m.particle_centre, float(cam.target_W.x()), float(cam.target_W.y()), float(cam.target_W.z()));
    gl.Uniform1f(m.particle_cell, kParticleCell_m);
    gl.Uniform1f(m.particle_scale, 0.006f * static_cast<float>(o.height));
    gl.BindVertexArray(m.particle_vao);
    gl.DrawArrays(GL_POINTS, 0, kParticles);
    gl.DepthMask(GL_TRUE);
  }
  if (f.theory) {
    // The ghost: front faces only, nearest part first, depth writes on, so each pixel shows its
    // nearest ghost surface once. Pushed back a little (polygon offset) so a ghost that coincides
    // with the solid robot loses the depth test and is not drawn at all.
    m.setFrameUniforms(m.mesh, vp, cam.eye_W, f.t_s);
    gl.BindVertexArray(m.mesh_vao);
    gl.Enable(GL_CULL_FACE);
    gl.Enable(GL_POLYGON_OFFSET_FILL);
    gl.PolygonOffset(1.0f, 2.0f);
    gl.Uniform1f(m.mesh_rim, 0.6f);
    m.drawRobot(*f.theory, Palette::ghost_rgba, &cam.eye_W);
    gl.Uniform1f(m.mesh_rim, 0.0f);
    gl.Disable(GL_POLYGON_OFFSET_FILL);
    gl.Disable(GL_CULL_FACE);
  }

  if (m.msaa_fbo) {
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, m.msaa_fbo);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, target_fbo);
    gl.BlitFramebuffer(0, 0, o.width, o.height, 0, 0, o.width, o.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.BindFramebuffer(GL_FRAMEBUFFER, target_fbo);
  }

  if (o.hud) {
    m.buildHud(f);
    gl.Disable(GL_DEPTH_TEST);
    gl.UseProgram(m.hud.id);
    gl.Uniform2f(m.hud_viewport, float(o.width), float(o.height));
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, m.atlas_texture);
    gl.Uniform1i(m.hud_atlas, 0);
    gl.BindVertexArray(m.hud_vao);
    gl.BindBuffer(GL_ARRAY_BUFFER, m.hud_vbo);
    if (m.hud_vertices.size() > m.hud_capacity) {
      m.hud_capacity = m.hud_vertices.size();
      gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.hud_capacity * sizeof(HudVertex)), nullptr, GL_DYNAMIC_DRAW);
    }
    gl.BufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(m.hud_vertices.size() * sizeof(HudVertex)),
                     m.hud_vertices.data());
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(m.hud_vertices.size()));
  }
  gl.Disable(GL_BLEND);
}

}  // namespace castor::render
