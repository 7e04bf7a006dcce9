// One bind_* function per concept; module.cpp only assembles them.
#pragma once

#include <pybind11/pybind11.h>

namespace impedance_transfer::bindings {
void bind_plants(pybind11::module_& m);
void bind_dynamics(pybind11::module_& m);
void bind_ilqg(pybind11::module_& m);
void bind_tracker(pybind11::module_& m);
void bind_open_loop(pybind11::module_& m);
}  // namespace impedance_transfer::bindings
