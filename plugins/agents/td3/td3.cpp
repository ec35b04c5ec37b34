// td3: Twin Delayed Deep Deterministic policy gradient (Fujimoto et al. 2018), the paper's
// Algorithm 2 line by line. Twin critics whose minimum is the target, target policy
// smoothing, and an actor and targets updated every policy_freq critic updates. Defaults
// as sfujim/TD3.
#include <algorithm>

#include <vn/actor_critic/actor_critic.hpp>

namespace {

using vn::actor_critic::ActorCritic;
using vn::actor_critic::Stat;
namespace nn = vn::nn;

class Td3 final : public ActorCritic {
 public:
  static vn::Schema schema() {
    return vn::actor_critic::actor_critic_schema()
        .number("policy_noise", 0.2, "std of the target policy smoothing noise, as a fraction of half the action range",
                {.min = 0})
        .number("noise_clip", 0.5, "the smoothing noise is clipped to ±noise_clip (same units)", {.min = 0})
        .integer("policy_freq", 2, "critic updates per actor and target update (Algorithm 2's d)", {.min = 1});
  }

  Td3(const vn::Params& p, const vn::Context& context)
      : ActorCritic(p, context, 2, "td3"),
        policy_noise_(p.number("policy_noise")),
        noise_clip_(p.number("noise_clip")),
        policy_freq_(static_cast<std::uint64_t>(p.integer("policy_freq"))) {}

  std::vector<std::string> stat_names() const override { return stat_names_with("q1_mean"); }

  void learn(vn::ReplayBuffer& buffer, vn::Rng& rng, std::span<double> stats) override {
    if (!sample(buffer, rng)) return;  // lines 2-7
    ++total_it_;
    vn::actor_critic::Learner& critic1 = critic(0);
    vn::actor_critic::Learner& critic2 = critic(1);

    // Lines 8-10: ã = clip(μ′(s′) + clip(N(0, policy_noise), −noise_clip, noise_clip), −1, 1).
    nn::MutableView next_action = next_action_.resize(action_size(), batch_size());
    next_action = actor().target.forward(next_state());
    for (Eigen::Index i = 0; i < next_action.size(); ++i) {
      const double noise = std::clamp(rng.normal(0, policy_noise_), -noise_clip_, noise_clip_);
      next_action(i) = std::clamp(next_action(i) + static_cast<float>(noise), -1.0f, 1.0f);
    }

    // Line 11: q̃′ = min(Q′1(s′, ã), Q′2(s′, ã)).
    const vn::actor_critic::State next_sa = with_action(next_state(), next_action_.view(), next_state_action_);
    next_q_.resize(1, batch_size()) = critic1.target.forward(next_sa).cwiseMin(critic2.target.forward(next_sa));

    // Line 12: q′* = r + γ·(1 − terminated)·q̃′ (γ^k and a k-step r with n_step: vn::Returns).
    const nn::View y = td_target(next_q_.view());

    // Line 13: q̃1 = Q1(s, a), q̃2 = Q2(s, a).
    const vn::actor_critic::State sa = with_action(state(), actions(), state_action_);
    const nn::View q1 = critic1.net.forward(sa);
    const nn::View q2 = critic2.net.forward(sa);

    // Lines 14-21: both critics on the (importance-weighted) squared error; new priorities |q′* − q̃1|.
    stats[Stat::critic_loss] = update_critic(critic1, q1, y) + update_critic(critic2, q2, y);
    update_encoder();  // a shared encoder learns from the critics' loss alone
    if (buffer.prioritized()) update_priorities(buffer, q1, y);
    stats[Stat::q_mean] = q1.mean();  // before the actor update runs critic 1 again, over q1
    stats[Stat::target_mean] = y.mean();

    // Lines 22-28: every policy_freq-th update, the actor on −mean Q1(s, μ(s)), then all targets.
    if (total_it_ % policy_freq_ == 0) {
      actor_loss_ = update_actor(critic1);
      soft_update_targets();
    }
    stats[Stat::actor_loss] = actor_loss_;
    stats[Stat::actor_saturation] = actor_saturation_;
  }

 private:
  double policy_noise_, noise_clip_;
  std::uint64_t policy_freq_;
  nn::Buffer next_action_, next_state_action_, next_q_, state_action_;
};

}  // namespace

VN_PLUGIN(Td3, "td3", "1.2.0", "TD3: twin critics, target policy smoothing, delayed actor updates (Algorithm 2)")
