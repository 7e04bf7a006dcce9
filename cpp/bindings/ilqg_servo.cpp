// ILQG solve overloads for the servo-lag models: a second translation unit of
// the ILQG bindings, so that the two halves compile in parallel.
//
// ILQG with servo lag is compiled for the one-joint robots. The arms' servo
// models (12 and 16 states, second-order jets over up to 22 variables) would
// about double the extension's compile time; ILQG on an arm runs on its joint
// dynamics (python/impedance_transfer/ilqg.py tells a caller so).
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg_servo(py::module_& m) {
  for_each_plant_type([&](auto plant) {
    using Plant = decltype(plant);
    if constexpr (Plant::kHasServo && Plant::P == 1) bind_dyn_solver<JointDynamics<Plant, true>>(m);
  });
}

}  // namespace impedance_transfer::bindings
