// The OpenGL 3.3 core renderer (see renderer.hpp).
//
// A frame: background gradient (a full-screen triangle, no depth), opaque lit bodies
// (Blinn–Phong, two camera-fixed lights; a solid's back faces culled, Mesh::solid), triads (lit arrows), the edge pass (outlines from
// the depth so far: post_process.hpp), unlit bodies, the ground grid (lines), the ground
// shadow (ground_shadow.hpp), translucent bodies (X-ray: back to front, blended, no depth
// writes, over the outlines of what they hold), then — after the multisampled colour is
// resolved — labels, the colour legend and plots through the ImGui overlay, and the read-back
// (rows flipped: GL's first row is the bottom one).
#include "render/renderer.hpp"

#include "render/ground_shadow.hpp"
#include "render/overlay.hpp"
#include "render/post_process.hpp"
#include "render/procedural.hpp"
#include "render/shader_program.hpp"

#include <glad/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace rs::render {

namespace {

// ---- shaders ------------------------------------------------------------------------------

constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_mvp;
uniform mat4 u_model_view;
uniform mat3 u_normal_matrix;
out vec3 v_position;
out vec3 v_normal;
void main() {
  v_position = (u_model_view * vec4(a_position, 1.0)).xyz;
  v_normal = u_normal_matrix * a_normal;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

// Blinn–Phong in view space: I = c·(ambient + k_key·max(n·l_key, 0) + k_fill·max(n·l_fill, 0))
// + k_s·max(n·h, 0)^shininess, h = normalize(l_key + v). Back faces are lit as seen (two-sided),
// so open or inconsistently wound meshes still shade.
// X-ray (translucent bodies): opacity rises towards the silhouette, α' = α + (1 − α)·0.75·(1 − |n·v|)²,
// so a housing reads by its outline while what is inside shows through its faces.
constexpr const char* kMeshFragment = R"(#version 330 core
in vec3 v_position;
in vec3 v_normal;
uniform vec4 u_color;
uniform int u_unlit;
uniform int u_ortho;
uniform int u_xray;
out vec4 frag_color;
void main() {
  if (u_unlit != 0) { frag_color = u_color; return; }
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = u_ortho != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-v_position);
  float alpha = u_color.a;
  if (u_xray != 0) {
    float rim = 1.0 - abs(dot(n, v));
    alpha = clamp(alpha + (1.0 - alpha) * 0.75 * rim * rim, 0.0, 1.0);
  }
  const vec3 key = vec3(-0.3522, 0.5534, 0.7546);
  const vec3 fill = vec3(0.7926, -0.1321, 0.5944);
  float kd = max(dot(n, key), 0.0);
  float fd = max(dot(n, fill), 0.0);
  vec3 h = normalize(key + v);
  float ks = kd > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) : 0.0;
  vec3 c = u_color.rgb * (0.36 + 0.60 * kd + 0.24 * fd) + vec3(0.30 * ks);
  frag_color = vec4(min(c, vec3(1.0)), alpha);
}
)";

constexpr const char* kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
uniform mat4 u_mvp;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_mvp * vec4(a_position, 1.0);
}
)";

constexpr const char* kLineFragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

// A full-screen triangle from gl_VertexID (no vertex buffer), shaded top to bottom.
constexpr const char* kBackgroundVertex = R"(#version 330 core
out float v_t;
void main() {
  vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
  v_t = p.y * 0.5 + 0.5;
  gl_Position = vec4(p, 0.0, 1.0);
}
)";

constexpr const char* kBackgroundFragment = R"(#version 330 core
in float v_t;
uniform vec4 u_top;
uniform vec4 u_bottom;
out vec4 frag_color;
void main() { frag_color = mix(u_bottom, u_top, clamp(v_t, 0.0, 1.0)); }
)";

/// The upper-left 3×3 of M as a column-major float[9].
void upper3x3(const Mat4f& m, float out[9]) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) out[c * 3 + r] = m(r, c);
}

/// A mesh's buffers on the GPU.
struct GpuMesh {
  std::weak_ptr<const Mesh> source;  ///< expired: the mesh is gone and the buffers can go
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  Bounds bounds;                     ///< in mesh coordinates (scene bounds, depth order of translucent bodies)
};

/// True when the linear part of `m` reverses orientation (det < 0): a mirrored body's winding is reversed.
bool mirrors(const Mat4f& m) { return determinant3(m) < 0.0f; }

/// A framebuffer with a colour and a depth renderbuffer.
struct Target {
  GLuint fbo = 0, color = 0, depth = 0;
  int width = 0, height = 0, samples = 0;

  void release() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (color) glDeleteRenderbuffers(1, &color);
    if (depth) glDeleteRenderbuffers(1, &depth);
    *this = Target{};
  }

  /// (Re)creates the buffers when the size or sample count changed.
  void ensure(int w, int h, int s) {
    if (fbo && w == width && h == height && s == samples) return;
    release();
    width = w, height = h, samples = s;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &color);
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    if (s > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_RGBA8, w, h);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    if (s > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT24, w, h);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      release();
      throw std::runtime_error("renderer: cannot make a " + std::to_string(w) + "×" + std::to_string(h) + " framebuffer with " +
                               std::to_string(s) + " samples (status " + std::to_string(status) + ")");
    }
  }
};

/// A coloured vertex of a line.
struct LineVertex {
  float x, y, z, r, g, b, a;
};

}  // namespace

struct Renderer::Impl {
  GLuint mesh_program = 0, line_program = 0, background_program = 0;
  GLint u_mvp = -1, u_model_view = -1, u_normal_matrix = -1, u_color = -1, u_unlit = -1, u_ortho = -1, u_xray = -1;
  GLint u_line_mvp = -1, u_top = -1, u_bottom = -1;
  GLuint empty_vao = 0, line_vao = 0, line_vbo = 0;
  std::map<const Mesh*, GpuMesh> meshes;
  std::shared_ptr<const Mesh> arrow = std::make_shared<const Mesh>(arrowMesh());
  Target multisampled, resolved;
  std::unique_ptr<Overlay> overlay;
  std::vector<LineVertex> lines;
  std::vector<std::uint8_t> readback;
  std::vector<std::pair<float, std::size_t>> translucent;  ///< (view depth, body) of this frame's translucent bodies
  std::vector<std::size_t> unlit;                          ///< this frame's unlit bodies (drawn after the outlines)
  std::vector<ShadowCaster> casters;                       ///< this frame's shadow casters
  std::unique_ptr<EdgePass> edges;                         ///< made on first use
  std::unique_ptr<GroundShadow> shadow;                    ///< made on first use

  Impl() {
    mesh_program = linkShaderProgram(kMeshVertex, kMeshFragment);
    u_mvp = glGetUniformLocation(mesh_program, "u_mvp");
    u_model_view = glGetUniformLocation(mesh_program, "u_model_view");
    u_normal_matrix = glGetUniformLocation(mesh_program, "u_normal_matrix");
    u_color = glGetUniformLocation(mesh_program, "u_color");
    u_unlit = glGetUniformLocation(mesh_program, "u_unlit");
    u_ortho = glGetUniformLocation(mesh_program, "u_ortho");
    u_xray = glGetUniformLocation(mesh_program, "u_xray");
    line_program = linkShaderProgram(kLineVertex, kLineFragment);
    u_line_mvp = glGetUniformLocation(line_program, "u_mvp");
    background_program = linkShaderProgram(kBackgroundVertex, kBackgroundFragment);
    u_top = glGetUniformLocation(background_program, "u_top");
    u_bottom = glGetUniformLocation(background_program, "u_bottom");
    glGenVertexArrays(1, &empty_vao);
    glGenVertexArrays(1, &line_vao);
    glGenBuffers(1, &line_vbo);
    glBindVertexArray(line_vao);
    glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(LineVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(LineVertex), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
  }

  ~Impl() {
    for (auto& [key, gpu] : meshes) freeMesh(gpu);
    multisampled.release();
    resolved.release();
    overlay.reset();
    edges.reset();
    shadow.reset();
    glDeleteBuffers(1, &line_vbo);
    glDeleteVertexArrays(1, &line_vao);
    glDeleteVertexArrays(1, &empty_vao);
    glDeleteProgram(mesh_program);
    glDeleteProgram(line_program);
    glDeleteProgram(background_program);
  }

  static void freeMesh(GpuMesh& gpu) {
    glDeleteBuffers(1, &gpu.vbo);
    glDeleteBuffers(1, &gpu.ebo);
    glDeleteVertexArrays(1, &gpu.vao);
  }

  /// The GPU copy of a mesh, uploaded on first use (interleaved position, normal).
  const GpuMesh& upload(const std::shared_ptr<const Mesh>& mesh) {
    auto it = meshes.find(mesh.get());
    if (it != meshes.end()) {
      if (!it->second.source.expired() && it->second.source.lock() == mesh) return it->second;
      freeMesh(it->second);  // a new mesh at the address of a freed one
      meshes.erase(it);
    }
    GpuMesh gpu;
    gpu.source = mesh;
    gpu.bounds = meshBounds(*mesh);
    std::vector<float> interleaved;
    interleaved.reserve(mesh->positions.size() * 6);
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
      const Vec3f p = mesh->positions[i];
      const Vec3f n = i < mesh->normals.size() ? mesh->normals[i] : Vec3f{0, 0, 1};
      interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    glGenVertexArrays(1, &gpu.vao);
    glBindVertexArray(gpu.vao);
    glGenBuffers(1, &gpu.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
                 GL_STATIC_DRAW);
    glGenBuffers(1, &gpu.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh->indices.size() * sizeof(std::uint32_t)),
                 mesh->indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    gpu.count = static_cast<GLsizei>(mesh->indices.size());
    return meshes.emplace(mesh.get(), gpu).first->second;
  }

  /// Frees the GPU copies of meshes nobody holds any more.
  void collectGarbage() {
    for (auto it = meshes.begin(); it != meshes.end();) {
      if (it->second.source.expired()) {
        freeMesh(it->second);
        it = meshes.erase(it);
      } else {
        ++it;
      }
    }
  }

  Overlay& ensureOverlay() {
    if (!overlay) overlay = std::make_unique<Overlay>();
    return *overlay;
  }

  void drawMesh(const std::shared_ptr<const Mesh>& mesh, const Mat4f& model, const Mat4f& view, const Mat4f& proj,
                Color color, bool unlit) {
    if (!mesh || mesh->indices.empty()) return;
    const GpuMesh& gpu = upload(mesh);
    const Mat4f model_view = view * model;
    const Mat4f mvp = proj * model_view;
    // Normals map by the inverse transpose of the model-view's linear part.
    float normal_matrix[9];
    upper3x3(transpose(inverse(model_view)), normal_matrix);
    glUniformMatrix4fv(u_mvp, 1, GL_FALSE, mvp.m);
    glUniformMatrix4fv(u_model_view, 1, GL_FALSE, model_view.m);
    glUniformMatrix3fv(u_normal_matrix, 1, GL_FALSE, normal_matrix);
    glUniform4f(u_color, color.r, color.g, color.b, color.a);
    glUniform1i(u_unlit, unlit ? 1 : 0);
    glBindVertexArray(gpu.vao);
    glDrawElements(GL_TRIANGLES, gpu.count, GL_UNSIGNED_INT, nullptr);
  }

  /// sceneBounds(scene), from the meshes' bounds kept with their GPU copies (not every vertex
  /// of every mesh each frame): the 8 corners of each body's mesh box, and the triads.
  Bounds boundsOf(const Scene& scene) {
    Bounds out;
    for (const Body& body : scene.bodies) {
      if (!body.mesh || body.mesh->positions.empty()) continue;
      const Bounds& b = upload(body.mesh).bounds;
      for (int i = 0; i < 8; ++i)
        out.add(transformPoint(body.transform, {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                                (i & 4) ? b.max.z : b.min.z}));
    }
    Scene triads_only;
    triads_only.triads = scene.triads;
    out.add(sceneBounds(triads_only));
    return out;
  }

  /// Grid lines in the plane z = const under the scene, spaced by a 1-2-5 step.
  void buildGrid(const Bounds& b, Color color, Bounds& grid_bounds) {
    lines.clear();
    if (b.empty()) return;
    const float span = std::max({b.max.x - b.min.x, b.max.y - b.min.y, 0.5f * b.diagonal(), 1e-3f});
    const double step = niceTicks(0, span, 4, true).step;
    const auto half_cells = static_cast<int>(std::ceil(0.9 * span / step));
    const double cx = std::round(b.center().x / step) * step, cy = std::round(b.center().y / step) * step;
    const float z = std::min(0.0f, b.min.z);
    const double half = half_cells * step;
    for (int i = -half_cells; i <= half_cells; ++i) {
      const auto x = static_cast<float>(cx + i * step), y = static_cast<float>(cy + i * step);
      const auto x0 = static_cast<float>(cx - half), x1 = static_cast<float>(cx + half);
      const auto y0 = static_cast<float>(cy - half), y1 = static_cast<float>(cy + half);
      lines.push_back({x, y0, z, color.r, color.g, color.b, color.a});
      lines.push_back({x, y1, z, color.r, color.g, color.b, color.a});
      lines.push_back({x0, y, z, color.r, color.g, color.b, color.a});
      lines.push_back({x1, y, z, color.r, color.g, color.b, color.a});
    }
    grid_bounds.add(Vec3f{static_cast<float>(cx - half), static_cast<float>(cy - half), z});
    grid_bounds.add(Vec3f{static_cast<float>(cx + half), static_cast<float>(cy + half), z});
  }

  /// The bodies that cast a ground shadow: lit ones with a mesh, as dark as they are opaque.
  void collectCasters(const Scene& scene) {
    casters.clear();
    for (const Body& body : scene.bodies) {
      if (body.unlit || !body.mesh || body.mesh->indices.empty()) continue;
      const GpuMesh& gpu = upload(body.mesh);
      casters.push_back({gpu.vao, gpu.count, body.transform, std::clamp(body.color.a, 0.0f, 1.0f)});
    }
  }

  /// Draws the scene into the bound framebuffer (everything but the labels).
  void drawScene(const Scene& scene, const Camera& camera, const RenderOptions& o, Mat4f& view_proj) {
    collectGarbage();
    const Bounds bounds = boundsOf(scene);
    Bounds all = bounds;
    if (scene.grid) buildGrid(bounds, o.grid_color, all);
    const float aspect = static_cast<float>(o.width) / static_cast<float>(std::max(1, o.height));
    const Mat4f view = camera.view();
    const Mat4f proj = camera.projection(aspect, all);
    view_proj = proj * view;
    // The ground shadow lies in the grid's plane, seen from above it only.
    const float ground_z = std::min(0.0f, bounds.min.z);
    const bool from_above = camera.orthographic ? camera.target.z < camera.eye.z : camera.eye.z > ground_z;
    const bool shadow_on = o.ground_shadow && scene.grid && !bounds.empty() && from_above;
    if (shadow_on) {
      collectCasters(scene);
      if (!shadow) shadow = std::make_unique<GroundShadow>();
      shadow->update(casters, bounds, ground_z);  // its own framebuffer; ours stays bound
    }

    glViewport(0, 0, o.width, o.height);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glClearColor(o.background_bottom.r, o.background_bottom.g, o.background_bottom.b, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    const bool flat_background = o.background_top.r == o.background_bottom.r && o.background_top.g == o.background_bottom.g &&
                                 o.background_top.b == o.background_bottom.b;
    if (!flat_background) {
      glDisable(GL_DEPTH_TEST);
      glUseProgram(background_program);
      glUniform4f(u_top, o.background_top.r, o.background_top.g, o.background_top.b, 1);
      glUniform4f(u_bottom, o.background_bottom.r, o.background_bottom.g, o.background_bottom.b, 1);
      glBindVertexArray(empty_vao);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glUseProgram(mesh_program);
    glUniform1i(u_ortho, camera.orthographic ? 1 : 0);
    glUniform1i(u_xray, 0);
    // Opaque lit bodies first; the unlit and the translucent ones (alpha < 1) later.
    translucent.clear();
    unlit.clear();
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
      const Body& body = scene.bodies[i];
      if (body.color.a < 1.0f && !body.unlit && body.mesh && !body.mesh->indices.empty()) {
        // View depth of its bounds' centre: −z in view space, farthest drawn first.
        const Vec3f c = transformPoint(view * body.transform, upload(body.mesh).bounds.center());
        translucent.push_back({-c.z, i});
        continue;
      }
      if (body.unlit) {
        unlit.push_back(i);
        continue;
      }
      // A solid's back faces lie behind its front faces: culled, they cost no pixels (a fifth
      // of an orbiting frame at the HR120's low level). Open meshes are drawn two-sided.
      // A mirrored body's faces turn clockwise seen from outside: its front faces are the
      // clockwise ones, for the culling and for the shader's two-sided lighting alike.
      glFrontFace(mirrors(body.transform) ? GL_CW : GL_CCW);
      if (body.mesh && body.mesh->solid) {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
      } else {
        glDisable(GL_CULL_FACE);
      }
      drawMesh(body.mesh, body.transform, view, proj, body.highlight ? kHighlightColor : body.color, false);
    }
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    // Triads: the shared unit arrow along +z turned onto x, y and z and scaled to length.
    const float to_x[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0};   // Ry(+90°): z → x
    const float to_y[9] = {1, 0, 0, 0, 0, 1, 0, -1, 0};   // Rx(−90°): z → y
    const Mat4f axes[3] = {Mat4f::rigid(to_x, {}), Mat4f::rigid(to_y, {}), Mat4f::identity()};
    const Color axis_colors[3] = {{0.86f, 0.16f, 0.13f, 1}, {0.18f, 0.66f, 0.20f, 1}, {0.16f, 0.32f, 0.86f, 1}};
    for (const Triad& t : scene.triads)
      for (int a = 0; a < 3; ++a)
        drawMesh(arrow, t.pose * axes[a] * Mat4f::scaling({t.length, t.length, t.length}), view, proj, axis_colors[a],
                 false);
    if (o.edges && !bounds.empty()) {
      glBindVertexArray(0);
      if (!edges) edges = std::make_unique<EdgePass>();
      edges->apply({o.width, o.height, proj, camera.orthographic, std::max(bounds.diagonal(), 1e-4f)});
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      glUseProgram(mesh_program);
    }
    for (std::size_t i : unlit) {
      const Body& body = scene.bodies[i];
      drawMesh(body.mesh, body.transform, view, proj, body.highlight ? kHighlightColor : body.color, true);
    }
    if (scene.grid && !lines.empty()) {
      glUseProgram(line_program);
      glUniformMatrix4fv(u_line_mvp, 1, GL_FALSE, view_proj.m);
      glBindVertexArray(line_vao);
      glBindBuffer(GL_ARRAY_BUFFER, line_vbo);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(LineVertex)), lines.data(),
                   GL_STREAM_DRAW);
      glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(lines.size()));
    }
    if (shadow_on) shadow->draw(view_proj);
    glUseProgram(mesh_program);
    if (!translucent.empty()) {
      // Back to front, blended over what is drawn, without writing depth (so that what lies
      // behind a translucent body in the list still shows); front faces only: one layer per
      // housing, its far wall left out (it would double the cost and muddy what is inside).
      std::stable_sort(translucent.begin(), translucent.end(),
                       [](const std::pair<float, std::size_t>& a, const std::pair<float, std::size_t>& b) { return a.first > b.first; });
      glEnable(GL_BLEND);
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
      glEnable(GL_CULL_FACE);
      glCullFace(GL_BACK);
      glUniform1i(u_xray, 1);
      for (const auto& [depth, i] : translucent) {
        const Body& body = scene.bodies[i];
        glFrontFace(mirrors(body.transform) ? GL_CW : GL_CCW);
        Color c = body.highlight ? kHighlightColor : body.color;
        c.a = body.color.a;
        drawMesh(body.mesh, body.transform, view, proj, c, false);
      }
      glUniform1i(u_xray, 0);
      glFrontFace(GL_CCW);
      glDisable(GL_CULL_FACE);
      glDepthMask(GL_TRUE);
      glDisable(GL_BLEND);
    }
    glBindVertexArray(0);
    glUseProgram(0);
  }

  /// Labels over the frame in the bound framebuffer, anchored at their projected points, and
  /// the colour legend.
  void drawLabels(const Scene& scene, const Mat4f& view_proj, int width, int height) {
    if (scene.labels.empty() && scene.legend.empty()) return;
    Overlay& ov = ensureOverlay();
    ImDrawList* dl = ov.begin(width, height);
    drawLabelList(ov, dl, scene.labels, view_proj, width, height);
    drawLegend(ov, dl, scene, height);
    ov.end();
  }

  Image readBack(int width, int height) { return readBack(resolved.fbo, width, height); }

  /// The bottom-left width × height pixels of framebuffer `fbo`, top row first.
  Image readBack(GLuint fbo, int width, int height) {
    readback.resize(static_cast<std::size_t>(width) * height * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    if (fbo == 0) glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, readback.data());
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(readback.size());
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    for (int y = 0; y < height; ++y)
      std::copy_n(readback.data() + static_cast<std::size_t>(height - 1 - y) * row, row, img.rgba.data() + y * row);
    return img;
  }

  static void drawLabelList(const Overlay& ov, ImDrawList* dl, const std::vector<Label>& labels, const Mat4f& vp,
                            int width, int height);
  static void drawLegend(const Overlay& ov, ImDrawList* dl, const Scene& scene, int height);
};

void Renderer::Impl::drawLegend(const Overlay& ov, ImDrawList* dl, const Scene& scene, int height) {
  if (scene.legend.empty()) return;
  // Top-left, on a light panel: the title, then a swatch and a line of text per entry. Text
  // height 1/40 of the image (11 to 14 px).
  const float size = std::clamp(static_cast<float>(height) / 40.0f, 11.0f, 14.0f);
  ImFont* font = ov.font(FontStyle::Regular, size);
  ImFont* bold = ov.font(FontStyle::Bold, size);
  const float pad = std::round(0.6f * size), row = std::round(1.35f * size), swatch = std::round(0.9f * size);
  float text_w = scene.legend_title.empty() ? 0 : bold->CalcTextSizeA(size, 1e9f, 0, scene.legend_title.c_str()).x;
  for (const LegendEntry& e : scene.legend)
    text_w = std::max(text_w, swatch + 0.5f * size + font->CalcTextSizeA(size, 1e9f, 0, e.text.c_str()).x);
  const float rows = static_cast<float>(scene.legend.size() + (scene.legend_title.empty() ? 0 : 1));
  const ImVec2 a(pad, pad), b(pad + 2 * pad + std::ceil(text_w), pad + 2 * pad + rows * row - (row - size));
  dl->AddRectFilled(a, b, IM_COL32(255, 255, 255, 215), 0.3f * size);
  dl->AddRect(a, b, IM_COL32(120, 124, 130, 200), 0.3f * size);
  const auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  float y = a.y + pad;
  if (!scene.legend_title.empty()) {
    dl->AddText(bold, size, ImVec2(a.x + pad, y), IM_COL32(30, 32, 36, 255), scene.legend_title.c_str());
    y += row;
  }
  for (const LegendEntry& e : scene.legend) {
    const ImVec2 s0(a.x + pad, y + 0.5f * (size - swatch)), s1(s0.x + swatch, s0.y + swatch);
    const Color c = e.color;
    if (c.a < 1) {
      // Translucent: the colour faded towards white, crossed by two diagonals.
      const float k = 0.35f + 0.65f * c.a;
      dl->AddRectFilled(s0, s1, IM_COL32(byte(1 - k + k * c.r), byte(1 - k + k * c.g), byte(1 - k + k * c.b), 255));
      dl->AddLine(s0, s1, IM_COL32(byte(c.r * 0.7f), byte(c.g * 0.7f), byte(c.b * 0.7f), 255));
      dl->AddLine(ImVec2(s0.x, s1.y), ImVec2(s1.x, s0.y), IM_COL32(byte(c.r * 0.7f), byte(c.g * 0.7f), byte(c.b * 0.7f), 255));
    } else {
      dl->AddRectFilled(s0, s1, IM_COL32(byte(c.r), byte(c.g), byte(c.b), 255));
    }
    dl->AddRect(s0, s1, IM_COL32(60, 62, 66, 255));
    dl->AddText(font, size, ImVec2(s1.x + 0.5f * size, y), IM_COL32(30, 32, 36, 255), e.text.c_str());
    y += row;
  }
}

void Renderer::Impl::drawLabelList(const Overlay& ov, ImDrawList* dl, const std::vector<Label>& labels, const Mat4f& vp,
                                   int width, int height) {
  const float size = std::clamp(static_cast<float>(height) / 20.0f, 12.0f, 22.0f);
  ImFont* font = ov.font(FontStyle::Regular, size);
  for (const Label& l : labels) {
    // Clip coordinates → normalised device coordinates → pixels (y down).
    const Vec3f p = l.position;
    const float cx = vp(0, 0) * p.x + vp(0, 1) * p.y + vp(0, 2) * p.z + vp(0, 3);
    const float cy = vp(1, 0) * p.x + vp(1, 1) * p.y + vp(1, 2) * p.z + vp(1, 3);
    const float cw = vp(3, 0) * p.x + vp(3, 1) * p.y + vp(3, 2) * p.z + vp(3, 3);
    if (cw <= 0) continue;  // behind the camera
    const float x = std::round((cx / cw * 0.5f + 0.5f) * static_cast<float>(width) + 0.3f * size);
    const float y = std::round((0.5f - cy / cw * 0.5f) * static_cast<float>(height) - 1.2f * size);
    // A light halo (the text offset by a pixel each way) keeps labels readable on any body.
    const ImU32 halo = IM_COL32(255, 255, 255, 200);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        if (dx || dy) dl->AddText(font, size, ImVec2(x + dx, y + dy), halo, l.text.c_str());
    const auto byte = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    dl->AddText(font, size, ImVec2(x, y), IM_COL32(byte(l.color.r), byte(l.color.g), byte(l.color.b), byte(l.color.a)),
                l.text.c_str());
  }
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}

Renderer::~Renderer() = default;

Image Renderer::render(const Scene& scene, const Camera& camera, const RenderOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw std::invalid_argument("renderer: image size must be positive, got " + std::to_string(options.width) + "×" +
                                std::to_string(options.height));
  Impl& m = *impl_;
  const int samples = options.samples > 1 ? options.samples : 0;
  m.resolved.ensure(options.width, options.height, 0);
  Mat4f view_proj;
  if (samples > 0) {
    m.multisampled.ensure(options.width, options.height, samples);
    glBindFramebuffer(GL_FRAMEBUFFER, m.multisampled.fbo);
    m.drawScene(scene, camera, options, view_proj);
    // Resolve: average the samples of each pixel into the single-sampled target.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.multisampled.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.resolved.fbo);
    glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
  } else {
    glBindFramebuffer(GL_FRAMEBUFFER, m.resolved.fbo);
    m.drawScene(scene, camera, options, view_proj);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, m.resolved.fbo);
  m.drawLabels(scene, view_proj, options.width, options.height);
  Image img = m.readBack(options.width, options.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

void Renderer::draw(const Scene& scene, const Camera& camera, const RenderOptions& options) {
  Mat4f view_proj;
  impl_->drawScene(scene, camera, options, view_proj);
  impl_->drawLabels(scene, view_proj, options.width, options.height);
}

Image Renderer::renderPlot(const Plot& plot, const PlotOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    throw std::invalid_argument("plot: image size must be positive, got " + std::to_string(options.width) + "×" +
                                std::to_string(options.height));
  Impl& m = *impl_;
  m.resolved.ensure(options.width, options.height, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, m.resolved.fbo);
  glViewport(0, 0, options.width, options.height);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const float font = options.font_size > 0 ? options.font_size
                                           : std::clamp(static_cast<float>(options.height) / 26.0f, 12.0f, 18.0f);
  Overlay& ov = m.ensureOverlay();
  ImDrawList* dl = ov.begin(options.width, options.height);
  drawPlot(ov, dl, plot, options.width, options.height, font);
  ov.end();
  Image img = m.readBack(options.width, options.height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

Image Renderer::readWindow(int width, int height) {
  Image img = impl_->readBack(0, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return img;
}

std::size_t Renderer::uploadedMeshes() const { return impl_->meshes.size(); }

int Renderer::groundShadowUpdates() const { return impl_->shadow ? impl_->shadow->maskUpdates() : 0; }

}  // namespace rs::render
