#include "outputs/episode_video.hpp"

#include <fmt/format.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <vn/error.hpp>

#include "figures/pictures.hpp"
#include "outputs/run_files.hpp"

namespace vn::host {
namespace fs = std::filesystem;
namespace {

constexpr double kFramesPerSecond = 2;
constexpr int kPanel = 256;   // px: the shorter side of each image at least this
constexpr int kCaption = 22;  // px: the strip above the images saying which step it is

}  // namespace

EpisodeVideo::EpisodeVideo(const fs::path& folder, const ObservationSpec& spec, std::int64_t every, Logger& log,
                           Files files)
    : folder_(folder), spec_(spec), every_(every), files_(files), scale_(1) {
  if (every_ > 0 && !spec.rgb.present() && !spec.depth.present()) {
    // The drone envs with images: false still render, for their own depth signals: say what
    // is filmed, the observation's images, rather than that there is no camera.
    log.info(
        "run.video_every: no episode is filmed, for a video shows the camera images in the env's observations "
        "and this env's hold none (a drone env's, with env.params.images: false, render for its signals alone)");
    every_ = 0;
  }
  const ImageSpec& image = spec.rgb.present() ? spec.rgb : spec.depth;
  if (every_ > 0)
    scale_ = std::max(1, (kPanel + std::min(image.width, image.height) - 1) / std::min(image.width, image.height));
}

EpisodeVideo::~EpisodeVideo() = default;

fs::path EpisodeVideo::file_of(const fs::path& folder, std::int64_t episode) {
  return folder / fmt::format("video_episode_{:06d}.avi", episode);
}

void EpisodeVideo::on_step(std::int64_t episode, std::int64_t step, const EnvStep& out, bool last) {
  if (every_ == 0 || episode % every_ != 0) return;
  std::vector<cv::Mat> panels;
  if (out.obs.rgb.present()) {
    const cv::Mat rgb(out.obs.rgb.height, out.obs.rgb.width, CV_8UC3,
                      const_cast<std::uint8_t*>(out.obs.rgb.data.data()));
    panels.emplace_back();
    cv::cvtColor(rgb, panels.back(), cv::COLOR_RGB2BGR);
  }
  if (out.obs.depth.present()) panels.push_back(depth_colours(out.obs.depth, spec_.depth_max));
  cv::Mat images;
  cv::hconcat(panels, images);
  cv::resize(images, images, {images.cols * scale_, images.rows * scale_}, 0, 0, cv::INTER_NEAREST);
  cv::Mat frame(images.rows + kCaption, images.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  images.copyTo(frame(cv::Rect(0, kCaption, images.cols, images.rows)));
  cv::putText(frame, fmt::format("episode {}  step {}", episode, step), {6, kCaption - 6}, cv::FONT_HERSHEY_SIMPLEX,
              0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  if (step == 0) {
    const fs::path file = file_of(folder_, episode);
    refuse_link(file);
    if (files_ == Files::listed_in_run_folder) add_run_file(folder_, file.filename().string());
    writer_ =
        std::make_unique<cv::VideoWriter>(file.string(), cv::CAP_OPENCV_MJPEG,
                                          cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), kFramesPerSecond, frame.size());
    if (!writer_->isOpened()) {
      throw Error("cannot write the video " + file.string() + "; check that the run folder can be written");
    }
  }
  if (writer_) writer_->write(frame);
  if (last) {
    writer_.reset();
    ++filmed_;
  }
}

}  // namespace vn::host
