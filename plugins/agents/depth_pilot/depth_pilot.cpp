// depth_pilot: a scripted flight controller that sees — the baseline a vision learner must
// beat. Where pilot flies blind along a line (or given waypoints), depth_pilot steers round
// what the camera's depth map (the paper's DMI) shows. It learns nothing.
//
// What it reads: the observation alone — the depth image (metres per pixel) and the Eq. (5)
// features, with the velocity and the command held that env params observe_velocity: true
// and observe_command: true append (and images: true, depth: true) — and its own params, of
// which fov, reach_radius, max_altitude, world_size and the drone's (thrust_to_weight,
// linear_drag, the attitude loop's, physics_hz, step_seconds) must equal the env's. No
// world file, no map it is handed, no physics engine: what it knows of the world it saw.
//
// Each call, one agent step:
//
//   see   each depth pixel nearer than depth_max is a point on a surface: the pinhole
//         camera (horizontal fov, square pixels, looking along the body's x with y right and
//         z down, range the Euclidean distance) and the drone's pose put it in NED. Points
//         above ground_height go into a top-down map of map_cell cells, which keeps per cell
//         the box round its points, its highest point whose top is known and its highest
//         whose top is not, its lowest point with open space under it and its lowest other.
//         A point's top is known when a walk up the image (the world's up, turned with the
//         roll) along its surface ends at a silhouette (sky, or a surface much farther, just
//         above) or at a surface that faces up (a roof): the top is where the walk ended. A
//         walk that leaves the image or passes behind a nearer surface leaves it unknown (a
//         wall rising out of the view). A cell's top is its highest point — infinite where a
//         point of unknown top is higher than every known top round it (3×3) — and it rises
//         from the ground unless its lowest point faces down or has sky or far surfaces just
//         under it (a tree's crown). Cells a ray crossed within view_below under to
//         view_above over the drone's height before it hit, and where the drone has been,
//         count as seen.
//   plan  cells that meet cruise_altitude within vertical_margin block the route. A
//         Dijkstra from the reach circle (reach_radius, at cruise_altitude over the
//         destination), 16-connected, makes a metre cost 1 + clearance_cost·x², x falling
//         from 1 at near_radius to 0 at `clearance` from a blocking cell, and forbids cells
//         nearer than near_radius or outside world_size: the distance to go from each cell
//         and the way on from it. Cells not seen are free.
//   fly   model-predictive, one step ahead: over a grid of commands — tilt_steps pitches ×
//         tilt_steps rolls within one delta's reach (Eq. 7), × climb_accelerations a_up,
//         each made a throttle by the pilot's law hover·(1 + a_up/g) / (cos pitch · cos roll)
//         — with the yaw that faces the route `lookahead` metres on, it simulates the step
//         each command is held: the env's attitude loop (PD on the quaternion error, its
//         natural frequencies and damping) and thrust = throttle · thrust_to_weight · g along
//         the body's −z with linear drag, at physics_hz, Bullet's semi-implicit Euler order.
//         A step that comes within body_radius of a cell it does not clear by overfly_margin
//         over or underfly_margin under, or leaves floor … max_altitude − ceiling_margin,
//         fails (the later the better; through the ceiling or out of the world is worst); one
//         that enters the reach circle wins. The rest score the time left: the step, plus
//         near_cost for passing within near_radius, plus the time to go the field's distance
//         from where it ends at `acceleration` up to cruise_speed from its speed along the
//         way there, plus lateral_weight times the time to cancel its speed across it, plus
//         altitude_weight per metre off cruise_altitude half a second on; a step after which
//         braking (the pilot's tilt from a wanted acceleration −brake_gain·v, throttle for
//         climb toward cruise_altitude, for two steps) would hit the map or fly where it has
//         not seen at its height scores as failing later. The best command, refined once on
//         a finer grid round it, is the action: its change from the held command (Eq. 7), or
//         with action_mode absolute the command itself.
//   A drone already within the margins (a start beside a wall or under a roof's edge,
//   which start_jitter allows) shrinks them for that step, to its own size at least, until
//   where it is passes; past the floor's or the ceiling's margin likewise.
//
// State: the map, kept over the episode (what the camera no longer sees, e.g. beside the
// drone). It is cleared when an observation starts an episode: velocity, linear
// acceleration and angular velocity exactly 0 and the held pitch, roll and yaw 0 (what a
// drone reset gives and no flight does), or the destination moved, or the remaining
// distance grew by more than 20 m since the last call (an episode whose start the agent
// did not see, as an exploration guide's). Same observations, same actions: the map is a
// max and min over the frames seen, and the choice scans a fixed grid in a fixed order.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <queue>
#include <string>
#include <vector>
#include <vn/pilots/drone_readings.hpp>
#include <vn/plugin.hpp>

namespace {

using vn::pilots::kGravity;
using vn::pilots::wrap;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kRestart = 20;    // m the remaining distance may grow between calls within one episode
constexpr double kThin = 0.15;     // m: its half height (0.055 m), tilted
constexpr double kBody = 0.35;     // m: the drone's half diagonal (0.33 m) and Bullet's margin: nearer, it touches
constexpr int kMaxMapSide = 4096;  // cells a side of its map: 16M cells, about 600 MB

// The env's commanded attitude (vn::uav::commanded_attitude): yaw about the start heading,
// then pitch (positive: nose down, thrust forward), then roll (positive: thrust right).
Eigen::Quaterniond commanded(double heading, double pitch, double roll) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

// Time to go `distance` from speed `u` along the way, accelerating at `a` up to `top`;
// faster than `top` costs as much time as braking down to it.
double travel_time(double distance, double u, double a, double top) {
  double t = 0;
  if (u < 0) {  // stop first, and come back
    t += -u / a;
    distance += u * u / (2 * a);
    u = 0;
  }
  if (u >= top) return t + distance / top + (u - top) / a;
  const double ramp = (top * top - u * u) / (2 * a);
  if (distance <= ramp) return t + (std::sqrt(u * u + 2 * a * distance) - u) / a;
  return t + (top - u) / a + (distance - ramp) / top;
}

// The top-down map of one episode: per cell the highest point seen whose top is known
// (capped) and the highest whose top is not, in metres above the ground; -inf: none.
struct Map {
  double n0 = 0, e0 = 0, cell = 1;  // south-west corner (m, NED) and side of a cell
  int rows = 0, cols = 0;           // rows along north, columns along east
  std::vector<float> capped, uncapped;
  // The lowest point seen whose underside is open (the pixel below it sees past it, as
  // under a tree's crown), and the lowest of the others; +inf: none.
  std::vector<float> floored, grounded;
  // Whether a ray crossed the cell near the drone's height before it hit anything, or the
  // drone has been there: seen, at the height it flies.
  std::vector<std::uint8_t> viewed;
  // The box round the cell's points (north and east extents, m): where in the cell they are.
  std::vector<Eigen::Vector4f> extent;

  void reset(double n_min, double e_min, double side, double cell_size) {
    n0 = n_min;
    e0 = e_min;
    cell = cell_size;
    rows = cols = static_cast<int>(std::ceil(side / cell));
    capped.assign(static_cast<std::size_t>(rows) * cols, -kInf);
    uncapped.assign(capped.size(), -kInf);
    floored.assign(capped.size(), kInf);
    grounded.assign(capped.size(), kInf);
    viewed.assign(capped.size(), 0);
    extent.assign(capped.size(), Eigen::Vector4f(kInf, -kInf, kInf, -kInf));
  }
  int size() const { return rows * cols; }
  // -1 outside the map.
  int at(double n, double e) const {
    const int i = static_cast<int>(std::floor((n - n0) / cell)), j = static_cast<int>(std::floor((e - e0) / cell));
    return i < 0 || j < 0 || i >= rows || j >= cols ? -1 : i * cols + j;
  }
  Eigen::Vector2d centre(int index) const {
    return {n0 + (index / cols + 0.5) * cell, e0 + (index % cols + 0.5) * cell};
  }
};

struct Candidate {
  double pitch = 0, roll = 0, throttle = 0;
  double cost = std::numeric_limits<double>::infinity();
};

class DepthPilot final : public vn::Agent {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("cruise_altitude", 9.0,
                "altitude to fly at (m): over the roofs lower than it by vertical_margin, under the ceiling",
                {.min = 0})
        .number("cruise_speed", 18, "top horizontal speed it plans for (m/s)", {.min = 0.1})
        .number("acceleration", 8, "horizontal acceleration it expects to reach cruise_speed with (m/s²)", {.min = 0.1})
        .number("clearance", 3, "horizontal distance (m) from blocking cells within which the route costs more",
                {.min = 0})
        .number("clearance_cost", 2, "extra cost per metre of route right at body_radius from a blocking cell",
                {.min = 0})
        .number("body_radius", 0.5,
                "horizontal distance (m) from what it has seen that the drone's centre must keep, where it is not "
                "overfly_margin above it (its half diagonal is 0.33 m)",
                {.min = 0})
        .number("near_radius", 1.2, "a simulated step nearer than this (m) to what it has seen pays up to near_cost",
                {.min = 0})
        .number("near_cost", 2, "seconds a simulated step pays for passing at body_radius", {.min = 0})
        .number("vertical_margin", 1.0, "cells whose top is higher than cruise_altitude less this (m) block the route",
                {.min = 0})
        .number("overfly_margin", 0.6, "height (m) a simulated step must keep over a mapped top", {.min = 0})
        .number("underfly_margin", 0.5,
                "height (m) a simulated step must keep under the open underside of what it has seen, as a "
                "tree's crown",
                {.min = 0})
        .number("max_altitude", 10,
                "the env's ceiling (m): its max_altitude; a simulated step keeps ceiling_margin under it", {.min = 0})
        .number("world_size", 200,
                "the env's size (m): the side of its square world, centred on the origin, which the drone must not "
                "leave; 0: unbounded",
                {.min = 0})
        .number("ceiling_margin", 0.4, "distance (m) a simulated step keeps under max_altitude", {.min = 0})
        .number("floor", 1.0, "lowest altitude (m) a simulated step may reach", {.min = 0})
        .number("ground_height", 0.5, "points lower than this (m) are the ground and roads, not obstacles", {.min = 0})
        .number("reach_radius", 15, "the env's reach_radius (m): the destination counts within it", {.min = 0})
        .number("fov", 90, "camera's horizontal field of view (degrees): the env's fov", {.min = 1, .max = 170})
        .number("map_cell", 1.0, "side of a top-down map cell (m)", {.min = 0.1, .max = 10})
        .number("map_margin", 40, "how far (m) beyond the start and the destination the map reaches",
                {.min = 1, .max = 1000})
        .number("view_range", 60, "how far (m) along a ray its cells count as seen", {.min = 0})
        .number("view_below", 2.5, "a ray's cells count as seen where it is at most this far (m) under the drone",
                {.min = 0})
        .number("view_above", 1.5, "a ray's cells count as seen where it is at most this far (m) over the drone",
                {.min = 0})
        .number("lookahead", 15, "the yaw faces the route this far (m) ahead", {.min = 0})
        .number("lateral_weight", 0.5,
                "weight of the time it would take to cancel the speed across the route at `acceleration`", {.min = 0})
        .number("altitude_weight", 0.3, "seconds it counts per m off cruise_altitude, half a second ahead", {.min = 0})
        .number("brake_gain", 1.0, "braking asks for a = −brake_gain·v (1/s), the pilot's velocity gain", {.min = 0})
        .number("altitude_gain", 1.0, "braking climbs at altitude_gain per m below cruise_altitude (1/s)", {.min = 0})
        .number("max_climb", 4, "fastest climb or descent braking asks for (m/s)", {.min = 0})
        .number("climb_gain", 1.5, "vertical acceleration braking asks per m/s of climb-rate error (1/s)", {.min = 0})
        .integer("tilt_steps", 11, "pitch and roll values tried each step, each", {.min = 2, .max = 41})
        .number_list("climb_accelerations", {-6, -4, -2, -1, 0, 1, 2, 4, 6, 9},
                     "vertical accelerations (m/s²) tried each step, turned into throttle", {})
        // The drone and its attitude loop: the env's params of the same names.
        .number("thrust_to_weight", 1.7, "the env's thrust_to_weight", {.min = 1.01})
        .number("linear_drag", 0.3, "the env's linear_drag over its mass (1/s)", {.min = 0})
        .number("attitude_frequency", 15, "the env's attitude_frequency (rad/s)", {.min = 0.1})
        .number("attitude_damping", 0.9, "the env's attitude_damping", {.min = 0})
        .number("yaw_frequency", 6, "the env's yaw_frequency (rad/s)", {.min = 0.1})
        .number("yaw_damping", 1.0, "the env's yaw_damping", {.min = 0})
        .number("physics_hz", 240, "the env's physics_hz: the rate it simulates a step at", {.min = 10, .max = 10000})
        .number("step_seconds", 1.0, "the env's step_seconds: how long a command is held", {.min = 0.001, .max = 60});
  }

  DepthPilot(const vn::Params& p, const vn::Context& context)
      : cruise_altitude_(p.number("cruise_altitude")),
        cruise_speed_(p.number("cruise_speed")),
        acceleration_(p.number("acceleration")),
        clearance_(p.number("clearance")),
        clearance_cost_(p.number("clearance_cost")),
        body_radius_(p.number("body_radius")),
        near_radius_(std::max(p.number("near_radius"), p.number("body_radius") + 0.01)),
        near_cost_(p.number("near_cost")),
        vertical_margin_(p.number("vertical_margin")),
        overfly_margin_(p.number("overfly_margin")),
        underfly_margin_(p.number("underfly_margin")),
        max_altitude_(p.number("max_altitude")),
        ceiling_(p.number("max_altitude") - p.number("ceiling_margin")),
        half_world_(p.number("world_size") > 0 ? p.number("world_size") / 2 : kInf),
        floor_(p.number("floor")),
        ground_height_(p.number("ground_height")),
        reach_radius_(p.number("reach_radius")),
        tan_half_fov_(std::tan(p.number("fov") * std::numbers::pi / 360)),
        cell_(p.number("map_cell")),
        map_margin_(p.number("map_margin")),
        view_range_(p.number("view_range")),
        view_below_(p.number("view_below")),
        view_above_(p.number("view_above")),
        lookahead_(p.number("lookahead")),
        lateral_weight_(p.number("lateral_weight")),
        altitude_weight_(p.number("altitude_weight")),
        brake_gain_(p.number("brake_gain")),
        altitude_gain_(p.number("altitude_gain")),
        max_climb_(p.number("max_climb")),
        climb_gain_(p.number("climb_gain")),
        tilt_steps_(static_cast<int>(p.integer("tilt_steps"))),
        climbs_(p.number_list("climb_accelerations")),
        thrust_(p.number("thrust_to_weight") * kGravity),
        drag_(p.number("linear_drag")),
        hover_(1 / p.number("thrust_to_weight")),
        step_(p.number("step_seconds")),
        ticks_(std::max(1, static_cast<int>(std::lround(p.number("step_seconds") * p.number("physics_hz"))))),
        depth_max_(context.observation.depth_max),
        low_(context.action.low),
        high_(context.action.high) {
    const Eigen::Vector3d frequency(p.number("attitude_frequency"), p.number("attitude_frequency"),
                                    p.number("yaw_frequency"));
    const Eigen::Vector3d damping(p.number("attitude_damping"), p.number("attitude_damping"), p.number("yaw_damping"));
    kp_ = frequency.cwiseAbs2();
    kd_ = 2 * damping.cwiseProduct(frequency);
    dt_ = step_ / ticks_;
    if (climbs_.empty()) throw vn::Error("depth_pilot: climb_accelerations is empty; give at least one, e.g. [0]");
    const vn::ObservationSpec& obs = context.observation;
    if (!obs.depth.present()) {
      throw vn::Error(
          "depth_pilot: the env observes no depth map; it steers by it (env params images: true, "
          "depth: true)");
    }
    if (obs.depth.channels != 1) {
      throw vn::Error("depth_pilot: the depth map it is given has " + std::to_string(obs.depth.channels) +
                      " channels, and it reads one frame: leave run.frame_stack at 1 for it");
    }
    const auto at = [&](const std::string& name) { return vn::pilots::feature(context, "depth_pilot", name); };
    angular_ = at("angular_velocity_n");
    linear_acceleration_ = at("linear_acceleration_n");
    orientation_ = at("orientation_w");
    position_ = at("position_n");
    destination_ = at("destination_n");
    remaining_ = at("remaining_distance");
    velocity_ = at("velocity_n");
    command_ = at("command_pitch");
    absolute_ = vn::pilots::absolute_actions(context, "depth_pilot");
    // The command limits: an absolute action's bounds, or a delta's (Eq. 7: half the range).
    limit_ = Eigen::Vector3d(high_[0], high_[1], high_[2]);
  }

  void policy(const vn::Observation& obs, Eigen::VectorXf& action) override {
    const Eigen::VectorXd f = obs.features.cast<double>();
    const Eigen::Vector3d position = f.segment<3>(position_), velocity = f.segment<3>(velocity_);
    const Eigen::Vector3d destination = f.segment<3>(destination_);
    Eigen::Quaterniond q(f[orientation_], f[orientation_ + 1], f[orientation_ + 2], f[orientation_ + 3]);
    q.normalize();
    const Eigen::Vector4d held = f.segment<4>(command_);
    if (starts_episode(f)) start_episode(f, q);
    last_remaining_ = f[remaining_];

    see(obs.depth, position, q);
    plan();

    // Yaw: face the route lookahead metres on, as the pilot faces the destination; the
    // command is relative to the start heading and within its limit and one step's change.
    const Eigen::Vector2d ahead = along_route(position.head<2>(), lookahead_, destination.head<2>());
    const Eigen::Vector2d to_ahead = ahead - position.head<2>();
    const Eigen::Vector3d nose = q * Eigen::Vector3d::UnitX();
    const double bearing =
        to_ahead.norm() > 0.1 ? std::atan2(to_ahead.y(), to_ahead.x()) : std::atan2(nose.y(), nose.x());
    const double yaw = reachable(2, held[2], wrap(bearing - start_heading_));

    const Candidate best = choose(position, velocity, q, f.segment<3>(angular_), held, yaw, destination);
    Eigen::Vector4d command(best.pitch, best.roll, yaw, best.throttle);
    if (!absolute_) command -= held;  // Eq. (7): the change that makes the held command this one
    action = command.cast<float>().cwiseMax(low_).cwiseMin(high_);
  }

  void learn(vn::ReplayBuffer&, vn::Rng&, std::span<double>) override {}
  void save(std::ostream&) const override {}
  void load(std::istream&) override {}

 private:
  // The rule of the header comment: a reset's observation, another destination, or a jump
  // away from it.
  bool starts_episode(const Eigen::VectorXd& f) const {
    if (!started_) return true;
    const bool still = f.segment<3>(velocity_).isZero(0) && f.segment<3>(linear_acceleration_).isZero(0) &&
                       f.segment<3>(angular_).isZero(0) && f.segment<3>(command_).isZero(0);
    return still || (f.segment<3>(destination_) - destination_seen_).norm() > 1e-3 ||
           f[remaining_] > last_remaining_ + kRestart;
  }

  // A map round the start and the destination; the start heading the yaw command is relative to.
  void start_episode(const Eigen::VectorXd& f, const Eigen::Quaterniond& q) {
    started_ = true;
    destination_seen_ = f.segment<3>(destination_);
    const Eigen::Vector2d start = f.segment<2>(position_), goal = destination_seen_.head<2>();
    const Eigen::Vector2d middle = (start + goal) / 2;
    const double half = (goal - start).norm() / 2 + map_margin_;
    // A map of a route too long for its cells (an unbounded world, a far destination) would
    // take gigabytes: refused with the figures instead.
    if (const double side = std::ceil(2 * half / cell_); side > kMaxMapSide) {
      throw vn::Error("depth_pilot: the map of this route would be " + vn::to_string(vn::ParamValue(side)) +
                      " cells of " + vn::to_string(vn::ParamValue(cell_)) + " m a side, more than " +
                      std::to_string(kMaxMapSide) + ": raise map_cell or lower map_margin");
    }
    map_.reset(middle.x() - half, middle.y() - half, 2 * half, cell_);
    // The held yaw command is 0 at a reset, so the heading is the start heading; an episode
    // seen late takes the heading less the held yaw.
    const Eigen::Vector3d nose = q * Eigen::Vector3d::UnitX();
    start_heading_ = wrap(std::atan2(nose.y(), nose.x()) - f[command_ + 2]);
  }

  // One depth image and where it was taken from, as see()'s stages read it.
  struct View {
    const vn::DepthImage& depth;
    const Eigen::Vector3d& position;
    Eigen::Matrix3d rotation;
    float far;           // ranges from here on are sky
    int up_row, up_col;  // the neighbouring pixel that looks most nearly straight up in the world
    int w() const { return depth.width; }
    int h() const { return depth.height; }
    float range(int row, int col) const { return depth.data[static_cast<std::size_t>(row) * depth.width + col]; }
  };

  // The pixel's ray in the body frame: pinhole with square pixels, centres at half pixels.
  Eigen::Vector3d ray(const View& v, int row, int col) const {
    const double right = (2 * (col + 0.5) / v.w() - 1) * tan_half_fov_;
    const double down = (2 * (row + 0.5) / v.h() - 1) * tan_half_fov_ * v.h() / v.w();
    return Eigen::Vector3d(1, right, down).normalized();
  }
  const Eigen::Vector3d& point(const View& v, int row, int col) const {
    return points_[static_cast<std::size_t>(row) * v.w() + col];
  }

  // The depth map into the top-down map (the header's "see").
  void see(const vn::DepthImage& depth, const Eigen::Vector3d& position, const Eigen::Quaterniond& q) {
    // The neighbouring pixel that looks most nearly straight up in the world: up is (row −1,
    // col 0) level, and turns with the roll.
    const Eigen::Vector3d up = q.conjugate() * Eigen::Vector3d(0, 0, -1);
    const double up_angle = std::atan2(up.y(), -up.z());  // 0: up the image; positive: toward its right
    const View v{depth,
                 position,
                 q.toRotationMatrix(),
                 depth_max_ * 0.999f,
                 -static_cast<int>(std::lround(std::cos(up_angle) * 1.4)),
                 static_cast<int>(std::lround(std::sin(up_angle) * 1.4))};
    points_.resize(static_cast<std::size_t>(v.w()) * v.h());
    for (int row = 0; row < v.h(); ++row)
      for (int col = 0; col < v.w(); ++col) {
        const float range = v.range(row, col);
        points_[static_cast<std::size_t>(row) * v.w() + col] =
            range < v.far ? Eigen::Vector3d(position + v.rotation * (range * ray(v, row, col)))
                          : Eigen::Vector3d::Constant(kInf);
      }
    mark_viewed(v);
    find_facing(v);
    find_tops(v);
    record_surfaces(v);
  }

  // The cells the drone can see are open near its height.
  void mark_viewed(const View& v) {
    // Where the drone is, it can be.
    if (const int c = map_.at(v.position.x(), v.position.y()); c >= 0) {
      const int i = c / map_.cols, j = c % map_.cols;
      for (int a = std::max(0, i - 1); a <= std::min(map_.rows - 1, i + 1); ++a)
        for (int b = std::max(0, j - 1); b <= std::min(map_.cols - 1, j + 1); ++b) map_.viewed[a * map_.cols + b] = 1;
    }
    // The cells each ray crosses near the drone's height (view_below under it to
    // view_above over it) before it hits: every other pixel, as neighbouring rays cross the
    // same cells, up to view_range.
    const double altitude = -v.position.z(), lowest = std::max(ground_height_, altitude - view_below_),
                 highest = altitude + view_above_;
    for (int row = 0; row < v.h(); row += 2)
      for (int col = 0; col < v.w(); col += 2) {
        const Eigen::Vector3d d = v.rotation * ray(v, row, col);
        const double end = std::min<double>(v.range(row, col), view_range_);
        for (double t = 0; t < end - map_.cell; t += 0.5 * map_.cell) {
          const Eigen::Vector3d p = v.position + t * d;
          const double height = -p.z();
          if ((height < lowest && d.z() > 0) || (height > highest && d.z() < 0)) break;
          if (height < lowest || height > highest) continue;
          const int c = map_.at(p.x(), p.y());
          if (c < 0) break;
          map_.viewed[c] = 1;
        }
      }
  }

  // Per pixel: how much the surface faces up (-1) or down (+1), from its normal toward the
  // camera where the four neighbours lie on it.
  void find_facing(const View& v) {
    facing_.assign(static_cast<std::size_t>(v.w()) * v.h(), 0);
    for (int row = 1; row + 1 < v.h(); ++row)
      for (int col = 1; col + 1 < v.w(); ++col) {
        const float range = v.range(row, col);
        if (!(range < v.far)) continue;
        const float jump = 0.5f + 0.1f * range;
        if (std::abs(v.range(row - 1, col) - range) < jump && std::abs(v.range(row + 1, col) - range) < jump &&
            std::abs(v.range(row, col - 1) - range) < jump && std::abs(v.range(row, col + 1) - range) < jump) {
          const Eigen::Vector3d& p = point(v, row, col);
          Eigen::Vector3d normal = (point(v, row, col + 1) - point(v, row, col - 1))
                                       .cross(point(v, row + 1, col) - point(v, row - 1, col));
          if (normal.dot(v.position - p) < 0) normal = -normal;
          if (normal.norm() > 0)
            facing_[static_cast<std::size_t>(row) * v.w() + col] = static_cast<float>(normal.z() / normal.norm());
        }
      }
  }

  // Per pixel: the top of the surface it is on, found by walking up the image (the world's
  // up) while the surface goes on: a silhouette (sky or a surface much farther just above)
  // or a surface facing up ends it there, the image's edge or a nearer surface leaves it
  // unknown (NaN).
  void find_tops(const View& v) {
    const int w = v.w(), h = v.h();
    const float unknown = std::numeric_limits<float>::quiet_NaN(), pending = -kInf;
    chain_top_.assign(static_cast<std::size_t>(w) * h, pending);
    std::vector<std::size_t>& walk = walk_;
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < w; ++col) {
        int r0 = row, c0 = col;
        walk.clear();
        float top = unknown;
        while (true) {
          const std::size_t at = static_cast<std::size_t>(r0) * w + c0;
          if (chain_top_[at] != pending) {
            top = chain_top_[at];
            break;
          }
          const float range = v.range(r0, c0);
          if (!(range < v.far)) break;  // sky: no surface
          walk.push_back(at);
          const float height = static_cast<float>(-point(v, r0, c0).z());
          if (facing_[at] < -0.9f) {
            top = height;
            break;
          }
          const int r1 = r0 + v.up_row, c1 = c0 + v.up_col;
          if (r1 < 0 || r1 >= h || c1 < 0 || c1 >= w) break;  // the image's edge
          const float above = v.range(r1, c1);
          if (above > range + 1 + 0.1f * range) {  // a silhouette
            top = height;
            break;
          }
          if (above < range - 1 - 0.1f * range) break;  // behind a nearer surface
          r0 = r1;
          c0 = c1;
        }
        for (std::size_t at : walk) chain_top_[at] = top;
        if (walk.empty() && chain_top_[static_cast<std::size_t>(row) * w + col] == pending)
          chain_top_[static_cast<std::size_t>(row) * w + col] = unknown;
      }
  }

  // Each surface pixel into its cell: its tops (capped where its surface's top is known)
  // and bottoms (floored where open space is under it), and the cell's extent.
  void record_surfaces(const View& v) {
    const int w = v.w(), h = v.h();
    for (int row = 0; row < h; ++row)
      for (int col = 0; col < w; ++col) {
        const float range = v.range(row, col);
        if (!(range < v.far)) continue;
        const Eigen::Vector3d& p = point(v, row, col);
        const double height = -p.z();
        if (height < ground_height_) continue;
        const int c = map_.at(p.x(), p.y());
        if (c < 0) continue;
        const std::size_t at = static_cast<std::size_t>(row) * w + col;
        const double facing = facing_[at];
        const float chain = chain_top_[at];
        const bool capped = !std::isnan(chain);
        float& top = capped ? map_.capped[c] : map_.uncapped[c];
        top = std::max({top, static_cast<float>(height), capped ? chain : -kInf});
        // Floored: the pixel below sees sky or a surface much farther, or the surface faces
        // down (a crown's underside).
        const int below_row = row - v.up_row, below_col = col - v.up_col;
        const bool floored = facing > 0.5 || (below_row >= 0 && below_row < h && below_col >= 0 && below_col < w &&
                                              v.range(below_row, below_col) > range + 1 + 0.1 * range);
        float& bottom = floored ? map_.floored[c] : map_.grounded[c];
        bottom = std::min(bottom, static_cast<float>(height));
        Eigen::Vector4f& box = map_.extent[c];
        box = Eigen::Vector4f(std::min(box[0], static_cast<float>(p.x())), std::max(box[1], static_cast<float>(p.x())),
                              std::min(box[2], static_cast<float>(p.y())), std::max(box[3], static_cast<float>(p.y())));
      }
  }

  // Cells' tops, the map the simulated steps keep clear of, and the field (the header's "plan").
  void plan() {
    find_heights();
    find_clearances();
    find_field();
  }

  // Each cell's top (inf where a surface rises above what is known of it) and bottom.
  void find_heights() {
    const int rows = map_.rows, cols = map_.cols, n = map_.size();
    top_.assign(n, -kInf);
    bottom_.assign(n, 0.0f);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        const int c = i * cols + j;
        float uncapped = map_.uncapped[c];
        float top = map_.capped[c];
        if (uncapped > -kInf) {
          float known = -kInf;
          for (int di = -1; di <= 1; ++di)
            for (int dj = -1; dj <= 1; ++dj) {
              const int a = i + di, b = j + dj;
              if (a >= 0 && b >= 0 && a < rows && b < cols) known = std::max(known, map_.capped[a * cols + b]);
            }
          top = uncapped > known + 0.3f ? kInf : std::max(top, uncapped);
        }
        top_[c] = top;
        // A cell rises from the ground unless its lowest point has open space under it.
        bottom_[c] = map_.floored[c] < map_.grounded[c] - 0.3f ? map_.floored[c] : 0.0f;
      }
  }

  // Distance from each cell's centre to the nearest blocking cell's square, within clearance.
  void find_clearances() {
    const int rows = map_.rows, cols = map_.cols, n = map_.size();
    const float block = static_cast<float>(cruise_altitude_ - vertical_margin_),
                under = static_cast<float>(cruise_altitude_ + vertical_margin_);
    const double horizon = std::max(clearance_, near_radius_);
    const int wide = static_cast<int>(std::ceil(horizon / map_.cell)) + 1;
    clear_.assign(n, static_cast<float>(horizon));
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        if (!(top_[i * cols + j] > block) || !(bottom_[i * cols + j] < under)) continue;
        for (int di = -wide; di <= wide; ++di)
          for (int dj = -wide; dj <= wide; ++dj) {
            const int a = i + di, b = j + dj;
            if (a < 0 || b < 0 || a >= rows || b >= cols) continue;
            const double x = std::max(0.0, std::abs(di) - 0.5) * map_.cell,
                         y = std::max(0.0, std::abs(dj) - 0.5) * map_.cell;
            float& d = clear_[a * cols + b];
            d = std::min(d, static_cast<float>(std::sqrt(x * x + y * y)));
          }
      }
  }

  // Dijkstra from the reach circle at cruise altitude: each cell's cost of the way to the
  // destination, and the cell it goes on to.
  void find_field() {
    const int rows = map_.rows, cols = map_.cols, n = map_.size();
    field_.assign(n, kInf);
    parent_.assign(n, -1);
    const double dz = cruise_altitude_ + destination_seen_.z();
    const double circle = std::sqrt(std::max(0.0, reach_radius_ * reach_radius_ - dz * dz)) - 0.5;
    using Entry = std::pair<float, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    auto cost = [&](int c) {
      const double d = clear_[c];
      if (d < near_radius_) return kInf;
      if (clearance_ <= near_radius_ || d >= clearance_) return 1.0f;
      const double x = (clearance_ - d) / (clearance_ - near_radius_);
      return static_cast<float>(1 + clearance_cost_ * x * x);
    };
    cell_cost_.resize(n);
    for (int c = 0; c < n; ++c) {
      const Eigen::Vector2d at = map_.centre(c);
      const bool inside = std::abs(at.x()) < half_world_ - 1.5 && std::abs(at.y()) < half_world_ - 1.5;
      cell_cost_[c] = inside ? cost(c) : kInf;
    }
    for (int c = 0; c < n; ++c) {
      if (cell_cost_[c] == kInf) continue;
      const double d = (map_.centre(c) - destination_seen_.head<2>()).norm() - circle;
      if (d <= map_.cell) {
        field_[c] = static_cast<float>(std::max(0.0, d));
        open.emplace(field_[c], c);
      }
    }
    static constexpr std::array<std::array<int, 2>, 16> kMoves{{{1, 0},
                                                                {-1, 0},
                                                                {0, 1},
                                                                {0, -1},
                                                                {1, 1},
                                                                {1, -1},
                                                                {-1, 1},
                                                                {-1, -1},
                                                                {1, 2},
                                                                {2, 1},
                                                                {-1, 2},
                                                                {-2, 1},
                                                                {1, -2},
                                                                {2, -1},
                                                                {-1, -2},
                                                                {-2, -1}}};
    while (!open.empty()) {
      const auto [d, c] = open.top();
      open.pop();
      if (d > field_[c]) continue;
      const int i = c / cols, j = c % cols;
      for (const auto& [di, dj] : kMoves) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= rows || b >= cols) continue;
        const int next = a * cols + b;
        if (cell_cost_[next] == kInf) continue;
        float step_cost = 0.5f * (cell_cost_[c] + cell_cost_[next]);
        if (std::abs(di) + std::abs(dj) == 3) {  // a knight's move passes two cells beside it
          const int side1 = (i + (std::abs(di) == 2 ? di / 2 : 0)) * cols + j + (std::abs(dj) == 2 ? dj / 2 : 0);
          const int side2 = (i + (std::abs(di) == 2 ? di / 2 : di)) * cols + j + (std::abs(dj) == 2 ? dj / 2 : dj);
          if (cell_cost_[side1] == kInf || cell_cost_[side2] == kInf) continue;
          step_cost = std::max({step_cost, cell_cost_[side1], cell_cost_[side2]});
        }
        const float candidate = d + step_cost * static_cast<float>(map_.cell * std::hypot(di, dj));
        if (candidate < field_[next]) {
          field_[next] = candidate;
          parent_[next] = c;
          open.emplace(candidate, next);
        }
      }
    }
  }

  // The field's distance at a point: from its cell, or the best of the cells round it plus
  // the way there; inf where none of them leads to the destination.
  double distance_to_go(const Eigen::Vector2d& p, int* from = nullptr) const {
    const int c = map_.at(p.x(), p.y());
    if (c < 0) return kInf;
    const int i = c / map_.cols, j = c % map_.cols;
    if (field_[c] < kInf) {
      if (from) *from = c;
      // Bilinear between the four cell centres round p, where all four lead somewhere.
      const double x = (p.x() - map_.n0) / map_.cell - 0.5, y = (p.y() - map_.e0) / map_.cell - 0.5;
      const int a = static_cast<int>(std::floor(x)), b = static_cast<int>(std::floor(y));
      if (a < 0 || b < 0 || a + 1 >= map_.rows || b + 1 >= map_.cols) return field_[c];
      const float f00 = field_[a * map_.cols + b], f01 = field_[a * map_.cols + b + 1];
      const float f10 = field_[(a + 1) * map_.cols + b], f11 = field_[(a + 1) * map_.cols + b + 1];
      if (f00 == kInf || f01 == kInf || f10 == kInf || f11 == kInf) return field_[c];
      const double s = x - a, t = y - b;
      return (1 - s) * ((1 - t) * f00 + t * f01) + s * ((1 - t) * f10 + t * f11);
    }
    double best = kInf;
    for (int di = -2; di <= 2; ++di)
      for (int dj = -2; dj <= 2; ++dj) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= map_.rows || b >= map_.cols) continue;
        const int k = a * map_.cols + b;
        if (field_[k] == kInf) continue;
        const double d = field_[k] + (map_.centre(k) - p).norm() * 2;
        if (d < best) {
          best = d;
          if (from) *from = k;
        }
      }
    return best;
  }

  // The point `length` metres along the field's way from p (the destination where p's
  // cell has no way).
  Eigen::Vector2d along_route(const Eigen::Vector2d& p, double length, const Eigen::Vector2d& goal) const {
    int c = -1;
    if (distance_to_go(p, &c) == kInf || c < 0) return goal;
    Eigen::Vector2d at = map_.centre(c);
    double gone = (at - p).norm();
    while (gone < length && parent_[c] >= 0) {
      const Eigen::Vector2d next = map_.centre(parent_[c]);
      gone += (next - at).norm();
      at = next;
      c = parent_[c];
    }
    if (parent_[c] < 0 && gone < length) {  // in the reach circle: on toward the destination
      const Eigen::Vector2d to_goal = goal - at;
      const double left = std::min(length - gone, to_goal.norm());
      if (to_goal.norm() > 0) at += to_goal.normalized() * left;
    }
    return at;
  }

  // The horizontal distance from p to the box round the points of the nearest cell whose
  // column p does not clear (by over_ above its top, by under_ below a floating bottom), up
  // to `within`.
  double gap(const Eigen::Vector3d& p, double within) const {
    const float low = static_cast<float>(-p.z() - over_), high = static_cast<float>(-p.z() + under_);
    const int i = static_cast<int>(std::floor((p.x() - map_.n0) / map_.cell)),
              j = static_cast<int>(std::floor((p.y() - map_.e0) / map_.cell));
    const int w = static_cast<int>(std::ceil(within / map_.cell));
    double best = within * within;
    for (int a = std::max(0, i - w); a <= std::min(map_.rows - 1, i + w); ++a)
      for (int b = std::max(0, j - w); b <= std::min(map_.cols - 1, j + w); ++b) {
        const int k = a * map_.cols + b;
        if (!(top_[k] > low) || !(bottom_[k] < high)) continue;
        // To the box round the cell's points.
        const Eigen::Vector4f& box = map_.extent[k];
        const double dx = std::max({0.0, box[0] - p.x(), p.x() - box[1]});
        const double dy = std::max({0.0, box[2] - p.y(), p.y() - box[3]});
        best = std::min(best, dx * dx + dy * dy);
      }
    return std::sqrt(best);
  }

  // -1 where p fails (within radius_ of what the map holds, past the floor or the
  // ceiling's margins), else how near it passes: 0 beyond near_radius, 1 at body_radius.
  double nearness(const Eigen::Vector3d& p) const {
    const double altitude = -p.z();
    if (altitude < low_limit_ || altitude > high_limit_) return -1;
    if (std::abs(p.x()) > half_world_ - 1 || std::abs(p.y()) > half_world_ - 1) return -1;
    const double g = gap(p, near_radius_);
    if (g < radius_) return -1;
    return std::max(0.0, (near_radius_ - g) / (near_radius_ - body_radius_));
  }

  // Beyond the ceiling or on the ground: the episode's end for certain, not a margin.
  bool fatal(const Eigen::Vector3d& p) const {
    return -p.z() > max_altitude_ || -p.z() < 0.2 || std::abs(p.x()) > half_world_ || std::abs(p.y()) > half_world_;
  }

  bool viewed(const Eigen::Vector3d& p) const {
    const int c = map_.at(p.x(), p.y());
    return c >= 0 && map_.viewed[c];
  }

  // The command's value within its limit and one step's change from the held one.
  double reachable(int axis, double held, double wanted) const {
    double lo = -limit_[axis], hi = limit_[axis];
    if (!absolute_) {
      lo = std::max(lo, held - static_cast<double>(high_[axis]));
      hi = std::min(hi, held + static_cast<double>(high_[axis]));
    }
    return std::clamp(wanted, lo, hi);
  }

  // The simulated steps: the attitude loop for every tilt, then each throttle by superposition.
  Candidate choose(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity, const Eigen::Quaterniond& q,
                   const Eigen::Vector3d& angular, const Eigen::Vector4d& held, double yaw,
                   const Eigen::Vector3d& destination) {
    // The motion with no thrust (gravity and drag) and, per unit throttle, what thrust adds;
    // the env's order: velocity, then position (semi-implicit Euler), as Bullet steps.
    free_p_.resize(ticks_ + 1);
    free_v_.resize(ticks_ + 1);
    free_p_[0] = position;
    free_v_[0] = velocity;
    for (int k = 0; k < ticks_; ++k) {
      free_v_[k + 1] = free_v_[k] + dt_ * (Eigen::Vector3d(0, 0, kGravity) - drag_ * free_v_[k]);
      free_p_[k + 1] = free_p_[k] + dt_ * free_v_[k + 1];
    }
    const double heading = start_heading_ + yaw;
    // A drone already nearer what it has seen than the margins allow (a start beside a
    // tree or under a low roof's edge, a wall seen late) may still leave: the margins shrink,
    // to the drone's own size at the least, until where it is passes.
    low_limit_ = -kInf;
    high_limit_ = kInf;
    for (int shrink = 5; shrink >= 0; --shrink) {
      const double f = shrink / 5.0;
      radius_ = kBody + (body_radius_ - kBody) * f;
      over_ = kThin + (overfly_margin_ - kThin) * f;
      under_ = kThin + (underfly_margin_ - kThin) * f;
      if (nearness(position) >= 0) break;
    }
    // So with the floor and the ceiling's margins: a drone past one may come back.
    low_limit_ = std::min(floor_, -position.z() - 0.05);
    high_limit_ = std::max(ceiling_, -position.z() + 0.05);

    double lo_p = reachable(0, held[0], -limit_[0]), hi_p = reachable(0, held[0], limit_[0]);
    double lo_r = reachable(1, held[1], -limit_[1]), hi_r = reachable(1, held[1], limit_[1]);
    Candidate best;
    auto try_tilt = [&](double pitch, double roll, const std::vector<double>& climbs) {
      simulate_attitude(q, angular, commanded(heading, pitch, roll));
      for (double a_up : climbs) {
        const double wanted = hover_ * (1 + a_up / kGravity) / (std::cos(pitch) * std::cos(roll));
        Candidate c{pitch, roll, reachable_throttle(held[3], wanted)};
        c.cost = score(c, heading, destination);
        if (c.cost < best.cost) best = c;
      }
    };
    const int steps = tilt_steps_;
    for (int a = 0; a < steps; ++a)
      for (int b = 0; b < steps; ++b)
        try_tilt(lo_p + (hi_p - lo_p) * a / (steps - 1), lo_r + (hi_r - lo_r) * b / (steps - 1), climbs_);
    // Once finer, round the best.
    const double fine_p = (hi_p - lo_p) / (steps - 1) / 2, fine_r = (hi_r - lo_r) / (steps - 1) / 2;
    const Candidate coarse = best;
    const double hover_up = (coarse.throttle * std::cos(coarse.pitch) * std::cos(coarse.roll) / hover_ - 1) * kGravity;
    const std::vector<double> fine_climbs{hover_up - 0.75, hover_up, hover_up + 0.75};
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        try_tilt(std::clamp(coarse.pitch + a * fine_p, lo_p, hi_p), std::clamp(coarse.roll + b * fine_r, lo_r, hi_r),
                 fine_climbs);
    return best;
  }

  double reachable_throttle(double held, double wanted) const {
    double lo = 0, hi = 1;
    if (!absolute_) {
      lo = std::max(lo, held - static_cast<double>(high_[3]));
      hi = std::min(hi, held + static_cast<double>(high_[3]));
    }
    return std::clamp(wanted, lo, hi);
  }

  // The env's attitude controller and a rigid body's rotation over one step, toward `goal`:
  // what unit throttle adds to the velocity and the position at every tick, and the thrust's
  // direction at the end.
  void simulate_attitude(const Eigen::Quaterniond& start, const Eigen::Vector3d& angular,
                         const Eigen::Quaterniond& goal) {
    thrust_v_.resize(ticks_ + 1);
    thrust_p_.resize(ticks_ + 1);
    thrust_v_[0].setZero();
    thrust_p_[0].setZero();
    Eigen::Quaterniond q = start;
    Eigen::Vector3d rates = q.conjugate() * angular;  // body frame
    const Eigen::Quaterniond goal_inverse = goal.conjugate();
    for (int k = 0; k < ticks_; ++k) {
      Eigen::Quaterniond error = goal_inverse * q;
      if (error.w() < 0) error.coeffs() = -error.coeffs();
      const Eigen::Vector3d e = 2 * error.vec();
      const Eigen::Vector3d up = q * Eigen::Vector3d(0, 0, -1);
      thrust_v_[k + 1] = thrust_v_[k] + dt_ * (thrust_ * up - drag_ * thrust_v_[k]);
      thrust_p_[k + 1] = thrust_p_[k] + dt_ * thrust_v_[k + 1];
      rates += dt_ * (-(kp_.cwiseProduct(e) + kd_.cwiseProduct(rates)));
      const Eigen::Vector3d turn = rates * dt_;  // body frame: q ← q·exp(turn)
      const double angle = turn.norm();
      if (angle > 0) q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle))).normalized();
    }
    end_up_ = q * Eigen::Vector3d(0, 0, -1);
  }

  // A candidate's time left (the header's "fly"): about 1000 for a step that fails, 2000 for
  // one through the ceiling or out of the world, below 0 for one that arrives.
  double score(const Candidate& c, double heading, const Eigen::Vector3d& destination) const {
    constexpr int kCheckEvery = 4;
    const double reach = reach_radius_ - 0.3;
    // A step that fails on the map may still go on through the ceiling, which is worse: the
    // map's margins may be too careful, the ceiling is not.
    double failed = -1, failed_distance = 0, near = 0;
    for (int k = kCheckEvery; k <= ticks_; k += kCheckEvery) {
      const Eigen::Vector3d p = free_p_[k] + c.throttle * thrust_p_[k];
      if (fatal(p)) return 2000 - 10 * k * dt_;
      if (failed >= 0) continue;
      if ((p - destination).norm() <= reach) return -1000 + k * dt_;
      const double n = nearness(p);
      if (n < 0) {
        failed = k * dt_;
        failed_distance = (p - destination).norm();
      }
      near = std::max(near, n);
    }
    const Eigen::Vector3d p = free_p_[ticks_] + c.throttle * thrust_p_[ticks_];
    const Eigen::Vector3d v = free_v_[ticks_] + c.throttle * thrust_v_[ticks_];
    if (-v.z() > 0 && -p.z() + v.z() * v.z() / (2 * kGravity) > max_altitude_) return 2000 - 10 * step_;
    // Of steps that fail, the later the better, then the farther from the map it ends.
    if (failed >= 0) return 1000 - 10 * failed - gap(p, near_radius_) + 0.01 * failed_distance;
    const double stop = brakes(p, v, c, heading, destination);
    double cost = step_ + near_cost_ * near;
    if (stop >= 0) cost += 200 - 50 * stop;
    int from = -1;
    const double distance = distance_to_go(p.head<2>(), &from);
    if (distance == kInf) return cost + 500 + ((p - destination).norm());
    // The way's direction there, a few cells on.
    Eigen::Vector2d dir = destination.head<2>() - p.head<2>();
    if (from >= 0) {
      int k = from;
      for (int s = 0; s < 5 && parent_[k] >= 0; ++s) k = parent_[k];
      if (k != from) dir = map_.centre(k) - p.head<2>();
    }
    if (dir.norm() > 0) dir.normalize();
    const Eigen::Vector2d vh = v.head<2>();
    const double along = vh.dot(dir), across = (vh - along * dir).norm();
    cost += travel_time(distance, along, acceleration_, cruise_speed_) + lateral_weight_ * across / acceleration_;
    cost += altitude_weight_ * std::abs(-p.z() - 0.5 * v.z() - cruise_altitude_);
    return cost;
  }

  // Braking for two steps after a candidate's (a point mass whose thrust turns with a lag):
  // when it would first fail or fly where it has not seen, or -1.
  double brakes(Eigen::Vector3d p, Eigen::Vector3d v, const Candidate& c, double heading,
                const Eigen::Vector3d& destination) const {
    constexpr double kDt = 0.05, kLag = 0.12;  // s: the attitude loop settles a tilt in ~0.1 s
    Eigen::Vector3d up = end_up_;
    double pitch = c.pitch, roll = c.roll, throttle = c.throttle;
    const int per_step = std::max(1, static_cast<int>(std::lround(step_ / kDt)));
    for (int k = 0; k < 2 * per_step; ++k) {
      if (k % per_step == 0) {
        // The pilot's laws, toward v* = 0 and cruise_altitude, with the change one step allows.
        const Eigen::Vector2d a = -brake_gain_ * v.head<2>();
        const double forward = a.x() * std::cos(heading) + a.y() * std::sin(heading);
        const double right = -a.x() * std::sin(heading) + a.y() * std::cos(heading);
        const double climb_wanted = std::clamp(altitude_gain_ * (cruise_altitude_ + p.z()), -max_climb_, max_climb_);
        const double lift = std::clamp(hover_ * (1 + climb_gain_ * (climb_wanted + v.z()) / kGravity), 0.0, 1.0);
        const double tilt = std::acos(lift);
        pitch = reachable(0, pitch, std::clamp(std::atan2(forward, kGravity), -tilt, tilt));
        roll = reachable(1, roll, std::clamp(std::atan2(right, kGravity), -tilt, tilt));
        throttle = reachable_throttle(throttle, lift / (std::cos(pitch) * std::cos(roll)));
      }
      const Eigen::Vector3d target = commanded(heading, pitch, roll) * Eigen::Vector3d(0, 0, -1);
      up += (target - up) * (1 - std::exp(-kDt / kLag));
      v += kDt * (throttle * thrust_ * up.normalized() + Eigen::Vector3d(0, 0, kGravity) - drag_ * v);
      p += kDt * v;
      if ((p - destination).norm() <= reach_radius_) return -1;
      if (nearness(p) < 0 || !viewed(p)) return (k + 1) * kDt;
      if (v.head<2>().norm() < 1 && k % per_step == per_step - 1) return -1;
    }
    return -1;
  }

  // Params.
  double cruise_altitude_, cruise_speed_, acceleration_, clearance_, clearance_cost_, body_radius_, near_radius_,
      near_cost_, vertical_margin_, overfly_margin_, underfly_margin_, max_altitude_, ceiling_, half_world_, floor_,
      ground_height_, reach_radius_, tan_half_fov_, cell_, map_margin_, view_range_, view_below_, view_above_,
      lookahead_, lateral_weight_, altitude_weight_, brake_gain_, altitude_gain_, max_climb_, climb_gain_;
  int tilt_steps_;
  std::vector<double> climbs_;
  double thrust_, drag_, hover_, step_;
  int ticks_;
  double dt_ = 0;
  Eigen::Vector3d kp_, kd_, limit_;
  float depth_max_;
  Eigen::VectorXf low_, high_;
  Eigen::Index angular_ = 0, linear_acceleration_ = 0, orientation_ = 0, position_ = 0, destination_ = 0,
               remaining_ = 0, velocity_ = 0, command_ = 0;
  bool absolute_ = false;

  // The episode.
  bool started_ = false;
  Eigen::Vector3d destination_seen_ = Eigen::Vector3d::Zero();
  double last_remaining_ = 0, start_heading_ = 0;
  Map map_;

  // Scratch, rebuilt every call.
  std::vector<Eigen::Vector3d> points_;
  std::vector<float> facing_, chain_top_;
  std::vector<std::size_t> walk_;
  double radius_ = 0, over_ = 0, under_ = 0, low_limit_ = 0, high_limit_ = 0;
  std::vector<float> top_, bottom_, clear_, field_, cell_cost_;
  std::vector<int> parent_;
  std::vector<Eigen::Vector3d> free_p_, free_v_, thrust_p_, thrust_v_;
  Eigen::Vector3d end_up_ = Eigen::Vector3d::Zero();
};

}  // namespace

VN_PLUGIN(DepthPilot, "depth_pilot", "1.0.0",
          "scripted drone controller that steers round what its depth map shows: a top-down map, a route, and "
          "simulated steps")
