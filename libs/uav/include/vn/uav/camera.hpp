// vn::uav::Camera: the drone's front camera, rendered headless through EGL and OpenGL ES 3.
//
// One render pass gives both images: RGB, each body in its class colour with directional
// shading, and the depth map of the paper (its DMI) as the Euclidean distance from the
// camera to each pixel's surface in metres — not the z-buffer's depth along the view axis —
// clamped to the maximum range, which is also what a pixel showing only sky reads.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>
#include <vn/logger.hpp>

#include <vn/uav/egl_context.hpp>
#include <vn/uav/world.hpp>

namespace vn::uav {

struct CameraParams {
  int width = 64;
  int height = 64;
  double fov = 90;         // horizontal field of view, degrees
  double max_range = 100;  // m
};

class Camera {
 public:
  // Uploads the world's bodies; logs which EGL platform and renderer it runs on.
  Camera(const World& world, const CameraParams& params, vn::Logger& log);
  ~Camera();
  Camera(const Camera&) = delete;
  Camera& operator=(const Camera&) = delete;

  // The world `t` seconds into the episode (moving bodies along their paths), seen from
  // `position` looking along the x axis of `orientation` (x forward, y right, z down: the
  // drone's body frame). `rgb` gets height × width × 3 bytes and `range` height × width
  // metres, both row-major with the top row first.
  void render(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation,
              std::span<std::uint8_t> rgb, std::span<float> range);

  // Another world's bodies in place of this one's, for an env that draws its world per
  // episode: the context, the shader, the framebuffer, each shape's mesh and its buffers
  // stay; a shape's instance buffer grows when a world has more of its bodies than any before.
  void load(const World& world);

  const CameraParams& params() const { return params_; }

 private:
  struct Group;  // the bodies of one shape, drawn with one instanced call
  void write_instance(const Body& body, double t, float* out) const;
  void create_framebuffer();

  CameraParams params_;
  EglContext context_;
  std::vector<Group> groups_;
  std::vector<float> pixels_;  // RGBA floats as read back
  unsigned program_ = 0, framebuffer_ = 0, colour_buffer_ = 0, depth_buffer_ = 0;
  int view_projection_ = -1, camera_position_ = -1;
};

}  // namespace vn::uav
