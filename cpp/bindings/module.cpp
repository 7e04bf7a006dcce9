// The _core extension module: assembles the per-concept bindings.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "C++ core of impedance_transfer: plants, impedance, dynamics (Eigen, exact AD derivatives)";
  impedance_transfer::bindings::bind_plants(m);
  impedance_transfer::bindings::bind_dynamics(m);
  impedance_transfer::bindings::bind_ilqg(m);
  impedance_transfer::bindings::bind_tracker(m);
  impedance_transfer::bindings::bind_open_loop(m);
}
