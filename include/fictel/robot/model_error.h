// The robot model's one exception type: a MuJoCo model file that cannot be loaded, or that lacks
// what the Panda model needs (a joint, its range, its motor). Thrown while a model is built, at
// set-up; the command line reports it as bad input (exit code 2).
#pragma once

#include <stdexcept>

namespace fictel::robot {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fictel::robot
