#pragma once
// The two kinds of failure every tool distinguishes (exit codes in cli/tool.hpp):
//   InputError — bad input or usage: a file, option or dataset is not what was expected (exit 2);
//   RunError   — the run itself failed: a solver diverged, a blow-up was detected (exit 1).
// Messages are one line and name the file, option or dataset and what was expected.
#include <stdexcept>
#include <string>

namespace solidus {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace solidus
