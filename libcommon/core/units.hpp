#pragma once
// SI everywhere in code and files; kelvin for temperature. Options and tables in °C carry
// "_C" / "[degC]" in their names and are converted at the edge with these helpers.
namespace solidus::units {
inline constexpr double kelvin_offset = 273.15;
constexpr double celsius_to_kelvin(double t_c) { return t_c + kelvin_offset; }
constexpr double kelvin_to_celsius(double t_k) { return t_k - kelvin_offset; }
inline constexpr double stefan_boltzmann = 5.670374419e-8;  // W/(m^2 K^4), CODATA 2018
inline constexpr double standard_gravity = 9.80665;         // m/s^2
}  // namespace solidus::units
