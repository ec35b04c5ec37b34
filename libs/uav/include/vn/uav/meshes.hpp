// The triangle meshes the camera draws every body with: one unit mesh per shape, scaled,
// turned and moved to each body by its instance transform.
//
// Unit means: a box of side 1; a cylinder and a cone of diameter 1 and height 1 on the z
// axis (the cone's apex at z = −0.5, up in NED); a sphere of diameter 1; all centred on
// the origin. Normals point outwards.
#pragma once

#include <cstdint>
#include <vector>

#include <vn/uav/world.hpp>

namespace vn::uav {

struct Mesh {
  std::vector<float> vertices;         // x, y, z, nx, ny, nz per vertex
  std::vector<std::uint16_t> indices;  // three per triangle
};

Mesh unit_mesh(Shape shape);

}  // namespace vn::uav
