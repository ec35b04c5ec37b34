// distance: the paper's distance reward, Eq. (9) — get closer to the destination, D being
// the remaining distance after the step:
//
//   λd            if D ≤ γd (the destination is reached)
//   αd·e^(βd·D)   if D decreased during the step
//   −αd·e^(βd·D)  otherwise
//
// Defaults are the constants as the paper prints them (Section 6.1.3); see
// configs/paper/common.yaml for how the shipped experiments read βd.
#include <cmath>
#include <vn/plugin.hpp>

namespace {

class Distance final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("lambda", 200, "λd: the reward once the remaining distance is at most gamma")
        .number("alpha", 100, "αd: the scale of the approach reward and the retreat penalty")
        .number("beta", 0.1, "βd: the rate (per m) in e^(βd·D)")
        .number("gamma", 15, "γd: the radius (m) within which the destination counts as reached", {.min = 0});
  }
  Distance(const vn::Params& p, const vn::Context&)
      : lambda_(p.number("lambda")), alpha_(p.number("alpha")), beta_(p.number("beta")), gamma_(p.number("gamma")) {}

  std::vector<std::string> required_signals() const override {
    return {"remaining_distance", "prev_remaining_distance"};
  }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    // Eq. (9)
    const double d = signal(now, 0);
    if (d <= gamma_) return lambda_;
    const double magnitude = alpha_ * std::exp(beta_ * d);
    return d < signal(now, 1) ? magnitude : -magnitude;
  }

 private:
  double lambda_, alpha_, beta_, gamma_;
};

}  // namespace

VN_PLUGIN(Distance, "distance", "1.0.0", "Eq. (9): λd within γd, ±αd·e^(βd·D) as the remaining distance D falls or not")
