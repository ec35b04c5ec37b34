// What every figure vnhost draws shares — learning curves (plot.cpp), camera pictures and
// maps (pictures.cpp): its colours, type and spacing, text written with OpenCV (measured,
// fitted into a width, shortened, written upwards) and the PNG file it ends as.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace vn::host::figure {

inline const cv::Scalar kBackground(255, 255, 255), kInk(30, 30, 30), kLegendBorder(170, 170, 170);
inline constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
inline constexpr double kTickScale = 0.45, kLabelScale = 0.55;
inline constexpr int kMargin = 14;     // around a figure
inline constexpr int kGap = 8;         // between neighbouring texts, and texts and frames
inline constexpr int kTickLength = 5;  // outside the frame
// Sub-pixel positions for cv::line and friends, so that short paths keep their shape.
inline constexpr int kShift = 4;
inline constexpr double kSubpixel = 1 << kShift;

struct TextBox {
  cv::Size size;  // width, and height from the baseline up
  int baseline;   // below the baseline
};

TextBox measure(const std::string& text, double scale, int thickness = 1);

// The scale at which text fits into max_width: long titles and labels shrink instead of clipping.
double fitted(const std::string& text, double scale, int thickness, int max_width);

// Text that does not fit into max_width loses characters at the end, marked by "...".
std::string shortened(const std::string& text, double scale, int max_width);

// org is the left end of the baseline, as for cv::putText.
void put_text(cv::Mat& img, const std::string& text, cv::Point org, double scale, int thickness = 1);

// A label written upwards (cv::putText writes only across), its left edge at x, centred on y.
void put_upwards(cv::Mat& img, const std::string& text, int x, int y, double scale);

// Enough decimals to tell neighbouring ticks `step` apart, and no more.
std::string tick_label(double value, double step);

// Writes the picture as a PNG; `what` starts the error message when it cannot.
void write_png(const cv::Mat& bgr, const std::filesystem::path& png, const std::string& what);

}  // namespace vn::host::figure
