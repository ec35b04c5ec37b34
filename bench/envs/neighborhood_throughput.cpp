// Throughput of the neighborhood env: agent steps per second with a 64×64 RGB + depth
// camera, 240 Hz physics and 1 s steps under random actions (resets included, as in
// training), then its two parts on their own on the same world: one step's physics (240
// physics steps with the attitude controller) and one camera frame.
//
//   build/bin/bench_envs --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <uav/attitude_controller.hpp>
#include <uav/camera.hpp>
#include <uav/physics.hpp>
#include <uav/quadrotor.hpp>
#include <uav/world_file.hpp>
#include <vn/loader.hpp>

namespace {

class QuietLogger final : public vn::Logger {
 public:
  void log(Level, std::string_view) override {}
};

QuietLogger quiet;

// The env with its defaults (64×64 RGB + depth, 240 Hz, 1 s steps); writes its world to
// `save_world` when given.
std::shared_ptr<vn::Environment> make_env(const std::string& save_world = "") {
  const vn::PluginFinder finder = vn::PluginFinder::standard();
  const vn::LoadedPlugin& plugin = finder.find(vn::Kind::env, "neighborhood");
  vn::Params params = plugin.schema.defaults();
  params.set("save_world", save_world);
  return vn::create<vn::Environment>(plugin, params, vn::Context{quiet, 1, {}, {}});
}

// The default neighbourhood as a uav::World, through its world file.
const uav::World& default_world() {
  static const uav::World world = [] {
    const auto file =
        std::filesystem::temp_directory_path() / ("vn_bench_world_" + std::to_string(::getpid()) + ".yaml");
    make_env(file.string());
    uav::World w = uav::read_world(file);
    std::filesystem::remove(file);
    return w;
  }();
  return world;
}

void BM_NeighborhoodRandomSteps(benchmark::State& state) {
  auto env = make_env();
  vn::EnvStep step;
  env->prepare_step(step);
  const vn::ActionSpec& spec = env->action_spec();
  Eigen::VectorXf action(spec.size());
  vn::Rng rng(3);
  std::uint64_t episode = 0;
  env->reset(episode, step);
  for (auto _ : state) {
    for (int i = 0; i < action.size(); ++i) action[i] = static_cast<float>(rng.uniform(spec.low[i], spec.high[i]));
    env->step(action, step);
    if (step.terminated) env->reset(++episode, step);
    benchmark::DoNotOptimize(step.obs.rgb.data.data());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(episode + 1);
}
BENCHMARK(BM_NeighborhoodRandomSteps)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// One agent step of physics: 240 steps of the controller and Bullet, random commands.
void BM_NeighborhoodPhysicsPerStep(benchmark::State& state) {
  const uav::World& world = default_world();
  uav::Physics physics(world);
  uav::Quadrotor drone(physics, {});
  const uav::AttitudeController controller({}, drone.inertia(), drone.max_thrust());
  const uav::CommandLimits limits;
  uav::Command command{0, 0, 0, drone.hover_throttle()};
  drone.place(world.start, world.start_yaw);
  vn::Rng rng(4);
  const double dt = 1.0 / 240;
  for (auto _ : state) {
    const Eigen::Vector4d action(rng.uniform(-0.785, 0.785), rng.uniform(-0.785, 0.785), rng.uniform(-0.785, 0.785),
                                 rng.uniform(-0.5, 0.5));
    command = uav::advance(command, action, limits);
    for (int tick = 0; tick < 240; ++tick) {
      const uav::Wrench w = controller(command, world.start_yaw, drone.orientation(), drone.body_rates());
      drone.apply(w.thrust, w.torque);
      physics.step(dt);
      if (drone.touching() || !world.contains(drone.position()) || drone.position().z() < -10) {
        physics.restart();
        drone.place(world.start, world.start_yaw);
        command = {0, 0, 0, drone.hover_throttle()};
        break;
      }
    }
  }
}
BENCHMARK(BM_NeighborhoodPhysicsPerStep)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

// One 64×64 RGB + depth frame from the start, looking along the route.
void BM_NeighborhoodRenderFrame(benchmark::State& state) {
  const uav::World& world = default_world();
  uav::Camera camera(world, {}, quiet);
  std::vector<std::uint8_t> rgb(64 * 64 * 3);
  std::vector<float> range(64 * 64);
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(world.start_yaw, Eigen::Vector3d::UnitZ()));
  for (auto _ : state) {
    camera.render(0, world.start, facing, rgb, range);
    benchmark::DoNotOptimize(range.data());
  }
}
BENCHMARK(BM_NeighborhoodRenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

}  // namespace

BENCHMARK_MAIN();
