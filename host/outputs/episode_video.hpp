// Videos of training episodes (run.video_every = N): every N-th episode's camera, RGB and
// the depth map in colour side by side, one frame per step from the reset on, two frames a
// second, as MJPEG in an AVI file (OpenCV writes and reads that without FFmpeg):
// video_episode_<n>.avi in the run folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vn/environment.hpp>
#include <vn/logger.hpp>

#include "train/run_observer.hpp"

namespace cv {
class VideoWriter;
}

namespace vn::host {

class EpisodeVideo final : public RunObserver {
 public:
  // Whether each video is added to the run folder's list of its files (add_run_file), so
  // that --overwrite removes it with the run; an evaluation's folder has no such list.
  enum class Files { listed_in_run_folder, unlisted };
  // Films nothing when `every` is 0; says in `log`, once, when the env has no camera.
  EpisodeVideo(const std::filesystem::path& folder, const ObservationSpec& spec, std::int64_t every, Logger& log,
               Files files = Files::listed_in_run_folder);
  ~EpisodeVideo();
  EpisodeVideo(const EpisodeVideo&) = delete;
  EpisodeVideo& operator=(const EpisodeVideo&) = delete;

  void on_step(std::int64_t episode, std::int64_t step, const EnvStep& out, bool last) override;

  // Episodes filmed so far.
  std::int64_t filmed() const { return filmed_; }

  static std::filesystem::path file_of(const std::filesystem::path& folder, std::int64_t episode);

 private:
  std::filesystem::path folder_;
  ObservationSpec spec_;
  std::int64_t every_;
  Files files_;
  int scale_;
  std::int64_t filmed_ = 0;
  std::unique_ptr<cv::VideoWriter> writer_;
};

}  // namespace vn::host
