// ddpg: Deep Deterministic Policy Gradient as the TD3 paper's "our DDPG" (sfujim/TD3's
// OurDDPG.py): Algorithm 2 with one critic, the target actor's action as it is, and the
// actor and targets updated on every step. policy_freq delays them as TD3 does (d critic
// updates per actor update): the TD3 paper's "DDPG + DP" ablation, and what lets a config that
// sets TD3's d = 1 switch to ddpg with one --set (1, the default, is "our DDPG").
#include <vn/actor_critic/actor_critic.hpp>

namespace {

using vn::actor_critic::ActorCritic;
using vn::actor_critic::Stat;
namespace nn = vn::nn;

class Ddpg final : public ActorCritic {
 public:
  static vn::Schema schema() {
    return vn::actor_critic::actor_critic_schema().integer(
        "policy_freq", 1, "critic updates per actor and target update (Algorithm 2's d; TD3's delay)", {.min = 1});
  }

  Ddpg(const vn::Params& p, const vn::Context& context)
      : ActorCritic(p, context, 1, "ddpg"), policy_freq_(static_cast<std::uint64_t>(p.integer("policy_freq"))) {}

  std::vector<std::string> stat_names() const override { return stat_names_with("q_mean"); }

  void learn(vn::ReplayBuffer& buffer, vn::Rng& rng, std::span<double> stats) override {
    if (!sample(buffer, rng)) return;  // lines 2-7
    ++total_it_;
    vn::actor_critic::Learner& q = critic(0);

    // Lines 8 and 11, without smoothing noise or a second critic: q̃′ = Q′(s′, μ′(s′)).
    const nn::View next_action = actor().target.forward(next_state());
    const nn::View next_q = q.target.forward(with_action(next_state(), next_action, next_state_action_));

    // Line 12: q′* = r + γ·(1 − terminated)·q̃′.
    const nn::View y = td_target(next_q);

    // Line 13: q̃ = Q(s, a).
    const nn::View current_q = q.net.forward(with_action(state(), actions(), state_action_));

    // Lines 14-21 with one critic: the (importance-weighted) squared error; priorities |q′* − q̃|.
    stats[Stat::critic_loss] = update_critic(q, current_q, y);
    update_encoder();  // a shared encoder learns from the critics' loss alone
    if (buffer.prioritized()) update_priorities(buffer, current_q, y);
    stats[Stat::q_mean] = current_q.mean();  // before the actor update runs the critic again, over current_q
    stats[Stat::target_mean] = y.mean();

    // Lines 22-28, every step by default: the actor on −mean Q(s, μ(s)), then the targets.
    if (total_it_ % policy_freq_ == 0) {
      actor_loss_ = update_actor(q);
      soft_update_targets();
    }
    stats[Stat::actor_loss] = actor_loss_;
    stats[Stat::actor_saturation] = actor_saturation_;
  }

 private:
  std::uint64_t policy_freq_;
  nn::Buffer next_state_action_, state_action_;
};

}  // namespace

VN_PLUGIN(Ddpg, "ddpg", "1.2.0",
          "DDPG as the TD3 paper's \"our DDPG\": one critic, actor and targets updated every step")
