// upright_bonus: a reward term for the pendulum env — a bonus for every step the pole is
// within `angle` of upright. What a researcher adds to shape a reward, without touching
// vnhost:
//   rewards:
//     - {plugin: env_reward}
//     - {plugin: upright_bonus, weight: 0.5, params: {angle: 0.2}}
#include <cmath>
#include <vn/plugin.hpp>

namespace {

class UprightBonus final : public vn::RewardTerm {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("angle", 0.3, "largest |theta| (rad) that counts as upright", {.min = 0, .max = 3.1416})
        .number("bonus", 1.0, "reward for a step that ends upright");
  }

  UprightBonus(const vn::Params& p, const vn::Context&) : angle_(p.number("angle")), bonus_(p.number("bonus")) {}

  // pendulum publishes theta already normalised to [-pi, pi).
  std::vector<std::string> required_signals() const override { return {"theta"}; }

  double compute(const vn::Signals& now, const vn::Signals&) override {
    return std::abs(signal(now, 0)) <= angle_ ? bonus_ : 0.0;
  }

 private:
  double angle_;
  double bonus_;
};

}  // namespace

VN_PLUGIN(UprightBonus, "upright_bonus", "1.0.0", "a bonus for each step the pendulum is near upright")
