// What TD3 and DDPG share, which is Algorithm 2 less their differences: the actor μ and
// the critics Q as multi-stream networks (Figure 5), each with its target and its Adam;
// the sampled batch laid out as their inputs; actions scaled between the env's bounds and
// the networks' [−1, 1]; the critic and actor updates; and checkpoints. Options beyond the
// paper: features scaled by running statistics (normalize_features), sampled images shifted
// (image_shift), and one image encoder learnt by the critics instead of conv streams in
// every network (encoder: shared), whose output joins the features of every network.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>
#include <vn/actor_critic/feature_normalizer.hpp>
#include <vn/actor_critic/random_shift.hpp>
#include <vn/nn/adam.hpp>
#include <vn/nn/multi_stream.hpp>
#include <vn/plugin.hpp>

namespace vn::actor_critic {

// The params both agents take, with sfujim/TD3's defaults.
Schema actor_critic_schema();

// The state part of a network's input (s or s′), one column per sample.
using State = nn::MultiStreamNet::Input;

// A network that learns, its target, and its optimiser. The target starts as a copy of
// the network (Algorithm 1, line 8).
struct Learner {
  Learner(const nn::NetworkInputs& inputs, const nn::Architecture& arch, int outputs, nn::OutputActivation activation,
          double lr, Rng& rng);

  nn::MultiStreamNet net;
  nn::MultiStreamNet target;
  nn::Adam adam;
};

// The statistics of a learn() call, their positions in stat_names() named once: an agent
// writes stats[Stat::q_mean], never stats[2].
struct Stat {
  enum : std::size_t { critic_loss, actor_loss, q_mean, target_mean, actor_saturation };
};

class ActorCritic : public Agent {
 public:
  // stat_names() in Stat's order; `q` names the critic value it reports (q_mean, q1_mean).
  static std::vector<std::string> stat_names_with(const std::string& q) {
    return {"critic_loss", "actor_loss", q, "target_mean", "actor_saturation"};
  }

  // μ(s) scaled from [−1, 1] to the env's bounds; the host adds exploration.
  void policy(const Observation& obs, Eigen::VectorXf& action) override;

  // Every network and target, the Adam moments and the counters.
  void save(std::ostream& out) const override;
  void load(std::istream& in) override;

 protected:
  // `name` names the checkpoints and messages; the agent has `critics` critics.
  ActorCritic(const Params& p, const Context& context, int critics, std::string name);

  // Lines 2-7: when the buffer holds a batch, samples one and lays it out as s, a and s′
  // (state(), actions(), next_state(); r and terminated go to td_target()); false when it
  // holds too few.
  bool sample(ReplayBuffer& buffer, Rng& rng);
  const State& state() const { return state_; }
  const State& next_state() const { return next_state_; }
  nn::View actions() const { return actions_.view(); }  // the batch's actions in [−1, 1]

  // The critics' input: `s` with `action` appended to its features, written into `into`.
  State with_action(const State& s, nn::View action, nn::Buffer& into) const;

  // Line 12: q′* = r + γ·(1 − terminated)·q̃′, where q̃′ is the target critics' value of s′.
  nn::View td_target(nn::View next_q);

  // Lines 14-20 for one critic: an Adam step on N⁻¹ Σ λ·(q′* − q̃)², with λ the importance
  // weights when the buffer is prioritised (else 1). Returns the loss.
  double update_critic(Learner& critic, nn::View q, nn::View target);

  // Line 16: the new priorities |q′* − q̃| for the sampled transitions.
  void update_priorities(ReplayBuffer& buffer, nn::View q, nn::View target);

  // Line 23: an Adam step of the actor on −N⁻¹ Σ Q(s, μ(s)), through `critic`, plus the
  // preactivation_penalty its tanh layer adds. Returns −N⁻¹ Σ Q(s, μ(s)).
  double update_actor(Learner& critic);

  // With encoder: shared, after the critics' updates: an Adam step of the image encoder on
  // the sum of the critics' gradients at its output; nothing otherwise.
  void update_encoder();

  // Lines 24-27: θ′ ← τθ + (1 − τ)θ′ for the actor, every critic and a shared encoder.
  void soft_update_targets();

  Learner& actor() { return *actor_; }
  Learner& critic(std::size_t i) { return *critics_[i]; }
  int batch_size() const { return batch_size_; }
  int action_size() const { return static_cast<int>(low_.size()); }

  std::uint64_t total_it_ = 0;  // learn() calls that learned
  double actor_loss_ = 0;       // of the last actor update, reported until the next
  // Of the last actor update, reported until the next: the share of μ(s) over the batch
  // within 1% of a bound of its action, where tanh′ < 0.02 and the actor hardly learns.
  // Near 1, the policy sits at its limits (too high an actor_lr, or a critic that pays for
  // the limits) and may stay there.
  double actor_saturation_ = 0;

 private:
  // s with its images replaced by their encoding: features [encoder(images); features].
  void encode(nn::MultiStreamNet& encoder, State& s, nn::Buffer& into);
  State state_of(const Eigen::MatrixXf& rgb, const Eigen::MatrixXf& depth, const Eigen::MatrixXf& features,
                 nn::Buffer& depth_scaled, nn::Buffer& features_scaled) const;

  std::string name_;
  Logger& log_;
  std::uint64_t saturated_updates_ = 0;  // actor updates in a row with every action at a bound
  int batch_size_;
  double gamma_;
  int n_step_;
  double tau_;
  bool act_with_target_;  // act_with: target
  Eigen::VectorXf low_, high_;
  Eigen::VectorXf to_unit_;  // 2 / (high − low): env actions to [−1, 1]
  float depth_scale_;        // 1 / depth_max: the depth stream sees [0, 1]
  std::unique_ptr<Learner> actor_;
  std::vector<std::unique_ptr<Learner>> critics_;
  std::optional<FeatureNormalizer> normalizer_;  // with normalize_features
  RandomShift shift_;                            // image_shift
  std::unique_ptr<Learner> encoder_;             // with encoder: shared
  int encoding_ = 0;                             // its outputs
  nn::Buffer encoded_, next_encoded_, dz_, obs_encoded_;

  Batch batch_;
  bool weighted_ = false;  // the batch came from a prioritised buffer
  State state_, next_state_;
  nn::Buffer depth_, next_depth_, features_, next_features_, actions_, target_, dq_, td_errors_;
  nn::Buffer policy_state_action_, dactions_;
  nn::Buffer obs_rgb_, obs_depth_, obs_features_;
};

}  // namespace vn::actor_critic
