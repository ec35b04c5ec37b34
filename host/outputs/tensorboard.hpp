// run.tensorboard: the run's scalars in a TensorBoard event file, for those who read their
// runs there (tensorboard --logdir runs/). The file is written here from the format's public
// description, with no TensorFlow or protobuf library:
//   a record:  uint64 length, uint32 masked CRC-32C of the length, the bytes, uint32 masked
//              CRC-32C of the bytes (little-endian; mask: ((c >> 15) | (c << 17)) + 0xa282ead8)
//   its bytes: an Event protocol buffer (tensorflow/core/util/event.proto): wall_time = 1
//              (double), step = 2 (int64), file_version = 3 (string), summary = 5 (Summary:
//              repeated Value value = 1; Value: tag = 1 (string), simple_value = 2 (float)).
// The first event is file_version "brain.Event:2", as every writer's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "files/file_writes.hpp"
#include "outputs/run_files.hpp"
#include "outputs/run_summary.hpp"
#include "train/run_observer.hpp"

namespace vn::host {

// Its name in the run folder: TensorBoard reads every file whose name holds "tfevents".
inline constexpr std::string_view kEventFileName = "events.out.tfevents.vnhost";

// One TensorBoard record around `bytes`, and the masked CRC-32C it carries (Castagnoli).
std::string event_record(std::string_view bytes);
std::uint32_t masked_crc32c(std::string_view bytes);

// An Event of scalars, encoded: `tag` -> value at `step`, `wall_time` in Unix seconds.
std::string scalar_event(double wall_time, std::int64_t step,
                         const std::vector<std::pair<std::string, double>>& scalars);

// A resumed run redoes what came after its checkpoint: the event file keeps its records up
// to and including `step` (and drops a record a killed run left half written).
void keep_events_through_step(const std::filesystem::path& file, std::int64_t step);

// The scalars, one event per training episode at its step (the run's training steps by its
// end): episode/return, episode/discounted_return, episode/steps, episode/epsilon,
// episode/success and episode/collided (where the env publishes reached and collided),
// reward/<term> (the term's sum over the episode, unweighted, as episodes.csv's r_<term>),
// learn/<stat> (learn.csv's, where the agent learnt in that episode); then each evaluation
// during training at its step (eval/return_mean, eval/return_std, and eval/success_rate,
// collision_rate, out_of_bounds_rate where the env publishes their signals), and the
// evaluation after training at the last step (final_eval/..., the same).
class TensorBoardEvents final : public RunObserver {
 public:
  // `evals`: the evaluations during training as they are made (those there already are
  // a resumed run's, written before); none without run.eval_every.
  TensorBoardEvents(const std::filesystem::path& file, const std::vector<std::string>& term_names,
                    const std::vector<std::string>& stat_names, const std::vector<std::string>& env_signals,
                    const std::vector<EvalPoint>* evals, bool append);
  void on_episode(const EpisodeResult& episode) override;
  void sync() override { file_.sync(); }
  void final_evaluation(std::int64_t step, const EpisodeStats& stats);

 private:
  void write(std::int64_t step, const std::vector<std::pair<std::string, double>>& scalars);
  // Return mean and std, and the outcome rates of the signals the env publishes.
  std::vector<std::pair<std::string, double>> outcome_scalars(const std::string& prefix,
                                                              const EpisodeStats& stats) const;

  LineFile file_;
  std::vector<std::string> terms_, stats_;
  bool has_reached_, has_collided_, has_out_of_bounds_;
  const std::vector<EvalPoint>* evals_;
  std::size_t evals_written_;
};

}  // namespace vn::host
