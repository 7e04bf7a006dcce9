// ILQG solve overloads for the servo-lag models (kIlqgServo): a second
// translation unit of the ILQG bindings, so that the two halves compile in
// parallel.
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg_servo(py::module_& m) { bind_registry_solvers<true>(m); }

}  // namespace impedance_transfer::bindings
