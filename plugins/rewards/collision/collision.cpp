// collision: the paper's collision reward, Eq. (8) — keep a safe distance from obstacles,
// seen in the depth map:
//
//   ρc               if the drone collided
//   −1 / min(depth)  if min(depth) < ζc
//   λc               otherwise
//
// A min(depth) of 0 — a surface touching the camera — counts as the collision it is.
// Defaults are the paper's constants (Section 6.1.3).
//
// Leaving the world (above max_altitude or past its edges) also pays ρc, unless
// out_of_bounds is false. Eq. (8) names only collisions, but the episode ends there as it
// does in a crash, and without a penalty leaving is an escape from the step penalties: the
// quickstart's TD3 learned to climb out in two steps (return −25) rather than fly on.
#include <vn/plugin.hpp>

namespace {

class Collision final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("lambda", 1, "λc: the reward while the nearest surface is at least zeta away")
        .number("rho", -100, "ρc: the reward of a step that ends in a collision")
        .number("zeta", 2, "ζc: the safe distance (m); nearer surfaces give −1/min(depth)", {.min = 0})
        .boolean("out_of_bounds", true,
                 "a step that leaves the world (the env's out_of_bounds signal) pays ρc as a collision does; "
                 "false: Eq. (8) as printed, where leaving costs nothing");
  }
  Collision(const vn::Params& p, const vn::Context&)
      : lambda_(p.number("lambda")),
        rho_(p.number("rho")),
        zeta_(p.number("zeta")),
        out_of_bounds_(p.boolean("out_of_bounds")) {}

  std::vector<std::string> required_signals() const override {
    if (out_of_bounds_) return {"collided", "min_depth", "out_of_bounds"};
    return {"collided", "min_depth"};
  }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    // Eq. (8)
    if (signal(now, 0) != 0 || (out_of_bounds_ && signal(now, 2) != 0)) return rho_;
    const double min_depth = signal(now, 1);
    if (min_depth >= zeta_) return lambda_;
    // A surface at 0 m touches the camera: that is a collision, where −1/min(depth) would
    // be infinite.
    if (min_depth <= 0) return rho_;
    return -1 / min_depth;
  }

 private:
  double lambda_, rho_, zeta_;
  bool out_of_bounds_;
};

}  // namespace

VN_PLUGIN(Collision, "collision", "1.0.0", "Eq. (8): ρc on collision, −1/min(depth) nearer than ζc, else λc")
