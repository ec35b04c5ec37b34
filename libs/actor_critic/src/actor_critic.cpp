#include <algorithm>
#include <vn/actor_critic/actor_critic.hpp>
#include <vn/nn/init.hpp>
#include <vn/nn/parallel.hpp>
#include <vn/nn/polyak.hpp>
#include <vn/nn/serialize.hpp>

namespace vn::actor_critic {
namespace {

// 2: actor_saturation_ kept, so a resumed run reports what an uninterrupted one does.
// 3: the feature statistics of normalize_features, the shared encoder.
// 4: the feature statistics in double, as learn() keeps them (3 rounded them to float).
constexpr std::uint32_t kCheckpointVersion = 4;
// |tanh| from which an actor output counts as saturated: tanh′ = 1 − tanh² < 0.02.
constexpr float kSaturated = 0.99f;
// Actor updates in a row with every action saturated before the agent says so.
constexpr std::uint64_t kStuckUpdates = 200;

std::vector<int> sizes(const IntList& list) { return {list.begin(), list.end()}; }

nn::Architecture architecture(const Params& p) {
  nn::Architecture arch;
  const IntTable& conv = p.integer_table("conv");
  for (std::size_t i = 0; i < conv.size(); ++i) {
    const IntList& row = conv[i];
    if (row.size() != 3 && row.size() != 4) {
      throw Error("conv layer " + std::to_string(i + 1) + " is " + to_string(ParamValue(row)) +
                  "; write each layer as [out_channels, kernel, stride] or [out_channels, kernel, stride, padding]");
    }
    arch.conv.push_back({static_cast<int>(row[0]), static_cast<int>(row[1]), static_cast<int>(row[2]),
                         row.size() == 4 ? static_cast<int>(row[3]) : 0});
  }
  arch.image_fc = sizes(p.integer_list("image_fc"));
  arch.feature_fc = sizes(p.integer_list("feature_fc"));
  arch.hidden = sizes(p.integer_list("hidden"));
  arch.tanh_penalty = static_cast<float>(p.number("preactivation_penalty"));  // the critics have no tanh
  return arch;
}

nn::NetworkInputs network_inputs(const ObservationSpec& spec, int extra_features) {
  nn::NetworkInputs in;
  if (spec.rgb.present()) in.rgb = {spec.rgb.channels, spec.rgb.height, spec.rgb.width};
  if (spec.depth.present()) in.depth = {spec.depth.channels, spec.depth.height, spec.depth.width};
  in.features = spec.features() + extra_features;
  return in;
}

void rebind(State& s, const State& to) {
  nn::rebind(s.rgb, to.rgb);
  nn::rebind(s.depth, to.depth);
  nn::rebind(s.features, to.features);
}

nn::View view_or_none(const Eigen::MatrixXf& m) { return m.size() ? nn::view(m) : nn::View(nullptr, 0, 0); }

}  // namespace

Schema actor_critic_schema() {
  return Schema{}
      .integer("batch_size", 256, "transitions per update (Algorithm 2's N)", {.min = 1, .max = 65536})
      .number("gamma", 0.99, "discount factor γ", {.min = 0, .max = 1})
      // Not in the paper (1: Algorithm 2 line 12's one-step target). n-step returns (Sutton &
      // Barto 2018, §7.1; 3 in DrQ-v2) carry a reward n decisions back in one update instead
      // of n, at the price of a bias toward the policy that flew the steps (here also the
      // guide's ε-steps). vn::Returns says how a buffer sums them.
      .integer("n_step", 1,
               "rewards the TD target sums before it bootstraps: r_t + γ·r_{t+1} + … + γ^(n−1)·r_{t+n−1} + "
               "γ^n·Q′(s_{t+n}), fewer where the episode ends; 1: the paper's r + γ·Q′(s′)",
               {.min = 1, .max = 1000})
      .number("tau", 0.005, "target update rate τ: θ′ ← τθ + (1 − τ)θ′", {.min = 0, .max = 1})
      // Not in the paper (online: Algorithm 1 line 9's μ(s|θ^μ)). The target actor θ^μ′ is
      // the online one's Polyak average over its last ~1/τ updates (lines 24-27), which TD3
      // keeps for its targets anyway: a policy with less of the last updates' noise in it,
      // as Polyak-averaged weights are in supervised learning. It is the learner's own, no
      // other's. Set for a run it flies training's own steps too; set for `vnhost eval` of
      // a checkpoint it changes only which of the learner's two actors is evaluated.
      .string("act_with", "online",
              "the actor policy() flies: online (the paper's μ) or target (its Polyak average θ′, with the "
              "shared encoder's target)",
              {"online", "target"})
      .number("actor_lr", 3e-4, "Adam learning rate of the actor", {.min = 0})
      .number("critic_lr", 3e-4, "Adam learning rate of the critics", {.min = 0})
      // Not in the paper nor in sfujim/TD3 (0 is their reading). Without it the paper's image
      // network drives every action to a bound within a few dozen updates, where tanh′ ≈ 0
      // and the actor stops learning (learn.csv: actor_saturation 1 from episode ~70 of the
      // quickstart); 0.1 keeps it at 0 there, lets the one-step conformance task through the
      // conv streams pass, and leaves pendulum TD3 where it was (eval −119.5 against −120.5).
      .number("preactivation_penalty", 0.1,
              "λ of λ·mean‖z‖² on the actor's outputs z before their tanh, added to the actor's loss: keeps "
              "actions out of tanh's flat ends, where the actor stops learning; 0: none, as in the paper and "
              "sfujim/TD3",
              {.min = 0})
      // Not in the paper nor in sfujim/TD3, whose features enter raw (false). See
      // feature_normalizer.hpp for why the drone's features need it.
      .boolean("normalize_features", false,
               "scale each state feature by its running mean and std (from the sampled batches; frozen when "
               "learning stops, as in evaluation), clipped to ±10; false: the features enter the networks raw")
      // Not in the paper nor in sfujim/TD3 (0). See random_shift.hpp.
      .integer("image_shift", 0,
               "DrQ's augmentation: each sampled image shifted by up to this many pixels in x and y (edges "
               "repeated); 0: none, as in the paper",
               {.min = 0, .max = 32})
      // Figure 5 gives every network its own conv streams (separate). shared is DrQ-v2's and
      // SAC-AE's design: one conv stack per image stream, learnt through the critics' loss;
      // the actor reads its output with the gradient stopped; its target follows by Polyak.
      .string("encoder", "separate",
              "separate: the actor, each critic and each target have their own conv streams (Figure 5); shared: "
              "one image encoder trained by the critics, read by the actor without its gradient",
              {"separate", "shared"})
      .integer("encoder_features", 50, "with encoder: shared, the size of the image encoding (tanh outputs)",
               {.min = 1, .max = 4096})
      .boolean("actor_images", true,
               "the actor sees the images (Figure 5); false: the features alone, the critics both")
      .integer_table("conv", {{32, 8, 4}, {64, 4, 2}, {64, 3, 1}, {64, 3, 1}},
                     "conv layers of the RGB and the depth stream, each [out_channels, kernel, stride] or "
                     "[out_channels, kernel, stride, padding], each followed by ReLU (unused without images)",
                     {.min = 0, .max = 4096})
      .integer_list("image_fc", {256, 256, 256},
                    "fully connected layers of each image stream after its flatten (FC1-FC3 of Figure 5)",
                    {.min = 1, .max = 8192})
      .integer_list("feature_fc", {},
                    "fully connected layers of the feature stream (the critic's features include the action); "
                    "none: the features go to FC4 as they are",
                    {.min = 1, .max = 8192})
      .integer_list("hidden", {256, 256},
                    "fully connected layers from FC4, where the streams are concatenated, to the output layer; "
                    "without images this is the whole MLP",
                    {.min = 1, .max = 8192})
      .integer("threads", 1,
               "threads for the network math; more help only on cores nothing else uses, since every product "
               "waits for its slowest thread; 0: OMP_NUM_THREADS, or one per core",
               {.min = 0});
}

Learner::Learner(const nn::NetworkInputs& inputs, const nn::Architecture& arch, int outputs,
                 nn::OutputActivation activation, double lr, Rng& rng)
    : net(inputs, arch, outputs, activation),
      target(inputs, arch, outputs, activation),
      adam(net.parameters(), {.lr = lr}) {
  nn::init_default(net.parameters(), rng);
  nn::copy_parameters(target.parameters(), net.parameters());
}

ActorCritic::ActorCritic(const Params& p, const Context& context, int critics, std::string name)
    : name_(std::move(name)),
      log_(context.log),
      batch_size_(static_cast<int>(p.integer("batch_size"))),
      gamma_(p.number("gamma")),
      n_step_(static_cast<int>(p.integer("n_step"))),
      tau_(p.number("tau")),
      act_with_target_(p.string("act_with") == "target"),
      low_(context.action.low),
      high_(context.action.high),
      to_unit_(2.0f / (high_ - low_).array()),
      depth_scale_(context.observation.depth_max > 0 ? 1.0f / context.observation.depth_max : 0.0f),
      shift_(static_cast<int>(p.integer("image_shift")), context.observation.rgb, context.observation.depth) {
  const ObservationSpec& obs = context.observation;
  if (context.action.size() < 1) throw Error("the env declares no actions; " + name_ + " needs at least one");
  if (obs.depth.present() && obs.depth_max <= 0) {
    throw Error("the env has a depth image but declares no depth_max, which " + name_ + " scales depth by");
  }
  nn::set_threads(static_cast<int>(p.integer("threads")));
  const nn::Architecture arch = architecture(p);
  const int actions = context.action.size();
  if (p.boolean("normalize_features")) normalizer_.emplace(obs.features());
  Rng rng(context.seed);
  const bool images = obs.rgb.present() || obs.depth.present();
  if (images && p.string("encoder") == "shared") {
    encoding_ = static_cast<int>(p.integer("encoder_features"));
    nn::Architecture conv_only = arch;
    conv_only.hidden.clear();
    conv_only.feature_fc.clear();
    conv_only.tanh_penalty = 0;
    nn::NetworkInputs in = network_inputs(obs, 0);
    in.features = 0;
    encoder_ =
        std::make_unique<Learner>(in, conv_only, encoding_, nn::OutputActivation::tanh, p.number("critic_lr"), rng);
  }
  // With a shared encoder every network reads [encoding; features] and no image.
  const auto inputs = [&](int extra) {
    nn::NetworkInputs in = network_inputs(obs, extra);
    if (encoder_) {
      in.rgb = in.depth = {0, 0, 0};
      in.features += encoding_;
    }
    return in;
  };
  // Actor: s → μ(s) in [−1, 1]; critics: (s, a) → Q, the action entering with the features.
  nn::NetworkInputs actor_inputs = inputs(0);
  if (!p.boolean("actor_images")) actor_inputs.rgb = actor_inputs.depth = {0, 0, 0};
  actor_ =
      std::make_unique<Learner>(actor_inputs, arch, actions, nn::OutputActivation::tanh, p.number("actor_lr"), rng);
  for (int i = 0; i < critics; ++i) {
    critics_.push_back(
        std::make_unique<Learner>(inputs(actions), arch, 1, nn::OutputActivation::none, p.number("critic_lr"), rng));
  }
}

State ActorCritic::state_of(const Eigen::MatrixXf& rgb, const Eigen::MatrixXf& depth, const Eigen::MatrixXf& features,
                            nn::Buffer& depth_scaled, nn::Buffer& features_scaled) const {
  State s;
  nn::rebind(s.rgb, view_or_none(rgb));
  if (depth.size()) {
    depth_scaled.resize(depth.rows(), depth.cols()) = depth * depth_scale_;
    nn::rebind(s.depth, depth_scaled.view());
  }
  if (normalizer_ && features.size())
    nn::rebind(s.features, normalizer_->apply(nn::view(features), features_scaled));
  else
    nn::rebind(s.features, view_or_none(features));
  return s;
}

bool ActorCritic::sample(ReplayBuffer& buffer, Rng& rng) {
  if (buffer.size() < static_cast<std::size_t>(batch_size_)) return false;  // line 2
  buffer.sample(batch_size_, rng, batch_, Returns{n_step_, static_cast<float>(gamma_)});  // line 3
  weighted_ = buffer.prioritized();                                         // lines 4-6: batch_.weights
  if (shift_.active()) {
    shift_.apply(batch_.rgb, batch_.depth, rng);
    shift_.apply(batch_.next_rgb, batch_.next_depth, rng);
  }
  if (normalizer_ && batch_.features.size()) normalizer_->update(nn::view(batch_.features));
  rebind(state_, state_of(batch_.rgb, batch_.depth, batch_.features, depth_, features_));  // line 7
  rebind(next_state_, state_of(batch_.next_rgb, batch_.next_depth, batch_.next_features, next_depth_, next_features_));
  if (encoder_) {
    encode(encoder_->net, state_, encoded_);  // with its gradient, for update_encoder()
    encode(encoder_->target, next_state_, next_encoded_);
    dz_.resize(encoding_, batch_size_).setZero();
  }
  actions_.resize(batch_.actions.rows(), batch_.actions.cols()) =
      ((batch_.actions.colwise() - low_).array().colwise() * to_unit_.array() - 1.0f).matrix();
  return true;
}

void ActorCritic::encode(nn::MultiStreamNet& encoder, State& s, nn::Buffer& into) {
  const nn::View z = encoder.forward(s);
  const Eigen::Index features = s.features.rows();
  nn::MutableView out = into.resize(encoding_ + features, z.cols());
  out.topRows(encoding_) = z;
  if (features) out.bottomRows(features) = s.features;
  nn::rebind(s.rgb, nn::View(nullptr, 0, 0));
  nn::rebind(s.depth, nn::View(nullptr, 0, 0));
  nn::rebind(s.features, into.view());
}

State ActorCritic::with_action(const State& s, nn::View action, nn::Buffer& into) const {
  const Eigen::Index features = s.features.rows();
  nn::MutableView sa = into.resize(features + action.rows(), action.cols());
  if (features) sa.topRows(features) = s.features;
  sa.bottomRows(action.rows()) = action;
  State out = s;
  nn::rebind(out.features, into.view());
  return out;
}

nn::View ActorCritic::td_target(nn::View next_q) {
  target_.resize(1, next_q.cols()).array() =
      batch_.rewards.array() + batch_.discounts.array() * (1.0f - batch_.terminated.array()) * next_q.array();
  return target_.view();
}

double ActorCritic::update_critic(Learner& critic, nn::View q, nn::View target) {
  const auto n = static_cast<float>(q.cols());
  nn::MutableView dq = dq_.resize(1, q.cols());
  dq = q - target;
  double loss = 0;
  if (weighted_) {
    loss = (batch_.weights.array() * dq.array().square()).sum() / n;
    dq.array() *= batch_.weights.array() * (2.0f / n);
  } else {
    loss = dq.squaredNorm() / n;
    dq *= 2.0f / n;
  }
  critic.net.backward(dq_.view(), true, encoder_ != nullptr);
  if (encoder_) dz_.map() += critic.net.feature_grad().topRows(encoding_);
  critic.adam.step();
  return loss;
}

void ActorCritic::update_priorities(ReplayBuffer& buffer, nn::View q, nn::View target) {
  nn::MutableView errors = td_errors_.resize(1, q.cols());
  errors = (target - q).cwiseAbs();
  buffer.update_priorities(batch_.indices, std::span<const float>(errors.data(), static_cast<std::size_t>(q.cols())));
}

double ActorCritic::update_actor(Learner& critic) {
  const nn::View mu = actor_->net.forward(state_);
  actor_saturation_ = (mu.array().abs() >= kSaturated).cast<double>().mean();
  // A policy pinned at its limits gets under 2% of its gradient through tanh, and may stay
  // there whatever the critic learns later: a user should hear of it, not find it in a CSV.
  saturated_updates_ = actor_saturation_ == 1 ? saturated_updates_ + 1 : 0;
  if (saturated_updates_ == kStuckUpdates) {
    log_.warn(name_ + ": every action of the actor has been within 1% of its bounds for " +
              std::to_string(kStuckUpdates) +
              " updates (actor_saturation 1 in learn.csv): its tanh outputs are saturated and it learns at under 2% "
              "of its rate, so the policy may stay at its limits; a larger agent.params.preactivation_penalty keeps it "
              "off them");
  }
  const nn::View q = critic.net.forward(with_action(state_, mu, policy_state_action_));
  const double loss = -q.mean();
  dq_.resize(1, q.cols()).setConstant(-1.0f / static_cast<float>(q.cols()));
  critic.net.backward(dq_.view(), false, true);  // dQ/da only: the critic does not learn here
  dactions_.resize(mu.rows(), mu.cols()) = critic.net.feature_grad().bottomRows(mu.rows());
  actor_->net.backward(dactions_.view(), true, false);
  actor_->adam.step();
  return loss;
}

void ActorCritic::update_encoder() {
  if (!encoder_) return;
  encoder_->net.backward(dz_.view(), true, false);
  encoder_->adam.step();
}

void ActorCritic::soft_update_targets() {
  const auto tau = static_cast<float>(tau_);
  if (encoder_) nn::polyak_update(encoder_->target.parameters(), encoder_->net.parameters(), tau);
  nn::polyak_update(actor_->target.parameters(), actor_->net.parameters(), tau);
  for (auto& c : critics_) nn::polyak_update(c->target.parameters(), c->net.parameters(), tau);
}

void ActorCritic::policy(const Observation& obs, Eigen::VectorXf& action) {
  State s;
  if (!obs.rgb.data.empty()) {
    nn::MutableView rgb = obs_rgb_.resize(static_cast<Eigen::Index>(obs.rgb.data.size()), 1);
    for (Eigen::Index i = 0; i < rgb.size(); ++i) rgb(i) = rgb_unit(obs.rgb.data[static_cast<std::size_t>(i)]);
    nn::rebind(s.rgb, obs_rgb_.view());
  }
  if (!obs.depth.data.empty()) {
    const Eigen::Map<const Eigen::VectorXf> depth(obs.depth.data.data(),
                                                  static_cast<Eigen::Index>(obs.depth.data.size()));
    obs_depth_.resize(depth.size(), 1) = depth * depth_scale_;
    nn::rebind(s.depth, obs_depth_.view());
  }
  if (obs.features.size()) {
    const nn::View features(obs.features.data(), obs.features.size(), 1);
    nn::rebind(s.features, normalizer_ ? normalizer_->apply(features, obs_features_) : features);
  }
  if (encoder_) encode(act_with_target_ ? encoder_->target : encoder_->net, s, obs_encoded_);
  const nn::View u = (act_with_target_ ? actor_->target : actor_->net).forward(s);
  action = (low_.array() + (u.col(0).array() + 1.0f) * 0.5f * (high_ - low_).array())
               .cwiseMax(low_.array())
               .cwiseMin(high_.array());
}

void ActorCritic::save(std::ostream& out) const {
  nn::StateWriter w(out, name_, kCheckpointVersion);
  w.put(total_it_);
  w.put(actor_loss_);
  w.put(actor_saturation_);
  const auto learner = [&](const Learner& l) {
    w.put(l.net.parameters());
    w.put(l.target.parameters());
    l.adam.save(w);
  };
  learner(*actor_);
  for (const auto& c : critics_) learner(*c);
  w.put(static_cast<std::uint64_t>(normalizer_.has_value()));
  if (normalizer_) normalizer_->save(w);
  w.put(static_cast<std::uint64_t>(encoder_ != nullptr));
  if (encoder_) learner(*encoder_);
  w.finish();
}

void ActorCritic::load(std::istream& in) {
  nn::StateReader r(in, name_, kCheckpointVersion);
  total_it_ = r.u64();
  actor_loss_ = r.f64();
  actor_saturation_ = r.f64();
  const auto learner = [&](Learner& l) {
    r.get(l.net.parameters());
    r.get(l.target.parameters());
    l.adam.load(r);
  };
  learner(*actor_);
  for (auto& c : critics_) learner(*c);
  if ((r.u64() != 0) != normalizer_.has_value()) {
    throw Error(name_ + ": the checkpoint was written with normalize_features " + (normalizer_ ? "false" : "true") +
                "; resume it with the setting it was trained with");
  }
  if (normalizer_) normalizer_->load(r);
  if ((r.u64() != 0) != (encoder_ != nullptr)) {
    throw Error(name_ + ": the checkpoint was written with encoder " + (encoder_ ? "separate" : "shared") +
                "; resume it with the encoder it was trained with");
  }
  if (encoder_) learner(*encoder_);
  r.finish();
}

}  // namespace vn::actor_critic
