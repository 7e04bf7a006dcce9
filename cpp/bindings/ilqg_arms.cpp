// ILQG solve overloads for the plain dynamics of the multi-joint plants: one of
// the three translation units of the solver bindings (ilqg_binder.hpp).
#include "ilqg_binder.hpp"

namespace impedance_transfer::bindings {

void bind_ilqg_arms(py::module_& m) { bind_registry_solvers<SolverGroup::MultiJoint>(m); }

}  // namespace impedance_transfer::bindings
