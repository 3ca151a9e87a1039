#pragma once
// A discrete PID controller for the control thermocouple, evaluated once per time step:
//   u = Kp e + Ki ∫ e dt + Kd de/dt,  e = setpoint - measured,
// with the output clamped to [0, u_max] (a Gleeble can only heat) and conditional integration
// as anti-windup: the integral does not grow while the output is saturated in the direction the
// error pushes it. The derivative acts on the measurement (no kick at setpoint changes).
namespace solidus::fem {

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;  // units of the output per K, per K s, times s per K
  double output_max = 0.0;              // clamp
};

class PidController {
 public:
  explicit PidController(PidGains g) : g_(g) {}
  // Output for the coming step of length dt, from the error now and the measurement now.
  double update(double error, double measurement, double dt);
  void reset();

  // State, for resume.
  double integral() const { return integral_; }
  double last_measurement() const { return last_measurement_; }
  bool primed() const { return primed_; }
  void restore(double integral, double last_measurement, bool primed) {
    integral_ = integral;
    last_measurement_ = last_measurement;
    primed_ = primed;
  }

 private:
  PidGains g_;
  double integral_ = 0.0;
  double last_measurement_ = 0.0;
  bool primed_ = false;
};

}  // namespace solidus::fem
