// progress: potential-based shaping toward the destination (Ng, Harada & Russell 1999),
// not one of the paper's terms. With Φ(s) = −k·D, D the remaining distance,
//
//   F = γ·Φ(s′) − Φ(s) = k·(D_before − γ·D_after)
//
// pays k per metre gained. Added to any reward it leaves the optimal policy unchanged
// (with γ the agent's discount), and it gives every step a signal that says which way the
// destination is — the paper's Eq. (9) pays a gain of 1 m at 100 m as little as a gain of
// 50 m. γ = 1 (the default) pays exactly k·(metres gained): the sum over an episode is
// k·(start distance − final distance), which a reader checks in episodes.csv.
#include <vn/plugin.hpp>

namespace {

class Progress final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("k", 1, "reward per metre the remaining distance falls")
        .number("gamma", 1, "γ of F = k·(D_before − γ·D_after); the agent's discount makes it policy-invariant",
                {.min = 0, .max = 1});
  }
  Progress(const vn::Params& p, const vn::Context&) : k_(p.number("k")), gamma_(p.number("gamma")) {}

  std::vector<std::string> required_signals() const override {
    return {"remaining_distance", "prev_remaining_distance"};
  }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    return k_ * (signal(now, 1) - gamma_ * signal(now, 0));
  }

 private:
  double k_, gamma_;
};

}  // namespace

VN_PLUGIN(Progress, "progress", "1.0.0", "shaping k·(D_before − γ·D_after): k per metre gained toward the destination")
