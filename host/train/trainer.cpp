#include "train/trainer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "experiment/seed_streams.hpp"

namespace vn::host {
namespace {

std::ptrdiff_t position(const std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : it - names.begin();
}

// The env writes every field of the EnvStep it is handed (vn/environment.hpp), which the
// loop reuses from step to step. A debug build hands it one with every field spoiled, so
// that a field an env forgets shows at once (a NaN the finite checks name, or an episode
// that ends at every step) instead of as a stale value from an earlier step.
void poison([[maybe_unused]] EnvStep& out) {
#ifndef NDEBUG
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  out.obs.features.setConstant(nan);
  std::fill(out.obs.depth.data.begin(), out.obs.depth.data.end(), nan);
  std::fill(out.obs.rgb.data.begin(), out.obs.rgb.data.end(), std::uint8_t{0xA5});
  std::fill(out.signals.begin(), out.signals.end(), std::numeric_limits<double>::quiet_NaN());
  out.terminated = true;
#endif
}

}  // namespace

std::uint64_t train_episode_seed(std::uint64_t run_seed, std::int64_t index) {
  return derive_seed(run_seed, seed_stream::train_episodes, static_cast<std::uint64_t>(index));
}

std::uint64_t eval_episode_seed(std::uint64_t run_seed, std::int64_t index) {
  return derive_seed(run_seed, seed_stream::eval_episodes, static_cast<std::uint64_t>(index));
}

std::optional<std::uint64_t> train_world(const RunSettings& run, std::int64_t index) {
  const WorldRange& r = run.train_worlds;
  if (r.empty()) return std::nullopt;
  return r.first + derive_seed(run.seed, seed_stream::train_worlds, static_cast<std::uint64_t>(index)) % r.count;
}

std::optional<std::uint64_t> eval_world(const RunSettings& run, std::int64_t index) {
  const WorldRange& r = run.eval_worlds;
  if (r.empty()) return std::nullopt;
  return r.first + static_cast<std::uint64_t>(index) % r.count;
}

Trainer::Trainer(Experiment& experiment)
    : ex_(experiment),
      exploration_(experiment.spec.exploration, experiment.env->action_spec()),
      checks_(experiment),
      explore_rng_(derive_seed(experiment.spec.run.seed, seed_stream::explore)),
      learn_rng_(derive_seed(experiment.spec.run.seed, seed_stream::learn)),
      stack_(experiment.env->observation_spec(), static_cast<int>(experiment.spec.run.frame_stack)),
      action_(experiment.env->action_spec().size()),
      stats_(experiment.agent->stat_names().size()),
      reached_signal_(position(experiment.env->signal_names(), "reached")),
      collided_signal_(position(experiment.env->signal_names(), "collided")),
      out_of_bounds_signal_(position(experiment.env->signal_names(), "out_of_bounds")) {
  for (EnvStep& step : steps_) experiment.env->prepare_step(step);
  if (stack_.active()) {
    for (Observation& view : seen_) view.resize(stack_.spec());
  }
}

// What the agent, the guide and the buffer see of an env step: its observation, or with
// frames stacked the stack it tops, in seen_[slot].
const Observation& Trainer::observed(const EnvStep& step, std::size_t slot) {
  if (!stack_.active()) return step.obs;
  stack_.push(step.obs, seen_[slot]);
  return seen_[slot];
}

double Trainer::elapsed() const {
  return elapsed_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

TrainerState Trainer::state() const {
  TrainerState s{totals_, explore_rng_.state(), learn_rng_.state(), curriculum_};
  s.totals.wall_time_s = elapsed();
  return s;
}

void Trainer::restore(const TrainerState& state) {
  totals_ = state.totals;
  elapsed_before_ = state.totals.wall_time_s;
  explore_rng_.set_state(state.explore_rng);
  learn_rng_.set_state(state.learn_rng);
  curriculum_ = state.curriculum;
  const std::size_t stages = std::max<std::size_t>(1, ex_.spec.run.curriculum.size());
  if (curriculum_.stage() >= stages) {
    throw Error(fmt::format("the checkpoint's curriculum is at stage {}, and run.curriculum has {}: resume with the "
                            "run's own curriculum (its config.yaml), or start the run again",
                            curriculum_.stage_starts.size(), stages));
  }
}

// build_experiment made sure the env has difficulties when the run has a curriculum.
void Trainer::set_difficulty(double level) {
  if (ex_.spec.run.curriculum.empty()) return;
  plugin_call(checks_.env(), "set_difficulty()", [&] { ex_.env->set_difficulty(level); });
}

// A curriculum moves to its next stage after a window of training episodes that reached
// run.curriculum_promote, and judges window after window until one does.
void Trainer::judge_curriculum(const EpisodeResult& result) {
  const RunSettings& run = ex_.spec.run;
  const std::size_t stage = curriculum_.stage();
  if (stage + 1 >= run.curriculum.size()) return;  // the last stage holds
  ++curriculum_.window_episodes;
  curriculum_.window_successes += result.success;
  if (curriculum_.window_episodes < run.curriculum_window) return;
  const double rate =
      static_cast<double>(curriculum_.window_successes) / static_cast<double>(curriculum_.window_episodes);
  curriculum_.window_episodes = curriculum_.window_successes = 0;
  if (rate < run.curriculum_promote) return;
  curriculum_.stage_starts.push_back(result.episode + 1);
  set_difficulty(run.curriculum[stage + 1]);
  ex_.log->info(fmt::format("curriculum: stage {} of {} (difficulty {}) from training episode {}, after {:.0f}% "
                            "success in episodes {}-{}",
                            stage + 2, run.curriculum.size(), run.curriculum[stage + 1], result.episode + 1,
                            100 * rate, result.episode - run.curriculum_window + 1, result.episode));
}

double Trainer::reward(const Signals& now, const Signals& before, std::vector<double>& term_sums) {
  double r = 0;
  for (std::size_t i = 0; i < ex_.rewards.size(); ++i) {
    const WeightedTerm& w = ex_.rewards[i];
    const double term =
        plugin_call(checks_.reward_term_plugin(i), "compute()", [&] { return w.term->compute(now, before); });
    checks_.reward_term(i, term);
    term_sums[i] += term;
    r += w.weight * term;  // Eq. (12)
  }
  checks_.reward(r);
  return r;
}

// Lines 14-16: the policy's action, or on an ε-step the guide's or a random one; in
// training, noise and clipping.
void Trainer::act(const Observation& obs, bool explores, bool training) {
  if (!explores) {
    plugin_call(checks_.agent(), "policy()", [&] { ex_.agent->policy(obs, action_); });
    checks_.action(action_, checks_.agent());
  } else if (ex_.guide) {
    plugin_call(checks_.guide(), "policy()", [&] { ex_.guide->policy(obs, action_); });
    checks_.action(action_, checks_.guide());
  } else {
    exploration_.random_action(action_, explore_rng_);
  }
  if (training) exploration_.add_noise_and_clip(action_, explore_rng_);
}

// Lines 10-12: the episode's world and first observation, and the policies' and reward
// terms' episode state.
void Trainer::begin_episode(std::uint64_t seed, std::optional<std::uint64_t> world, bool training, EnvStep& first) {
  Environment& env = *ex_.env;
  // build_experiment made sure the env draws worlds when the run asks for them.
  if (world) plugin_call(checks_.env(), "select_world()", [&] { env.select_world(*world); });
  poison(first);
  plugin_call(checks_.env(), "reset()", [&] { env.reset(seed, first); });
  checks_.env_wrote(first, "reset");
  const std::uint64_t policy_seed = derive_seed(seed, seed_stream::episode_policy);
  plugin_call(checks_.agent(), "begin_episode()", [&] { ex_.agent->begin_episode(policy_seed); });
  if (training && ex_.guide) {
    plugin_call(checks_.guide(), "begin_episode()", [&] { ex_.guide->begin_episode(policy_seed); });
  }
  for (std::size_t i = 0; i < ex_.rewards.size(); ++i) {
    plugin_call(checks_.reward_term_plugin(i), "reset()", [&] { ex_.rewards[i].term->reset(); });
  }
}

// Line 22, every train_freq-th training step (once the buffer holds learn_start), gradient_steps times.
void Trainer::learn(EpisodeResult& result) {
  const RunSettings& run = ex_.spec.run;
  if (ex_.buffer->size() < static_cast<std::size_t>(run.learn_start) || totals_.steps % run.train_freq != 0) return;
  for (std::int64_t g = 0; g < run.gradient_steps; ++g) {
    plugin_call(checks_.agent(), "learn()", [&] { ex_.agent->learn(*ex_.buffer, learn_rng_, stats_); });
    checks_.learn_stats(stats_);
    for (std::size_t i = 0; i < stats_.size(); ++i) result.learn_stats[i] += stats_[i];
    ++result.learn_calls;
    ++totals_.learn_calls;
  }
}

// The outcome the env's last signals say, and the learn statistics averaged over the
// episode's calls.
void Trainer::end_episode(const EnvStep& last, bool training, EpisodeResult& result) const {
  const Signals& signals = last.signals;
  if (reached_signal_ >= 0) result.success = signals[static_cast<std::size_t>(reached_signal_)] != 0;
  if (collided_signal_ >= 0) result.collided = signals[static_cast<std::size_t>(collided_signal_)] != 0;
  if (out_of_bounds_signal_ >= 0) {
    result.out_of_bounds = signals[static_cast<std::size_t>(out_of_bounds_signal_)] != 0;
  }
  for (double& stat : result.learn_stats) {
    stat = result.learn_calls > 0 ? stat / static_cast<double>(result.learn_calls) : NAN;
  }
  result.total_steps = training ? totals_.steps : 0;
  result.wall_time_s = elapsed();
}

EpisodeResult Trainer::run_episode(std::int64_t episode, std::uint64_t seed, std::optional<std::uint64_t> world,
                                   double epsilon, Mode mode, std::int64_t step_budget, const RunObservers& observers) {
  const RunSettings& run = ex_.spec.run;
  const bool training = mode == Mode::train;
  EpisodeResult result;
  result.episode = episode;
  result.epsilon = epsilon;
  result.world_seed = world;
  result.terms.assign(ex_.rewards.size(), 0.0);
  result.learn_stats.assign(stats_.size(), 0.0);

  EnvStep* now = &steps_[0];
  EnvStep* next = &steps_[1];
  checks_.at(episode, 0, !training);
  begin_episode(seed, world, training, *now);
  stack_.reset();
  std::size_t slot = 0;
  const Observation* seen = &observed(*now, slot);
  for (RunObserver* o : observers) o->on_step(episode, 0, *now, false);

  const std::int64_t limit = std::min(run.max_steps, step_budget);
  // ε per step (line 14), or once for the whole episode (exploration.epsilon_per: episode).
  const bool whole_episode = training && exploration_.per_episode();
  const bool episode_explores = whole_episode && exploration_.explores(epsilon, explore_rng_);
  const auto explores = [&] {
    if (!training) return false;
    return whole_episode ? episode_explores : exploration_.explores(epsilon, explore_rng_);
  };
  double discount = 1;
  for (std::int64_t t = 1;; ++t) {
    checks_.at(episode, t, !training);
    act(*seen, explores(), training);  // lines 14-16

    poison(*next);
    plugin_call(checks_.env(), "step()", [&] { ex_.env->step(action_, *next); });  // lines 17-18
    checks_.env_wrote(*next, "step");
    const double r = reward(next->signals, now->signals, result.terms);  // line 19
    result.total_return += r;
    result.discounted_return += discount * r;
    discount *= run.discount;

    const Observation* seen_next = &observed(*next, 1 - slot);
    const bool terminated = next->terminated;
    const bool truncated = !terminated && t >= limit;
    for (RunObserver* o : observers) o->on_step(episode, t, *next, terminated || truncated);
    if (training) {
      const bool ends = terminated || (truncated && run.time_limit_ends_task);  // run.time_limit
      plugin_call(checks_.buffer(), "add()", [&] {                             // line 20
        ex_.buffer->add({*seen, action_, static_cast<float>(r), *seen_next, ends, truncated && !ends});
      });
      ++totals_.steps;
      learn(result);
    }
    std::swap(now, next);  // line 21
    seen = seen_next;
    slot = 1 - slot;
    if (terminated || truncated) {
      result.steps = t;
      break;
    }
  }
  end_episode(*now, training, result);
  // Before the observers: a checkpoint written in on_episode counts this episode's judgement.
  if (training) judge_curriculum(result);
  for (RunObserver* o : observers) o->on_episode(result);
  return result;
}

TrainingTotals Trainer::train(const RunObservers& observers, const std::function<bool()>& stop) {
  start_ = std::chrono::steady_clock::now();
  const RunSettings& run = ex_.spec.run;
  auto more_episodes = [&] { return run.episodes == 0 || totals_.episodes < run.episodes; };
  auto more_steps = [&] { return run.total_steps == 0 || totals_.steps < run.total_steps; };
  set_difficulty(curriculum_.difficulty(run.curriculum));
  while (more_episodes() && more_steps() && !(stop && stop())) {  // line 9
    const std::int64_t budget = run.total_steps == 0 ? run.max_steps : run.total_steps - totals_.steps;
    const std::int64_t index = totals_.episodes++;
    run_episode(index + 1, train_episode_seed(run.seed, index), train_world(run, index), exploration_.epsilon(index),
                Mode::train, budget, observers);
  }
  totals_.wall_time_s = elapsed();
  for (RunObserver* o : observers) o->on_training_end();
  return totals_;
}

std::vector<EpisodeResult> Trainer::evaluate(std::int64_t episodes, const RunObservers& observers) {
  // Evaluation episodes time themselves from their start; training's clock, which an
  // evaluation during training interrupts, carries on afterwards (counting the evaluation).
  const auto training_start = start_;
  const double training_before = elapsed_before_;
  start_ = std::chrono::steady_clock::now();
  elapsed_before_ = 0;
  const RunSettings& run = ex_.spec.run;
  set_difficulty(1);  // the task itself, whatever stage training is at
  std::vector<EpisodeResult> results;
  for (std::int64_t i = 0; i < episodes; ++i) {
    results.push_back(
        run_episode(i + 1, eval_episode_seed(run.seed, i), eval_world(run, i), 0, Mode::evaluate, run.max_steps, observers));
  }
  set_difficulty(curriculum_.difficulty(run.curriculum));
  start_ = training_start;
  elapsed_before_ = training_before;
  return results;
}

EpisodeLog::EpisodeLog(std::size_t keep, std::vector<EpisodeResult> earlier)
    : keep_(keep), episodes_(std::move(earlier)) {
  if (keep_ > 0 && episodes_.size() > keep_) episodes_.erase(episodes_.begin(), episodes_.end() - keep_);
}

void EpisodeLog::on_episode(const EpisodeResult& episode) {
  if (keep_ > 0 && episodes_.size() == keep_) episodes_.erase(episodes_.begin());
  episodes_.push_back(episode);
}

}  // namespace vn::host
