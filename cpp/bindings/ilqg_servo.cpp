// ILQG solve overloads for the wrist and the servo-lag models (a second
// translation unit of the ILQG bindings so that the build runs in parallel).
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg_servo(py::module_& m) {
  bind_dyn_solver<JointDynamics<HumanWrist>>(m);
  bind_dyn_solver<JointDynamics<IdealVSA1, true>>(m);
  bind_dyn_solver<JointDynamics<Maccepa, true>>(m);
  bind_dyn_solver<JointDynamics<EdinburghSEA, true>>(m);
}

}  // namespace impedance_transfer::bindings
