#include <vn/uav/meshes.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace vn::uav {
namespace {

// Coarse on purpose: at the camera's resolutions a tree a few metres away covers a few
// pixels, and every triangle costs a software renderer time.
constexpr int kSegments = 12;  // around cylinders, cones and spheres
constexpr int kRings = 6;      // from pole to pole of a sphere

class Builder {
 public:
  std::uint16_t vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d unit = n.normalized();
    for (double x : {p.x(), p.y(), p.z(), unit.x(), unit.y(), unit.z()})
      mesh_.vertices.push_back(static_cast<float>(x));
    return static_cast<std::uint16_t>(mesh_.vertices.size() / 6 - 1);
  }
  void triangle(std::uint16_t a, std::uint16_t b, std::uint16_t c) {
    mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
  }
  void quad(std::uint16_t a, std::uint16_t b, std::uint16_t c, std::uint16_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // A flat disc of radius 0.5 at height z, facing `normal_z` (±1).
  void disc(double z, double normal_z) {
    const Eigen::Vector3d n(0, 0, normal_z);
    const std::uint16_t centre = vertex({0, 0, z}, n);
    std::uint16_t first = 0, previous = 0;
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2 * std::numbers::pi * i / kSegments;
      const std::uint16_t v = i == kSegments ? first : vertex({0.5 * std::cos(a), 0.5 * std::sin(a), z}, n);
      if (i == 0)
        first = v;
      else
        triangle(centre, previous, v);
      previous = v;
    }
  }
  Mesh take() { return std::move(mesh_); }

 private:
  Mesh mesh_;
};

Mesh box() {
  Builder b;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-0.5, 0.5}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = side * 2;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint16_t corners[4];
      int k = 0;
      for (auto [du, dv] : {std::pair{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}}) {
        Eigen::Vector3d p = n / 2;
        p[u] = du;
        p[v] = dv;
        corners[k++] = b.vertex(p, n);
      }
      b.quad(corners[0], corners[1], corners[2], corners[3]);
    }
  }
  return b.take();
}

Mesh cylinder() {
  Builder b;
  std::uint16_t top[kSegments + 1], bottom[kSegments + 1];
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2 * std::numbers::pi * i / kSegments;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0);
    top[i] = b.vertex(0.5 * radial + Eigen::Vector3d(0, 0, -0.5), radial);
    bottom[i] = b.vertex(0.5 * radial + Eigen::Vector3d(0, 0, 0.5), radial);
  }
  for (int i = 0; i < kSegments; ++i) b.quad(top[i], top[i + 1], bottom[i + 1], bottom[i]);
  b.disc(-0.5, -1);
  b.disc(0.5, 1);
  return b.take();
}

Mesh cone() {
  Builder b;
  // Apex at z = −0.5, base of radius 0.5 at z = +0.5: the side's outward normal is
  // (h·cos a, h·sin a, −r) with h = 1, r = 0.5.
  for (int i = 0; i < kSegments; ++i) {
    const double a0 = 2 * std::numbers::pi * i / kSegments;
    const double a1 = 2 * std::numbers::pi * (i + 1) / kSegments;
    const double am = (a0 + a1) / 2;
    auto normal = [](double a) { return Eigen::Vector3d(std::cos(a), std::sin(a), -0.5); };
    const std::uint16_t apex = b.vertex({0, 0, -0.5}, normal(am));
    const std::uint16_t v0 = b.vertex({0.5 * std::cos(a0), 0.5 * std::sin(a0), 0.5}, normal(a0));
    const std::uint16_t v1 = b.vertex({0.5 * std::cos(a1), 0.5 * std::sin(a1), 0.5}, normal(a1));
    b.triangle(apex, v0, v1);
  }
  b.disc(0.5, 1);
  return b.take();
}

Mesh sphere() {
  Builder b;
  std::vector<std::uint16_t> grid;
  for (int r = 0; r <= kRings; ++r) {
    const double polar = std::numbers::pi * r / kRings;
    for (int i = 0; i <= kSegments; ++i) {
      const double a = 2 * std::numbers::pi * i / kSegments;
      const Eigen::Vector3d n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
      grid.push_back(b.vertex(0.5 * n, n));
    }
  }
  const int row = kSegments + 1;
  for (int r = 0; r < kRings; ++r)
    for (int i = 0; i < kSegments; ++i)
      b.quad(grid[r * row + i], grid[r * row + i + 1], grid[(r + 1) * row + i + 1], grid[(r + 1) * row + i]);
  return b.take();
}

}  // namespace

Mesh unit_mesh(Shape shape) {
  switch (shape) {
    case Shape::box:
      return box();
    case Shape::cylinder:
      return cylinder();
    case Shape::sphere:
      return sphere();
    case Shape::cone:
      return cone();
  }
  return {};
}

}  // namespace vn::uav
