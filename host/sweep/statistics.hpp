// What a results table says about runs over seeds: a mean with its 95% confidence
// interval, and the difference of two means with Welch's t-test. Both use Student's t
// (Boost.Math), since a sweep has a handful of seeds and a normal interval would be too
// narrow: with 3 seeds t₀.₉₇₅ is 4.30, not 1.96.
#pragma once

#include <vector>

namespace vn::host {

struct Estimate {
  int n = 0;          // finite values
  double mean = 0;    // NaN when n is 0
  double std = 0;     // sample standard deviation (n − 1); 0 for one value
  double ci95 = 0;    // half-width: mean ± t₀.₉₇₅,ₙ₋₁·std/√n; NaN for fewer than 2 values
};

// Over the finite values of `x` (a run that never reached a mark gives NaN and is left out).
Estimate estimate(const std::vector<double>& x);

struct Difference {
  double diff = 0;        // mean(a) − mean(b)
  double ci_low = 0, ci_high = 0;  // 95%, with Welch's degrees of freedom
  double t = 0, df = 0;   // Welch's statistic and the Welch–Satterthwaite degrees of freedom
  double p = 0;           // two-sided
};

// Welch's unequal-variance t-test of a against b. Fewer than 2 values on either side, or
// no spread on both, give NaN for everything but diff.
Difference welch(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace vn::host
