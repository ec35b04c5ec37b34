#include "sweep/statistics.hpp"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace vn::host {
namespace {

std::vector<double> finite(const std::vector<double>& x) {
  std::vector<double> out;
  for (const double v : x) {
    if (std::isfinite(v)) out.push_back(v);
  }
  return out;
}

double t975(double df) { return boost::math::quantile(boost::math::students_t(df), 0.975); }

}  // namespace

Estimate estimate(const std::vector<double>& values) {
  const std::vector<double> x = finite(values);
  Estimate e;
  e.n = static_cast<int>(x.size());
  if (x.empty()) {
    e.mean = e.std = e.ci95 = NAN;
    return e;
  }
  for (const double v : x) e.mean += v;
  e.mean /= e.n;
  if (e.n < 2) {
    e.ci95 = NAN;
    return e;
  }
  double squares = 0;
  for (const double v : x) squares += (v - e.mean) * (v - e.mean);
  e.std = std::sqrt(squares / (e.n - 1));
  e.ci95 = t975(e.n - 1) * e.std / std::sqrt(double(e.n));
  return e;
}

Difference welch(const std::vector<double>& a, const std::vector<double>& b) {
  const Estimate ea = estimate(a), eb = estimate(b);
  Difference d;
  d.diff = ea.mean - eb.mean;
  d.ci_low = d.ci_high = d.t = d.df = d.p = NAN;
  if (ea.n < 2 || eb.n < 2) return d;
  const double va = ea.std * ea.std / ea.n, vb = eb.std * eb.std / eb.n;
  if (va + vb == 0) return d;
  const double se = std::sqrt(va + vb);
  d.t = d.diff / se;
  d.df = (va + vb) * (va + vb) / (va * va / (ea.n - 1) + vb * vb / (eb.n - 1));
  const double half = t975(d.df) * se;
  d.ci_low = d.diff - half;
  d.ci_high = d.diff + half;
  d.p = 2 * boost::math::cdf(boost::math::complement(boost::math::students_t(d.df), std::abs(d.t)));
  return d;
}

}  // namespace vn::host
