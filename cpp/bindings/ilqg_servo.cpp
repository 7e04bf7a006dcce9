// ILQG solve overloads for the servo-lag models (kIlqgServo): one of the three
// translation units of the solver bindings (ilqg_binder.hpp).
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg_servo(py::module_& m) { bind_registry_solvers<SolverGroup::Servo>(m); }

}  // namespace impedance_transfer::bindings
