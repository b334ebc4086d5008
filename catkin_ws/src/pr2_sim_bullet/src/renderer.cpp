#include "pr2_sim_bullet/renderer.h"

#include "pr2_sim_bullet/bilinear_remap.h"

#include "bullet_util.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

namespace pr2_sim_bullet {

namespace {

// Everything that is linear over a triangle, or smooth enough to be, is computed per vertex: llvmpipe's cost is per
// fragment, and each varying the fragment shader reads costs an interpolation there.
const char* kVertexShader = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model;
uniform mat4 view;
uniform mat4 projection;
uniform mat3 normal_matrix;
uniform vec3 size;
uniform vec3 light_direction;
uniform float ambient;
uniform float seed;
uniform mat4 projector_texel_from_world;
out vec2 surface_uv;
out float shade;
out vec3 projector_xyw;
void main() {
  vec4 w = model * vec4(position, 1.0);
  vec4 e = view * w;
  // The surface texture's coordinates: the object's own frame in metres, projected on the plane of the two axes
  // the face is most nearly parallel to (exact on flat faces; on the curved primitives' facets it changes plane at
  // 45 degrees), in texture tiles of 192 mm. Offset per object by its seed, and by 8 tiles so that they stay
  // positive on objects up to 3 m across (the fragment shader truncates them to texels) and small (float precision).
  vec3 m = position * size;
  vec3 a = abs(normal);
  vec2 uv = a.z >= max(a.x, a.y) ? m.xy : (a.x >= a.y ? m.yz : m.xz);
  surface_uv = uv / 0.192 + fract(seed * vec2(0.371, 0.619)) + 8.0;
  // Lambert (per vertex: exact on flat faces, Gouraud on the curved primitives' smooth normals).
  shade = ambient + (1.0 - ambient) * abs(dot(normalize(normal_matrix * normal), light_direction));
#ifdef PROJECTOR
  // The projector's texel coordinates times w, and w, the depth along its axis: linear in the world position, so
  // their perspective-correct interpolation is exact.
  projector_xyw = (projector_texel_from_world * w).xyw;
#endif
  gl_Position = projection * e;
}
)";

// Colour: the object's colour times a fixed multi-scale value-noise texture (so stereo finds texture on plain frames;
// its nearest texel, as it is smooth over four texels or more and a filtered lookup costs llvmpipe far more) times
// the Lambert shade, plus (PROJECTOR) the projector's dots where the projector sees the surface. PROJECTOR_PASS is
// the projector's own pass: per texel of its pattern, the pattern's value and the linear depth of what it lights, so
// that the camera pass reads both in one lookup. DEPTH_ONLY draws the depth mask. The variants are separate programs
// because llvmpipe evaluates both sides of a branch on a uniform. Output 1 is the linear depth along the optical axis.
//
// Texture reads, measured on the benchmark's pairs (2026-12-18): the noise through texture() at its nearest texel is
// about 1.5 ms a pair faster than the same texels through texelFetch(); the dots and the projector's depth in one
// filtered read of a two-channel target 1.3 ms faster than a filtered read of the pattern and a second, nearest read of
// a depth target.
const char* kFragmentShader = R"(
in vec2 surface_uv;
in float shade;
in vec3 projector_xyw;
uniform vec3 colour;
uniform float seed;
uniform ivec2 projector_size;
uniform sampler2D projector_pattern;
uniform sampler2D projector_light;
uniform float projector_brightness;
uniform float projector_depth_scale;
uniform sampler2D noise;
layout(location = 0) out vec4 frag_colour;
layout(location = 1) out float frag_depth;
void main() {
  // The depth along the optical axis is the clip w of our projections, and gl_FragCoord.w is its inverse: one
  // varying fewer to interpolate.
  frag_depth = 1.0 / gl_FragCoord.w;
#if defined(DEPTH_ONLY)
  frag_colour = vec4(0.0);
#elif defined(PROJECTOR_PASS)
  // The pass is drawn at the pattern's size, so this fragment's texel is the pattern's. Depth over the scale fits the
  // unsigned normalised target (16 bits: 0.09 mm steps over 6 m).
  frag_colour = vec4(texelFetch(projector_pattern, ivec2(gl_FragCoord.xy), 0).r, frag_depth / projector_depth_scale,
                     0.0, 0.0);
#else
  // seed 0: a plain surface.
  float texture_level = seed > 0.0 ? 0.35 + 0.65 * texture(noise, surface_uv).r : 1.0;
  vec3 c = colour * (texture_level * shade);
#ifdef PROJECTOR
  {
    // Depth along the projector's axis, and the texel of the projector's pass this point lies on.
    float z = projector_xyw.z, inverse_z = 1.0 / z;
    vec2 texel = projector_xyw.xy * inverse_z;
    // The dots and the depth the projector sees there, both filtered in one read (the dots read nearest move in
    // steps of a texel, 1.3 camera pixels, as the surface moves: Debian's stereo_image_proc then errs 40 % more).
    // The filtered depth is exact on a plane; within a texel of an occluder's edge it lies between the two surfaces,
    // which darkens a texel's width more of the surface behind: a shadow's edge a texel softer. Points off the
    // pattern read its border, which is dark. Lit when the projector sees this surface (not something in front of
    // it), fading with the square of the distance (the pattern holds the 1 / (1 + x^2 + y^2) that turns the axial
    // depth into the distance; the brightness the 0.09 m^2 of its reference distance).
    vec2 light = texture(projector_light, texel / vec2(projector_size)).rg;
    float dots = light.r, seen = light.g * projector_depth_scale;
    bool seen_here = z > 0.0 && z <= seen + 0.001 + 0.004 * z;
    float lit = seen_here ? dots * projector_brightness * (inverse_z * inverse_z) : 0.0;
    c += vec3(lit);
  }
#endif
  frag_colour = vec4(clamp(c, 0.0, 1.0), 1.0);
#endif
}
)";

/// Projection of a pinhole camera (x right, y down, z forward; pixel centres at integer coordinates) into OpenGL clip
/// space with image row 0 at the top of the framebuffer.
Eigen::Matrix4f projectionOf(int w, int h, double fx, double fy, double cx, double cy, double n, double f) {
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = static_cast<float>(2 * fx / w);
  p(0, 2) = static_cast<float>(1 - (2 * cx + 1) / w);
  p(1, 1) = static_cast<float>(2 * fy / h);
  p(1, 2) = static_cast<float>((2 * cy + 1) / h - 1);
  p(2, 2) = static_cast<float>(-(f + n) / (f - n));
  p(2, 3) = static_cast<float>(-2 * f * n / (f - n));
  p(3, 2) = -1;
  return p;
}

/// OpenGL view matrix (eye looks along -z, y up) of an optical frame (z forward, y down).
Eigen::Matrix4f viewOf(const Eigen::Isometry3d& world_from_optical) {
  Eigen::Isometry3d optical_to_gl = Eigen::Isometry3d::Identity();
  optical_to_gl.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return (optical_to_gl * world_from_optical.inverse()).matrix().cast<float>();
}

struct Mesh {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei count = 0;
  double extent = 0;  ///< largest distance of a vertex from the origin
};

/// Unit meshes (extent 1 along each axis, centred): position and normal per vertex.
void appendQuad(std::vector<float>& v, std::vector<GLuint>& idx, const Eigen::Vector3f& c, const Eigen::Vector3f& du,
                const Eigen::Vector3f& dv, const Eigen::Vector3f& n) {
  const GLuint base = static_cast<GLuint>(v.size() / 6);
  const Eigen::Vector3f corners[4] = {c - du - dv, c + du - dv, c + du + dv, c - du + dv};
  for (const Eigen::Vector3f& p : corners) {
    v.insert(v.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  idx.insert(idx.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

void boxMesh(std::vector<float>& v, std::vector<GLuint>& idx) {
  for (int a = 0; a < 3; ++a) {
    for (float s : {-1.f, 1.f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[a] = s;
      Eigen::Vector3f du = Eigen::Vector3f::Zero(), dv = Eigen::Vector3f::Zero();
      // du x dv along n: counter-clockwise seen from outside, so back faces can be culled.
      du[(a + 1) % 3] = 0.5f;
      dv[(a + 2) % 3] = 0.5f * s;
      appendQuad(v, idx, 0.5f * n, du, dv, n);
    }
  }
}

/// The same prism as the collision hull (kCylinderSides faces at radius 0.5), with smooth side normals.
void cylinderMesh(std::vector<float>& v, std::vector<GLuint>& idx) {
  const int n = kCylinderSides;
  const float r = 0.5f / std::cos(static_cast<float>(M_PI) / n);
  for (int k = 0; k < n; ++k) {
    const float a0 = 2.f * static_cast<float>(M_PI) * k / n, a1 = 2.f * static_cast<float>(M_PI) * (k + 1) / n;
    const GLuint base = static_cast<GLuint>(v.size() / 6);
    for (float a : {a0, a1}) {
      for (float z : {-0.5f, 0.5f})
        v.insert(v.end(), {r * std::cos(a), r * std::sin(a), z, std::cos(a), std::sin(a), 0});
    }
    idx.insert(idx.end(), {base, base + 2, base + 3, base, base + 3, base + 1});
    for (float z : {-0.5f, 0.5f}) {
      const GLuint c = static_cast<GLuint>(v.size() / 6);
      const float nz = z > 0 ? 1.f : -1.f;
      v.insert(v.end(), {0, 0, z, 0, 0, nz});
      v.insert(v.end(), {r * std::cos(a0), r * std::sin(a0), z, 0, 0, nz});
      v.insert(v.end(), {r * std::cos(a1), r * std::sin(a1), z, 0, 0, nz});
      // Counter-clockwise seen from outside (back faces are culled).
      if (z > 0)
        idx.insert(idx.end(), {c, c + 1, c + 2});
      else
        idx.insert(idx.end(), {c, c + 2, c + 1});
    }
  }
}

void sphereMesh(std::vector<float>& v, std::vector<GLuint>& idx) {
  // 96 x 48: the facets lie within 0.03 % of the radius of the true sphere Bullet collides with.
  const int slices = 96, stacks = 48;
  for (int i = 0; i <= stacks; ++i) {
    const float phi = static_cast<float>(M_PI) * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const float theta = 2.f * static_cast<float>(M_PI) * j / slices;
      const Eigen::Vector3f n(std::sin(phi) * std::cos(theta), std::sin(phi) * std::sin(theta), std::cos(phi));
      v.insert(v.end(), {0.5f * n.x(), 0.5f * n.y(), 0.5f * n.z(), n.x(), n.y(), n.z()});
    }
  }
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const GLuint a = i * (slices + 1) + j, b = a + slices + 1;
      idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
}

Mesh upload(const std::vector<float>& v, const std::vector<GLuint>& idx) {
  Mesh m;
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(float)), v.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &m.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(idx.size() * sizeof(GLuint)), idx.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  m.count = static_cast<GLsizei>(idx.size());
  return m;
}

GLuint compile(GLenum type, const std::string& defines, const char* source) {
  const GLuint s = glCreateShader(type);
  const std::string text = "#version 330 core\n" + defines + source;
  const char* c = text.c_str();
  glShaderSource(s, 1, &c, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return s;
}

/// An off-screen target: RGBA8 colour, R32F linear depth, and a depth buffer.
struct Target {
  GLuint fbo = 0, colour = 0, depth_out = 0, depth_buffer = 0;
  int width = 0, height = 0;
};

Target makeTarget(int width, int height, GLenum colour_format = GL_RGBA8) {
  Target t;
  t.width = width;
  t.height = height;
  glGenFramebuffers(1, &t.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glGenTextures(1, &t.colour);
  glBindTexture(GL_TEXTURE_2D, t.colour);
  glTexImage2D(GL_TEXTURE_2D, 0, colour_format, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour, 0);
  glGenTextures(1, &t.depth_out);
  glBindTexture(GL_TEXTURE_2D, t.depth_out);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width, height, 0, GL_RED, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, t.depth_out, 0);
  glGenRenderbuffers(1, &t.depth_buffer);
  glBindRenderbuffer(GL_RENDERBUFFER, t.depth_buffer);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth_buffer);
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, buffers);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("renderer: off-screen framebuffer is incomplete");
  }
  return t;
}

/// Undistortion of a camera: where each distorted pixel looks on the pinhole canvas.
struct CameraMaps {
  int canvas_width = 0, canvas_height = 0;
  double canvas_fx = 0, canvas_fy = 0, canvas_cx = 0, canvas_cy = 0;
  cv::Mat map_x, map_y;
  /// The same maps in OpenCV's fixed-point form (what remap converts float maps to on every call): bilinear, and
  /// rounded to the nearest pixel for nearest-neighbour lookups.
  cv::Mat linear_xy, linear_frac, nearest_xy;
  BilinearRemap colour_remap;  ///< the colour image's (RGBA canvas to RGB)
  Target target;
  GLuint depth_mask = 0;  ///< framebuffer of a depth buffer: 0 on the canvas pixels the maps never read, else 1
  cv::Mat rgba, depth;    ///< read-back buffers of the canvas, kept between frames
};

bool sameParts(const std::vector<VisualPart>& a, const std::vector<VisualPart>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].shape != b[i].shape || a[i].size != b[i].size || !(a[i].pose.matrix() == b[i].pose.matrix())) return false;
  }
  return true;
}

}  // namespace

struct Renderer::Impl {
  RenderParams params;
  OSMesaContext context = nullptr;
  std::vector<unsigned char> dummy;
  enum Variant { kDepthOnly = 0, kPlain, kProjector, kProjectorPass };
  GLuint programs[4] = {0, 0, 0, 0};
  GLuint program = 0;  // the one in use
  std::map<ShapeType, Mesh> meshes;
  std::map<std::tuple<int, int, double, double, double, double, std::array<double, 5>>, CameraMaps> cameras;
  Target projector_target;
  GLuint pattern = 0, noise = 0;
  bool shadow_valid = false;  // the projector pass below holds shadow_parts seen from shadow_pose
  Eigen::Isometry3d shadow_pose = Eigen::Isometry3d::Identity();
  std::vector<VisualPart> shadow_parts;
  uint32_t pattern_seed = 0;
  int pattern_dots = -1;
  static constexpr int kPatternWidth = 512, kPatternHeight = 384;

  std::map<const TriangleMesh*, std::pair<std::shared_ptr<const TriangleMesh>, Mesh>> triangle_meshes;

  GLint uniform(const char* name) const { return glGetUniformLocation(program, name); }

  /// GPU copy of a mesh object's triangles, flat-shaded (one normal per face), uploaded once per mesh.
  const Mesh& meshOf(const VisualPart& p) {
    if (!p.mesh) throw std::invalid_argument("renderer: a mesh part without triangles");
    auto it = triangle_meshes.find(p.mesh.get());
    if (it != triangle_meshes.end()) return it->second.second;
    std::vector<float> v;
    std::vector<GLuint> idx;
    const auto& verts = p.mesh->vertices;
    for (size_t t = 0; t + 2 < p.mesh->indices.size(); t += 3) {
      const Eigen::Vector3f& a = verts[p.mesh->indices[t]];
      const Eigen::Vector3f& b = verts[p.mesh->indices[t + 1]];
      const Eigen::Vector3f& c = verts[p.mesh->indices[t + 2]];
      const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
      for (const Eigen::Vector3f* q : {&a, &b, &c}) {
        v.insert(v.end(), {q->x(), q->y(), q->z(), n.x(), n.y(), n.z()});
        idx.push_back(static_cast<GLuint>(idx.size()));
      }
    }
    Mesh mesh = upload(v, idx);
    for (const Eigen::Vector3f& q : verts) mesh.extent = std::max(mesh.extent, 1.001 * q.cast<double>().norm());
    // Kept with its owner pointer so the key cannot be reused by another mesh while cached.
    return triangle_meshes.emplace(p.mesh.get(), std::make_pair(p.mesh, mesh)).first->second.second;
  }

  /// Radius about the part's origin that holds all of it (the unit primitives reach at most 0.503 along an axis:
  /// the cylinder's prism).
  double boundingRadius(const VisualPart& p) {
    if (p.shape != ShapeType::kMesh) return 0.51 * p.size.norm();
    return meshOf(p).extent * p.size.maxCoeff();
  }

  void draw(const std::vector<VisualPart>& parts, const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection) {
    glUniformMatrix4fv(uniform("view"), 1, GL_FALSE, view.data());
    glUniformMatrix4fv(uniform("projection"), 1, GL_FALSE, projection.data());
    // Front to back, large surfaces (the table) last: llvmpipe then skips shading most hidden fragments.
    const Eigen::Vector3d eye = Eigen::Isometry3d(view.cast<double>()).inverse().translation();
    // Parts whose bounding sphere lies wholly outside the view volume are not drawn: each draw costs llvmpipe its
    // vertices and its setup even when no fragment comes of it. The planes of the volume, from the rows of the
    // view-projection (Gribb and Hartmann): inside when every plane . (x, 1) >= 0.
    const Eigen::Matrix4d clip_from_world = (projection * view).cast<double>();
    Eigen::Matrix<double, 6, 4> planes;
    for (int k = 0; k < 3; ++k) {
      planes.row(2 * k) = clip_from_world.row(3) + clip_from_world.row(k);
      planes.row(2 * k + 1) = clip_from_world.row(3) - clip_from_world.row(k);
    }
    for (int k = 0; k < 6; ++k) planes.row(k) /= planes.row(k).head<3>().norm();
    std::vector<const VisualPart*> order;
    for (const VisualPart& p : parts) {
      const double radius = boundingRadius(p);
      const Eigen::Vector4d centre = p.pose.translation().homogeneous();
      if (((planes * centre).array() < -radius).any()) continue;
      order.push_back(&p);
    }
    std::sort(order.begin(), order.end(), [&](const VisualPart* a, const VisualPart* b) {
      const bool big_a = a->size.maxCoeff() > 0.5, big_b = b->size.maxCoeff() > 0.5;
      if (big_a != big_b) return big_b;
      return (a->pose.translation() - eye).squaredNorm() < (b->pose.translation() - eye).squaredNorm();
    });
    for (const VisualPart* part : order) {
      const VisualPart& p = *part;
      Eigen::Affine3d model = p.pose * Eigen::Scaling(p.size);
      const Eigen::Matrix4f m = model.matrix().cast<float>();
      const Eigen::Matrix3f nm = model.linear().inverse().transpose().cast<float>();
      glUniformMatrix4fv(uniform("model"), 1, GL_FALSE, m.data());
      glUniformMatrix3fv(uniform("normal_matrix"), 1, GL_FALSE, nm.data());
      glUniform3f(uniform("size"), static_cast<float>(p.size.x()), static_cast<float>(p.size.y()),
                  static_cast<float>(p.size.z()));
      glUniform3f(uniform("colour"), static_cast<float>(p.colour.x()), static_cast<float>(p.colour.y()),
                  static_cast<float>(p.colour.z()));
      glUniform1f(uniform("seed"), static_cast<float>(p.texture_seed % 9973));
      // Our primitives are closed and wound counter-clockwise outside: their back faces are hidden, and culling
      // them saves shading those drawn before the front faces. Meshes from files may be open or wound either way.
      if (p.shape == ShapeType::kMesh)
        glDisable(GL_CULL_FACE);
      else
        glEnable(GL_CULL_FACE);
      const Mesh& mesh = p.shape == ShapeType::kMesh ? meshOf(p) : meshes.at(p.shape);
      glBindVertexArray(mesh.vao);
      glDrawElements(GL_TRIANGLES, mesh.count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
  }

  CameraMaps& mapsFor(const CameraModel& camera) {
    const Calibration cal = camera.calibration();
    const auto key =
        std::make_tuple(camera.width(), camera.height(), cal.K[0], cal.K[4], cal.K[2], cal.K[5], camera.distortion());
    auto it = cameras.find(key);
    if (it != cameras.end()) return it->second;
    CameraMaps m;
    CanvasMaps canvas = canvasMaps(camera, params.canvas_scale);
    m.canvas_fx = params.canvas_scale * cal.K[0];
    m.canvas_fy = params.canvas_scale * cal.K[4];
    m.canvas_width = canvas.canvas.width;
    m.canvas_height = canvas.canvas.height;
    m.canvas_cx = 0.5 * (m.canvas_width - 1);
    m.canvas_cy = 0.5 * (m.canvas_height - 1);
    m.map_x = canvas.map_x;
    m.map_y = canvas.map_y;
    cv::convertMaps(m.map_x, m.map_y, m.linear_xy, m.linear_frac, CV_16SC2, false);
    cv::Mat unused;
    cv::convertMaps(m.map_x, m.map_y, m.nearest_xy, unused, CV_16SC2, true);
    m.colour_remap = BilinearRemap(m.map_x, m.map_y, cv::Size(m.canvas_width, m.canvas_height));
    m.target = makeTarget(m.canvas_width, m.canvas_height);
    m.depth_mask = makeDepthMask(m);
    m.rgba.create(m.canvas_height, m.canvas_width, CV_8UC4);
    m.depth.create(m.canvas_height, m.canvas_width, CV_32FC1);
    return cameras.emplace(key, std::move(m)).first->second;
  }

  /// The canvas pixels no distorted pixel reads (the corners and edges of the pincushion the camera's field makes on
  /// the pinhole canvas, 15 % of it for the WGE100) set to the nearest depth: copied in place of clearing the
  /// depth buffer, they make the rasteriser reject every fragment there before shading it.
  GLuint makeDepthMask(const CameraMaps& m) {
    const int w = m.canvas_width, h = m.canvas_height;
    cv::Mat used(h, w, CV_8UC1, cv::Scalar(0));
    for (int v = 0; v < m.map_x.rows; ++v) {
      for (int u = 0; u < m.map_x.cols; ++u) {
        // The 2 x 2 texels of a bilinear lookup (the nearest one is among them).
        const int x0 = static_cast<int>(std::floor(m.map_x.at<float>(v, u)));
        const int y0 = static_cast<int>(std::floor(m.map_y.at<float>(v, u)));
        for (int y = std::max(0, y0); y <= std::min(h - 1, y0 + 1); ++y) {
          for (int x = std::max(0, x0); x <= std::min(w - 1, x0 + 1); ++x) used.at<uint8_t>(y, x) = 1;
        }
      }
    }
    cv::dilate(used, used, cv::Mat());  // a pixel of margin
    // One quad per run of unused pixels in a row, in normalised device coordinates on the near plane (z = -1).
    std::vector<float> v;
    std::vector<GLuint> idx;
    for (int y = 0; y < h; ++y) {
      const uint8_t* row = used.ptr<uint8_t>(y);
      for (int x = 0; x < w;) {
        if (row[x]) {
          ++x;
          continue;
        }
        int end = x;
        while (end < w && !row[end]) ++end;
        const float cx = (x + end) / static_cast<float>(w) - 1.f, cy = (2.f * y + 1.f) / h - 1.f;
        appendQuad(v, idx, Eigen::Vector3f(cx, cy, -1.f), Eigen::Vector3f((end - x) / static_cast<float>(w), 0, 0),
                   Eigen::Vector3f(0, 1.f / h, 0), Eigen::Vector3f::UnitZ());
        x = end;
      }
    }
    GLuint fbo = 0, buffer = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);  // as the target's, so it can be blitted
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffer);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("renderer: depth mask framebuffer is incomplete");
    }
    glViewport(0, 0, w, h);
    glClear(GL_DEPTH_BUFFER_BIT);
    if (!idx.empty()) {
      // The depth-only program with identity transforms draws the quads where they are given.
      program = programs[kDepthOnly];
      glUseProgram(program);
      const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
      const Eigen::Matrix3f identity3 = Eigen::Matrix3f::Identity();
      for (const char* name : {"model", "view", "projection"})
        glUniformMatrix4fv(uniform(name), 1, GL_FALSE, identity.data());
      glUniformMatrix3fv(uniform("normal_matrix"), 1, GL_FALSE, identity3.data());
      glDisable(GL_CULL_FACE);
      const Mesh quads = upload(v, idx);
      glBindVertexArray(quads.vao);
      glDrawElements(GL_TRIANGLES, quads.count, GL_UNSIGNED_INT, nullptr);
      glBindVertexArray(0);
      glDeleteVertexArrays(1, &quads.vao);
      glDeleteBuffers(1, &quads.vbo);
      glDeleteBuffers(1, &quads.ebo);
    }
    return fbo;
  }

  void makePattern(const ProjectorSpec& spec) {
    if (pattern && pattern_seed == spec.seed && pattern_dots == spec.dots) return;
    shadow_valid = false;  // the projector pass holds the pattern's values
    // Round dots about 2.4 texels across: each spans a few camera pixels at any distance, as the grating's do.
    cv::Mat img(kPatternHeight, kPatternWidth, CV_8UC1, cv::Scalar(0));
    std::mt19937 rng(spec.seed);
    std::uniform_real_distribution<float> ux(0, kPatternWidth), uy(0, kPatternHeight);
    for (int i = 0; i < spec.dots; ++i) {
      cv::circle(img, cv::Point2f(ux(rng), uy(rng)), 1, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
    }
    // Stored times cos^2 of the texel's angle off the axis, so the camera pass's fall-off with the axial depth z is
    // the fall-off with the distance (d = z / cos). The border stays dark: points outside the pattern read it.
    const double tan_x = std::tan(0.5 * spec.hfov), tan_y = tan_x / spec.aspect;
    cv::Mat values(kPatternHeight, kPatternWidth, CV_8UC1, cv::Scalar(0));
    for (int y = 1; y + 1 < kPatternHeight; ++y) {
      for (int x = 1; x + 1 < kPatternWidth; ++x) {
        const double nx = ((x + 0.5) / kPatternWidth * 2 - 1) * tan_x,
                     ny = ((y + 0.5) / kPatternHeight * 2 - 1) * tan_y;
        values.at<uint8_t>(y, x) = static_cast<uint8_t>(std::lround(img.at<uint8_t>(y, x) / (1 + nx * nx + ny * ny)));
      }
    }
    if (!pattern) glGenTextures(1, &pattern);
    glBindTexture(GL_TEXTURE_2D, pattern);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kPatternWidth, kPatternHeight, 0, GL_RED, GL_UNSIGNED_BYTE, values.data);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    pattern_seed = spec.seed;
    pattern_dots = spec.dots;
  }
};

CanvasMaps canvasMaps(const CameraModel& camera, double scale) {
  const Calibration cal = camera.calibration();
  const int w = camera.width(), h = camera.height();
  std::vector<Eigen::Vector2d> rays(static_cast<size_t>(w) * h);
  double max_x = 0, max_y = 0;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector2d n = camera.undistort(Eigen::Vector2d(u, v));
      rays[static_cast<size_t>(v) * w + u] = n;
      max_x = std::max(max_x, std::abs(n.x()));
      max_y = std::max(max_y, std::abs(n.y()));
    }
  }
  const double fx = scale * cal.K[0], fy = scale * cal.K[4];
  CanvasMaps m;
  m.canvas = cv::Size(2 * static_cast<int>(std::ceil(max_x * fx)) + 5, 2 * static_cast<int>(std::ceil(max_y * fy)) + 5);
  const double cx = 0.5 * (m.canvas.width - 1), cy = 0.5 * (m.canvas.height - 1);
  m.map_x.create(h, w, CV_32FC1);
  m.map_y.create(h, w, CV_32FC1);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector2d& n = rays[static_cast<size_t>(v) * w + u];
      m.map_x.at<float>(v, u) = static_cast<float>(fx * n.x() + cx);
      // OpenGL's rows run bottom-up: the map reads the canvas as it comes back, without a flip.
      m.map_y.at<float>(v, u) = static_cast<float>(m.canvas.height - 1 - (fy * n.y() + cy));
    }
  }
  return m;
}

Renderer::Renderer(const RenderParams& params) : impl_(std::make_unique<Impl>()) {
  if (!(params.near > 0 && params.far > params.near && std::isfinite(params.far))) {
    throw std::invalid_argument("renderer: needs 0 < near < far, finite");
  }
  if (!(params.canvas_scale >= 0.5 && params.canvas_scale <= 2)) {
    throw std::invalid_argument("renderer: canvas_scale must lie in [0.5, 2]");
  }
  impl_->params = params;
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw std::runtime_error("renderer: OSMesa cannot create an OpenGL 3.3 core context");
  impl_->dummy.resize(16 * 16 * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->dummy.data(), GL_UNSIGNED_BYTE, 16, 16)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  }
  const char* defines[4] = {"#define DEPTH_ONLY\n", "", "#define PROJECTOR\n", "#define PROJECTOR_PASS\n"};
  for (int k = 0; k < 4; ++k) {
    const GLuint vs = compile(GL_VERTEX_SHADER, defines[k], kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, defines[k], kFragmentShader);
    const GLuint prog = glCreateProgram();
    glAttachShader(prog, vs);
    glAttachShader(prog, fs);
    glLinkProgram(prog);
    GLint ok = 0;
    glGetProgramiv(prog, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("renderer: shader program does not link");
    glDeleteShader(vs);
    glDeleteShader(fs);
    impl_->programs[k] = prog;
  }
  std::vector<float> v;
  std::vector<GLuint> idx;
  boxMesh(v, idx);
  impl_->meshes[ShapeType::kBox] = upload(v, idx);
  v.clear();
  idx.clear();
  cylinderMesh(v, idx);
  impl_->meshes[ShapeType::kCylinder] = upload(v, idx);
  v.clear();
  idx.clear();
  sphereMesh(v, idx);
  impl_->meshes[ShapeType::kSphere] = upload(v, idx);
  {
    // Surface texture: 256 x 256 texels (0.75 mm) over a 192 mm tile, three octaves of tiling value noise (3, 12
    // and 48 mm cells: random lattices of 64, 16 and 4 per tile, bilinearly upsampled) summed 0.5 / 0.3 / 0.2. Two
    // dimensional, on the plane of each face (vertex shader), and read at the nearest texel (the finest octave
    // spans four). Measured on the benchmark's pairs without the projector: the 3D texture's trilinear lookup this
    // replaces took 8 of their 22 ms.
    const int n = 256;
    std::mt19937 rng(12345);
    std::uniform_real_distribution<float> unit(0.f, 1.f);
    std::vector<float> sum(static_cast<size_t>(n) * n, 0.f);
    const int lattices[3] = {64, 16, 4};
    const float weights[3] = {0.5f, 0.3f, 0.2f};
    for (int o = 0; o < 3; ++o) {
      const int m = lattices[o];
      std::vector<float> lattice(static_cast<size_t>(m) * m);
      for (float& v : lattice) v = unit(rng);
      auto at = [&](int x, int y) { return lattice[(y % m) * m + (x % m)]; };
      const float step = static_cast<float>(m) / n;
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          const float fx = x * step, fy = y * step;
          const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
          const float ax = fx - x0, ay = fy - y0;
          const float v = (at(x0, y0) * (1 - ax) + at(x0 + 1, y0) * ax) * (1 - ay) +
                          (at(x0, y0 + 1) * (1 - ax) + at(x0 + 1, y0 + 1) * ax) * ay;
          sum[static_cast<size_t>(y) * n + x] += weights[o] * v;
        }
      }
    }
    // Stretched to the full range: the sum of octaves clusters round the middle.
    const auto [lo, hi] = std::minmax_element(sum.begin(), sum.end());
    const float scale = 255.f / std::max(1e-6f, *hi - *lo);
    std::vector<uint8_t> values(sum.size());
    for (size_t i = 0; i < sum.size(); ++i) values[i] = static_cast<uint8_t>(std::lround((sum[i] - *lo) * scale));
    glGenTextures(1, &impl_->noise);
    glBindTexture(GL_TEXTURE_2D, impl_->noise);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, n, n, 0, GL_RED, GL_UNSIGNED_BYTE, values.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  }
  // The projector pass: the pattern's value and the depth it lights (PROJECTOR_PASS), read filtered.
  impl_->projector_target = makeTarget(Impl::kPatternWidth, Impl::kPatternHeight, GL_RG16);
  glBindTexture(GL_TEXTURE_2D, impl_->projector_target.colour);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glEnable(GL_DEPTH_TEST);
}

Renderer::~Renderer() {
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

RenderOutput Renderer::render(const CameraModel& camera, const Eigen::Isometry3d& world_from_optical,
                              const std::vector<VisualPart>& parts, const ProjectorSpec* projector, bool with_depth) {
  Impl& r = *impl_;
  OSMesaMakeCurrent(r.context, r.dummy.data(), GL_UNSIGNED_BYTE, 16, 16);
  CameraMaps& maps = r.mapsFor(camera);
  auto use = [&](Impl::Variant variant) {
    r.program = r.programs[variant];
    glUseProgram(r.program);
    const Eigen::Vector3f light = r.params.light_direction.normalized().cast<float>();
    glUniform3f(r.uniform("light_direction"), light.x(), light.y(), light.z());
    glUniform1f(r.uniform("ambient"), static_cast<float>(r.params.ambient));
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, r.noise);
    glUniform1i(r.uniform("noise"), 2);
  };

  Eigen::Matrix4f projector_view = Eigen::Matrix4f::Identity(), projector_projection = Eigen::Matrix4f::Identity();
  if (projector) {
    // Pass 1: what the projector lights, per texel of its pattern the pattern's value and the linear depth of the
    // surface there (for the line-of-sight test of pass 2).
    r.makePattern(*projector);
    const Target& pt = r.projector_target;
    const double pfx = 0.5 * pt.width / std::tan(0.5 * projector->hfov);
    const double pheight = pt.width / projector->aspect;
    const double pfy = pfx * pt.height / pheight;
    projector_view = viewOf(projector->pose);
    projector_projection = projectionOf(pt.width, pt.height, pfx, pfy, 0.5 * (pt.width - 1), 0.5 * (pt.height - 1),
                                        r.params.near, r.params.far);
    // The two cameras of a pair see the same projector pass: redraw it only when the projector or a part moved.
    if (!r.shadow_valid || !(r.shadow_pose.matrix() == projector->pose.matrix()) || !sameParts(r.shadow_parts, parts)) {
      glBindFramebuffer(GL_FRAMEBUFFER, pt.fbo);
      const GLenum light_only[2] = {GL_COLOR_ATTACHMENT0, GL_NONE};
      glDrawBuffers(2, light_only);
      glViewport(0, 0, pt.width, pt.height);
      const float nothing_seen[4] = {0, 1, 0, 0};
      glClearBufferfv(GL_COLOR, 0, nothing_seen);
      glClear(GL_DEPTH_BUFFER_BIT);
      use(Impl::kProjectorPass);
      glUniform1f(r.uniform("projector_depth_scale"), static_cast<float>(r.params.far));
      glActiveTexture(GL_TEXTURE1);
      glBindTexture(GL_TEXTURE_2D, r.pattern);
      glUniform1i(r.uniform("projector_pattern"), 1);
      r.draw(parts, projector_view, projector_projection);
      r.shadow_valid = true;
      r.shadow_pose = projector->pose;
      r.shadow_parts = parts;
    }
  }

  // Pass 2: the camera's pinhole canvas.
  const Target& t = maps.target;
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  glViewport(0, 0, t.width, t.height);
  const float black[4] = {0, 0, 0, 1}, no_depth[4] = {0, 0, 0, 0};
  // Without depth wanted, output 1 is not written at all (a third less memory traffic per fragment).
  const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, with_depth ? GLenum{GL_COLOR_ATTACHMENT1} : GLenum{GL_NONE}};
  glDrawBuffers(2, buffers);
  glClearBufferfv(GL_COLOR, 0, black);
  if (with_depth) glClearBufferfv(GL_COLOR, 1, no_depth);
  // The depth buffer starts as the mask: pixels the maps never read are not shaded.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, maps.depth_mask);
  glBlitFramebuffer(0, 0, t.width, t.height, 0, 0, t.width, t.height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo);
  use(projector ? Impl::kProjector : Impl::kPlain);
  if (projector) {
    // Clip coordinates to texel coordinates of the projector pass (x' = (x / w + 1) / 2 * width, likewise y),
    // folded into one matrix with the projector's view and projection.
    const Target& pt = r.projector_target;
    Eigen::Matrix4f texel_from_clip = Eigen::Matrix4f::Identity();
    texel_from_clip.row(0) << 0.5f * pt.width, 0, 0, 0.5f * pt.width;
    texel_from_clip.row(1) << 0, 0.5f * pt.height, 0, 0.5f * pt.height;
    const Eigen::Matrix4f projector_texel_from_world = texel_from_clip * projector_projection * projector_view;
    glUniformMatrix4fv(r.uniform("projector_texel_from_world"), 1, GL_FALSE, projector_texel_from_world.data());
    glUniform2i(r.uniform("projector_size"), pt.width, pt.height);
    glUniform1f(r.uniform("projector_brightness"), static_cast<float>(projector->brightness * 0.09 / 255.0));
    glUniform1f(r.uniform("projector_depth_scale"), static_cast<float>(r.params.far));
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, r.projector_target.colour);
    glUniform1i(r.uniform("projector_light"), 0);
  }
  const Eigen::Matrix4f projection = projectionOf(t.width, t.height, maps.canvas_fx, maps.canvas_fy, maps.canvas_cx,
                                                  maps.canvas_cy, r.params.near, r.params.far);
  r.draw(parts, viewOf(world_from_optical), projection);

  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, maps.rgba.data);
  if (with_depth) {
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glReadPixels(0, 0, t.width, t.height, GL_RED, GL_FLOAT, maps.depth.data);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  RenderOutput out;
  maps.colour_remap.apply(maps.rgba, out.colour);
  if (!with_depth) return out;
  // Depth: interpolated on surfaces (exact for a plane to well under a micrometre), nearest across edges, where
  // interpolation would invent points between the two surfaces.
  cv::Mat nearest;
  cv::remap(maps.depth, out.depth, maps.linear_xy, maps.linear_frac, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(maps.depth, nearest, maps.nearest_xy, cv::noArray(), cv::INTER_NEAREST, cv::BORDER_CONSTANT);
  nearest.copyTo(out.depth, cv::abs(out.depth - nearest) > 0.002f);
  return out;
}

cv::Mat toRawImage(const cv::Mat& rgb, bool bayer, double noise_sd, uint32_t seed) {
  CV_Assert(rgb.type() == CV_8UC3);
  // What each photosite measures first (its colour filter's channel, or grey), then that value's noise: one noise
  // draw per pixel instead of three.
  cv::Mat clean(rgb.size(), CV_8UC1);
  if (bayer) {
    // BGGR: even rows B G B G ..., odd rows G R G R ... (RGB channel indices 2 1 / 1 0)
    for (int v = 0; v < clean.rows; ++v) {
      const uint8_t* in = rgb.ptr<uint8_t>(v);
      uint8_t* o = clean.ptr<uint8_t>(v);
      const int even = (v % 2 == 0) ? 2 : 1, odd = (v % 2 == 0) ? 1 : 0;
      int u = 0;
      for (; u + 1 < clean.cols; u += 2) {
        o[u] = in[3 * u + even];
        o[u + 1] = in[3 * u + 3 + odd];
      }
      if (u < clean.cols) o[u] = in[3 * u + even];
    }
  } else {
    cv::cvtColor(rgb, clean, cv::COLOR_RGB2GRAY);
  }
  if (noise_sd <= 0) return clean;
  cv::Mat noise(rgb.size(), CV_32FC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sd);
  cv::Mat out;
  cv::add(clean, noise, out, cv::noArray(), CV_8U);  // rounds and saturates: the 8-bit sensor output
  return out;
}

}  // namespace pr2_sim_bullet
