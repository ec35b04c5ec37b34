// vnhost eval: a trained run's deterministic policy on fresh episodes, without learning.
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "experiment/config.hpp"
#include "experiment/experiment.hpp"
#include "outputs/console.hpp"
#include "outputs/episode_video.hpp"
#include "outputs/run_files.hpp"
#include "outputs/run_summary.hpp"
#include "outputs/checkpoint.hpp"
#include "train/trainer.hpp"

namespace vn::host {
namespace fs = std::filesystem;

void eval_command(const EvalOptions& options) {
  const Config config = load_config(options.config, options.sets);
  RunLog log;
  Experiment ex = build_experiment(config, log);
  if (options.episodes) ex.spec.run.eval_episodes = *options.episodes;
  if (ex.spec.run.eval_episodes < 1) throw Error("say how many episodes to evaluate: --episodes N");
  TrainerState state;
  if (!read_checkpoint(options.checkpoint, state, *ex.agent, nullptr)) {
    throw Error(options.checkpoint.string() + " holds no checkpoint.bin: name the folder of a run");
  }
  const fs::path folder = options.out ? *options.out : options.checkpoint / "evaluation";
  // A second evaluation replaced the first without a word; as a run folder, it is kept
  // unless --overwrite says otherwise.
  if (std::error_code ec; !options.overwrite && fs::exists(folder / "eval.json", ec)) {
    throw Error(folder.string() +
                " already holds an evaluation (eval.json): pass --overwrite to replace it, or --out "
                "DIR for another folder");
  }
  fs::create_directories(folder);
  // The videos of the evaluation replaced: by their names, in a folder that holds an evaluation.
  for (std::error_code ec; const auto& entry : fs::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.starts_with("video_episode_") && name.ends_with(".avi")) fs::remove(entry.path(), ec);
  }
  log.add_file(folder / "log.txt", false);

  Trainer trainer(ex);
  EpisodeCsv csv(folder / "eval.csv", reward_names(ex));
  EpisodeVideo video(folder, ex.env->observation_spec(), options.video_every, log, EpisodeVideo::Files::unlisted);
  const std::vector<EpisodeResult> eval = trainer.evaluate(ex.spec.run.eval_episodes, {&csv, &video});
  csv.sync();
  write_eval_summary(folder / "eval.json", {options.checkpoint, state.totals.episodes, eval, provenance_of(ex)});
  const EpisodeStats s = episode_stats(eval);
  log.info(
      fmt::format("evaluated {} episodes after {} trained: return {:.2f} ± {:.2f}, success {:.0f}%, "
                  "collisions {:.0f}%, out of bounds {:.0f}%",
                  eval.size(), state.totals.episodes, s.return_mean, s.return_std, 100 * s.success_rate,
                  100 * s.collision_rate, 100 * s.out_of_bounds_rate));
  log.info("outputs in " + folder.string() + "/: eval.csv eval.json log.txt" +
           (video.filmed() > 0 ? " video_episode_*.avi" : ""));
}

}  // namespace vn::host
