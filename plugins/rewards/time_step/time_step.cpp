// time_step: the paper's time-step reward, Eq. (11) — α·log(step), the step counted from 1
// within the episode, so the first step gives 0. A step signal below 1 (the 0 an env
// publishes at reset) counts as the first step.
//
// The default is α as the paper prints it (Section 6.1.3); see
// configs/paper/common.yaml for how the shipped experiments read its sign.
#include <algorithm>
#include <cmath>
#include <vn/plugin.hpp>

namespace {

class TimeStep final : public vn::RewardTerm {
 public:
  static vn::Schema schema() { return vn::Schema{}.number("alpha", 10, "αs: the scale of log(step)"); }
  TimeStep(const vn::Params& p, const vn::Context&) : alpha_(p.number("alpha")) {}

  std::vector<std::string> required_signals() const override { return {"step"}; }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    return alpha_ * std::log(std::max(signal(now, 0), 1.0));  // Eq. (11)
  }

 private:
  double alpha_;
};

}  // namespace

VN_PLUGIN(TimeStep, "time_step", "1.0.0", "Eq. (11): αs·log(step), the step counted from 1")
