#include <vn/uav/camera.hpp>

#include <GLES3/gl3.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vn/error.hpp>

#include <vn/uav/meshes.hpp>

namespace vn::uav {
namespace {

// Per instance: the model matrix's three rows (12 floats), the normal matrix's three rows
// (9) and the colour (3).
constexpr int kInstanceFloats = 24;
constexpr double kNear = 0.05;  // m: nearer surfaces are clipped

const char* const kVertexShader = R"(#version 300 es
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec4 a_model0;
layout(location = 3) in vec4 a_model1;
layout(location = 4) in vec4 a_model2;
layout(location = 5) in vec3 a_normal0;
layout(location = 6) in vec3 a_normal1;
layout(location = 7) in vec3 a_normal2;
layout(location = 8) in vec3 a_colour;
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_normal;
flat out vec3 v_colour;
void main() {
  vec4 p = vec4(a_position, 1.0);
  v_world = vec3(dot(a_model0, p), dot(a_model1, p), dot(a_model2, p));
  v_normal = vec3(dot(a_normal0, a_normal), dot(a_normal1, a_normal), dot(a_normal2, a_normal));
  v_colour = a_colour;
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
)";

// rgb: the colour, lit by a sun from above and to the side; a: the Euclidean distance
// from the camera, from the interpolated world position (perspective-correct, so exact on
// every flat face).
const char* const kFragmentShader = R"(#version 300 es
precision highp float;
uniform vec3 u_camera;
uniform float u_max_range;
in vec3 v_world;
in vec3 v_normal;
flat in vec3 v_colour;
layout(location = 0) out vec4 o_colour_range;
void main() {
  const vec3 to_sun = normalize(vec3(-0.3, -0.5, -1.0));
  float shade = 0.45 + 0.55 * max(dot(normalize(v_normal), to_sun), 0.0);
  o_colour_range = vec4(v_colour * shade, min(length(v_world - u_camera), u_max_range));
}
)";

unsigned compile(GLenum type, const char* source) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw vn::Error(std::string("the camera's shader does not compile on this OpenGL ES driver: ") + log);
  }
  return shader;
}

unsigned link_program() {
  const GLuint program = glCreateProgram();
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    throw vn::Error(std::string("the camera's shaders do not link on this OpenGL ES driver: ") + log);
  }
  return program;
}

// World (NED) to OpenGL's eye frame (x right, y up, looking down −z), through the camera's
// frame (x forward, y right, z down): eye = (y, −z, −x).
Eigen::Matrix4d view_matrix(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  Eigen::Matrix3d eye_from_camera;
  eye_from_camera << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  const Eigen::Matrix3d rotation = eye_from_camera * orientation.toRotationMatrix().transpose();
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = rotation;
  view.topRightCorner<3, 1>() = -rotation * position;
  return view;
}

Eigen::Matrix4d projection_matrix(const CameraParams& p) {
  const double fx = 1 / std::tan(p.fov * std::numbers::pi / 360);
  const double fy = fx * p.width / p.height;
  // Nothing farther along the view axis than max_range can be nearer than it either.
  const double n = kNear, f = p.max_range;
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = fx;
  m(1, 1) = fy;
  m(2, 2) = (f + n) / (n - f);
  m(2, 3) = 2 * f * n / (n - f);
  m(3, 2) = -1;
  return m;
}

// The camera's view volume as planes in its own frame (x forward, y right, z down).
class Frustum {
 public:
  Frustum(const CameraParams& p, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation)
      : position_(position), to_camera_(orientation.conjugate().toRotationMatrix()), far_(p.max_range) {
    const double half_width = p.fov * std::numbers::pi / 360;
    const double half_height = std::atan(std::tan(half_width) * p.height / p.width);
    // Inward normals of the four side planes, which all pass through the camera.
    sides_[0] = {std::sin(half_width), -std::cos(half_width), 0};
    sides_[1] = {std::sin(half_width), std::cos(half_width), 0};
    sides_[2] = {std::sin(half_height), 0, -std::cos(half_height)};
    sides_[3] = {std::sin(half_height), 0, std::cos(half_height)};
  }

  // Whether a sphere may show in the image: not wholly behind a side plane, behind the
  // camera or beyond the far plane.
  bool sees(const Eigen::Vector3d& centre, double radius) const {
    const Eigen::Vector3d c = to_camera_ * (centre - position_);
    if (c.x() < kNear - radius || c.x() > far_ + radius) return false;
    for (const Eigen::Vector3d& n : sides_)
      if (n.dot(c) < -radius) return false;
    return true;
  }

 private:
  Eigen::Vector3d position_;
  Eigen::Matrix3d to_camera_;
  double far_;
  Eigen::Vector3d sides_[4];
};

// Distances go into a float colour buffer, which OpenGL ES has only from 3.2 or with an
// extension.
void require_float_colour_buffer(const EglContext& context) {
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if ((major < 3 || (major == 3 && minor < 2)) &&
      !(extensions && std::strstr(extensions, "GL_EXT_color_buffer_float"))) {
    throw vn::Error(
        "the camera renders distances into a float framebuffer, which needs OpenGL ES 3.2 or "
        "GL_EXT_color_buffer_float; this driver (" +
        context.description() + ") has neither");
  }
}

}  // namespace

struct Camera::Group {
  Shape shape;
  GLuint vertex_array = 0, vertices = 0, indices = 0, instances = 0;
  GLsizei index_count = 0;
  std::size_t capacity = 0;  // floats the instance buffer holds
  std::vector<Body> bodies;
  std::vector<float> instance_data;  // every static body's (moving ones are written per frame)
  std::vector<float> visible;        // this frame's: the bodies in view
  std::vector<double> radius;        // of each body's bounding sphere

  void upload(const Mesh& mesh);
};

// The shape's mesh, drawn once per body: attributes 0-1 per vertex from the mesh, 2-8 per
// instance from a buffer that render() fills with the bodies in view.
void Camera::Group::upload(const Mesh& mesh) {
  index_count = static_cast<GLsizei>(mesh.indices.size());
  glGenVertexArrays(1, &vertex_array);
  glBindVertexArray(vertex_array);
  glGenBuffers(1, &vertices);
  glBindBuffer(GL_ARRAY_BUFFER, vertices);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(float)), mesh.vertices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glGenBuffers(1, &indices);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint16_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &instances);
  glBindBuffer(GL_ARRAY_BUFFER, instances);
  const int sizes[] = {4, 4, 4, 3, 3, 3, 3};
  int offset = 0;
  for (int a = 0; a < 7; ++a) {
    glEnableVertexAttribArray(2 + a);
    glVertexAttribPointer(2 + a, sizes[a], GL_FLOAT, GL_FALSE, kInstanceFloats * sizeof(float),
                          reinterpret_cast<void*>(offset * sizeof(float)));
    glVertexAttribDivisor(2 + a, 1);
    offset += sizes[a];
  }
}

Camera::Camera(const World& world, const CameraParams& params, vn::Logger& log) : params_(params) {
  // llvmpipe mallocs and frees its vertex and scene buffers at every frame. With glibc's
  // default policy the freed top of the heap goes back to the kernel each time, and the
  // page faults of taking it back make a small frame up to ten times slower; a high trim
  // threshold keeps it. Harmless on a GPU, and for the rest of a training process.
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  context_.make_current();
  log.info("camera: " + std::to_string(params.width) + "x" + std::to_string(params.height) + " RGB and depth on " +
           context_.description());
  require_float_colour_buffer(context_);

  program_ = link_program();
  view_projection_ = glGetUniformLocation(program_, "u_view_projection");
  camera_position_ = glGetUniformLocation(program_, "u_camera");
  glUseProgram(program_);
  glUniform1f(glGetUniformLocation(program_, "u_max_range"), static_cast<float>(params.max_range));

  // A group per shape, in one order whatever the worlds: each draws its bodies with one
  // instanced call of its mesh.
  for (Shape shape : {Shape::box, Shape::cylinder, Shape::sphere, Shape::cone}) {
    groups_.push_back({.shape = shape});
    groups_.back().upload(unit_mesh(shape));
  }
  glBindVertexArray(0);
  load(world);
  create_framebuffer();
  glEnable(GL_DEPTH_TEST);
  glViewport(0, 0, params.width, params.height);
  pixels_.resize(static_cast<std::size_t>(params.width) * params.height * 4);
  if (glGetError() != GL_NO_ERROR) {
    throw vn::Error("the camera could not set up OpenGL ES on " + context_.description());
  }
}

// Each shape's group takes this world's bodies of its shape, their instance data written
// once here (a moving body's again at every frame); a group whose shape the world lacks
// draws nothing.
void Camera::load(const World& world) {
  context_.make_current();
  for (Group& g : groups_) {
    g.bodies.clear();
    g.radius.clear();
    for (const Body& b : world.bodies) {
      if (b.shape != g.shape) continue;
      g.bodies.push_back(b);
      g.radius.push_back(b.size.norm() / 2);
    }
    g.instance_data.resize(g.bodies.size() * kInstanceFloats);
    for (std::size_t i = 0; i < g.bodies.size(); ++i) write_instance(g.bodies[i], 0, &g.instance_data[i * kInstanceFloats]);
    g.visible.reserve(g.instance_data.size());
    if (g.instance_data.size() > g.capacity) {
      g.capacity = g.instance_data.size();
      glBindBuffer(GL_ARRAY_BUFFER, g.instances);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.capacity * sizeof(float)), nullptr, GL_STREAM_DRAW);
    }
  }
  if (glGetError() != GL_NO_ERROR) throw vn::Error("the camera could not upload a world on " + context_.description());
}

// Headless, the camera draws into renderbuffers: RGB and distance as floats, and depth.
void Camera::create_framebuffer() {
  glGenRenderbuffers(1, &colour_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_buffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, params_.width, params_.height);
  glGenRenderbuffers(1, &depth_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, params_.width, params_.height);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_buffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw vn::Error("the camera's " + std::to_string(params_.width) + "x" + std::to_string(params_.height) +
                    " float framebuffer is not supported by " + context_.description() +
                    "; try a smaller width and height");
  }
}

Camera::~Camera() {
  // A camera destroyed in another thread than its context's (a Python env collected there)
  // leaves its objects to the context's own destruction: deleting them here would delete
  // another context's.
  if (!context_.try_make_current()) return;
  for (Group& g : groups_) {
    glDeleteVertexArrays(1, &g.vertex_array);
    const GLuint buffers[] = {g.vertices, g.indices, g.instances};
    glDeleteBuffers(3, buffers);
  }
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &colour_buffer_);
  glDeleteRenderbuffers(1, &depth_buffer_);
  glDeleteProgram(program_);
}

void Camera::write_instance(const Body& body, double t, float* out) const {
  const Pose pose = body.pose_at(t);
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d model = turn * body.size.asDiagonal();
  // Normals go through the inverse transpose: the turn times the inverse scale.
  const Eigen::Matrix3d normal = turn * body.size.cwiseInverse().asDiagonal();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) *out++ = static_cast<float>(model(r, c));
    *out++ = static_cast<float>(pose.position[r]);
  }
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) *out++ = static_cast<float>(normal(r, c));
  for (int c = 0; c < 3; ++c) *out++ = body.colour[c];
}

void Camera::render(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
                    std::span<std::uint8_t> rgb, std::span<float> range) {
  const std::size_t w = static_cast<std::size_t>(params_.width), h = static_cast<std::size_t>(params_.height);
  if (rgb.size() != w * h * 3 || range.size() != w * h) {
    throw vn::Error("Camera::render needs buffers of " + std::to_string(w * h * 3) + " bytes and " +
                    std::to_string(w * h) + " floats for a " + std::to_string(w) + "x" + std::to_string(h) + " image");
  }
  context_.make_current();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glUseProgram(program_);
  const Eigen::Matrix4f view_projection =
      (projection_matrix(params_) * view_matrix(position, orientation)).cast<float>();
  glUniformMatrix4fv(view_projection_, 1, GL_FALSE, view_projection.data());  // column-major, as Eigen's
  glUniform3f(camera_position_, static_cast<float>(position.x()), static_cast<float>(position.y()),
              static_cast<float>(position.z()));
  const Eigen::Vector3f sky = class_colour("sky");
  const float clear[] = {sky.x(), sky.y(), sky.z(), static_cast<float>(params_.max_range)};
  glClearBufferfv(GL_COLOR, 0, clear);
  const float far = 1;
  glClearBufferfv(GL_DEPTH, 0, &far);
  // Only the bodies whose bounding sphere reaches into the view frustum are drawn: the
  // image is the same, and a software renderer spends its time on fewer triangles.
  const Frustum frustum(params_, position, orientation);
  for (Group& g : groups_) {
    g.visible.clear();
    for (std::size_t i = 0; i < g.bodies.size(); ++i) {
      const Body& b = g.bodies[i];
      if (!frustum.sees(b.pose_at(t).position, g.radius[i])) continue;
      const std::size_t at = g.visible.size();
      g.visible.resize(at + kInstanceFloats);
      if (b.moving())
        write_instance(b, t, &g.visible[at]);
      else
        std::copy_n(&g.instance_data[i * kInstanceFloats], kInstanceFloats, &g.visible[at]);
    }
    if (g.visible.empty()) continue;
    glBindVertexArray(g.vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, g.instances);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(g.visible.size() * sizeof(float)), g.visible.data());
    glDrawElementsInstanced(GL_TRIANGLES, g.index_count, GL_UNSIGNED_SHORT, nullptr,
                            static_cast<GLsizei>(g.visible.size() / kInstanceFloats));
  }
  glBindVertexArray(0);
  glReadPixels(0, 0, params_.width, params_.height, GL_RGBA, GL_FLOAT, pixels_.data());
  // OpenGL's first row is the bottom one.
  for (std::size_t row = 0; row < h; ++row) {
    const float* in = &pixels_[(h - 1 - row) * w * 4];
    std::uint8_t* out_rgb = &rgb[row * w * 3];
    float* out_range = &range[row * w];
    for (std::size_t col = 0; col < w; ++col, in += 4) {
      for (int c = 0; c < 3; ++c)
        out_rgb[col * 3 + c] = static_cast<std::uint8_t>(std::lround(std::clamp(in[c], 0.0f, 1.0f) * 255.0f));
      out_range[col] = in[3];
    }
  }
}

}  // namespace vn::uav
