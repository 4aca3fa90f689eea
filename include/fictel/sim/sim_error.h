// The simulator's one exception type. The simulated world is set up at the edge, from a
// configuration and model files: a constructor that is handed a bad parameter or a model it
// cannot use (a missing site, a wrong integrator) throws SimError naming the field, and the
// command line reports it as bad input (exit code 2). configure() methods return a Status
// instead (docs/contract.md); nothing throws once a run has started.
#pragma once

#include <stdexcept>

namespace fictel::sim {

class SimError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fictel::sim
