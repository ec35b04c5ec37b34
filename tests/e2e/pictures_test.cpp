// Pictures from vnhost: snapshot's rgb.png, depth.png and map.png, a run's trajectories.csv,
// trajectories.png and videos, and vnhost trajectories drawing them again — checked for
// their sizes and for what shows where: the test world's start, destination and building
// on the map, each path in its outcome's colour along it, one video frame per step.
#include "figures/pictures.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <set>

#include "run_vnhost.hpp"

namespace {
namespace fs = std::filesystem;
using vn::test::lines_of;
using vn::test::read_file;
using vn::test::run_vnhost;
using vn::test::split;

// tests/plugins/envs/worlds/map_layout.yaml: 200 m × 200 m, the start at (-50, -50), the
// destination at (50, 40), a 20 m × 10 m building at the centre.
const std::string kWorld = VN_SOURCE_DIR "/tests/plugins/envs/worlds/map_layout.yaml";

fs::path city_config(const fs::path& dir, const std::string& run = "") {
  const fs::path file = dir / "city.yaml";
  std::ofstream(file) << "run: {name: pictures, seed: 1, episodes: 4, max_steps: 3, learn_start: 1000, "
                         "checkpoint_every: 0"
                      << run << "}\n"
                      << "env: {plugin: city, params: {width: 32, height: 32, vary_traffic: false, world_file: "
                      << kWorld
                      << "}}\n"
                         "agent: {plugin: random}\n"
                         "buffer: {plugin: er, params: {capacity: 100}}\n"
                         "rewards:\n"
                         "  - {plugin: collision}\n";
  return file;
}

struct Bgr {
  int b, g, r;
};
Bgr pixel(const cv::Mat& img, int x, int y) {
  const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
  return {p[0], p[1], p[2]};
}
double distance(const Bgr& a, int r, int g, int b) { return std::hypot(a.r - r, a.g - g, a.b - b); }

std::set<std::uint32_t> colours(const cv::Mat& img) {
  std::set<std::uint32_t> out;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const Bgr p = pixel(img, x, y);
      out.insert(std::uint32_t(p.r) << 16 | std::uint32_t(p.g) << 8 | std::uint32_t(p.b));
    }
  return out;
}

// Where the point north, east (m) of the test world is in a map figure of width × height:
// the world's 200 m fitted into the map area with square pixels, centred.
cv::Point2d figure_point(int width, int height, double north, double east) {
  const vn::host::MapArea a = vn::host::map_area(width, height);
  const double metres_per_pixel = std::max(200.0 / a.height, 200.0 / a.width);
  return {a.x + (east + metres_per_pixel * a.width / 2) / metres_per_pixel,
          a.y + (metres_per_pixel * a.height / 2 - north) / metres_per_pixel};
}

TEST(Snapshot, WritesTheCameraPicturesAndTheMapWithItsMarksWhereTheyAre) {
  const fs::path dir = vn::test::test_dir();
  const auto outcome =
      run_vnhost("snapshot " + city_config(dir).string() + " --out " + (dir / "snap").string() + " --map-size 640x480");
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("rgb.png depth.png map.png"), std::string::npos) << outcome.out;

  // 32 × 32 camera pixels, each a 16 × 16 square: 512 × 512, sky above and ground below.
  const cv::Mat rgb = cv::imread((dir / "snap/rgb.png").string());
  ASSERT_EQ(rgb.cols, 512);
  ASSERT_EQ(rgb.rows, 512);
  for (int y = 0; y < 512; y += 37)
    for (int x = 0; x < 512; x += 41) {
      const Bgr p = pixel(rgb, x, y), corner = pixel(rgb, x / 16 * 16, y / 16 * 16);
      ASSERT_TRUE(p.r == corner.r && p.g == corner.g && p.b == corner.b)
          << "camera pixels are squares: " << x << "," << y;
    }
  EXPECT_GT(pixel(rgb, 256, 8).b, pixel(rgb, 256, 8).r + 40) << "the sky is blue";
  EXPECT_GT(pixel(rgb, 256, 504).g, pixel(rgb, 256, 504).b + 30) << "the ground green";

  // The depth map beside its 100 px scale bar: the sky at the range's end is black, the
  // ground at the camera's feet is bright.
  const cv::Mat depth = cv::imread((dir / "snap/depth.png").string());
  ASSERT_EQ(depth.cols, 512 + vn::host::depth_bar_width);
  ASSERT_EQ(depth.rows, 512);
  EXPECT_LT(distance(pixel(depth, 256, 8), 0, 0, 0), 20);
  EXPECT_GT(pixel(depth, 256, 504).r, 200);
  EXPECT_GT(colours(depth).size(), 20u) << "colour-mapped, with a labelled bar";

  const cv::Mat map = cv::imread((dir / "snap/map.png").string());
  ASSERT_EQ(map.cols, 640);
  ASSERT_EQ(map.rows, 480);
  const cv::Point2d start = figure_point(640, 480, -50, -50), goal = figure_point(640, 480, 50, 40),
                    building = figure_point(640, 480, 0, 0);
  EXPECT_LT(distance(pixel(map, int(start.x), int(start.y)), 255, 255, 255), 10) << "the white start";
  EXPECT_LT(distance(pixel(map, int(goal.x), int(goal.y)), 255, 210, 0), 10) << "the yellow destination";
  EXPECT_LT(distance(pixel(map, int(building.x), int(building.y)), 140, 153, 173), 10) << "the grey-blue building";
}

TEST(Snapshot, AConfigWithoutDepthWritesNoDepthPictureAndSaysSo) {
  const fs::path dir = vn::test::test_dir();
  const auto outcome = run_vnhost("snapshot " + city_config(dir).string() + " --set env.params.depth=false --out " +
                                  (dir / "snap").string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("no depth.png"), std::string::npos) << outcome.out;
  EXPECT_FALSE(fs::exists(dir / "snap/depth.png"));
  EXPECT_TRUE(fs::exists(dir / "snap/rgb.png"));
  const cv::Mat map = cv::imread((dir / "snap/map.png").string());
  EXPECT_EQ(map.cols, 900);  // the default size
  EXPECT_EQ(map.rows, 700);
}

TEST(Snapshot, NothingToPictureOrABadSizeIsOneClearLine) {
  const fs::path dir = vn::test::test_dir();
  std::ofstream(dir / "pendulum.yaml") << "env: {plugin: pendulum}\nagent: {plugin: random}\nbuffer: {plugin: er}\n"
                                          "rewards: [{plugin: env_reward}]\n";
  const auto nothing = run_vnhost("snapshot " + (dir / "pendulum.yaml").string() + " --out " + (dir / "p").string());
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_EQ(lines_of(nothing.err).size(), 1u) << nothing.err;
  EXPECT_NE(nothing.err.find("env 'pendulum' has no camera images and draws no top-down map"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "p"));

  const auto size =
      run_vnhost("snapshot " + city_config(dir).string() + " --out " + (dir / "s").string() + " --map-size 90x70");
  EXPECT_EQ(size.exit_code, 1);
  EXPECT_EQ(lines_of(size.err).size(), 1u) << size.err;
  EXPECT_NE(size.err.find("--map-size must be WIDTHxHEIGHT in pixels, from 400x300"), std::string::npos) << size.err;
}

struct Row {
  std::int64_t episode, step;
  double north, east;
  std::string outcome;
};

std::vector<Row> trajectory_rows(const fs::path& csv) {
  const auto lines = lines_of(read_file(csv));
  EXPECT_EQ(lines.at(0), "episode,step,north,east,outcome");
  std::vector<Row> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto f = split(lines[i], ',');
    rows.push_back({std::stoll(f.at(0)), std::stoll(f.at(1)), std::stod(f.at(2)), std::stod(f.at(3)), f.at(4)});
  }
  return rows;
}

// The colours of docs/config.md, as RGB.
cv::Vec3i outcome_rgb(const std::string& outcome) {
  if (outcome == "reached") return {44, 160, 44};
  if (outcome == "collided") return {214, 39, 40};
  if (outcome == "out_of_bounds") return {148, 103, 189};
  if (outcome == "timed_out") return {31, 119, 180};
  return {127, 127, 127};
}

TEST(RunPictures, TheLastEpisodesFlightPathsAndEveryOtherEpisodesVideo) {
  const fs::path dir = vn::test::test_dir();
  const fs::path run = dir / "run";
  const auto outcome =
      run_vnhost("run " + city_config(dir, ", trajectories: 3, video_every: 2").string() + " --out " + run.string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  EXPECT_NE(outcome.out.find("trajectories.csv trajectories.png video_episode_*.avi"), std::string::npos)
      << outcome.out;

  // episodes.csv: episode,steps,return,discounted_return,success,collided,...
  std::map<std::int64_t, std::vector<std::string>> episodes;
  for (const auto& line : lines_of(read_file(run / "episodes.csv")))
    if (line[0] != 'e') episodes[std::stoll(split(line, ',')[0])] = split(line, ',');
  ASSERT_EQ(episodes.size(), 4u);

  // The last three episodes, steps 0 to their end, from the world's start.
  const std::vector<Row> rows = trajectory_rows(run / "trajectories.csv");
  std::map<std::int64_t, int> per_episode;
  for (const Row& r : rows) {
    EXPECT_EQ(r.step, per_episode[r.episode]++) << "episode " << r.episode;
    if (r.step == 0) {
      EXPECT_DOUBLE_EQ(r.north, -50);
      EXPECT_DOUBLE_EQ(r.east, -50);
    }
    const auto& e = episodes.at(r.episode);
    EXPECT_EQ(r.outcome == "reached", e[4] == "1") << "episode " << r.episode;
    EXPECT_EQ(r.outcome == "collided", e[5] == "1") << "episode " << r.episode;
    if (r.outcome == "timed_out") EXPECT_EQ(e[1], "3") << "only at the 3-step limit";
  }
  ASSERT_EQ(per_episode.size(), 3u);
  for (const auto& [episode, n] : per_episode) {
    EXPECT_GE(episode, 2);
    EXPECT_EQ(n, std::stoi(episodes.at(episode)[1]) + 1) << "episode " << episode;
  }

  // Over the map, each path in its outcome's colour: the last episode's is drawn on top,
  // so at the middle of its longest leg there is its colour.
  const cv::Mat png = cv::imread((run / "trajectories.png").string());
  ASSERT_EQ(png.cols, 900);
  ASSERT_EQ(png.rows, 700);
  std::vector<cv::Point2d> last;
  std::string last_outcome;
  for (const Row& r : rows)
    if (r.episode == 4) {
      last.push_back(figure_point(900, 700, r.north, r.east));
      last_outcome = r.outcome;
    }
  ASSERT_GE(last.size(), 2u);
  std::size_t longest = 1;
  for (std::size_t i = 1; i < last.size(); ++i)
    if (cv::norm(last[i] - last[i - 1]) > cv::norm(last[longest] - last[longest - 1])) longest = i;
  const cv::Point2d middle = (last[longest] + last[longest - 1]) / 2;
  const cv::Vec3i want = outcome_rgb(last_outcome);
  double nearest = 1e9;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      nearest =
          std::min(nearest, distance(pixel(png, int(middle.x) + dx, int(middle.y) + dy), want[0], want[1], want[2]));
  EXPECT_LT(nearest, 30) << last_outcome << " at " << middle;

  // vnhost trajectories draws it again from trajectories.csv, pixel for pixel, or at
  // another size.
  const auto again = run_vnhost("trajectories " + run.string() + " -o " + (dir / "again.png").string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(read_file(dir / "again.png"), read_file(run / "trajectories.png"));
  const auto small =
      run_vnhost("trajectories " + run.string() + " --last 1 --size 640x480 -o " + (dir / "small.png").string());
  ASSERT_EQ(small.exit_code, 0) << small.err;
  EXPECT_NE(small.out.find("flight paths of 1 episode(s)"), std::string::npos) << small.out;
  const cv::Mat small_png = cv::imread((dir / "small.png").string());
  EXPECT_EQ(small_png.cols, 640);
  EXPECT_EQ(small_png.rows, 480);

  // Episodes 2 and 4 filmed, one frame per step from the reset: RGB and depth, each
  // 32 px × 8, side by side under a 22 px caption.
  EXPECT_FALSE(fs::exists(run / "video_episode_000001.avi"));
  EXPECT_FALSE(fs::exists(run / "video_episode_000003.avi"));
  for (const int e : {2, 4}) {
    cv::VideoCapture video((run / ("video_episode_00000" + std::to_string(e) + ".avi")).string());
    ASSERT_TRUE(video.isOpened()) << "episode " << e;
    const int steps = std::stoi(episodes.at(e)[1]);
    EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), steps + 1) << "episode " << e;
    int frames = 0;
    for (cv::Mat frame; video.read(frame); ++frames) {
      EXPECT_EQ(frame.cols, 512);
      EXPECT_EQ(frame.rows, 256 + 22);
    }
    EXPECT_EQ(frames, steps + 1) << "episode " << e;
  }
}

// vnhost eval --video N films every N-th evaluation episode as a run films its training
// episodes; an evaluation made again with --overwrite leaves none of the earlier videos.
TEST(RunPictures, EvalFilmsEveryNthEpisodeAndAnOverwriteReplacesItsVideos) {
  const fs::path dir = vn::test::test_dir();
  const fs::path run = dir / "run";
  const std::string config = city_config(dir).string();
  ASSERT_EQ(run_vnhost("run " + config + " --out " + run.string()).exit_code, 0);
  const std::string eval = "eval " + config + " --checkpoint " + run.string() + " --episodes 3 ";
  const auto filmed = run_vnhost(eval + "--video 2");
  ASSERT_EQ(filmed.exit_code, 0) << filmed.err;
  EXPECT_NE(filmed.out.find("eval.csv eval.json log.txt video_episode_*.avi"), std::string::npos) << filmed.out;
  const fs::path folder = run / "evaluation";
  EXPECT_FALSE(fs::exists(folder / "video_episode_000001.avi"));
  EXPECT_FALSE(fs::exists(folder / "video_episode_000003.avi"));
  const auto rows = lines_of(read_file(folder / "eval.csv"));
  ASSERT_EQ(rows.size(), 4u);
  cv::VideoCapture video((folder / "video_episode_000002.avi").string());
  ASSERT_TRUE(video.isOpened());
  EXPECT_EQ(video.get(cv::CAP_PROP_FRAME_COUNT), std::stoi(split(rows[2], ',')[1]) + 1);  // the reset and each step

  const auto again = run_vnhost(eval + "--video 3 --overwrite");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_FALSE(fs::exists(folder / "video_episode_000002.avi"));
  EXPECT_TRUE(fs::exists(folder / "video_episode_000003.avi"));
  EXPECT_FALSE(fs::exists(run / "video_episode_000003.avi"));  // not in the run's folder
}

TEST(RunPictures, AResumedRunKeepsTheFlightPathsOfItsEarlierEpisodes) {
  const fs::path dir = vn::test::test_dir();
  const std::string config = city_config(dir, ", trajectories: 3").string();
  ASSERT_EQ(run_vnhost("run " + config + " --out " + (dir / "whole").string()).exit_code, 0);
  // Half the run, checkpointed at its end; then the rest of it, resumed.
  ASSERT_EQ(run_vnhost("run " + config + " --set run.episodes=2 --set run.checkpoint_every=2 --out " +
                       (dir / "halves").string())
                .exit_code,
            0);
  std::string saved = read_file(dir / "halves/config.yaml");
  const auto at = saved.find("episodes: 2");
  ASSERT_NE(at, std::string::npos) << saved;
  std::ofstream(dir / "halves/config.yaml") << saved.replace(at, 11, "episodes: 4");
  fs::remove(dir / "halves/summary.json");
  const auto resumed = run_vnhost("run " + (dir / "halves").string() + " --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("resumed after episode 2"), std::string::npos) << resumed.out;
  EXPECT_EQ(read_file(dir / "halves/trajectories.csv"), read_file(dir / "whole/trajectories.csv"));
  EXPECT_EQ(trajectory_rows(dir / "whole/trajectories.csv").front().episode, 2) << "the last three of four";
}

TEST(RunPictures, AnEnvWithoutPositionsGetsOneLineAndNoPictures) {
  const fs::path dir = vn::test::test_dir();
  std::ofstream(dir / "pendulum.yaml") << "run: {episodes: 2, max_steps: 5, video_every: 1}\n"
                                          "env: {plugin: pendulum}\nagent: {plugin: random}\nbuffer: {plugin: er}\n"
                                          "rewards: [{plugin: env_reward}]\n";
  const auto outcome = run_vnhost("run " + (dir / "pendulum.yaml").string() + " --out " + (dir / "run").string());
  ASSERT_EQ(outcome.exit_code, 0) << outcome.err;
  const auto count = [&](const std::string& text) {
    std::size_t n = 0;
    for (std::size_t at = outcome.out.find(text); at != std::string::npos; at = outcome.out.find(text, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("no flight paths"), 1u) << outcome.out;
  EXPECT_EQ(count("no episode is filmed, for a video shows the camera images in the env's observations"), 1u)
      << outcome.out;
  EXPECT_FALSE(fs::exists(dir / "run/trajectories.csv"));
  EXPECT_FALSE(fs::exists(dir / "run/trajectories.png"));
  EXPECT_FALSE(fs::exists(dir / "run/video_episode_000001.avi"));

  const auto redraw = run_vnhost("trajectories " + (dir / "run").string());
  EXPECT_EQ(redraw.exit_code, 1);
  EXPECT_EQ(lines_of(redraw.err).size(), 1u) << redraw.err;
  EXPECT_NE(redraw.err.find("holds no trajectories.csv"), std::string::npos) << redraw.err;
}

}  // namespace
