#include "figures/figure.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <vector>
#include <vn/error.hpp>

#include "files/file_writes.hpp"

namespace vn::host::figure {

TextBox measure(const std::string& text, double scale, int thickness) {
  TextBox box;
  box.size = cv::getTextSize(text, kFont, scale, thickness, &box.baseline);
  return box;
}

double fitted(const std::string& text, double scale, int thickness, int max_width) {
  const int width = measure(text, scale, thickness).size.width;
  return width <= max_width ? scale : scale * max_width / width;
}

std::string shortened(const std::string& text, double scale, int max_width) {
  if (measure(text, scale).size.width <= max_width) return text;
  std::string cut = text;
  while (!cut.empty() && measure(cut + "...", scale).size.width > max_width) cut.pop_back();
  return cut + "...";
}

void put_text(cv::Mat& img, const std::string& text, cv::Point org, double scale, int thickness) {
  cv::putText(img, text, org, kFont, scale, kInk, thickness, cv::LINE_AA);
}

void put_upwards(cv::Mat& img, const std::string& text, int x, int y, double scale) {
  const TextBox box = measure(text, scale);
  cv::Mat patch(box.size.height + box.baseline + 2, box.size.width + 2, CV_8UC3, kBackground);
  put_text(patch, text, {1, box.size.height + 1}, scale);
  cv::rotate(patch, patch, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int top = std::clamp(y - patch.rows / 2, 0, img.rows - patch.rows);
  patch.copyTo(img(cv::Rect(x, top, patch.cols, patch.rows)));
}

std::string tick_label(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::abs(value) < step * 1e-6) value = 0;  // no "-0.0" from rounding
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void write_png(const cv::Mat& bgr, const std::filesystem::path& png, const std::string& what) {
  std::vector<unsigned char> bytes;
  cv::imencode(".png", bgr, bytes);
  refuse_link(png);
  std::ofstream out(png, std::ios::binary);
  if (out) out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (out) out.close();
  if (!out) {
    throw Error(what + ": cannot write the file (" + std::strerror(errno) +
                "); check that its folder exists and can be written");
  }
}

}  // namespace vn::host::figure
