// pilot: a scripted flight controller for the drone worlds, learning nothing — the
// platform's reference for what a decent controller reaches, as PD controllers are in
// control benchmarks. It flies from the features alone, blind to the camera: toward the
// destination (or the next of its waypoints) at cruise_speed, less within
// approach_distance, at cruise_altitude, through the flight law of
// <vn/pilots/velocity_law.hpp> (heading, tilt and throttle for one agent step).
//
//   detour    with detour_angle > 0, each episode flies its heading turned by an angle of its
//             own, drawn in ±detour_angle from the episode's seed (begin_episode), fading to
//             the straight bearing between 2·detour_distance and detour_distance from the
//             destination: a blind exploration guide that tries a way round on one side or the
//             other, not knowing which is free (the vision benchmark's guide)
//
// A policy is a function of one observation, so the pilot needs what the Eq. (5) features
// lack (the state they make is not Markov): the velocity and the command the drone holds
// (env params observe_velocity and observe_command). With action_mode delta its action is
// the change from the held command to its own (Eq. 7); with absolute, its command; with
// course, the course itself (turn, altitude, speed), which the env flies through the same law.
#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>
#include <numbers>
#include <vn/pilots/drone_readings.hpp>
#include <vn/pilots/velocity_law.hpp>
#include <vn/plugin.hpp>
#include <vn/rng.hpp>

namespace {

using vn::pilots::wrap;

class Pilot final : public vn::Agent {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("cruise_altitude", 10.5, "altitude to fly at (m): above the neighbourhood's roofs (≤ 9.5 m), under a 12 m ceiling",
                {.min = 0})
        .number("cruise_speed", 14, "horizontal speed toward the destination (m/s)", {.min = 0})
        .number("approach_distance", 0, "within this distance (m) the speed falls linearly to 0; 0: never slows",
                {.min = 0})
        .number_list("waypoints", {},
                     "points [n1, e1, n2, e2, ...] (m, NED) to fly through on the way, e.g. the corner of a street; "
                     "it flies to the first that is nearer the destination than the drone is, then to the destination",
                     {})
        .number("climb_band", 5,
                "the speed falls linearly from cruise_speed to 0 as the drone sinks this far (m) below "
                "cruise_altitude: it climbs over the roofs before it flies on; 0: never",
                {.min = 0})
        .number("velocity_gain", 0.8, "horizontal acceleration asked per m/s of velocity error (1/s)", {.min = 0})
        .number("drag", 0.3, "feed-forward of the drag at v* (1/s: linear drag over mass)", {.min = 0})
        .number("altitude_gain", 1.0, "climb rate asked per m below cruise_altitude (1/s)", {.min = 0})
        .number("max_climb", 4, "fastest climb or descent it asks for (m/s)", {.min = 0})
        .number("climb_gain", 1.5, "vertical acceleration asked per m/s of climb-rate error (1/s)", {.min = 0})
        .number("max_tilt", 0.785398, "largest pitch or roll it commands (rad)", {.min = 0, .max = 1.5})
        .number("hover_throttle", 1 / 1.7, "the throttle that holds a level drone's weight (1 / thrust_to_weight)",
                {.min = 0.01, .max = 1})
        .number("detour_angle", 0,
                "each episode turns the heading by an angle drawn in ±detour_angle (rad) from its seed, "
                "a blind try at a way round; 0: straight at the destination",
                {.min = 0, .max = 1.5})
        .number("detour_distance", 30,
                "the detour's turn fades from whole at twice this distance (m) from the destination to none at it",
                {.min = 0});
  }

  Pilot(const vn::Params& p, const vn::Context& context)
      : cruise_altitude_(p.number("cruise_altitude")),
        cruise_speed_(p.number("cruise_speed")),
        approach_distance_(p.number("approach_distance")),
        law_{.velocity_gain = p.number("velocity_gain"),
             .drag = p.number("drag"),
             .altitude_gain = p.number("altitude_gain"),
             .max_climb = p.number("max_climb"),
             .climb_gain = p.number("climb_gain"),
             .max_tilt = p.number("max_tilt"),
             .hover = p.number("hover_throttle"),
             .climb_band = p.number("climb_band")},
        detour_angle_(p.number("detour_angle")),
        detour_distance_(p.number("detour_distance")),
        low_(context.action.low),
        high_(context.action.high) {
    const vn::NumberList& points = p.number_list("waypoints");
    if (points.size() % 2 != 0) {
      throw vn::Error("pilot: waypoints are pairs [n, e, n, e, ...]; " + std::to_string(points.size()) +
                      " numbers leave one without its pair");
    }
    for (std::size_t i = 0; i < points.size(); i += 2) waypoints_.emplace_back(points[i], points[i + 1]);
    const auto at = [&](const std::string& name) { return vn::pilots::feature(context, "pilot", name); };
    position_ = at("position_n");
    destination_ = at("destination_n");
    orientation_ = at("orientation_w");
    mode_ = vn::pilots::drone_actions(context, "pilot");
    if (mode_ != Mode::course) {  // the env flies a course through the law itself
      velocity_ = at("velocity_n");
      command_ = at("command_pitch");
    }
  }

  void begin_episode(std::uint64_t seed) override {
    vn::Rng rng(seed);
    detour_ = detour_angle_ > 0 ? rng.uniform(-detour_angle_, detour_angle_) : 0;
  }

  void policy(const vn::Observation& obs, Eigen::VectorXf& action) override {
    const Eigen::VectorXd f = obs.features.cast<double>();
    const Eigen::Vector3d position = f.segment<3>(position_);
    const Eigen::Vector3d to_goal = f.segment<3>(destination_) - position;
    const Eigen::Quaterniond q(f[orientation_], f[orientation_ + 1], f[orientation_ + 2], f[orientation_ + 3]);

    // Heading: the nose's bearing, and the yaw command turned by its error to the goal's.
    const Eigen::Vector3d nose = q * Eigen::Vector3d::UnitX();
    const double heading = std::atan2(nose.y(), nose.x());
    // The first waypoint nearer the destination than the drone, else the destination: a
    // rule on the observation alone, so the pilot stays a function of what it sees.
    Eigen::Vector2d horizontal = to_goal.head<2>();
    const Eigen::Vector2d goal = f.segment<2>(destination_);
    for (const Eigen::Vector2d& w : waypoints_) {
      if ((goal - w).norm() < horizontal.norm()) {
        horizontal = w - position.head<2>();
        break;
      }
    }
    // This episode's detour turns the way; it fades to none near the destination.
    const double fade = detour_distance_ > 0 ? std::clamp(to_goal.head<2>().norm() / detour_distance_ - 1, 0.0, 1.0) : 1.0;
    if (detour_ * fade != 0) horizontal = Eigen::Rotation2Dd(detour_ * fade) * horizontal;
    const double distance = horizontal.norm();
    const double bearing = distance > 0 ? std::atan2(horizontal.y(), horizontal.x()) : heading;

    double speed = cruise_speed_;
    if (approach_distance_ > 0) speed *= std::min(1.0, distance / approach_distance_);
    if (mode_ == Mode::course) {
      // The env flies the course through the same law: the turn from the destination's
      // bearing, the altitude, the speed.
      const double to_destination = std::atan2(to_goal.y(), to_goal.x());
      action << static_cast<float>(wrap(bearing - to_destination)), static_cast<float>(cruise_altitude_),
          static_cast<float>(speed);
    } else {
      const vn::pilots::Course course{distance > 0 ? Eigen::Vector2d(horizontal / distance) : Eigen::Vector2d::Zero(),
                                      bearing, speed, cruise_altitude_};
      const Eigen::Vector3d velocity = f.segment<3>(velocity_);
      const Eigen::Vector4d held = f.segment<4>(command_);
      Eigen::Vector4d command = vn::pilots::fly(law_, {position, velocity, heading, held[2]}, course);
      if (mode_ == Mode::delta) command -= held;  // Eq. (7): the change that makes the held command this one
      action = command.cast<float>();
    }
    action = action.cwiseMax(low_).cwiseMin(high_);
  }

  void learn(vn::ReplayBuffer&, vn::Rng&, std::span<double>) override {}
  void save(std::ostream&) const override {}
  void load(std::istream&) override {}

 private:
  using Mode = vn::pilots::DroneActions;
  double cruise_altitude_, cruise_speed_, approach_distance_;
  vn::pilots::VelocityLaw law_;
  double detour_angle_, detour_distance_;
  double detour_ = 0;  // this episode's turn (rad), from begin_episode
  std::vector<Eigen::Vector2d> waypoints_;
  Eigen::VectorXf low_, high_;
  Eigen::Index position_ = 0, destination_ = 0, orientation_ = 0, velocity_ = 0, command_ = 0;
  Mode mode_ = Mode::delta;
};

}  // namespace

VN_PLUGIN(Pilot, "pilot", "1.1.0",
          "scripted drone controller on the features: face the destination, hold an altitude, fly at a set speed")
