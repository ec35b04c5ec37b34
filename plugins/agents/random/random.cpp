// random: uniform actions within the bounds, learning nothing. The baseline a learning
// agent must beat, and the agent for measuring the host and the envs on their own.
#include <vn/checkpoint_io.hpp>
#include <vn/plugin.hpp>

namespace {

class RandomAgent final : public vn::Agent {
 public:
  static vn::Schema schema() { return vn::Schema{}; }
  RandomAgent(const vn::Params&, const vn::Context& context)
      : low_(context.action.low), high_(context.action.high), rng_(context.seed) {}

  // Not a function of the observation, so not deterministic in the usual sense: each
  // call draws afresh. That is what a random baseline is.
  void policy(const vn::Observation&, Eigen::VectorXf& action) override {
    action.resize(low_.size());
    for (Eigen::Index i = 0; i < action.size(); ++i) action[i] = static_cast<float>(rng_.uniform(low_[i], high_[i]));
  }

  void learn(vn::ReplayBuffer&, vn::Rng&, std::span<double>) override {}

  void save(std::ostream& out) const override {
    vn::CheckpointWriter writer(out, "random", 1);
    writer.value(rng_.state());
    writer.finish();
  }
  void load(std::istream& in) override {
    vn::CheckpointReader reader(in, "random", 1);
    const auto s = reader.value<vn::Rng::State>();
    reader.finish();
    rng_.set_state(s);
  }

 private:
  Eigen::VectorXf low_, high_;
  vn::Rng rng_;
};

}  // namespace

VN_PLUGIN(RandomAgent, "random", "1.0.0", "uniform random actions within the bounds; learns nothing")
