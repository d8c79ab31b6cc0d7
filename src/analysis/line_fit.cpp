#include "analysis/line_fit.hpp"

#include <algorithm>
#include <cmath>

namespace capsph {

LineFit fit_line(const std::vector<Real>& x, const std::vector<Real>& y) {
  LineFit f;
  const std::size_t n = std::min(x.size(), y.size());
  f.points = n;
  if (n < 2) return f;
  Real mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  Real sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  Real ss = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Real e = y[k] - (f.slope * x[k] + f.intercept);
    ss += e * e;
  }
  f.rms_residual = std::sqrt(ss / n);
  f.slope_error = n > 2 ? std::sqrt(ss / (n - 2) / sxx) : 0;
  f.valid = true;
  return f;
}

}  // namespace capsph
