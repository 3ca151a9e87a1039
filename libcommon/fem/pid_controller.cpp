#include "fem/pid_controller.hpp"

#include <algorithm>

namespace solidus::fem {

double PidController::update(double error, double measurement, double dt) {
  const double derivative = primed_ && dt > 0 ? -(measurement - last_measurement_) / dt : 0.0;
  last_measurement_ = measurement;
  primed_ = true;
  const double trial_integral = integral_ + error * dt;
  const double raw = g_.kp * error + g_.ki * trial_integral + g_.kd * derivative;
  const bool saturated_high = raw > g_.output_max && error > 0;
  const bool saturated_low = raw < 0.0 && error < 0;
  if (!saturated_high && !saturated_low) integral_ = trial_integral;
  const double u = g_.kp * error + g_.ki * integral_ + g_.kd * derivative;
  return std::clamp(u, 0.0, g_.output_max);
}

void PidController::reset() {
  integral_ = 0.0;
  last_measurement_ = 0.0;
  primed_ = false;
}

}  // namespace solidus::fem
