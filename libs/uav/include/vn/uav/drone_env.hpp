// vn::uav::DroneEnv: the vn::Environment every drone world shares. A world plugin derives from
// it, adds its own parameters to schema() and hands it the vn::uav::World it built; the
// drone, its control, the camera, the state and the episode's end are all here.
//
// Action, Eq. (7): (Δpitch, Δroll, Δyaw, Δthrottle), added to the flight command, which is
// clamped to ±max_pitch, ±max_roll, ±max_yaw and a throttle in [0, 1]. An action's bounds
// are half each command's range (±max_angle; ±0.5 for throttle), so one step can take a
// command from its middle to either limit. The command starts level at hover throttle.
// One agent step holds the command for step_seconds, with the attitude controller and the
// physics at physics_hz.
//
// Observation, Eqs. (5)-(6): the front camera's RGB (unless images is false) and, unless
// depth is false, its depth
// map in metres; 18 features, all in NED: angular velocity (3, rad/s), linear acceleration
// (3, m/s², of the last physics step, gravity not included), orientation quaternion (4:
// w, x, y, z, body FRD to NED, w ≥ 0), position (3), destination (3), remaining distance
// (m) and angle to the destination (rad, Eqs. 3-4). observe_velocity appends the velocity
// (velocity_n/e/d, m/s), observe_command the command held (command_pitch/roll/yaw/throttle)
// and observe_step the episode's step count (step);
// action_mode absolute makes an action the command itself rather than its change;
// action_mode course makes it a course, (turn, altitude, speed): the heading turned from the
// destination's bearing (rad, within ±max_turn), the altitude to hold (m, within
// course_altitudes) and the speed (m/s, within course_speeds), flown for the step through
// the blind pilot's flight law (<vn/pilots/velocity_law.hpp>), which sets the command once a
// step as the pilot does.
//
// Signals: collided, min_depth (m, the depth map's minimum, measured with depth off too),
// remaining_distance, prev_remaining_distance (before this step), angle_to_goal (rad),
// step (1 after the first step), reached, out_of_bounds, altitude (m above the ground).
//
// The episode ends (terminated) the physics step the drone reaches the destination (within
// reach_radius), touches anything, climbs above max_altitude or leaves the world's bounds.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <vector>
#include <vn/pilots/velocity_law.hpp>
#include <vn/plugin.hpp>

#include <vn/uav/attitude_controller.hpp>
#include <vn/uav/camera.hpp>
#include <vn/uav/flight_command.hpp>
#include <vn/uav/physics.hpp>
#include <vn/uav/quadrotor.hpp>
#include <vn/uav/world.hpp>
#include <vn/uav/world_builder.hpp>

namespace vn::uav {

class DroneEnv : public vn::Environment {
 public:
  // The parameters of every drone world; a world appends its own.
  static vn::Schema schema();

  // `name` is the plugin's, for messages. Throws vn::Error when the world's start is not
  // clear of bodies or already within reach of the destination.
  DroneEnv(const vn::Params& params, const vn::Context& context, WorldSource worlds, std::string name);

  const vn::ObservationSpec& observation_spec() const override { return observation_; }
  const vn::ActionSpec& action_spec() const override { return action_; }
  const std::vector<std::string>& signal_names() const override { return signal_names_; }

  // The seed draws the start with start_jitter > 0, and the moment the moving bodies start
  // at where a world overrides traffic_start(); the world and its route are select_world's.
  void reset(std::uint64_t seed, vn::EnvStep& out) override;

  // The world generated from world_seed in place of the one flown, its route included:
  // Bullet's world object, the drone, the camera's context and meshes are kept (a world
  // costs its generation, its bodies and their upload). False for a world read from a file.
  bool select_world(std::uint64_t world_seed) override;

  // The route of the worlds select_world() generates from then on: easiest_route at 0,
  // route_length at 1 (the task). False for a world read from a file.
  bool set_difficulty(double level) override;
  void step(const Eigen::VectorXf& action, vn::EnvStep& out) override;

  // The world as it is now, moving bodies included, with this episode's start.
  bool top_down_map(int width, int height, vn::TopDownMap& out) const override;

  const World& world() const { return world_; }

 protected:
  // The moment of the moving bodies' loops an episode starts at (s). 0, where the world
  // puts them, unless a world draws it from the episode's seed.
  virtual double traffic_start(std::uint64_t /*seed*/) const { return 0; }

 private:
  void make_action_spec();
  void check_route() const;
  Eigen::Vector3d jittered_start(std::uint64_t seed) const;
  Command course_command(const Eigen::Vector3d& course) const;
  void obstacle_profile(std::span<const float> range, const Eigen::Vector3d& position, const Eigen::Quaterniond& q,
                        Eigen::Ref<Eigen::VectorXf> out) const;
  void observe(vn::EnvStep& out);

  std::string name_;
  WorldGenerator generate_;
  std::optional<std::uint64_t> world_seed_;  // of world_, when generated at route_ and all in place
  double route_length_, easiest_route_;
  double route_;  // the route length of the worlds generated: route_length_ but in a curriculum
  World world_;
  Physics physics_;
  Quadrotor drone_;
  AttitudeController controller_;
  Camera camera_;
  CommandLimits limits_;
  double dt_;
  int ticks_per_step_;
  double reach_radius_, max_altitude_, start_jitter_, drone_radius_;
  bool observe_rgb_, observe_depth_;
  enum class Actions { delta, absolute, course } actions_;
  vn::pilots::VelocityLaw law_;  // flies a course's actions
  double max_turn_;
  Eigen::Vector2d course_altitudes_, course_speeds_;  // a course's [low, high]
  bool observe_velocity_, observe_command_, observe_step_;
  int obstacle_profile_;  // strips of the depth map read into features
  int image_width_;
  double fov_;

  vn::ObservationSpec observation_;
  vn::ActionSpec action_;
  std::vector<std::string> signal_names_;
  std::vector<std::uint8_t> rgb_;  // the RGB image when it is not observed
  std::vector<float> range_;       // the depth map when it is not observed

  // The episode.
  Eigen::Vector3d start_;
  Command command_;
  int steps_ = 0;
  bool collided_ = false, out_of_bounds_ = false, reached_ = false, ended_ = true;
  double remaining_ = 0, prev_remaining_ = 0;
  Eigen::Vector3d acceleration_ = Eigen::Vector3d::Zero();
};

}  // namespace vn::uav
