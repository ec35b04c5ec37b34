// pendulum: Gymnasium's Pendulum-v1, exactly, for fast checks of agents and the host.
//
// Swing a pendulum up and keep it upright with a torque in [-2, 2]. The reward is
// -(angle_normalize(θ)² + 0.1·θ̇² + 0.001·u²) on the state before the step, published as
// the signal `reward` (the env_reward term passes it on). No terminal state: episodes end
// at run.max_steps (Gymnasium: 200).
#include <cmath>
#include <numbers>
#include <vn/plugin.hpp>

namespace {

// Into [-π, π), as Gymnasium's ((x + π) % 2π) − π with Python's non-negative modulo.
double angle_normalize(double x) {
  constexpr double pi = std::numbers::pi;
  double r = std::fmod(x + pi, 2 * pi);
  if (r < 0) r += 2 * pi;
  return r - pi;
}

class Pendulum final : public vn::Environment {
 public:
  static vn::Schema schema() {
    return vn::Schema{}
        .number("max_speed", 8.0, "limit of the angular velocity (rad/s)", {.min = 0})
        .number("max_torque", 2.0, "action bound (N·m)", {.min = 0})
        .number("dt", 0.05, "time step (s)", {.min = 0})
        .number("g", 10.0, "gravity (m/s²)")
        .number("m", 1.0, "mass (kg)", {.min = 0})
        .number("l", 1.0, "length (m)", {.min = 0});
  }

  Pendulum(const vn::Params& p, const vn::Context&)
      : max_speed_(p.number("max_speed")),
        max_torque_(p.number("max_torque")),
        dt_(p.number("dt")),
        g_(p.number("g")),
        m_(p.number("m")),
        l_(p.number("l")) {
    spec_.feature_names = {"cos_theta", "sin_theta", "theta_dot"};
    action_.names = {"torque"};
    action_.low = Eigen::VectorXf::Constant(1, static_cast<float>(-max_torque_));
    action_.high = Eigen::VectorXf::Constant(1, static_cast<float>(max_torque_));
  }

  const vn::ObservationSpec& observation_spec() const override { return spec_; }
  const vn::ActionSpec& action_spec() const override { return action_; }
  const std::vector<std::string>& signal_names() const override { return signals_; }

  void reset(std::uint64_t seed, vn::EnvStep& out) override {
    vn::Rng rng(seed);
    theta_ = rng.uniform(-std::numbers::pi, std::numbers::pi);
    theta_dot_ = rng.uniform(-1.0, 1.0);
    observe(out, 0.0);
  }

  void step(const Eigen::VectorXf& action, vn::EnvStep& out) override {
    const double u = std::clamp(static_cast<double>(action[0]), -max_torque_, max_torque_);
    const double th = angle_normalize(theta_);
    const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
    double new_theta_dot = theta_dot_ + (3 * g_ / (2 * l_) * std::sin(theta_) + 3.0 / (m_ * l_ * l_) * u) * dt_;
    new_theta_dot = std::clamp(new_theta_dot, -max_speed_, max_speed_);
    theta_ += new_theta_dot * dt_;
    theta_dot_ = new_theta_dot;
    observe(out, -cost);
  }

 private:
  void observe(vn::EnvStep& out, double reward) const {
    out.obs.features << static_cast<float>(std::cos(theta_)), static_cast<float>(std::sin(theta_)),
        static_cast<float>(theta_dot_);
    out.signals[0] = reward;
    out.signals[1] = angle_normalize(theta_);
    out.signals[2] = theta_dot_;
    out.terminated = false;
  }

  double max_speed_, max_torque_, dt_, g_, m_, l_;
  double theta_ = 0, theta_dot_ = 0;
  vn::ObservationSpec spec_;
  vn::ActionSpec action_;
  std::vector<std::string> signals_{"reward", "theta", "theta_dot"};
};

}  // namespace

VN_PLUGIN(Pendulum, "pendulum", "1.0.0", "Gymnasium Pendulum-v1: swing up and balance, reward as a signal")
