// The plant registry: the one list that every layer iterates. The bindings
// (plants, dynamics with and without servo lag, ILQG, tracker), the Python
// classes in impedance_transfer.plants, the C++ unit tests, the benchmarks
// and the Python contract tests are generated from it.
//
// Adding a plant: write its header in plants/ (the contract of plant.hpp and
// the declarations of plant_description.hpp) and add it to PlantList below.
#pragma once

#include <tuple>

#include "impedance_transfer/plants/coupled_vsa_arm.hpp"
#include "impedance_transfer/plants/edinburgh_sea.hpp"
#include "impedance_transfer/plants/ideal_vsa.hpp"
#include "impedance_transfer/plants/maccepa.hpp"
#include "impedance_transfer/plants/maccepa_arm.hpp"
#include "impedance_transfer/plants/muscle_joint.hpp"
#include "impedance_transfer/plants/qbmove.hpp"
#include "impedance_transfer/plants/qbmove_arm.hpp"

namespace impedance_transfer {

using IdealVSA1 = IdealVSA<1>;
using IdealVSA2 = IdealVSA<2>;  // two independent joints: exercises P > 1 everywhere

// Two-link arms (P = 2, configuration-dependent inertia, links.hpp): HumanArm and
// the robot arms MaccepaArm, QbMoveArm and CoupledVsaArm.
using PlantList = std::tuple<IdealVSA1, IdealVSA2, Maccepa, EdinburghSEA, HumanWrist, QbMove,
                             HumanArm, MaccepaArm, QbMoveArm, CoupledVsaArm>;

// Calls f(Plant{}) for every registered plant, in registry order.
template <class F>
void for_each_plant_type(F&& f) {
  std::apply([&](auto... p) { (f(p), ...); }, PlantList{});
}

}  // namespace impedance_transfer
