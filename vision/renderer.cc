#include "vision/renderer.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace els {
namespace {

constexpr double kNear = 0.05, kFar = 200.0;
constexpr float kGroundHalfSide = 50.0f;
constexpr int kBevelLevels = 5;  // meshes of bevelled cubes, besides the sharp one
constexpr int kShadowSide = 1024;  // texels of the key light's depth map

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 world_from_model;
uniform mat3 normal_to_world;
uniform mat4 camera_from_world;
uniform mat4 clip_from_camera;
out vec3 p_W;
out vec3 n_W;
out float depth;
void main() {
  vec4 p = world_from_model * vec4(position, 1.0);
  vec4 p_C = camera_from_world * p;
  p_W = p.xyz;
  n_W = normal_to_world * normal;
  depth = p_C.z;
  gl_Position = clip_from_camera * p_C;
}
)";

// Compiled twice, with SHADOWS 0 and 1 (llvmpipe would pay for a branch it does not take).
const char* kFragmentShader = R"(
in vec3 p_W;
in vec3 n_W;
in float depth;
uniform vec3 base_color;
uniform int metal;
uniform float instance;
uniform vec3 eye_W;
uniform vec3 key_W;
uniform vec3 fill_W;
uniform vec3 gains;  // ambient, key, fill
uniform int graded;
uniform vec4 grade;  // exposure, saturation, gamma
uniform vec3 white;
uniform vec2 light_gradient;  // the lights scale by 1 + dot(xy, gradient), 0.5 to 1.5 (world, per metre)
uniform vec3 shadow;  // the share of the key light a caster takes (0: none), blur and bias in the map's units
uniform mat4 light_from_world;  // the depth map's coordinates and depth, 0 to 1
uniform sampler2DShadow shadow_map;
layout(location = 0) out vec4 color_and_id;
layout(location = 1) out float depth_out;
void main() {
  vec3 n = normalize(n_W);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(eye_W - p_W);
  vec3 k_W = normalize(key_W);
  float key = max(dot(n, k_W), 0.0);
  float lit = 1.0;
#if SHADOWS
  // The share of 16 taps of the depth map, spread over the blur, that sees the light.
  vec4 q = light_from_world * vec4(p_W + 0.02 * n, 1.0);
  float seen = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      seen += texture(shadow_map, vec3(q.xy + shadow.y * (vec2(i, j) - 1.5) / 1.5, q.z - shadow.z));
  lit = 1.0 - shadow.x * (1.0 - seen / 16.0);
#endif
  key *= lit;
  float fill = max(dot(n, normalize(fill_W)), 0.0);
  vec3 h = normalize(k_W + v);
  float ndoth = max(dot(n, h), 0.0);
  vec3 c;
  if (metal == 1) {
    // A mirror-like tinted reflection: the dark ground below the horizon, the bright sky above.
    vec3 r = reflect(-v, n);
    vec3 env = mix(vec3(0.06), vec3(1.0), smoothstep(-0.1, 0.3, r.z));
    c = base_color * (0.08 * gains.x + 0.2 * gains.y * key + 0.05 * gains.z * fill) + base_color * env * 0.8 * gains.x
        + vec3(1.0) * pow(ndoth, 80.0) * 0.9 * gains.y * lit;
  } else {
    c = base_color * (0.3 * gains.x + 0.6 * gains.y * key + 0.2 * gains.z * fill)
        + vec3(1.0) * pow(ndoth, 8.0) * 0.04 * gains.y * lit;
  }
  c *= clamp(1.0 + dot(p_W.xy, light_gradient), 0.5, 1.5);
  if (graded == 1) {
    c *= white * grade.x;
    c = mix(vec3(dot(c, vec3(0.2126, 0.7152, 0.0722))), c, grade.y);
  }
  // Shading is linear, as in CLEVR's Blender scenes; the image is sRGB.
  c = clamp(c, 0.0, 1.0);
  c = mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
  if (graded == 1) c = pow(c, vec3(grade.z));
  color_and_id = vec4(c, instance);
  depth_out = depth;
}
)";

// The key light's depth map: depth only.
const char* kShadowVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 world_from_model;
uniform mat4 light_clip_from_world;
void main() {
  gl_Position = light_clip_from_world * world_from_model * vec4(position, 1.0);
}
)";

const char* kShadowFragmentShader = R"(#version 330 core
void main() {}
)";

struct Vertex {
  float p[3];
  float n[3];
};

struct Range {
  GLint first = 0;
  GLsizei count = 0;
};

void Push(std::vector<Vertex>& v, const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  v.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}});
}

// Two triangles a b c, a c d (counter-clockwise seen from outside).
void Quad(std::vector<Vertex>& v, const Eigen::Vector3f (&p)[4], const Eigen::Vector3f (&n)[4]) {
  for (int k : {0, 1, 2, 0, 2, 3}) Push(v, p[k], n[k]);
}

// Unit meshes span [-1, 1]^3 and are scaled by the object's half-extents.
// A cube's edges and corners are rounded with radius `bevel` (of its half
// side; 0: sharp): each face a grid, denser in the rounded band, each grid
// point pushed out from the inner box by the radius.
void Cube(std::vector<Vertex>& v, float bevel) {
  constexpr int kBand = 4;  // grid steps across the rounded band
  std::vector<float> s = {-1, 1};
  if (bevel > 0) {
    s.clear();
    for (int k = 0; k <= kBand; ++k)
      s.push_back(-(1 - bevel) - bevel * std::cos(std::numbers::pi_v<float> / 2 * k / kBand));
    for (int k = kBand; k >= 0; --k) s.push_back(-s[static_cast<size_t>(k)]);
  }
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {-1.0f, 1.0f}) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = sign;
      Eigen::Vector3f a = Eigen::Vector3f::Zero(), b = Eigen::Vector3f::Zero();
      a[(axis + 1) % 3] = 1;
      b[(axis + 2) % 3] = 1;
      if (sign < 0) std::swap(a, b);
      auto place = [&](float x, float y, Eigen::Vector3f& normal) {
        const Eigen::Vector3f p = n + a * x + b * y;
        if (bevel <= 0) {
          normal = n;
          return p;
        }
        const Eigen::Vector3f inner = p.cwiseMax(-(1 - bevel)).cwiseMin(1 - bevel);
        normal = (p - inner).normalized();
        return Eigen::Vector3f(inner + bevel * normal);
      };
      for (size_t i = 0; i + 1 < s.size(); ++i)
        for (size_t j = 0; j + 1 < s.size(); ++j) {
          Eigen::Vector3f p[4], ns[4];
          const float x[4] = {s[i], s[i + 1], s[i + 1], s[i]}, y[4] = {s[j], s[j], s[j + 1], s[j + 1]};
          for (int k = 0; k < 4; ++k) p[k] = place(x[k], y[k], ns[k]);
          Quad(v, p, ns);
        }
    }
  }
}

// A surface of revolution about z: profile(t) gives (radius, z, normal radial,
// normal z); quads wind counter-clockwise seen from the side the normal faces
// when the profile runs upwards or inwards.
template <typename Profile>
void Revolve(std::vector<Vertex>& v, int rings, int segments, Profile profile) {
  for (int i = 0; i < rings; ++i) {
    const Eigen::Vector4f a = profile(static_cast<float>(i) / rings);
    const Eigen::Vector4f b = profile(static_cast<float>(i + 1) / rings);
    for (int j = 0; j < segments; ++j) {
      const float t0 = 2 * std::numbers::pi_v<float> * j / segments;
      const float t1 = 2 * std::numbers::pi_v<float> * (j + 1) / segments;
      auto point = [](const Eigen::Vector4f& q, float t) {
        return Eigen::Vector3f(q[0] * std::cos(t), q[0] * std::sin(t), q[1]);
      };
      auto normal = [](const Eigen::Vector4f& q, float t) {
        return Eigen::Vector3f(q[2] * std::cos(t), q[2] * std::sin(t), q[3]);
      };
      const Eigen::Vector3f p[4] = {point(a, t0), point(a, t1), point(b, t1), point(b, t0)};
      const Eigen::Vector3f n[4] = {normal(a, t0), normal(a, t1), normal(b, t1), normal(b, t0)};
      Quad(v, p, n);
    }
  }
}

void Sphere(std::vector<Vertex>& v) {
  Revolve(v, 24, 48, [](float t) {  // from the bottom pole to the top
    const float theta = std::numbers::pi_v<float> * (1 - t);
    return Eigen::Vector4f(std::sin(theta), std::cos(theta), std::sin(theta), std::cos(theta));
  });
}

void Cylinder(std::vector<Vertex>& v) {
  Revolve(v, 1, 48, [](float t) { return Eigen::Vector4f(1, -1 + 2 * t, 1, 0); });
  Revolve(v, 1, 48, [](float t) { return Eigen::Vector4f(1 - t, 1, 0, 1); });    // top cap
  Revolve(v, 1, 48, [](float t) { return Eigen::Vector4f(t, -1, 0, -1); });      // bottom cap
}

// A hemispherical shell: scaled by (r, r, r/2) it is a hemisphere of radius
// r, rim up. Unit-space normals are chosen so the scaled normal is radial.
void Bowl(std::vector<Vertex>& v) {
  Revolve(v, 12, 48, [](float t) {
    const float theta = std::numbers::pi_v<float> / 2 * t;
    return Eigen::Vector4f(std::sin(theta), 1 - 2 * std::cos(theta), std::sin(theta), -std::cos(theta) / 2);
  });
}

void Ground(std::vector<Vertex>& v) {
  const float s = kGroundHalfSide;
  const Eigen::Vector3f p[4] = {{-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0}};
  const Eigen::Vector3f up(0, 0, 1);
  const Eigen::Vector3f n[4] = {up, up, up, up};
  Quad(v, p, n);
}

Eigen::Matrix4f ModelMatrix(const Object& o) {
  const Eigen::Affine3d model = Eigen::Translation3d(o.box.center) *
                                Eigen::AngleAxisd(o.box.yaw_rad, Eigen::Vector3d::UnitZ()) *
                                Eigen::Scaling(o.box.half_extents);
  return model.matrix().cast<float>();
}

Eigen::Matrix4f ClipFromCamera(const Camera& c) {
  // OpenCV camera axes in, GL clip coordinates out. Window rows grow with v,
  // so glReadPixels returns rows top-down; a GL pixel centre sits at +0.5.
  const double w = c.width, h = c.height;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = 2 * c.fx / w;
  m(0, 2) = 2 * (c.cx + 0.5) / w - 1;
  m(1, 1) = 2 * c.fy / h;
  m(1, 2) = 2 * (c.cy + 0.5) / h - 1;
  m(2, 2) = (kFar + kNear) / (kFar - kNear);
  m(2, 3) = -2 * kFar * kNear / (kFar - kNear);
  m(3, 2) = 1;
  return m.cast<float>();
}

GLuint Compile(GLenum type, const char* source, std::string& log) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char text[2048];
    glGetShaderInfoLog(shader, sizeof text, nullptr, text);
    log = text;
  }
  return shader;
}

Status Link(const char* vertex_source, const char* fragment_source, GLuint& program) {
  std::string log;
  const GLuint vs = Compile(GL_VERTEX_SHADER, vertex_source, log);
  const GLuint fs = Compile(GL_FRAGMENT_SHADER, fragment_source, log);
  if (!log.empty()) {
    glDeleteShader(vs);
    glDeleteShader(fs);
    return Internal("shader compilation failed: " + log);
  }
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  return linked ? Status::Ok() : Internal("shader program failed to link");
}

}  // namespace

class OsMesaRenderer final : public Renderer {
 public:
  Status Init();
  using Renderer::Render;
  Status Render(const Scene& scene, const Stage& stage, const Camera& camera, Frame& frame) override;
  void SetStyle(const RenderStyle& style) override { this->style = style; }
  const std::string& name() const override { return renderer_name; }
  ~OsMesaRenderer() override;

 private:
  Status Resize(int width, int height);
  Status InitShadowMap();
  // Draws the objects' (and props') depth seen from the key light; false if nothing casts a shadow.
  bool RenderShadowMap(const Scene& scene, std::span<const Prop> props, Eigen::Matrix4f& light_from_world,
                       Eigen::Vector3f& shadow);
  int BevelLevel() const {
    return static_cast<int>(std::lround(std::clamp(style.cube_bevel / kMaxCubeBevel, 0.0f, 1.0f) * kBevelLevels));
  }
  const Range& MeshOf(const Object& o, int bevel) const {
    return o.shape == Shape::kCube && bevel > 0 ? bevelled_cubes[bevel - 1] : meshes[static_cast<int>(o.shape)];
  }
  void Draw(const Range& range, const Eigen::Matrix4f& model, const Eigen::Vector3f& color, bool is_metal,
            float instance);

  OSMesaContext context = nullptr;
  std::vector<unsigned char> dummy = std::vector<unsigned char>(4);  // the default framebuffer
  std::string renderer_name;
  // The shading program's uniforms.
  struct Shading {
    GLuint program = 0;
    GLint model, normal, view, clip, color, metal, instance, eye, key, fill, gains, graded, grade, white, gradient,
        shadow, light, shadow_map;
  };
  Shading shading[2];  // without and with shadows
  const Shading* active = &shading[0];
  GLuint vao = 0, vbo = 0;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0, zbuffer_rb = 0;
  int fbo_width = 0, fbo_height = 0;
  Range meshes[4];  // by Shape
  Range bevelled_cubes[kBevelLevels];  // bevel kMaxCubeBevel * (k + 1) / kBevelLevels
  Range ground;
  GLuint shadow_program = 0, shadow_fbo = 0, shadow_texture = 0;
  GLint u_shadow_model, u_shadow_clip;
  RenderStyle style;
  std::vector<uint8_t> rgba;
};

OsMesaRenderer::~OsMesaRenderer() {
    if (context == nullptr) return;
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (shadow_fbo) glDeleteFramebuffers(1, &shadow_fbo);
    if (shadow_texture) glDeleteTextures(1, &shadow_texture);
    if (shadow_program) glDeleteProgram(shadow_program);
    GLuint rbs[3] = {color_rb, depth_rb, zbuffer_rb};
    glDeleteRenderbuffers(3, rbs);
    if (vbo) glDeleteBuffers(1, &vbo);
    if (vao) glDeleteVertexArrays(1, &vao);
    for (const Shading& s : shading)
      if (s.program) glDeleteProgram(s.program);
    OSMesaDestroyContext(context);
}

Status OsMesaRenderer::Init() {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (context == nullptr) return Internal("OSMesa could not create an OpenGL 3.3 core context");
    if (!OSMesaMakeCurrent(context, dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
      return Internal("OSMesa could not make its context current");
    const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    renderer_name = renderer ? renderer : "(none)";
    if (renderer_name.find("llvmpipe") == std::string::npos)
      return Internal("OSMesa answered with renderer \"" + renderer_name +
                      "\"; els renders with Mesa's llvmpipe (check LIBGL_ALWAYS_SOFTWARE and GALLIUM_DRIVER)");
    for (int shadows = 0; shadows < 2; ++shadows) {
      Shading& s = shading[shadows];
      const std::string source = "#version 330 core\n#define SHADOWS " + std::to_string(shadows) + kFragmentShader;
      ELS_RETURN_IF_ERROR(Link(kVertexShader, source.c_str(), s.program));
      auto at = [&s](const char* name) { return glGetUniformLocation(s.program, name); };
      s.model = at("world_from_model");
      s.normal = at("normal_to_world");
      s.view = at("camera_from_world");
      s.clip = at("clip_from_camera");
      s.color = at("base_color");
      s.metal = at("metal");
      s.instance = at("instance");
      s.eye = at("eye_W");
      s.key = at("key_W");
      s.fill = at("fill_W");
      s.gains = at("gains");
      s.graded = at("graded");
      s.grade = at("grade");
      s.white = at("white");
      s.gradient = at("light_gradient");
      s.shadow = at("shadow");
      s.light = at("light_from_world");
      s.shadow_map = at("shadow_map");
    }
    ELS_RETURN_IF_ERROR(InitShadowMap());

    std::vector<Vertex> vertices;
    auto add = [&](const auto& build) {
      Range r;
      r.first = static_cast<GLint>(vertices.size());
      build(vertices);
      r.count = static_cast<GLsizei>(vertices.size() - r.first);
      return r;
    };
    meshes[static_cast<int>(Shape::kCube)] = add([](std::vector<Vertex>& v) { Cube(v, 0); });
    meshes[static_cast<int>(Shape::kSphere)] = add(Sphere);
    meshes[static_cast<int>(Shape::kCylinder)] = add(Cylinder);
    meshes[static_cast<int>(Shape::kBowl)] = add(Bowl);
    for (int k = 0; k < kBevelLevels; ++k)
      bevelled_cubes[k] = add([k](std::vector<Vertex>& v) { Cube(v, kMaxCubeBevel * (k + 1) / kBevelLevels); });
    ground = add(Ground);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(Vertex), vertices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<void*>(offsetof(Vertex, n)));
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CW);  // the projection flips v, and with it the winding
    return glGetError() == GL_NO_ERROR ? Status::Ok() : Internal("OpenGL set-up failed");
}

Status OsMesaRenderer::InitShadowMap() {
    ELS_RETURN_IF_ERROR(Link(kShadowVertexShader, kShadowFragmentShader, shadow_program));
    u_shadow_model = glGetUniformLocation(shadow_program, "world_from_model");
    u_shadow_clip = glGetUniformLocation(shadow_program, "light_clip_from_world");
    glGenTextures(1, &shadow_texture);
    glBindTexture(GL_TEXTURE_2D, shadow_texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowSide, kShadowSide, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float far[4] = {1, 1, 1, 1};  // outside the map nothing casts
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, far);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &shadow_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_texture, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return complete ? Status::Ok() : Internal("OpenGL shadow framebuffer is incomplete");
}

bool OsMesaRenderer::RenderShadowMap(const Scene& scene, std::span<const Prop> props,
                                     Eigen::Matrix4f& light_from_world, Eigen::Vector3f& shadow) {
    if (style.shadow <= 0 || (scene.size() == 0 && props.empty())) return false;
    // The light's axes: z towards the scene, along the key light's rays.
    const Eigen::Vector3d k = style.key.cast<double>().normalized();
    if (k.z() < 0.05) return false;  // a light at the horizon: no useful map
    const Eigen::Vector3d z = -k;
    const Eigen::Vector3d x = (std::abs(k.z()) < 0.99 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).cross(z).normalized();
    const Eigen::Vector3d y = z.cross(x);
    // Bounds of the casters and of their shadows on the ground.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    auto bound = [&](const Eigen::Vector3d& corner) {
      for (const Eigen::Vector3d& p : {corner, Eigen::Vector3d(corner - (corner.z() / k.z()) * k)}) {
        const Eigen::Vector3d l(x.dot(p), y.dot(p), z.dot(p));
        lo = lo.cwiseMin(l);
        hi = hi.cwiseMax(l);
      }
    };
    for (const Object& o : scene.objects())
      for (const Eigen::Vector3d& corner : o.box.Corners()) bound(corner);
    for (const Prop& p : props)
      for (int c = 0; c < 8; ++c)
        bound(p.model * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
    const double margin = 0.5, side = std::max(hi.x() - lo.x(), hi.y() - lo.y()) + 2 * margin;
    const Eigen::Vector2d mid = 0.5 * (lo.head<2>() + hi.head<2>());
    const double near = lo.z() - margin, far = hi.z() + margin;
    // World to the map's unit cube: x, y and depth in [0, 1].
    Eigen::Matrix4d unit = Eigen::Matrix4d::Identity();
    unit.block<1, 3>(0, 0) = x.transpose() / side;
    unit.block<1, 3>(1, 0) = y.transpose() / side;
    unit.block<1, 3>(2, 0) = z.transpose() / (far - near);
    unit(0, 3) = 0.5 - mid.x() / side;
    unit(1, 3) = 0.5 - mid.y() / side;
    unit(2, 3) = -near / (far - near);
    Eigen::Matrix4d clip = Eigen::Matrix4d::Identity();
    clip.topLeftCorner<3, 3>() *= 2;
    clip.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(-1);
    light_from_world = unit.cast<float>();
    constexpr double kBias = 0.02;  // metres
    shadow = Eigen::Vector3f(style.shadow, static_cast<float>(style.shadow_blur / side),
                             static_cast<float>(kBias / (far - near)));
    const Eigen::Matrix4f light_clip = (clip * unit).cast<float>();

    glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
    glViewport(0, 0, kShadowSide, kShadowSide);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);  // against self-shadowing stripes on lit faces
    glPolygonOffset(2, 4);
    glUseProgram(shadow_program);
    glUniformMatrix4fv(u_shadow_clip, 1, GL_FALSE, light_clip.data());
    const int bevel = BevelLevel();
    for (size_t i = 0; i < scene.size(); ++i) {
      const Eigen::Matrix4f model = ModelMatrix(scene.object(i));
      glUniformMatrix4fv(u_shadow_model, 1, GL_FALSE, model.data());
      const Range& range = MeshOf(scene.object(i), bevel);
      glDrawArrays(GL_TRIANGLES, range.first, range.count);
    }
    for (const Prop& p : props) {
      const Eigen::Matrix4f model = p.model.matrix().cast<float>();
      glUniformMatrix4fv(u_shadow_model, 1, GL_FALSE, model.data());
      const Range& range = meshes[static_cast<int>(p.shape)];
      glDrawArrays(GL_TRIANGLES, range.first, range.count);
    }
    glDisable(GL_POLYGON_OFFSET_FILL);
    return true;
}

Status OsMesaRenderer::Resize(int width, int height) {
    if (width == fbo_width && height == fbo_height) return Status::Ok();
    if (fbo == 0) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &color_rb);
      glGenRenderbuffers(1, &depth_rb);
      glGenRenderbuffers(1, &zbuffer_rb);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32F, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, zbuffer_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, zbuffer_rb);
    const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
    glDrawBuffers(2, buffers);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return Internal("OpenGL framebuffer of " + std::to_string(width) + "x" + std::to_string(height) +
                      " is incomplete");
    fbo_width = width;
    fbo_height = height;
    return Status::Ok();
}

void OsMesaRenderer::Draw(const Range& range, const Eigen::Matrix4f& model, const Eigen::Vector3f& color,
                          bool is_metal, float instance) {
    const Eigen::Matrix3f normal = model.topLeftCorner<3, 3>().inverse().transpose();
    glUniformMatrix4fv(active->model, 1, GL_FALSE, model.data());
    glUniformMatrix3fv(active->normal, 1, GL_FALSE, normal.data());
    glUniform3fv(active->color, 1, color.data());
    glUniform1i(active->metal, is_metal ? 1 : 0);
    glUniform1f(active->instance, instance);
    glDrawArrays(GL_TRIANGLES, range.first, range.count);
}

Status OsMesaRenderer::Render(const Scene& scene, const Stage& stage, const Camera& camera, Frame& frame) {
  if (camera.width < 1 || camera.height < 1 || camera.width > kMaxRenderSide ||
      camera.height > kMaxRenderSide)
    return InvalidArgument("image size must be from 1x1 to " + std::to_string(kMaxRenderSide) + "x" +
                           std::to_string(kMaxRenderSide) + ", got " + std::to_string(camera.width) +
                           "x" + std::to_string(camera.height));
  if (scene.size() > 255)
    return InvalidArgument("an 8-bit mask holds at most 255 objects; the scene has " +
                           std::to_string(scene.size()));
  if (!OSMesaMakeCurrent(context, dummy.data(), GL_UNSIGNED_BYTE, 1, 1))
    return Internal("OSMesa could not make its context current");
  Eigen::Matrix4f light_from_world = Eigen::Matrix4f::Identity();
  Eigen::Vector3f shadow = Eigen::Vector3f::Zero();
  const bool shadows = RenderShadowMap(scene, stage.props, light_from_world, shadow);
  ELS_RETURN_IF_ERROR(Resize(camera.width, camera.height));
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, camera.width, camera.height);
  const float sky[4] = {0.78f, 0.80f, 0.84f, 0.0f};
  const float no_depth[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, sky);
  glClearBufferfv(GL_COLOR, 1, no_depth);
  glClear(GL_DEPTH_BUFFER_BIT);
  active = &shading[shadows ? 1 : 0];
  glUseProgram(active->program);
  const Eigen::Matrix4f view = camera.X_WC.inverse().matrix().cast<float>();
  const Eigen::Matrix4f clip = ClipFromCamera(camera);
  const Eigen::Vector3f eye = camera.X_WC.translation().cast<float>();
  glUniformMatrix4fv(active->view, 1, GL_FALSE, view.data());
  glUniformMatrix4fv(active->clip, 1, GL_FALSE, clip.data());
  glUniform3fv(active->eye, 1, eye.data());
  glUniform3fv(active->key, 1, style.key.data());
  glUniform3fv(active->fill, 1, style.fill.data());
  glUniform3fv(active->gains, 1, style.gains.data());
  glUniform1i(active->graded, style.Graded() ? 1 : 0);
  glUniform4f(active->grade, style.exposure, style.saturation, style.gamma, 0);
  glUniform3fv(active->white, 1, style.white.data());
  glUniform2fv(active->gradient, 1, style.light_gradient.data());
  glUniform3fv(active->shadow, 1, shadow.data());
  glUniformMatrix4fv(active->light, 1, GL_FALSE, light_from_world.data());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadow_texture);
  glUniform1i(active->shadow_map, 0);

  if (stage.ground) Draw(ground, Eigen::Matrix4f::Identity(), Eigen::Vector3f::Constant(style.ground), false, 0);
  const int bevel = BevelLevel();
  for (size_t i = 0; i < scene.size(); ++i) {
    const Object& o = scene.object(i);
    const Eigen::Vector3f color = Rgb(o.color).cast<float>() / 255.0f;
    Draw(MeshOf(o, bevel), ModelMatrix(o), color, o.material == Material::kMetal, static_cast<float>(i + 1) / 255.0f);
  }
  for (const Prop& p : stage.props)
    Draw(meshes[static_cast<int>(p.shape)], p.model.matrix().cast<float>(), p.color, p.metal, 0);

  const int w = camera.width, h = camera.height;
  const size_t n = static_cast<size_t>(w) * h;
  rgba.resize(n * 4);
  frame.camera = camera;
  if (frame.rgb.width != w || frame.rgb.height != h) {
    frame.rgb = ImageRgb8(w, h, 3);
    frame.depth = ImageDepth(w, h, 1);
    frame.mask = ImageMask(w, h, 1);
  }
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED, GL_FLOAT, frame.depth.pixels.data());
  if (glGetError() != GL_NO_ERROR) return Internal("OpenGL read-back failed");
  for (size_t i = 0; i < n; ++i) {
    frame.rgb.pixels[3 * i + 0] = rgba[4 * i + 0];
    frame.rgb.pixels[3 * i + 1] = rgba[4 * i + 1];
    frame.rgb.pixels[3 * i + 2] = rgba[4 * i + 2];
    frame.mask.pixels[i] = rgba[4 * i + 3];
  }
  return Status::Ok();
}

StatusOr<std::unique_ptr<Renderer>> CreateRenderer() {
  auto renderer = std::make_unique<OsMesaRenderer>();
  ELS_RETURN_IF_ERROR(renderer->Init());
  return std::unique_ptr<Renderer>(std::move(renderer));
}

}  // namespace els
