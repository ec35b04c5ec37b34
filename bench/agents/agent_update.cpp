// One learn() call of the td3 and ddpg plugins, as vnhost makes them, on batches from the
// er buffer: the sfujim/TD3 MLP (state 17, action 6, 256-256, batch 256) and the
// paper-style network (64×64 RGB + 64×64 depth, four conv layers per stream, batch 64),
// next to plain Eigen products of the conv layers' sizes. Each benchmark's argument is the
// thread count; GFLOP/s counts the multiply-adds of the update's forward and backward
// passes (2 FLOPs each, from the layer shapes below), averaged over the policy_freq cycle.
//
//   build/bin/bench_agents --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <numeric>
#include <vn/loader.hpp>
#include <vn/nn/conv2d.hpp>
#include <vn/nn/gemm.hpp>
#include <vn/nn/init.hpp>
#include <vn/nn/parallel.hpp>
#include <vn/plugin.hpp>

namespace {

class QuietLogger final : public vn::Logger {
 public:
  void log(Level, std::string_view) override {}
};

struct Problem {
  const char* agent;
  vn::ObservationSpec observation;
  vn::ActionSpec action;
  int batch;
  const char* encoder = "separate";  // agent.params.encoder
};

vn::ActionSpec actions(int n) {
  vn::ActionSpec a;
  for (int i = 0; i < n; ++i) a.names.push_back("a" + std::to_string(i));
  a.low = Eigen::VectorXf::Constant(n, -1);
  a.high = Eigen::VectorXf::Constant(n, 1);
  return a;
}

vn::ObservationSpec features(int n) {
  vn::ObservationSpec s;
  for (int i = 0; i < n; ++i) s.feature_names.push_back("f" + std::to_string(i));
  return s;
}

Problem sfujim_mlp(const char* agent) { return {agent, features(17), actions(6), 256}; }

Problem paper_network(const char* agent) {
  Problem p{agent, features(18), actions(4), 64};  // Eq. (5)'s 18 features, Eq. (7)'s 4 actions
  p.observation.rgb = {64, 64, 3};
  p.observation.depth = {64, 64, 1};
  p.observation.depth_max = 100;
  return p;
}

// Multiply-adds per sample of the network the agent builds from `p`: forward, the weight
// gradients (as many), the input gradients backward() computes when the network learns
// (every learning layer's but a stream's first), and those on the path to the action
// input, which the actor update follows through a critic.
struct Macs {
  double forward = 0, input_grads = 0, action_path = 0;
};

struct Stream {
  std::vector<double> layers;  // multiply-adds of each layer
  int outputs;
};

void fully_connected(Stream& s, const vn::IntList& sizes) {
  for (const std::int64_t n : sizes) {
    s.layers.push_back(double(s.outputs) * double(n));
    s.outputs = static_cast<int>(n);
  }
}

Stream image_stream(const vn::Params& p, const vn::ImageSpec& image) {
  Stream s{{}, 0};
  int c = image.channels, h = image.height, w = image.width;
  for (const vn::IntList& l : p.integer_table("conv")) {
    const int k = static_cast<int>(l[1]), stride = static_cast<int>(l[2]);
    const int pad = l.size() > 3 ? static_cast<int>(l[3]) : 0;
    h = (h + 2 * pad - k) / stride + 1;
    w = (w + 2 * pad - k) / stride + 1;
    s.layers.push_back(double(l[0]) * k * k * c * h * w);
    c = static_cast<int>(l[0]);
  }
  s.outputs = c * h * w;
  fully_connected(s, p.integer_list("image_fc"));
  return s;
}

double sum(const std::vector<double>& v, std::size_t from = 0) {
  return std::accumulate(v.begin() + static_cast<std::ptrdiff_t>(std::min(from, v.size())), v.end(), 0.0);
}

Macs network_macs(const vn::Params& p, const vn::ObservationSpec& obs, int extra_features, int outputs) {
  std::vector<Stream> images;
  if (obs.rgb.present()) images.push_back(image_stream(p, obs.rgb));
  if (obs.depth.present()) images.push_back(image_stream(p, obs.depth));
  Stream features{{}, obs.features() + extra_features};
  fully_connected(features, p.integer_list("feature_fc"));
  const vn::IntList& hidden = p.integer_list("hidden");
  const double fc4 = hidden.empty() ? outputs : double(hidden[0]);  // FC4's outputs
  Stream head{{}, static_cast<int>(fc4)};
  if (!hidden.empty()) {
    fully_connected(head, vn::IntList(hidden.begin() + 1, hidden.end()));
    fully_connected(head, {outputs});
  }
  Macs m;
  for (const Stream& s : images) {
    m.forward += sum(s.layers) + s.outputs * fc4;
    m.input_grads += sum(s.layers, 1) + s.outputs * fc4;
  }
  m.forward += sum(features.layers) + features.outputs * fc4 + sum(head.layers);
  if (!features.layers.empty()) m.input_grads += sum(features.layers, 1) + features.outputs * fc4;
  m.input_grads += sum(head.layers);
  m.action_path = sum(head.layers) + features.outputs * fc4 + sum(features.layers);
  return m;
}

// Algorithm 2's passes: target actor and target critics on s′, critics on s forward and
// backward, and every `policy_freq`-th step the actor through critic 1.
double update_flops(const Problem& p, const vn::Params& params) {
  const int a = p.action.size();
  const Macs actor = network_macs(params, p.observation, 0, a), critic = network_macs(params, p.observation, a, 1);
  const bool td3 = std::string(p.agent) == "td3";
  const double critics = td3 ? 2 : 1, actor_every = td3 ? 0.5 : 1;
  const double critic_update =
      actor.forward + 2 * critics * critic.forward + critics * (critic.forward + critic.input_grads);
  const double actor_update = 2 * actor.forward + actor.input_grads + critic.forward + critic.action_path;
  return 2.0 * p.batch * (critic_update + actor_every * actor_update);
}

void learn(benchmark::State& state, const Problem& p) {
  const int threads = static_cast<int>(state.range(0));
  QuietLogger log;
  const vn::PluginFinder finder = vn::PluginFinder::standard();
  const vn::LoadedPlugin& agent_plugin = finder.find(vn::Kind::agent, p.agent);
  const vn::LoadedPlugin& buffer_plugin = finder.find(vn::Kind::buffer, "er");
  vn::Params agent_params = agent_plugin.schema.defaults();
  agent_params.set("batch_size", std::int64_t{p.batch});
  agent_params.set("threads", std::int64_t{threads});
  agent_params.set("encoder", std::string(p.encoder));
  auto agent = vn::create<vn::Agent>(agent_plugin, agent_params, vn::Context{log, 1, p.observation, p.action});
  vn::Params buffer_params = buffer_plugin.schema.defaults();
  const int stored = p.observation.rgb.present() ? 300 : 10000;
  buffer_params.set("capacity", std::int64_t{stored});
  auto buffer =
      vn::create<vn::ReplayBuffer>(buffer_plugin, buffer_params, vn::Context{log, 2, p.observation, p.action});

  vn::Rng rng(3);
  vn::Observation obs, next;
  obs.resize(p.observation);
  next.resize(p.observation);
  Eigen::VectorXf action(p.action.size());
  auto randomise = [&](vn::Observation& o) {
    for (auto& v : o.rgb.data) v = static_cast<std::uint8_t>(rng.below(256));
    for (auto& v : o.depth.data) v = static_cast<float>(rng.uniform(0, p.observation.depth_max));
    for (Eigen::Index i = 0; i < o.features.size(); ++i) o.features[i] = static_cast<float>(rng.normal());
  };
  for (int k = 0; k < stored; ++k) {
    randomise(obs);
    randomise(next);
    for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = static_cast<float>(rng.uniform(-1, 1));
    buffer->add({obs, action, static_cast<float>(rng.normal()), next, k % 50 == 49, false});
  }
  std::vector<double> stats(agent->stat_names().size());
  agent->learn(*buffer, rng, stats);  // the first step sizes every buffer
  for (auto _ : state) {
    agent->learn(*buffer, rng, stats);
    benchmark::DoNotOptimize(stats.data());
  }
  if (std::string(p.encoder) != "separate") return;  // update_flops counts Figure 5's passes
  const double flops = update_flops(p, agent_params);
  state.counters["GFLOP/s"] =
      benchmark::Counter(flops * 1e-9 * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["GFLOP/update"] = flops * 1e-9;
}

void BM_Td3UpdateSfujimMlp(benchmark::State& state) { learn(state, sfujim_mlp("td3")); }
void BM_DdpgUpdateSfujimMlp(benchmark::State& state) { learn(state, sfujim_mlp("ddpg")); }
void BM_Td3UpdatePaperNetwork(benchmark::State& state) { learn(state, paper_network("td3")); }
// The same conv streams as one image encoder, trained by the critics (encoder: shared).
void BM_Td3UpdatePaperNetworkSharedEncoder(benchmark::State& state) {
  Problem p = paper_network("td3");
  p.encoder = "shared";
  learn(state, p);
}

// A plain Eigen product C = A·B (M×K times K×N), split over threads as the toolkit splits
// its products (vn::nn::gemm; the MLP's 256³ is below the size worth splitting and stays on
// one thread); the sizes are the first two RGB conv layers' im2col products over a batch
// of 64 (32×192 by 192×14400, 64×512 by 512×2304) and the MLP's 256³.
void BM_EigenGemm(benchmark::State& state) {
  const Eigen::Index m = state.range(0), k = state.range(1), n = state.range(2);
  vn::nn::set_threads(static_cast<int>(state.range(3)));
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(m, k), b = Eigen::MatrixXf::Random(k, n);
  Eigen::MatrixXf c(m, n);
  for (auto _ : state) {
    vn::nn::gemm(c, a, b);
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2e-9 * double(m) * double(n) * double(k) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Td3UpdateSfujimMlp)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DdpgUpdateSfujimMlp)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Td3UpdatePaperNetwork)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Td3UpdatePaperNetworkSharedEncoder)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_EigenGemm)
    ->ArgNames({"M", "K", "N", "threads"})
    ->Args({32, 192, 14400, 1})
    ->Args({32, 192, 14400, 2})
    ->Args({64, 512, 2304, 1})
    ->Args({64, 512, 2304, 2})
    ->Args({256, 256, 256, 1})
    ->Args({256, 256, 256, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One conv layer of the paper network's RGB stream (Figure 5; its ReLU fused), forward and
// the whole backward (dL/dW and dL/dx) over a batch of 64, on one thread: what the products
// of its tiled_product reach, against BM_EigenGemm's figures for Eigen's product on the
// same shapes. Layer 1 reads its patches in the image; dL/dx is not counted for it, as the
// network never asks for it.
void BM_Conv2dPaperLayer(benchmark::State& state) {
  struct Layer {
    vn::nn::Shape input;
    vn::nn::ConvSpec spec;
  };
  const Layer layers[] = {{{3, 64, 64}, {32, 8, 4}}, {{32, 15, 15}, {64, 4, 2}}, {{64, 6, 6}, {64, 3, 1}}};
  const Layer& l = layers[state.range(0) - 1];
  vn::nn::set_threads(1);
  vn::nn::Conv2d conv(l.input, l.spec, vn::nn::ConvOutput::relu);
  vn::Rng rng(5);
  vn::nn::init_default(conv.parameters(), rng);
  const Eigen::MatrixXf x = Eigen::MatrixXf::Random(l.input.size(), 64);
  const Eigen::MatrixXf dy = Eigen::MatrixXf::Random(conv.output_shape().size(), 64);
  const bool input_grad = state.range(0) > 1;
  for (auto _ : state) {
    benchmark::DoNotOptimize(conv.forward(vn::nn::view(x)).data());
    benchmark::DoNotOptimize(conv.backward(vn::nn::view(dy), true, input_grad).data());
  }
  const double macs = double(conv.output_shape().size()) * l.spec.kernel * l.spec.kernel * l.input.channels * 64;
  state.counters["GFLOP/s"] = benchmark::Counter(2e-9 * macs * (input_grad ? 3 : 2) * double(state.iterations()),
                                                 benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Conv2dPaperLayer)->ArgName("layer")->DenseRange(1, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
