#include <vn/uav/drone_env.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>

#include <vn/uav/navigation.hpp>
#include <vn/uav/top_down_map.hpp>

namespace vn::uav {
namespace {

// The signals a drone world publishes, in signal_names()'s order, named once side by side:
// a step writes each by its name (put(Signal::reached, ...)), never as signals[6].
enum class Signal : std::size_t {
  collided, min_depth, remaining_distance, prev_remaining_distance, angle_to_goal, step, reached, out_of_bounds, altitude
};
constexpr std::array<const char*, 9> kSignalNames = {
    "collided", "min_depth", "remaining_distance", "prev_remaining_distance", "angle_to_goal", "step", "reached",
    "out_of_bounds", "altitude"};
static_assert(kSignalNames.size() == static_cast<std::size_t>(Signal::altitude) + 1, "a name for every signal");

constexpr int kPaperFeatures = 18;  // Eq. (5)

QuadrotorParams quadrotor_params(const vn::Params& p) {
  QuadrotorParams q;
  q.mass = p.number("mass");
  const vn::NumberList& frame = p.number_list("frame");
  if (frame.size() != 3) {
    throw vn::Error("frame must be the drone's length, width and height in metres, e.g. [0.47, 0.47, 0.11]");
  }
  q.frame = {frame[0], frame[1], frame[2]};
  q.thrust_to_weight = p.number("thrust_to_weight");
  q.linear_drag = p.number("linear_drag");
  q.angular_drag = p.number("angular_drag");
  return q;
}

AttitudeGains gains(const vn::Params& p) {
  return {p.number("attitude_frequency"), p.number("attitude_damping"), p.number("yaw_frequency"),
          p.number("yaw_damping")};
}

CameraParams camera_params(const vn::Params& p) {
  return {static_cast<int>(p.integer("width")), static_cast<int>(p.integer("height")), p.number("fov"),
          p.number("depth_max")};
}

// For messages: 4 significant digits.
std::string text(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

std::string metres(const Eigen::Vector3d& v) {
  return "[" + text(v.x()) + ", " + text(v.y()) + ", " + text(v.z()) + "]";
}

// A [low, high] param; `otherwise` when it is empty.
Eigen::Vector2d range(const vn::Params& p, const std::string& name, const Eigen::Vector2d& otherwise) {
  const vn::NumberList& v = p.number_list(name);
  if (v.empty()) return otherwise;
  if (v.size() != 2 || v[0] > v[1]) {
    throw vn::Error(name + " is [low, high] with low <= high, e.g. [" + text(otherwise[0]) + ", " +
                    text(otherwise[1]) + "]; " +
                    (v.size() != 2 ? std::to_string(v.size()) + " numbers" : text(v[0]) + " is above " + text(v[1])) +
                    " will not do");
  }
  return {v[0], v[1]};
}

// obstacle_profile's strips, each at least a column of the image.
int obstacle_strips(const vn::Params& p) {
  const std::int64_t n = p.integer("obstacle_profile"), w = p.integer("width");
  if (n > w) {
    throw vn::Error("obstacle_profile (" + std::to_string(n) + ") has more strips than the image has columns (width " +
                    std::to_string(w) + "); use at most " + std::to_string(w));
  }
  return static_cast<int>(n);
}

}  // namespace

vn::Schema DroneEnv::schema() {
  return vn::Schema{}
      // Up to 1024: the paper's camera is 64 × 64, and a buffer of 100,000 frames of a
      // larger camera would not fit a machine's memory anyway.
      .integer("width", 64, "camera image width (pixels)", {.min = 1, .max = 1024})
      .integer("height", 64, "camera image height (pixels)", {.min = 1, .max = 1024})
      .number("fov", 90, "camera's horizontal field of view (degrees)", {.min = 1, .max = 170})
      .boolean("images", true,
               "observe the camera (RGB, and depth unless depth is false); false: the features alone, for fast "
               "agents on features (the camera still renders, for min_depth)")
      .boolean("depth", true,
               "observe the depth map (DMI) besides RGB; false: RGB only (min_depth is measured either way)")
      .number("depth_max", 100, "range of the depth map (m): farther surfaces and the sky read this", {.min = 0.1})
      .number("physics_hz", 240, "rate of the physics and the attitude controller (Hz)", {.min = 10, .max = 10000})
      .number("step_seconds", 1.0, "how long one agent step holds its command (s)", {.min = 0.001, .max = 60})
      .number("max_pitch", 0.785398, "limit of the pitch command (rad); Section 6.1.3", {.min = 0, .max = 1.5})
      .number("max_roll", 0.785398, "limit of the roll command (rad); Section 6.1.3", {.min = 0, .max = 1.5})
      .number("max_yaw", 0.785398, "limit of the yaw command (rad), relative to the start heading; Section 6.1.3",
              {.min = 0, .max = std::numbers::pi})
      .number("mass", 1.0, "drone mass (kg)", {.min = 0.01})
      .number_list("frame", {0.47, 0.47, 0.11}, "drone frame box: length, width, height (m); gives the inertia",
                   {.min = 0.01})
      .number("thrust_to_weight", 1.7, "maximum collective thrust over the drone's weight", {.min = 1.01})
      .number("linear_drag", 0.3, "linear drag (N per m/s)", {.min = 0})
      .number("angular_drag", 0.01, "angular drag (N·m per rad/s)", {.min = 0})
      .number("attitude_frequency", 15, "roll and pitch loop natural frequency (rad/s)", {.min = 0.1})
      .number("attitude_damping", 0.9, "roll and pitch loop damping ratio", {.min = 0})
      .number("yaw_frequency", 6, "yaw loop natural frequency (rad/s)", {.min = 0.1})
      .number("yaw_damping", 1.0, "yaw loop damping ratio", {.min = 0})
      .number("reach_radius", 15, "the destination counts as reached within this distance (m); the paper's γd",
              {.min = 0})
      .number("max_altitude", 10, "above this altitude (m) the episode ends out of bounds; Section 6.1.3", {.min = 0})
      .number("start_jitter", 0,
              "start drawn from the episode seed within this horizontal radius (m) of the world's start, 3 m "
              "clear of every body as the world's start is; 0: fixed",
              {.min = 0})
      // The paper's action (Eq. 7) and state (Eq. 5) are the defaults. Under them the state
      // is not Markov: the command the next delta is added to is not observed, nor is the
      // velocity: a scripted flight needs both (plugins/agents/pilot), and
      // configs/learnable/common.yaml turns all three on.
      .string("action_mode", "delta",
              "delta: an action changes the flight command, Eq. (7); absolute: an action is the command itself "
              "(pitch, roll, yaw within their limits, throttle in [0, 1]); course: an action is a course, "
              "(turn from the destination's bearing, altitude, speed), flown by the blind pilot's flight law",
              {"delta", "absolute", "course"})
      .number("max_turn", 1.570796, "action_mode course: limit of the turn from the destination's bearing (rad)",
              {.min = 0, .max = std::numbers::pi})
      .number_list("course_altitudes", {},
                   "action_mode course: [lowest, highest] altitude an action asks for (m); empty: [0, max_altitude]",
                   {.min = 0})
      .number_list("course_speeds", {0, 14}, "action_mode course: [slowest, fastest] speed an action asks for (m/s)",
                   {.min = 0})
      .boolean("observe_velocity", false, "append the linear velocity (NED, m/s) to the Eq. (5) features")
      .boolean("observe_command", false,
               "append the flight command the drone holds (pitch, roll, yaw, throttle) to the Eq. (5) features")
      // A memoryless policy under a step limit cannot tell a state with time to spare from
      // the same state at the last step: the time left is part of the state (Pardo et al.
      // 2018, "Time Limits in Reinforcement Learning"). With run.time_limit: terminal too,
      // running out of steps is what it is, the end of the task.
      .boolean("observe_step", false, "append the step count of the episode (0 at the reset) to the Eq. (5) features")
      .integer("obstacle_profile", 0,
               "append N features obstacle_1..N read from the depth map: for each of N equal vertical strips of "
               "the image, left to right, the horizontal distance (m) to the nearest surface it shows more than "
               "1 m above the ground (depth_max where none); 0: none",
               {.min = 0, .max = 1024});
}

DroneEnv::DroneEnv(const vn::Params& p, const vn::Context& context, WorldSource worlds, std::string name)
    : name_(std::move(name)),
      generate_(std::move(worlds.generate)),
      world_seed_(static_cast<std::uint64_t>(p.integer("world_seed"))),
      route_length_(p.number("route_length")),
      easiest_route_(p.number("easiest_route")),
      route_(route_length_),
      world_(std::move(worlds.world)),
      physics_(world_),
      drone_(physics_, quadrotor_params(p)),
      controller_(gains(p), drone_.inertia(), drone_.max_thrust()),
      camera_(world_, camera_params(p), context.log),
      limits_{p.number("max_pitch"), p.number("max_roll"), p.number("max_yaw")},
      dt_(1 / p.number("physics_hz")),
      ticks_per_step_(std::max(1, static_cast<int>(std::lround(p.number("step_seconds") * p.number("physics_hz"))))),
      reach_radius_(p.number("reach_radius")),
      max_altitude_(p.number("max_altitude")),
      start_jitter_(p.number("start_jitter")),
      drone_radius_(quadrotor_params(p).frame.norm() / 2),
      observe_rgb_(p.boolean("images")),
      observe_depth_(observe_rgb_ && p.boolean("depth")),
      actions_(p.string("action_mode") == "course"     ? Actions::course
               : p.string("action_mode") == "absolute" ? Actions::absolute
                                                       : Actions::delta),
      law_{.drag = p.number("linear_drag") / p.number("mass"),
           .max_tilt = std::min(limits_.pitch, limits_.roll),
           .hover = 1 / p.number("thrust_to_weight")},
      max_turn_(p.number("max_turn")),
      course_altitudes_(range(p, "course_altitudes", {0, p.number("max_altitude")})),
      course_speeds_(range(p, "course_speeds", {0, 14})),
      observe_velocity_(p.boolean("observe_velocity")),
      observe_command_(p.boolean("observe_command")),
      observe_step_(p.boolean("observe_step")),
      obstacle_profile_(obstacle_strips(p)),
      image_width_(static_cast<int>(p.integer("width"))),
      fov_(p.number("fov")),
      start_(world_.start) {
  check_route();

  const int w = static_cast<int>(p.integer("width")), h = static_cast<int>(p.integer("height"));
  if (observe_rgb_)
    observation_.rgb = {w, h, 3};
  else
    rgb_.resize(static_cast<std::size_t>(w) * h * 3);
  if (observe_depth_)
    observation_.depth = {w, h, 1};
  else
    range_.resize(static_cast<std::size_t>(w) * h);
  observation_.depth_max = static_cast<float>(p.number("depth_max"));
  observation_.feature_names = {"angular_velocity_n",
                                "angular_velocity_e",
                                "angular_velocity_d",
                                "linear_acceleration_n",
                                "linear_acceleration_e",
                                "linear_acceleration_d",
                                "orientation_w",
                                "orientation_x",
                                "orientation_y",
                                "orientation_z",
                                "position_n",
                                "position_e",
                                "position_d",
                                "destination_n",
                                "destination_e",
                                "destination_d",
                                "remaining_distance",
                                "angle_to_destination"};
  std::vector<std::string>& names = observation_.feature_names;
  if (observe_velocity_) names.insert(names.end(), {"velocity_n", "velocity_e", "velocity_d"});
  if (observe_command_) names.insert(names.end(), {"command_pitch", "command_roll", "command_yaw", "command_throttle"});
  if (observe_step_) names.push_back("step");
  for (int i = 1; i <= obstacle_profile_; ++i) names.push_back("obstacle_" + std::to_string(i));

  make_action_spec();

  signal_names_.assign(kSignalNames.begin(), kSignalNames.end());
  context.log.info("world: " + std::to_string(world_.bodies.size()) + " bodies, start " + metres(world_.start) +
                   ", destination " + metres(world_.destination) + ", " +
                   text((world_.destination - world_.start).norm()) + " m apart");
}

// Eq. (7)'s deltas, whose bounds are half each command's range; the command itself; or a
// course within its params' bounds.
void DroneEnv::make_action_spec() {
  if (actions_ == Actions::course) {
    action_.names = {"turn", "altitude", "speed"};
    action_.low = Eigen::Vector3d(-max_turn_, course_altitudes_[0], course_speeds_[0]).cast<float>();
    action_.high = Eigen::Vector3d(max_turn_, course_altitudes_[1], course_speeds_[1]).cast<float>();
  } else {
    action_.high.resize(4);
    action_.high << static_cast<float>(limits_.pitch), static_cast<float>(limits_.roll),
        static_cast<float>(limits_.yaw), 0.5f;
    action_.low = -action_.high;
    if (actions_ == Actions::absolute) {
      action_.names = {"pitch", "roll", "yaw", "throttle"};
      action_.low[3] = 0;
      action_.high[3] = 1;
    } else {
      action_.names = {"delta_pitch", "delta_roll", "delta_yaw", "delta_throttle"};
    }
  }
}

void DroneEnv::check_route() const {
  if ((world_.destination - world_.start).norm() <= reach_radius_) {
    throw vn::Error(name_ + ": the start lies within reach_radius (" + text(reach_radius_) +
                    " m) of the destination; move them apart or lower reach_radius");
  }
  if (!physics_.clear(world_.start, drone_radius_)) {
    throw vn::Error(name_ + ": the start " + metres(world_.start) +
                    " is inside or against a body of the world; move the start or the body");
  }
  if (-world_.start.z() > max_altitude_) {
    throw vn::Error(name_ + ": the start is " + text(-world_.start.z()) + " m high, above max_altitude (" +
                    text(max_altitude_) + " m); lower the start or raise max_altitude");
  }
}

bool DroneEnv::select_world(std::uint64_t world_seed) {
  if (!generate_) return false;
  if (world_seed == world_seed_) return true;  // a world is its seed's alone
  world_seed_.reset();  // until the new world is all in place
  try {
    world_ = generate_(world_seed, route_);
    physics_.load(world_);
    camera_.load(world_);
    check_route();
  } catch (const vn::Error& e) {
    throw vn::Error(std::string(e.what()) + " (in world_seed " + std::to_string(world_seed) +
                    ", an episode's world from run.train_worlds or run.eval_worlds: vnhost snapshot CONFIG "
                    "--world-seed " + std::to_string(world_seed) + " pictures it)");
  }
  world_seed_ = world_seed;
  return true;
}

bool DroneEnv::set_difficulty(double level) {
  if (!generate_) return false;
  if (easiest_route_ > route_length_) {
    throw vn::Error(name_ + ": easiest_route (" + metres(easiest_route_) + ") is longer than route_length (" +
                    metres(route_length_) + "), so a curriculum's easy routes would be the hard ones; set "
                    "easiest_route at most route_length");
  }
  const double route = easiest_route_ + level * (route_length_ - easiest_route_);
  if (route != route_) world_seed_.reset();  // the next select_world draws its world anew
  route_ = route;
  return true;
}

void DroneEnv::reset(std::uint64_t seed, vn::EnvStep& out) {
  physics_.restart(traffic_start(seed));  // the moving bodies out of the Bullet world until the first step
  start_ = start_jitter_ > 0 ? jittered_start(seed) : world_.start;
  drone_.place(start_, world_.start_yaw);
  command_ = {0, 0, 0, drone_.hover_throttle()};
  steps_ = 0;
  collided_ = out_of_bounds_ = reached_ = ended_ = false;
  acceleration_.setZero();
  remaining_ = prev_remaining_ = (world_.destination - start_).norm();
  observe(out);
}

// A start drawn uniformly over the disc of start_jitter round the world's start, among the
// points kRouteClearance clear of every static body, as the world's own start is: a point
// drawn inside a tree's crown or against a wall ends the episode in a collision at its first
// step, whatever the agent does (2-5 of every 100 of the vision benchmark's evaluation flights
// did, docs/results.md).
// Drawn again up to kTries times from the seed's stream, then the world's start.
Eigen::Vector3d DroneEnv::jittered_start(std::uint64_t seed) const {
  constexpr int kTries = 100;
  vn::Rng rng(seed);
  for (int attempt = 0; attempt < kTries; ++attempt) {
    const double r = start_jitter_ * std::sqrt(rng.uniform()), a = rng.uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector3d start = world_.start + Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0);
    // After restart() the Bullet world holds the static bodies alone (and the drone, which
    // clear() does not see); a car is the traffic's to avoid, once the episode runs.
    if (physics_.clear(start, kRouteClearance)) return start;
  }
  return world_.start;
}

void DroneEnv::step(const Eigen::VectorXf& action, vn::EnvStep& out) {
  if (ended_) {
    throw vn::Error(name_ +
                    ": step() after the episode ended (reached, collided or out of bounds); call reset() "
                    "to start the next one");
  }
  if (action.size() != action_.size()) {
    std::string names;
    for (const std::string& n : action_.names) names += (names.empty() ? "" : ", ") + n;
    throw vn::Error(name_ + ": an action has " + std::to_string(action_.size()) + " entries (" + names + "), not " +
                    std::to_string(action.size()));
  }
  const Eigen::VectorXd a = action.cwiseMax(action_.low).cwiseMin(action_.high).cast<double>();
  switch (actions_) {
    case Actions::delta: command_ = advance(command_, a.head<4>(), limits_); break;  // Eq. (7)
    case Actions::absolute: command_ = {a[0], a[1], a[2], a[3]}; break;
    case Actions::course: command_ = course_command(a.head<3>()); break;
  }
  prev_remaining_ = remaining_;
  for (int tick = 0; tick < ticks_per_step_; ++tick) {
    const Eigen::Vector3d velocity = drone_.velocity();
    const Wrench wrench = controller_(command_, world_.start_yaw, drone_.orientation(), drone_.body_rates());
    drone_.apply(wrench.thrust, wrench.torque);
    physics_.step(dt_);
    acceleration_ = (drone_.velocity() - velocity) / dt_;
    const Eigen::Vector3d position = drone_.position();
    remaining_ = (world_.destination - position).norm();
    collided_ = drone_.touching();
    out_of_bounds_ = -position.z() > max_altitude_ || !world_.contains(position);
    reached_ = remaining_ <= reach_radius_;
    if (collided_ || out_of_bounds_ || reached_) break;
  }
  ++steps_;
  ended_ = collided_ || out_of_bounds_ || reached_;
  observe(out);
}

// The command that flies (turn, altitude, speed) for this step, set once as the pilot sets
// its own, within the command's limits.
Command DroneEnv::course_command(const Eigen::Vector3d& course) const {
  const Eigen::Vector3d position = drone_.position();
  const Eigen::Vector3d nose = drone_.orientation() * Eigen::Vector3d::UnitX();
  const Eigen::Vector2d to_goal = (world_.destination - position).head<2>();
  const double bearing = std::atan2(to_goal.y(), to_goal.x()) + course[0];
  const vn::pilots::Flight flight{position, drone_.velocity(), std::atan2(nose.y(), nose.x()), command_.yaw};
  const Eigen::Vector4d c = vn::pilots::fly(
      law_, flight, {Eigen::Vector2d(std::cos(bearing), std::sin(bearing)), bearing, course[2], course[1]});
  return {std::clamp(c[0], -limits_.pitch, limits_.pitch), std::clamp(c[1], -limits_.roll, limits_.roll),
          std::clamp(c[2], -limits_.yaw, limits_.yaw), std::clamp(c[3], 0.0, 1.0)};
}

// Each pixel's surface point, from its range along its ray through the camera (at the drone,
// x forward, y right, z down, the image's columns spanning fov); the strips keep the nearest
// horizontal distance of the points more than 1 m above the ground.
void DroneEnv::obstacle_profile(std::span<const float> range, const Eigen::Vector3d& position,
                                const Eigen::Quaterniond& q, Eigen::Ref<Eigen::VectorXf> out) const {
  constexpr double kAboveGround = 1.0;  // m: lower points are the ground, the road, the grass
  const int w = image_width_, h = static_cast<int>(range.size()) / w;
  const double tan_x = std::tan(fov_ * std::numbers::pi / 360), tan_y = tan_x * h / w;
  const float far = observation_.depth_max;
  out.setConstant(far);
  const Eigen::Matrix3d to_world = q.toRotationMatrix();
  for (int row = 0; row < h; ++row) {
    const double y = (2 * (row + 0.5) / h - 1) * tan_y;
    for (int col = 0; col < w; ++col) {
      const float r = range[static_cast<std::size_t>(row) * w + col];
      if (r >= far) continue;  // sky, or beyond the range
      const Eigen::Vector3d ray = Eigen::Vector3d(1, (2 * (col + 0.5) / w - 1) * tan_x, y).normalized();
      const Eigen::Vector3d point = position + to_world * (ray * r);
      if (-point.z() <= kAboveGround) continue;
      const float horizontal = static_cast<float>((point - position).head<2>().norm());
      float& strip = out[col * obstacle_profile_ / w];
      strip = std::min(strip, horizontal);
    }
  }
}

bool DroneEnv::top_down_map(int width, int height, vn::TopDownMap& out) const {
  draw_top_down_map(world_, physics_.time(), {start_, world_.start_yaw, world_.destination, reach_radius_}, width,
                    height, out);
  return true;
}

void DroneEnv::observe(vn::EnvStep& out) {
  const Eigen::Vector3d position = drone_.position();
  Eigen::Quaterniond q = drone_.orientation();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // q and −q are one attitude: keep the features continuous
  std::span<float> range = observe_depth_ ? std::span<float>(out.obs.depth.data) : std::span<float>(range_);
  std::span<std::uint8_t> rgb = observe_rgb_ ? std::span<std::uint8_t>(out.obs.rgb.data) : std::span<std::uint8_t>(rgb_);
  camera_.render(physics_.time(), position, q, rgb, range);
  const double min_depth = *std::min_element(range.begin(), range.end());
  const double angle = angle_to_destination(position, q, world_.destination);

  // Eq. (5)
  const Eigen::Vector3d w = drone_.angular_velocity();
  const Eigen::Vector3d& d = world_.destination;
  out.obs.features.head<kPaperFeatures>() << w.cast<float>(), acceleration_.cast<float>(), static_cast<float>(q.w()),
      static_cast<float>(q.x()), static_cast<float>(q.y()), static_cast<float>(q.z()), position.cast<float>(),
      d.cast<float>(), static_cast<float>(remaining_), static_cast<float>(angle);
  Eigen::Index f = kPaperFeatures;
  if (observe_velocity_) {
    out.obs.features.segment<3>(f) = drone_.velocity().cast<float>();
    f += 3;
  }
  if (observe_command_) {
    out.obs.features.segment<4>(f) << static_cast<float>(command_.pitch), static_cast<float>(command_.roll),
        static_cast<float>(command_.yaw), static_cast<float>(command_.throttle);
    f += 4;
  }
  if (observe_step_) out.obs.features[f++] = static_cast<float>(steps_);
  if (obstacle_profile_ > 0) obstacle_profile(range, position, q, out.obs.features.segment(f, obstacle_profile_));

  auto put = [&](Signal k, double value) { out.signals[static_cast<std::size_t>(k)] = value; };
  put(Signal::collided, collided_);
  put(Signal::min_depth, min_depth);
  put(Signal::remaining_distance, remaining_);
  put(Signal::prev_remaining_distance, prev_remaining_);
  put(Signal::angle_to_goal, angle);
  put(Signal::step, static_cast<double>(steps_));
  put(Signal::reached, reached_);
  put(Signal::out_of_bounds, out_of_bounds_);
  put(Signal::altitude, -position.z());
  out.terminated = ended_;
}

}  // namespace vn::uav
