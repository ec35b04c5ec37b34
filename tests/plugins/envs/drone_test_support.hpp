// Helpers for the drone env tests: the neighborhood plugin on a test world, flown with
// actions, and readings of its observation by name.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "plugin_test_support.hpp"

namespace vn::test {

inline std::string world_path(const std::string& name) { return std::string(VN_TEST_WORLDS) + "/" + name + ".yaml"; }

// The neighborhood plugin on the test world `name` (tests/plugins/envs/worlds/).
inline std::shared_ptr<Environment> drone_env(const std::string& name, const std::function<void(Params&)>& set = {}) {
  return make_plugin<Environment>("neighborhood", [&](Params& p) {
    p.set("world_file", world_path(name));
    if (set) set(p);
  });
}

// One env and its current step, flown action by action.
struct Flight {
  std::shared_ptr<Environment> env;
  EnvStep now;

  explicit Flight(std::shared_ptr<Environment> e, std::uint64_t seed = 1) : env(std::move(e)) {
    env->prepare_step(now);
    env->reset(seed, now);
  }

  // One agent step: (Δpitch, Δroll, Δyaw, Δthrottle).
  void step(float pitch, float roll, float yaw, float throttle) {
    Eigen::VectorXf action(4);
    action << pitch, roll, yaw, throttle;
    env->step(action, now);
  }
  void hold(int steps) {
    for (int i = 0; i < steps && !now.terminated; ++i) step(0, 0, 0, 0);
  }

  double feature(const std::string& name) const {
    const auto& names = env->observation_spec().feature_names;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw Error("no feature " + name);
    return now.obs.features[it - names.begin()];
  }
  double signal(const std::string& name) const {
    const auto& names = env->signal_names();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) throw Error("no signal " + name);
    return now.signals[static_cast<std::size_t>(it - names.begin())];
  }
  Eigen::Vector3d position() const { return {feature("position_n"), feature("position_e"), feature("position_d")}; }
  Eigen::Quaterniond orientation() const {
    return {feature("orientation_w"), feature("orientation_x"), feature("orientation_y"), feature("orientation_z")};
  }
  // Heading of the body's x axis, clockwise from north.
  double heading() const {
    const Eigen::Vector3d forward = orientation() * Eigen::Vector3d::UnitX();
    return std::atan2(forward.y(), forward.x());
  }
  double altitude() const { return -feature("position_d"); }
  float depth_at(int row, int col) const { return now.obs.depth.data[row * now.obs.depth.width + col]; }
};

}  // namespace vn::test
