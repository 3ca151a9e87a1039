#include "seeding/tet_quadrature.hpp"

#include <cmath>

#include "core/error.hpp"

namespace solidus::seeding {

namespace {
double factorial(int n) {
  double f = 1.0;
  for (int i = 2; i <= n; ++i) f *= double(i);
  return f;
}
}  // namespace

std::vector<QuadraturePoint> grundmann_moeller_rule(int s) {
  if (s < 0) throw InputError("Grundmann-Moeller rule: s must be >= 0");
  constexpr int n = 3;
  const int d = 2 * s + 1;
  std::vector<QuadraturePoint> rule;
  for (int i = 0; i <= s; ++i) {
    const double denom = double(d + n - 2 * i);
    // n! converts from the standard simplex (volume 1/n!) to fractions of the element volume.
    const double w = (i % 2 == 0 ? 1.0 : -1.0) * std::pow(2.0, -2.0 * s) * std::pow(denom, d) /
                     (factorial(i) * factorial(d + n - i)) * factorial(n);
    const int m = s - i;  // |beta|
    for (int b0 = m; b0 >= 0; --b0)
      for (int b1 = m - b0; b1 >= 0; --b1)
        for (int b2 = m - b0 - b1; b2 >= 0; --b2) {
          const int b3 = m - b0 - b1 - b2;
          rule.push_back({{(2.0 * b0 + 1.0) / denom, (2.0 * b1 + 1.0) / denom,
                           (2.0 * b2 + 1.0) / denom, (2.0 * b3 + 1.0) / denom},
                          w});
        }
  }
  return rule;
}

const std::vector<QuadraturePoint>& degree5_rule() {
  static const std::vector<QuadraturePoint> rule = grundmann_moeller_rule(2);
  return rule;
}

}  // namespace solidus::seeding
