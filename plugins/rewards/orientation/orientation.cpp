// orientation: the paper's orientation reward, Eq. (10) — face the destination, the angle
// being Eqs. (3)-(4)'s between where the drone faces and where the destination lies:
//
//   α1·e^(β1·angle)    if angle ≤ ζo
//   −α2·e^(β2·angle)   otherwise
//
// The env publishes the angle in radians; `unit` says which unit the formula and ζo use.
// Defaults are the paper as printed (Section 6.1.3, the angle "in degrees" of Section 4.3);
// see configs/paper/common.yaml for how the shipped experiments read them.
#include <cmath>
#include <numbers>
#include <vn/plugin.hpp>

namespace {

class Orientation final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("alpha1", 10, "α1: the scale of the reward within the threshold")
        .number("beta1", 1, "β1: the rate in e^(β1·angle) within the threshold")
        .number("alpha2", 10, "α2: the scale of the penalty beyond the threshold")
        .number("beta2", 0.01, "β2: the rate in e^(β2·angle) beyond the threshold")
        .number("zeta", 0.349066, "ζo: the angle threshold, in `unit`", {.min = 0})
        .string("unit", "deg", "unit of the angle in the formula and of zeta", {"deg", "rad"});
  }
  Orientation(const vn::Params& p, const vn::Context&)
      : alpha1_(p.number("alpha1")),
        beta1_(p.number("beta1")),
        alpha2_(p.number("alpha2")),
        beta2_(p.number("beta2")),
        zeta_(p.number("zeta")),
        per_radian_(p.string("unit") == "deg" ? 180 / std::numbers::pi : 1) {}

  std::vector<std::string> required_signals() const override { return {"angle_to_goal"}; }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    // Eq. (10)
    const double angle = signal(now, 0) * per_radian_;
    if (angle <= zeta_) return alpha1_ * std::exp(beta1_ * angle);
    return -alpha2_ * std::exp(beta2_ * angle);
  }

 private:
  double alpha1_, beta1_, alpha2_, beta2_, zeta_, per_radian_;
};

}  // namespace

VN_PLUGIN(Orientation, "orientation", "1.0.0",
          "Eq. (10): α1·e^(β1·angle) within ζo of the destination, else −α2·e^(β2·angle)")
