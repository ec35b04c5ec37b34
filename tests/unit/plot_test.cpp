// Learning-curve plots: the smoothing and tick numbers by hand, then the PNG read back and
// looked at the way a reader would: where each curve's colour is, whether the band shows.
#include "figures/plot.hpp"

#include "cli/commands.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <vn/error.hpp>

namespace {
namespace fs = std::filesystem;
using vn::host::Curve;
using vn::host::PlotOptions;
using vn::host::Rgb;
using Band = PlotOptions::Band;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void expect_values(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (std::isnan(expected[i])) {
      EXPECT_TRUE(std::isnan(actual[i])) << "entry " << i << " is " << actual[i];
    } else {
      EXPECT_NEAR(actual[i], expected[i], 1e-12) << "entry " << i;
    }
  }
}

TEST(Smooth, TrailingWindowAveragesTheEpisodesThatExist) {
  const std::vector<double> y{1, 2, 3, 4, 5};
  expect_values(vn::host::smooth(y, 3), {1, 1.5, 2, 3, 4});
  expect_values(vn::host::smooth(y, 1), y);
  expect_values(vn::host::smooth(y, 10), {1, 1.5, 2, 2.5, 3});
  expect_values(vn::host::smooth({}, 4), {});
}

TEST(Smooth, SkipsMissingValues) {
  expect_values(vn::host::smooth({2, nan, 4, nan, nan, nan}, 2), {2, 2, 4, 4, nan, nan});
  expect_values(vn::host::smooth({nan, 6, 0}, 3), {nan, 6, 3});
}

TEST(Smooth, RejectsAWindowBelowOneEpisode) {
  try {
    vn::host::smooth({1, 2}, 0);
    FAIL() << "no error";
  } catch (const vn::Error& e) {
    EXPECT_STREQ(e.what(), "the smoothing window must be at least 1 episode (1 = no smoothing), not 0");
  }
}

TEST(NiceTicks, HandComputedRanges) {
  expect_values(vn::host::nice_ticks(0, 97, 6), {0, 20, 40, 60, 80});
  expect_values(vn::host::nice_ticks(0, 100, 6), {0, 20, 40, 60, 80, 100});
  expect_values(vn::host::nice_ticks(0, 97, 11), {0, 10, 20, 30, 40, 50, 60, 70, 80, 90});
  expect_values(vn::host::nice_ticks(-1530, -120, 8), {-1400, -1200, -1000, -800, -600, -400, -200});
  expect_values(vn::host::nice_ticks(-1530, -120, 4), {-1500, -1000, -500});
  expect_values(vn::host::nice_ticks(0.001, 0.0042, 6), {0.001, 0.002, 0.003, 0.004});
  expect_values(vn::host::nice_ticks(0.001, 0.0042, 8), {0.001, 0.0015, 0.002, 0.0025, 0.003, 0.0035, 0.004});
  // 0.3 / 0.1 is 2.9999999999999996 in binary, yet 0.3 is a tick.
  expect_values(vn::host::nice_ticks(0, 0.3, 4), {0, 0.1, 0.2, 0.3});
  expect_values(vn::host::nice_ticks(0.7, 1.2, 6), {0.7, 0.8, 0.9, 1.0, 1.1, 1.2});
  expect_values(vn::host::nice_ticks(3, 3, 5), {3});
}

TEST(NiceTicks, StayInsideTheRangeAtOneTwoFiveSteps) {
  for (const double low : {-7.3, 0.0, 0.02, 12.0, -2500.0}) {
    for (const double span : {0.004, 1.0, 3.7, 160.0, 9999.0}) {
      for (const int max_ticks : {2, 5, 9}) {
        const auto ticks = vn::host::nice_ticks(low, low + span, max_ticks);
        SCOPED_TRACE(::testing::Message() << "[" << low << ", " << low + span << "] max " << max_ticks);
        ASSERT_GE(ticks.size(), 1u);
        ASSERT_LE(ticks.size(), std::size_t(max_ticks));
        EXPECT_GE(ticks.front(), low - 1e-9 * span);
        EXPECT_LE(ticks.back(), low + span + 1e-9 * span);
        if (ticks.size() < 2) continue;
        const double step = ticks[1] - ticks[0];
        const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
        EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
            << "step " << step;
      }
    }
  }
}

TEST(Summarize, MeanAndBandAcrossRunsOverTheirCommonEpisodes) {
  const Curve two{"two", {{1, 2, 3, 4}, {3, 4, 5}}};
  const auto min_max = vn::host::summarize(two, 1, Band::min_max);
  expect_values(min_max.mean, {2, 3, 4});
  expect_values(min_max.low, {1, 2, 3});
  expect_values(min_max.high, {3, 4, 5});

  // Smoothed first, then averaged: {0, 1, 3} and {2, 3, 5}.
  const auto smoothed = vn::host::summarize({"s", {{0, 2, 4}, {2, 4, 6}}}, 2, Band::none);
  expect_values(smoothed.mean, {1, 2, 4});
  expect_values(smoothed.low, {1, 2, 4});

  const double sd = std::sqrt(6.0);  // of {0, 3, 6}, dividing by 3
  const auto std_band = vn::host::summarize({"three", {{0}, {3}, {6}}}, 1, Band::std);
  expect_values(std_band.low, {3 - sd});
  expect_values(std_band.high, {3 + sd});

  const auto missing = vn::host::summarize({"nan", {{1, nan, nan}, {3, 5, nan}}}, 1, Band::min_max);
  expect_values(missing.mean, {2, 5, nan});
  expect_values(missing.low, {1, 5, nan});
  expect_values(missing.high, {3, 5, nan});

  EXPECT_TRUE(vn::host::summarize({"none", {}}, 5, Band::std).mean.empty());
}

std::vector<double> constant(double value, int episodes) { return std::vector<double>(episodes, value); }

bool is_colour(const cv::Vec3b& p, Rgb c) {
  return std::abs(p[2] - c.r) <= 25 && std::abs(p[1] - c.g) <= 25 && std::abs(p[0] - c.b) <= 25;
}

// Lighter than c but of its hue (its channels in the same order): a band over white or grid.
bool is_tint(const cv::Vec3b& p, Rgb c) {
  const int pc[3] = {p[2], p[1], p[0]}, cc[3] = {c.r, c.g, c.b};
  if (*std::max_element(pc, pc + 3) - *std::min_element(pc, pc + 3) < 10) return false;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (cc[a] - cc[b] > 30 && pc[a] - pc[b] < 3) return false;
    }
  }
  return true;
}

struct Row {
  int y = -1, count = 0, first = -1, last = -1;  // first and last column in the colour
};

// The row with the most pixels in the curve's colour: where a horizontal mean line lies.
Row densest_row(const cv::Mat& img, Rgb c) {
  Row best;
  for (int y = 0; y < img.rows; ++y) {
    Row row{y, 0, -1, -1};
    for (int x = 0; x < img.cols; ++x) {
      if (!is_colour(img.at<cv::Vec3b>(y, x), c)) continue;
      ++row.count;
      if (row.first < 0) row.first = x;
      row.last = x;
    }
    if (row.count > best.count) best = row;
  }
  return best;
}

int tints_in_row(const cv::Mat& img, int y, Rgb c) {
  int n = 0;
  for (int x = 0; x < img.cols; ++x) n += is_tint(img.at<cv::Vec3b>(y, x), c);
  return n;
}

int pixels_of(const cv::Mat& img, Rgb c) {
  int n = 0;
  for (auto it = img.begin<cv::Vec3b>(); it != img.end<cv::Vec3b>(); ++it) n += is_colour(*it, c);
  return n;
}

class Plot : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vn_plot_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  cv::Mat draw(const std::vector<Curve>& curves, const PlotOptions& options) {
    const fs::path png = dir_ / "curves.png";
    vn::host::write_learning_curves(curves, options, png);
    EXPECT_TRUE(fs::exists(png));
    return cv::imread(png.string(), cv::IMREAD_COLOR);
  }

  std::string error_of(const std::vector<Curve>& curves, const PlotOptions& options, const fs::path& png) {
    try {
      vn::host::write_learning_curves(curves, options, png);
    } catch (const vn::Error& e) {
      return e.what();
    }
    return "(no error)";
  }

  static PlotOptions options(Band band = Band::none) {
    PlotOptions o;
    o.title = "test";
    o.smooth = 1;
    o.band = band;
    o.width = 800;
    o.height = 500;
    return o;
  }

  fs::path dir_;
};

TEST_F(Plot, IsAPngOfTheConfiguredSizeThatIsNotBlank) {
  std::vector<double> noisy;
  for (int e = 0; e < 200; ++e) noisy.push_back(-100 + e + 30 * std::sin(e * 0.7));
  std::vector<double> other = noisy;
  for (double& v : other) v += 25;
  const cv::Mat img = draw({{"DQN", {noisy, other}}, {"TD3", {other}}}, options(Band::min_max));
  ASSERT_FALSE(img.empty()) << "not a readable PNG";
  EXPECT_EQ(img.cols, 800);
  EXPECT_EQ(img.rows, 500);
  std::set<int> colours;
  int drawn = 0;
  for (auto it = img.begin<cv::Vec3b>(); it != img.end<cv::Vec3b>(); ++it) {
    colours.insert((*it)[0] << 16 | (*it)[1] << 8 | (*it)[2]);
    drawn += *it != cv::Vec3b(255, 255, 255);
  }
  EXPECT_GT(colours.size(), 100u);
  EXPECT_GT(drawn, img.total() / 20);
}

TEST_F(Plot, EachCurveIsALineInItsColourAtItsHeightAndLength) {
  const cv::Mat img =
      draw({{"high", {constant(10, 50)}}, {"middle", {constant(5, 50)}}, {"low", {constant(0, 25)}}}, options());
  const Row high = densest_row(img, vn::host::curve_colour(0));
  const Row middle = densest_row(img, vn::host::curve_colour(1));
  const Row low = densest_row(img, vn::host::curve_colour(2));
  for (const Row& r : {high, middle, low}) EXPECT_GT(r.count, img.cols / 4) << "a line in the curve's colour";
  EXPECT_LT(high.y, middle.y) << "a higher return is drawn higher";
  EXPECT_LT(middle.y, low.y);
  EXPECT_NEAR(middle.y - high.y, low.y - middle.y, 2) << "equal steps in y are equal steps in pixels";
  // Episodes 1..25 against 1..50: the short curve ends about half way.
  EXPECT_NEAR(low.first, high.first, 3);
  EXPECT_NEAR(double(low.last - low.first) / (high.last - high.first), 24.0 / 49.0, 0.03);
}

// A series of zeros (a success rate that never rose) lies on the floor of a [0, 1] axis,
// not in the middle of a -0.5...0.5 one, where it read as half-way.
TEST_F(Plot, AllZerosLieAtTheBottom) {
  const cv::Mat img = draw({{"never", {constant(0, 50)}}}, options());
  const Row zeros = densest_row(img, vn::host::curve_colour(0));
  EXPECT_GT(zeros.count, img.cols / 4);
  EXPECT_GT(zeros.y, img.rows * 3 / 4) << "row " << zeros.y << " of " << img.rows;
}

// Against steps, each run is read at equal steps: run A's episodes end at 10, 20, 30 and
// 40 steps, run B's at 5, 25 and 50; the shortest run (40) sets the grid, 10 steps apart,
// and each point takes the last episode ended by then.
TEST(ResampleToSteps, ReadsEachRunAtEqualStepsFromItsLastEndedEpisode) {
  std::vector<Curve> curves{{"a", {{1, 2, 3, 4}}, {{10, 20, 30, 40}}}, {"b", {{10, 20, 30}}, {{5, 25, 50}}}};
  const double x_step = vn::host::resample_to_steps(curves, 1, 4);
  EXPECT_DOUBLE_EQ(x_step, 10);
  EXPECT_EQ(curves[0].runs[0], (std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(curves[1].runs[0], (std::vector<double>{10, 10, 20, 20}));
  // Smoothed over 2 episodes first: A is 1, 1.5, 2.5, 3.5 by episode.
  std::vector<Curve> smoothed{{"a", {{1, 2, 3, 4}}, {{10, 20, 30, 40}}}};
  vn::host::resample_to_steps(smoothed, 2, 4);
  EXPECT_EQ(smoothed[0].runs[0], (std::vector<double>{1, 1.5, 2.5, 3.5}));
  // Before a run's first episode ends there is nothing to read.
  std::vector<Curve> late{{"a", {{1, 2}}, {{30, 40}}}};
  vn::host::resample_to_steps(late, 1, 4);
  EXPECT_TRUE(std::isnan(late[0].runs[0][0]));
  EXPECT_EQ(late[0].runs[0][2], 1);
}

TEST(ResampleToSteps, ASpreadIsReadAsItsRunAndAMarkGoesToThePointAfterItsEpisode) {
  std::vector<Curve> curves{{"a", {{1, 2, 3, 4}}, {{10, 20, 30, 40}}}};
  curves[0].spread = {0.1, 0.2, 0.3, 0.4};
  curves[0].marks = {1, 3};  // episodes 2 and 4, ending at steps 20 and 40
  EXPECT_DOUBLE_EQ(vn::host::resample_to_steps(curves, 1, 2), 20);  // points at steps 20 and 40
  EXPECT_EQ(curves[0].spread, (std::vector<double>{0.2, 0.4}));
  EXPECT_EQ(curves[0].marks, (std::vector<std::size_t>{0, 1}));
}

TEST_F(Plot, AgainstStepsTheAxisSpansTheSteps) {
  // Same data twice: once with x_step 1 and once with 1000 — only the axis labels differ,
  // and the line spans the same pixels.
  PlotOptions by_steps = options();
  by_steps.x_step = 1000;
  const cv::Mat a = draw({{"a", {constant(5, 50)}}}, options());
  const cv::Mat b = draw({{"a", {constant(5, 50)}}}, by_steps);
  const Row ra = densest_row(a, vn::host::curve_colour(0)), rb = densest_row(b, vn::host::curve_colour(0));
  EXPECT_NEAR(ra.first, rb.first, 30);
  EXPECT_NEAR(ra.last, rb.last, 30);
  EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0) << "the tick labels read steps";
}

TEST_F(Plot, BandShowsTheSpreadOfRunsAndOnlyWhereThereAreSeveral) {
  const std::vector<Curve> curves{{"one run", {constant(4, 40)}}, {"two runs", {constant(0, 40), constant(1, 40)}}};
  const Rgb one = vn::host::curve_colour(0), two = vn::host::curve_colour(1);
  const cv::Mat with_band = draw(curves, options(Band::min_max));
  const int one_y = densest_row(with_band, one).y, two_y = densest_row(with_band, two).y;
  ASSERT_GT(two_y, one_y);
  EXPECT_GT(tints_in_row(with_band, two_y - 20, two), with_band.cols / 3);
  EXPECT_GT(tints_in_row(with_band, two_y + 20, two), with_band.cols / 3);
  EXPECT_LT(tints_in_row(with_band, one_y - 20, one), 5) << "a single run has no band";
  EXPECT_LT(tints_in_row(with_band, one_y + 20, one), 5);

  const cv::Mat no_band = draw(curves, options(Band::none));
  EXPECT_LT(tints_in_row(no_band, densest_row(no_band, two).y - 20, two), 5);
}

// How far the band reaches above the mean, as a fraction of the way up to a reference line
// of one run: the band type sets it.
double band_reach(const cv::Mat& img, Rgb band_colour, Rgb reference_colour) {
  const Row mean = densest_row(img, band_colour);
  const int reference = densest_row(img, reference_colour).y;
  const int x = (mean.first + mean.last) / 2;
  int top = mean.y;
  while (top > 0 && is_tint(img.at<cv::Vec3b>(top - 1, x), band_colour)) --top;
  return double(mean.y - top) / (mean.y - reference);
}

TEST_F(Plot, BandReachesTheExtremeRunsOrOneStandardDeviation) {
  // Runs 0, 0 and 3: mean 1, best run 3, standard deviation √2; the reference line is at 4.
  const std::vector<Curve> curves{{"reference", {constant(4, 40)}},
                                  {"three runs", {constant(0, 40), constant(0, 40), constant(3, 40)}}};
  const Rgb reference = vn::host::curve_colour(0), band = vn::host::curve_colour(1);
  EXPECT_NEAR(band_reach(draw(curves, options(Band::min_max)), band, reference), 2.0 / 3.0, 0.03);
  EXPECT_NEAR(band_reach(draw(curves, options(Band::std)), band, reference), std::sqrt(2.0) / 3.0, 0.03);
}

// A report gives each variant its colour (Curve::style), whatever its place in a figure.
TEST_F(Plot, ACurveWithAStyleIsDrawnInThatColourWhereverItStands) {
  Curve styled{"variant 4", {constant(2, 40)}};
  styled.style = 3;
  const cv::Mat img = draw({styled}, options());
  EXPECT_GT(densest_row(img, vn::host::curve_colour(3)).count, img.cols / 4);
  EXPECT_EQ(densest_row(img, vn::host::curve_colour(0)).count, 0) << "not the first place's colour";
}

// Evaluations during training: a dot where each was measured, and the std over its
// episodes as the band of a single run.
TEST_F(Plot, ASpreadIsTheBandOfOneRunAndMarksAreDots) {
  Curve plain{"reference", {constant(4, 40)}};
  Curve eval{"eval", {constant(1, 40)}};
  eval.spread.assign(40, 1.5);  // mean 1 ± 1.5: up to 2.5, half way to the reference line at 4 from 1
  const Rgb band = vn::host::curve_colour(1), reference = vn::host::curve_colour(0);
  EXPECT_NEAR(band_reach(draw({plain, eval}, options(Band::none)), band, reference), 0.5, 0.03);

  Curve marked{"marked", {constant(1, 40)}};
  marked.marks = {9, 29};
  const cv::Mat dots = draw({marked}, options());
  const Curve unmarked{"marked", {constant(1, 40)}};
  const cv::Mat line = draw({unmarked}, options());
  const Rgb c = vn::host::curve_colour(0);
  const int y = densest_row(line, c).y;
  // A dot stands above and below the line, by the two marks only.
  int above = 0, above_line = 0;
  for (int x = 0; x < dots.cols; ++x) above += is_colour(dots.at<cv::Vec3b>(y - 3, x), c);
  for (int x = 0; x < line.cols; ++x) above_line += is_colour(line.at<cv::Vec3b>(y - 3, x), c);
  EXPECT_EQ(above_line, 0);
  EXPECT_GE(above, 2);
  EXPECT_LE(above, 2 * 12) << "two dots, not a line";
}

TEST_F(Plot, RunsAreSmoothedBeforeTheyAreDrawn) {
  std::vector<double> zigzag;
  for (int e = 0; e < 60; ++e) zigzag.push_back(e % 2 ? 10 : 0);
  PlotOptions smoothed = options();
  smoothed.smooth = 2;
  const Rgb c = vn::host::curve_colour(0);
  EXPECT_GT(densest_row(draw({{"zigzag", {zigzag}}}, smoothed), c).count, 400) << "a flat line at 5";
  EXPECT_LT(densest_row(draw({{"zigzag", {zigzag}}}, options()), c).count, 200) << "unsmoothed, it zigzags";
}

TEST_F(Plot, MissingEpisodesLeaveAGap) {
  std::vector<double> run = constant(2, 40);
  std::fill(run.begin() + 15, run.begin() + 25, nan);
  run[3] = 3;
  const cv::Mat img = draw({{"gappy", {run}}}, options());
  const Rgb c = vn::host::curve_colour(0);
  const Row row = densest_row(img, c);
  int longest = 0;
  for (int x = row.first, gap = 0; x <= row.last; ++x) {
    gap = is_colour(img.at<cv::Vec3b>(row.y, x), c) ? 0 : gap + 1;
    longest = std::max(longest, gap);
  }
  // Episodes 16..25 are missing: the line stops after 15 and starts again at 26.
  EXPECT_NEAR(double(longest) / (row.last - row.first), 10.0 / 39.0, 0.04);
}

TEST_F(Plot, ConstantDataAndASinglePointAreDrawnInTheMiddle) {
  const Rgb c = vn::host::curve_colour(0);
  const cv::Mat flat = draw({{"flat", {constant(-120, 30), constant(-120, 30)}}}, options(Band::std));
  const Row row = densest_row(flat, c);
  EXPECT_GT(row.count, flat.cols / 3);
  EXPECT_GT(row.y, flat.rows * 3 / 10);
  EXPECT_LT(row.y, flat.rows * 7 / 10);

  const cv::Mat point = draw({{"point", {{5.0}}}}, options());
  EXPECT_GT(pixels_of(point, c), 10) << "a single episode is a dot";
}

TEST_F(Plot, ManyCurvesStayDistinguishable) {
  std::vector<Curve> curves;
  for (int i = 0; i < 25; ++i) curves.push_back({"variant " + std::to_string(i), {constant(i, 30)}});
  const cv::Mat img = draw(curves, options());
  ASSERT_EQ(img.cols, 800);
  for (std::size_t i = 0; i < vn::host::curve_palette_size; ++i) {
    EXPECT_GT(densest_row(img, vn::host::curve_colour(i)).count, img.cols / 5) << "colour " << i;
  }
  // Curves 0, 10 and 20 share the first colour; from the bottom up they are solid, dashed
  // and dotted, so each covers less of its row than the one before.
  const Rgb c = vn::host::curve_colour(0);
  std::vector<int> lines;  // the most pixels in the colour in each band of rows, bottom up
  bool inside = false;
  for (int y = img.rows - 1; y >= 0; --y) {
    int n = 0;
    for (int x = 0; x < img.cols; ++x) n += is_colour(img.at<cv::Vec3b>(y, x), c);
    if (n > img.cols / 5 && !inside) lines.push_back(0);
    inside = n > img.cols / 5;
    if (inside) lines.back() = std::max(lines.back(), n);
  }
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_GT(lines[0], 1.15 * lines[1]) << "solid, then dashed";
  EXPECT_GT(lines[1], 1.15 * lines[2]) << "dashed, then dotted";
}

TEST_F(Plot, ErrorsSayWhatIsWrongAndWhere) {
  const fs::path png = dir_ / "out.png";
  const std::string empty = error_of({}, options(), png);
  EXPECT_NE(empty.find(png.string()), std::string::npos) << empty;
  EXPECT_NE(empty.find("nothing to plot: no curves were given"), std::string::npos) << empty;
  EXPECT_NE(error_of({{"nan", {{nan, nan}}}, {"none", {}}}, options(), png).find("nothing to plot"), std::string::npos);

  const fs::path nowhere = dir_ / "no_such_folder" / "out.png";
  const std::string unwritable = error_of({{"a", {{1, 2}}}}, options(), nowhere);
  EXPECT_NE(unwritable.find("plot " + nowhere.string() + ": cannot write the file"), std::string::npos) << unwritable;
  EXPECT_NE(unwritable.find("check that its folder exists"), std::string::npos) << unwritable;

  PlotOptions unsmoothed = options();
  unsmoothed.smooth = 0;
  EXPECT_NE(error_of({{"a", {{1, 2}}}}, unsmoothed, png).find("smoothing window must be at least 1"),
            std::string::npos);
  PlotOptions tiny = options();
  tiny.width = 100;
  EXPECT_NE(error_of({{"a", {{1, 2}}}}, tiny, png).find("too small"), std::string::npos);
  EXPECT_FALSE(fs::exists(png)) << "no file is written when the plot fails";
}

}  // namespace

namespace {

// The legend: two runs called seed_1 are told apart by their folders (they shared a label).
TEST(DistinctLabels, TheFewestTrailingPartsThatTellTheRunsApart) {
  using vn::host::distinct_labels;
  EXPECT_EQ(distinct_labels({"runs/a/seed_1", "runs/b/seed_1"}), (std::vector<std::string>{"a/seed_1", "b/seed_1"}));
  EXPECT_EQ(distinct_labels({"runs/a/seed_1", "runs/a/seed_2/"}), (std::vector<std::string>{"seed_1", "seed_2"}));
  EXPECT_EQ(distinct_labels({"x/s/run", "y/s/run", "quick"}),
            (std::vector<std::string>{"x/s/run", "y/s/run", "quick"}));
  EXPECT_EQ(distinct_labels({"same", "same"}), (std::vector<std::string>{"same", "same"}));
}


// vnhost plot from run folders: runs that share a --label are one curve, the mean of their
// evaluations with the band between them; a run of its own label is a line of its own.
TEST_F(Plot, RunsThatShareALabelAreOneCurveTheirMeanWithABand) {
  auto run_folder = [&](const std::string& name, double success) {
    const fs::path run = dir_ / name;
    fs::create_directories(run);
    std::ofstream episodes(run / "episodes.csv");
    episodes << "episode,steps,return,discounted_return,success,collided,epsilon,wall_time_s,world_seed\n";
    for (int e = 1; e <= 40; ++e) episodes << e << ",10,0,0,0,0,0,0.1," << e << "\n";
    std::ofstream evals(run / "eval_during_training.csv");
    evals << "step,episode,return_mean,return_std,success_rate,collision_rate,out_of_bounds_rate,world_seed\n";
    for (int e = 10; e <= 40; e += 10) evals << e * 10 << "," << e << ",0,0," << success << ",0,0,1-20\n";
    return run;
  };
  const std::vector<fs::path> runs{run_folder("a_s1", 0.2), run_folder("a_s2", 0.6), run_folder("b_s1", 0.9)};
  auto plot = [&](std::vector<std::string> labels, const std::string& band = "min_max") {
    vn::host::PlotCommandOptions o;
    o.runs = runs;
    o.metric = "eval_success";
    o.labels = std::move(labels);
    o.band = band;
    o.out = dir_ / "runs.png";
    vn::host::plot_command(o);
    return cv::imread(o.out.string(), cv::IMREAD_COLOR);
  };
  const Rgb first = vn::host::curve_colour(0), second = vn::host::curve_colour(1), third = vn::host::curve_colour(2);
  const cv::Mat apart = plot({"s1", "s2", "b"});
  const int at_02 = densest_row(apart, first).y, at_06 = densest_row(apart, second).y;
  const int at_09 = densest_row(apart, third).y;
  ASSERT_GT(at_02, at_06 + 40) << "0.2 lies below 0.6";

  const cv::Mat grouped = plot({"a", "a", "b"});
  const Row mean = densest_row(grouped, first);
  EXPECT_NEAR(mean.y, (at_02 + at_06) / 2.0, 3) << "the line is the mean of 0.2 and 0.6";
  EXPECT_GT(tints_in_row(grouped, at_06 + 5, first), grouped.cols / 3) << "the band reaches 0.6";
  EXPECT_GT(tints_in_row(grouped, at_02 - 5, first), grouped.cols / 3) << "the band reaches 0.2";
  EXPECT_LT(tints_in_row(grouped, at_06 - 10, first), 5) << "and stops there";
  EXPECT_NEAR(densest_row(grouped, second).y, at_09, 2) << "b is the second curve, a line of its own";
  EXPECT_LT(pixels_of(grouped, third), 20) << "two curves, not three";

  const cv::Mat no_band = plot({"a", "a", "b"}, "none");
  EXPECT_LT(tints_in_row(no_band, at_06 + 5, first), 5) << "--band none";
}

}  // namespace
