// Registry of all plants. Adding a plant: one header in plants/ and one entry
// in PlantList below; bindings, C++ tests and benchmarks iterate this list,
// and the Python contract tests iterate impedance_transfer.plants.REGISTRY.
#pragma once

#include <tuple>

#include "impedance_transfer/plants/edinburgh_sea.hpp"
#include "impedance_transfer/plants/ideal_vsa.hpp"
#include "impedance_transfer/plants/maccepa.hpp"
#include "impedance_transfer/plants/muscle_wrist.hpp"

namespace impedance_transfer {

using IdealVSA1 = IdealVSA<1>;
using IdealVSA2 = IdealVSA<2>;  // two independent joints: exercises P > 1 everywhere

using PlantList = std::tuple<IdealVSA1, IdealVSA2, Maccepa, EdinburghSEA, HumanWrist>;

template <class F>
void for_each_plant_type(F&& f) {
  std::apply([&](auto... p) { (f(p), ...); }, PlantList{});
}

}  // namespace impedance_transfer
