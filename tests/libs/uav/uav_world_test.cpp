// The uav library's world pieces on their own: moving bodies along their paths, world
// files read back exactly and their mistakes named, and the attitude controller's step
// response in real Bullet.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <vn/uav/attitude_controller.hpp>
#include <vn/uav/physics.hpp>
#include <vn/uav/quadrotor.hpp>
#include <vn/uav/world_file.hpp>

#include "plugin_test_support.hpp"

namespace {

vn::uav::Body body_on_triangle() {
  vn::uav::Body b;
  b.kind = "car";
  b.path.speed = 2;
  b.path.waypoints = {{0, 0, -1}, {10, 0, -1}, {10, 10, -1}};
  b.pose.position = b.path.waypoints.front();
  return b;
}

TEST(UavWorld, AMovingBodyGoesRoundItsClosedPathAtItsSpeedFacingItsWay) {
  const vn::uav::Body b = body_on_triangle();
  const double perimeter = 20 + std::sqrt(200.0);
  struct Expect {
    double t;
    Eigen::Vector3d position;
    double yaw;
  };
  for (const Expect& e : {Expect{2.5, {5, 0, -1}, 0}, Expect{7.5, {10, 5, -1}, std::numbers::pi / 2},
                          Expect{(20 + std::sqrt(200.0) / 2) / 2, {5, 5, -1}, -3 * std::numbers::pi / 4},
                          Expect{2.5 + perimeter / 2, {5, 0, -1}, 0}}) {
    const vn::uav::Pose p = b.pose_at(e.t);
    EXPECT_NEAR((p.position - e.position).norm(), 0, 1e-9) << "t = " << e.t;
    EXPECT_NEAR(p.yaw, e.yaw, 1e-9) << "t = " << e.t;
  }
}

TEST(UavWorld, AWorldFileReadsBackExactlyWhatWasWritten) {
  vn::uav::World w;
  w.size = {123.25, 98.5};
  w.start = {1.0 / 3, -2.0 / 7, -4.1};
  w.destination = {50.1, 0.3, -5};
  w.start_yaw = 0.1;
  int i = 0;
  for (vn::uav::Shape s : {vn::uav::Shape::box, vn::uav::Shape::cylinder, vn::uav::Shape::sphere, vn::uav::Shape::cone}) {
    vn::uav::Body b;
    b.shape = s;
    b.kind = i % 2 ? "house" : "tree_of_my_own";
    b.size = s == vn::uav::Shape::sphere ? Eigen::Vector3d::Constant(2.2) : Eigen::Vector3d(1.1, 1.1, 3.3 + i);
    b.pose = {{10.0 / (i + 3), 1e-7 * i, -std::sqrt(2.0)}, 0.7 * i};
    b.colour = {0.1f * i, 0.2f, 1.0f / 3};
    w.bodies.push_back(b);
    ++i;
  }
  w.bodies.push_back(body_on_triangle());
  w.bodies.back().colour = vn::uav::class_colour("car");

  const auto file = vn::test::fresh_dir("world") / "w.yaml";
  vn::uav::write_world(w, file);
  const vn::uav::World r = vn::uav::read_world(file);
  EXPECT_EQ(r.size, w.size);
  EXPECT_EQ(r.start, w.start);
  EXPECT_EQ(r.destination, w.destination);
  EXPECT_EQ(r.start_yaw, w.start_yaw);
  ASSERT_EQ(r.bodies.size(), w.bodies.size());
  for (std::size_t k = 0; k < w.bodies.size(); ++k) {
    EXPECT_EQ(r.bodies[k].shape, w.bodies[k].shape) << k;
    EXPECT_EQ(r.bodies[k].kind, w.bodies[k].kind) << k;
    EXPECT_EQ(r.bodies[k].size, w.bodies[k].size) << k;
    EXPECT_EQ(r.bodies[k].pose.position, w.bodies[k].pose.position) << k;
    EXPECT_EQ(r.bodies[k].pose.yaw, w.bodies[k].pose.yaw) << k;
    EXPECT_EQ(r.bodies[k].colour, w.bodies[k].colour) << k;
    EXPECT_EQ(r.bodies[k].path.waypoints, w.bodies[k].path.waypoints) << k;
    EXPECT_EQ(r.bodies[k].path.speed, w.bodies[k].path.speed) << k;
  }
}

TEST(UavWorld, WorldFileMistakesNameTheFileTheLineAndTheFix) {
  const auto dir = vn::test::fresh_dir("world");
  auto read = [&](const std::string& text) {
    const auto file = dir / "bad.yaml";
    std::ofstream(file) << text;
    return vn::test::error_of([&] { vn::uav::read_world(file); });
  };
  const std::string head = "size: [100, 100]\nstart: [0, 0, -5]\ndestination: [40, 0, -5]\nbodies:\n";

  std::string m = read(head + "  - {shape: box, kind: house, position: [5, 5, -2]}\n");
  EXPECT_NE(m.find("bad.yaml, line 5"), std::string::npos) << m;
  EXPECT_NE(m.find("body 1 needs 'size'"), std::string::npos) << m;

  m = read(head + "  - {shape: box, positon: [5, 5, -2], size: [1, 1, 1]}\n");
  EXPECT_NE(m.find("did you mean 'position'?"), std::string::npos) << m;

  m = read(head + "  - {shape: pyramid, position: [5, 5, -2], size: [1, 1, 1]}\n");
  EXPECT_NE(m.find("shape must be one of box, cylinder, sphere, cone"), std::string::npos) << m;

  m = read("size: [100, 100]\nstart: [0, 0, -5]\ndestination: [400, 0, -5]\n");
  EXPECT_NE(m.find("line 3: destination lies outside the world's size"), std::string::npos) << m;

  m = vn::test::error_of([&] { vn::uav::read_world(dir / "missing.yaml"); });
  EXPECT_NE(m.find("missing.yaml could not be opened"), std::string::npos) << m;
}

TEST(UavWorld, TheStartMustBeClearOfBodies) {
  const auto file = vn::test::fresh_dir("world") / "blocked.yaml";
  std::ofstream(file) << "size: [100, 100]\nstart: [0, 0, -5]\ndestination: [40, 0, -5]\n"
                         "bodies:\n  - {shape: sphere, position: [0.2, 0, -5], size: [1, 1, 1]}\n";
  const std::string m = vn::test::error_of([&] {
    vn::test::make_plugin<vn::Environment>("neighborhood", [&](vn::Params& p) { p.set("world_file", file.string()); });
  });
  EXPECT_NE(m.find("the start [0, 0, -5] is inside or against a body"), std::string::npos) << m;
}

// Roll, pitch and yaw of body FRD → NED, aerospace Z-Y-X.
Eigen::Vector3d euler(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.toRotationMatrix();
  return {std::atan2(r(2, 1), r(2, 2)), -std::asin(r(2, 0)), std::atan2(r(1, 0), r(0, 0))};
}

// Holds `command` from level hover for `seconds`, returning the Z-Y-X angles at every
// physics step.
std::vector<Eigen::Vector3d> respond(const vn::uav::Command& command, double seconds) {
  vn::uav::World world;
  world.bodies.clear();
  vn::uav::Physics physics(world);
  vn::uav::Quadrotor drone(physics, {});
  const vn::uav::AttitudeController controller({}, drone.inertia(), drone.max_thrust());
  drone.place({0, 0, -50}, 0);
  std::vector<Eigen::Vector3d> angles;
  for (int k = 0; k < seconds * 240; ++k) {
    const vn::uav::Wrench w = controller(command, 0, drone.orientation(), drone.body_rates());
    drone.apply(w.thrust, w.torque);
    physics.step(1.0 / 240);
    angles.push_back(euler(drone.orientation()));
  }
  return angles;
}

TEST(UavControl, RollAndPitchSettleWithin2PercentIn0Point35SecondsWithoutOvershoot) {
  for (int axis : {0, 1}) {
    vn::uav::Command command{0, 0, 0, 1 / 1.7};
    (axis == 0 ? command.roll : command.pitch) = 0.3;
    // The paper's positive pitch is nose down: aerospace pitch −0.3.
    const double target = axis == 0 ? 0.3 : -0.3;
    const auto angles = respond(command, 1.0);
    double peak = 0;
    for (const auto& a : angles) peak = std::max(peak, a[axis] / target);
    EXPECT_LT(peak, 1.02) << "axis " << axis;
    EXPECT_GT(angles[24][axis] / target, 0.5) << "axis " << axis << " at 0.1 s";
    for (std::size_t k = 84; k < angles.size(); ++k)  // from 0.35 s on
      ASSERT_NEAR(angles[k][axis], target, 0.02 * 0.3) << "axis " << axis << " step " << k;
  }
}

TEST(UavControl, YawSettlesWithin2PercentIn1Point2Seconds) {
  const auto angles = respond({0, 0, 0.5, 1 / 1.7}, 2.0);
  double peak = 0;
  for (const auto& a : angles) peak = std::max(peak, a[2] / 0.5);
  EXPECT_LT(peak, 1.02);
  for (std::size_t k = 288; k < angles.size(); ++k) ASSERT_NEAR(angles[k][2], 0.5, 0.01) << "step " << k;
}

}  // namespace
