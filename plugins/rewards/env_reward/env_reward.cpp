// env_reward: passes on a reward the env computes itself and publishes as a signal
// (pendulum's `reward`), so such envs train through the same weighted sum (Eq. 12).
#include <vn/plugin.hpp>

namespace {

class EnvReward final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}.string("signal", "reward", "name of the env signal that holds the reward");
  }
  EnvReward(const vn::Params& p, const vn::Context&) : signal_name_(p.string("signal")) {}

  std::vector<std::string> required_signals() const override { return {signal_name_}; }
  double compute(const vn::Signals& now, const vn::Signals&) override { return signal(now, 0); }

 private:
  std::string signal_name_;
};

}  // namespace

VN_PLUGIN(EnvReward, "env_reward", "1.0.0", "the reward the env publishes as a signal, passed on")
