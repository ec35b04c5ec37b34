// The training loop, Algorithm 1 of the paper, and the deterministic evaluation after it.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>
#include <vn/plugin.hpp>

#include "experiment/experiment.hpp"
#include "experiment/frame_stack.hpp"
#include "train/exploration.hpp"
#include "train/finite_checks.hpp"
#include "train/run_observer.hpp"

namespace vn::host {

struct EpisodeResult {
  std::int64_t episode = 0;  // 1-based
  std::int64_t steps = 0;
  std::int64_t total_steps = 0;  // training: the run's steps by the end of this episode; evaluation: 0
  double total_return = 0;       // Σ r_t, with r_t = Σ_i w_i · term_i (Eq. 12)
  double discounted_return = 0;  // Σ γ^t r_t (Eq. 1), γ = run.discount
  bool success = false;          // the env's `reached` signal at the last step, if it has one
  bool collided = false;         // the env's `collided` signal at the last step, if it has one
  bool out_of_bounds = false;    // the env's `out_of_bounds` signal at the last step, if it has one
  double epsilon = 0;
  double wall_time_s = 0;  // since training started
  std::optional<std::uint64_t>
      world_seed;                   // the world it flew (run.train_worlds, run.eval_worlds); none: the env's own
  std::vector<double> terms;        // Σ_t term_i, unweighted, in the config's order
  std::int64_t learn_calls = 0;     // learn() calls in this episode
  std::vector<double> learn_stats;  // agent.stat_names(): mean over the episode's learn() calls, NaN if none
};

struct TrainingTotals {
  std::int64_t episodes = 0;
  std::int64_t steps = 0;
  std::int64_t learn_calls = 0;
  double wall_time_s = 0;
};

// Where a curriculum (run.curriculum) stands.
struct CurriculumProgress {
  std::vector<std::int64_t> stage_starts{1};  // the training episode (1-based) each stage began with
  std::int64_t window_episodes = 0;           // training episodes of the window under way
  std::int64_t window_successes = 0;          // ... that reached the destination

  std::size_t stage() const { return stage_starts.size() - 1; }
  // The difficulty training flies now, of a curriculum's stages; without one, 1: the task.
  double difficulty(const std::vector<double>& stages) const { return stages.empty() ? 1 : stages[stage()]; }
};

// Everything of the training loop a checkpoint needs besides the agent and the buffer:
// the env needs nothing but the curriculum's difficulty (each episode's seed is derived
// from its index), reward terms are reset every episode.
struct TrainerState {
  TrainingTotals totals;
  Rng::State explore_rng;
  Rng::State learn_rng;
  CurriculumProgress curriculum;
};

// The env seed of training episode `index` (0-based) of a run seeded `run_seed`.
std::uint64_t train_episode_seed(std::uint64_t run_seed, std::int64_t index);

// The env seed of evaluation episode `index` (0-based): the same at every evaluation.
std::uint64_t eval_episode_seed(std::uint64_t run_seed, std::int64_t index);

// The world of training episode `index` (0-based): drawn from run.train_worlds by the run's
// seed and the index, so a resumed run flies the worlds an uninterrupted one does; none
// when the run flies the env's own world.
std::optional<std::uint64_t> train_world(const RunSettings& run, std::int64_t index);

// The world of evaluation episode `index` (0-based): run.eval_worlds in turn, so N episodes
// fly N distinct worlds while N fits the range, the same at every evaluation.
std::optional<std::uint64_t> eval_world(const RunSettings& run, std::int64_t index);

class Trainer {
 public:
  explicit Trainer(Experiment& experiment);

  // Algorithm 1: episodes of ε-greedy, noisy actions, every transition stored, and
  // agent.learn() after every step once the buffer holds run.learn_start transitions.
  // Each observer sees every step and episode, then the end of training. `stop`, asked
  // after every episode, ends training early when it says true (Ctrl-C): the observers see
  // the end of training all the same, so the checkpoint counts what was written.
  TrainingTotals train(const RunObservers& observers = {}, const std::function<bool()>& stop = {});

  // Deterministic episodes: the policy's own actions, no noise, no storing, no learning,
  // on episode seeds apart from training's. Between training episodes (run.eval_every) it
  // leaves training as it was: the same episodes follow as without it.
  std::vector<EpisodeResult> evaluate(std::int64_t episodes, const RunObservers& observers = {});

  // Between episodes (in an observer's on_episode, or before train()): the state to save,
  // and a saved state to continue from.
  TrainerState state() const;
  void restore(const TrainerState& state);

  // The curriculum's stages so far (run.curriculum; one stage, the task, without one).
  const CurriculumProgress& curriculum() const { return curriculum_; }

 private:
  enum class Mode { train, evaluate };
  EpisodeResult run_episode(std::int64_t episode, std::uint64_t seed, std::optional<std::uint64_t> world,
                            double epsilon, Mode mode, std::int64_t step_budget, const RunObservers& observers);
  void begin_episode(std::uint64_t seed, std::optional<std::uint64_t> world, bool training, EnvStep& first);
  void learn(EpisodeResult& result);
  void end_episode(const EnvStep& last, bool training, EpisodeResult& result) const;
  void act(const Observation& obs, bool explores, bool training);
  const Observation& observed(const EnvStep& step, std::size_t slot);
  double reward(const Signals& now, const Signals& before, std::vector<double>& term_sums);
  double elapsed() const;
  void set_difficulty(double level);
  void judge_curriculum(const EpisodeResult& result);

  Experiment& ex_;
  Exploration exploration_;
  FiniteChecks checks_;
  Rng explore_rng_;
  Rng learn_rng_;
  EnvStep steps_[2];
  FrameStack stack_;     // run.frame_stack
  Observation seen_[2];  // with frames stacked, the agent's views of steps_
  Eigen::VectorXf action_;
  std::vector<double> stats_;
  std::ptrdiff_t reached_signal_ = -1;
  std::ptrdiff_t collided_signal_ = -1;
  std::ptrdiff_t out_of_bounds_signal_ = -1;
  TrainingTotals totals_;
  CurriculumProgress curriculum_;
  std::chrono::steady_clock::time_point start_;
  double elapsed_before_ = 0;  // wall time of the run before it was resumed
};

// Keeps the results of the last `keep` episodes it sees (every one when `keep` is 0), after
// those of `earlier`: the summary's last training episodes, and tests.
class EpisodeLog final : public RunObserver {
 public:
  explicit EpisodeLog(std::size_t keep = 0, std::vector<EpisodeResult> earlier = {});
  void on_episode(const EpisodeResult& episode) override;
  const std::vector<EpisodeResult>& episodes() const { return episodes_; }

 private:
  std::size_t keep_;
  std::vector<EpisodeResult> episodes_;
};

}  // namespace vn::host
