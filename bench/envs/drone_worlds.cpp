// Throughput of the drone worlds: agent steps per second of the neighborhood and city envs
// with their 64×64 RGB + depth camera, 240 Hz physics and 1 s steps under random actions
// (resets included, as in training); then the two parts on their own on the same worlds:
// one agent step's physics (240 physics steps with the attitude controller) and one camera
// frame. And a world per episode (run.train_worlds): what select_world costs — generating
// the world, its Bullet bodies and the camera's upload of them — beside a 10-step episode
// (issue: under 10% of it):
//   build/bin/bench_envs --benchmark_filter='NewWorld|TenStepEpisode' --benchmark_repetitions=5 \
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
//
// The city is built with the neighbourhood's lot probability, so both hold about the same
// number of buildings (the `buildings` counter), once with its default traffic and once
// with none: what the moving obstacles cost is the difference (issue: at most 30%). On a
// shared machine, interleave the repetitions so that all of them see the same load:
//   build/bin/bench_envs --benchmark_filter=RandomSteps --benchmark_repetitions=6 \
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>
#include <vn/uav/attitude_controller.hpp>
#include <vn/uav/camera.hpp>
#include <vn/uav/physics.hpp>
#include <vn/uav/quadrotor.hpp>
#include <vn/uav/world_file.hpp>
#include <vn/loader.hpp>

namespace {

class QuietLogger final : public vn::Logger {
 public:
  void log(Level, std::string_view) override {}
};

QuietLogger quiet;

// The neighborhood's default chance of a lot having a house.
constexpr double kLotProbability = 0.85;

// The env with its defaults, the city's lots as likely built on as the neighbourhood's and
// its traffic only with `traffic`; writes its world to `save_world` when given.
std::shared_ptr<vn::Environment> make_env(const std::string& name, bool traffic, const std::string& save_world = "") {
  const vn::PluginFinder finder = vn::PluginFinder::standard();
  const vn::LoadedPlugin& plugin = finder.find(vn::Kind::env, name);
  vn::Params params = plugin.schema.defaults();
  params.set("save_world", save_world);
  if (name == "city") {
    params.set("building_probability", kLotProbability);
    if (!traffic) {
      params.set("cars", std::int64_t{0});
      params.set("pedestrians", std::int64_t{0});
    }
  }
  return vn::create<vn::Environment>(plugin, params, vn::Context{quiet, 1, {}, {}});
}

// That env's world as a vn::uav::World, through its world file.
vn::uav::World world_of(const std::string& name, bool traffic) {
  const auto file =
      std::filesystem::temp_directory_path() / ("vn_bench_" + name + "_" + std::to_string(::getpid()) + ".yaml");
  make_env(name, traffic, file.string());
  vn::uav::World w = vn::uav::read_world(file);
  std::filesystem::remove(file);
  return w;
}

double count_if(const vn::uav::World& w, const auto& predicate) {
  return static_cast<double>(std::count_if(w.bodies.begin(), w.bodies.end(), predicate));
}

void random_steps(benchmark::State& state, const std::string& name, bool traffic) {
  auto env = make_env(name, traffic);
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
  const vn::uav::World world = world_of(name, traffic);
  const std::string building = name == "city" ? "building" : "house";
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(episode + 1);
  state.counters["buildings"] = count_if(world, [&](const vn::uav::Body& b) { return b.kind == building; });
  state.counters["moving"] = count_if(world, [](const vn::uav::Body& b) { return b.moving(); });
}

void BM_NeighborhoodRandomSteps(benchmark::State& state) { random_steps(state, "neighborhood", false); }
void BM_CityRandomSteps(benchmark::State& state) { random_steps(state, "city", true); }
void BM_CityRandomStepsNoTraffic(benchmark::State& state) { random_steps(state, "city", false); }
BENCHMARK(BM_NeighborhoodRandomSteps)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);
// Two envs in two threads of one process, each made in its thread: the ceiling of
// viznav.VectorEnv(n=2) (docs/python.md), with nothing of Python in the way.
BENCHMARK(BM_NeighborhoodRandomSteps)->Name("BM_NeighborhoodRandomStepsTwoThreads")->Threads(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);
BENCHMARK(BM_CityRandomSteps)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);
BENCHMARK(BM_CityRandomStepsNoTraffic)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

void physics_per_step(benchmark::State& state, const vn::uav::World& world) {
  vn::uav::Physics physics(world);
  vn::uav::Quadrotor drone(physics, {});
  const vn::uav::AttitudeController controller({}, drone.inertia(), drone.max_thrust());
  const vn::uav::CommandLimits limits;
  vn::uav::Command command{0, 0, 0, drone.hover_throttle()};
  physics.restart();
  drone.place(world.start, world.start_yaw);
  vn::Rng rng(4);
  const double dt = 1.0 / 240;
  for (auto _ : state) {
    const Eigen::Vector4d action(rng.uniform(-0.785, 0.785), rng.uniform(-0.785, 0.785), rng.uniform(-0.785, 0.785),
                                 rng.uniform(-0.5, 0.5));
    command = vn::uav::advance(command, action, limits);
    for (int tick = 0; tick < 240; ++tick) {
      const vn::uav::Wrench w = controller(command, world.start_yaw, drone.orientation(), drone.body_rates());
      drone.apply(w.thrust, w.torque);
      physics.step(dt);
      if (drone.touching() || !world.contains(drone.position()) || drone.position().z() < -10) {
        physics.restart(physics.time());  // any traffic goes on where it is, as with vary_traffic
        drone.place(world.start, world.start_yaw);
        command = {0, 0, 0, drone.hover_throttle()};
        break;
      }
    }
  }
}

// select_world of a new seed at every iteration: the world generated, its bodies into the
// Bullet world and the camera.
void new_world(benchmark::State& state, const std::string& name) {
  auto env = make_env(name, true);
  std::uint64_t seed = 1000;
  for (auto _ : state) benchmark::DoNotOptimize(env->select_world(++seed));
}

// A reset and the paper's ten 1 s steps with the 64×64 RGB + depth camera, holding the
// hover command (a zero delta) so that no episode ends early.
void ten_step_episode(benchmark::State& state, const std::string& name) {
  auto env = make_env(name, true);
  vn::EnvStep step;
  env->prepare_step(step);
  const Eigen::VectorXf hover = Eigen::VectorXf::Zero(env->action_spec().size());
  std::uint64_t episode = 0;
  double steps = 0;
  for (auto _ : state) {
    env->reset(++episode, step);
    for (int t = 0; t < 10 && !step.terminated; ++t, ++steps) env->step(hover, step);
    benchmark::DoNotOptimize(step.obs.rgb.data.data());
  }
  state.counters["steps_per_episode"] = steps / static_cast<double>(state.iterations());
}

void BM_NeighborhoodNewWorld(benchmark::State& state) { new_world(state, "neighborhood"); }
void BM_CityNewWorld(benchmark::State& state) { new_world(state, "city"); }
void BM_NeighborhoodTenStepEpisode(benchmark::State& state) { ten_step_episode(state, "neighborhood"); }
void BM_CityTenStepEpisode(benchmark::State& state) { ten_step_episode(state, "city"); }
BENCHMARK(BM_NeighborhoodNewWorld)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_CityNewWorld)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_NeighborhoodTenStepEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_CityTenStepEpisode)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

// One 64×64 RGB + depth frame from the start along the route, any traffic moving on.
void render_frame(benchmark::State& state, const vn::uav::World& world) {
  vn::uav::Camera camera(world, {}, quiet);
  std::vector<std::uint8_t> rgb(64 * 64 * 3);
  std::vector<float> range(64 * 64);
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(world.start_yaw, Eigen::Vector3d::UnitZ()));
  double t = 0;
  for (auto _ : state) {
    camera.render(t += 1, world.start, facing, rgb, range);
    benchmark::DoNotOptimize(range.data());
  }
}

// The city ones: argument 1, with the default traffic.
void BM_NeighborhoodPhysicsPerStep(benchmark::State& state) { physics_per_step(state, world_of("neighborhood", false)); }
void BM_CityPhysicsPerStep(benchmark::State& state) { physics_per_step(state, world_of("city", state.range(0) != 0)); }
void BM_NeighborhoodRenderFrame(benchmark::State& state) { render_frame(state, world_of("neighborhood", false)); }
void BM_CityRenderFrame(benchmark::State& state) { render_frame(state, world_of("city", state.range(0) != 0)); }
BENCHMARK(BM_NeighborhoodPhysicsPerStep)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_CityPhysicsPerStep)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_NeighborhoodRenderFrame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);
BENCHMARK(BM_CityRenderFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2);

}  // namespace

BENCHMARK_MAIN();
