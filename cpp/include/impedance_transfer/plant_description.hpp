// What a plant declares about itself, beside its torque: the registry entry.
//
// Every plant class carries, as static members,
//
//   kName       unique snake_case name ("maccepa"), used in messages and by Python
//   kClassName  the Python class name ("Maccepa")
//   kSummary    one line: what it is, with the paper's equation
//   kRole       PlantRole::Human (a demonstrator) or PlantRole::Robot
//   kHasServo   whether the servo-lag dynamics (docs/models.md) apply to its commands
//   commands()  name, unit and meaning of each of the S commands
//   param_fields()  a tuple of ParamField: name, unit, doc and the member of Params
//
// and optionally presets() (named parameter sets, e.g. a lab device). The
// bindings, the C++ tests, the benchmarks and the Python classes are all
// generated from these declarations and the list in plants.hpp, so the
// declarations are the single source of names, units, docs and defaults
// (the defaults are those of a value-initialised Params).
#pragma once

#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace impedance_transfer {

enum class PlantRole { Human = 0, Robot = 1 };

// One command (or any named signal): name, unit and meaning.
struct SignalInfo {
  std::string name;
  std::string unit;
  std::string doc;
};

// One field of a plant's Params: a double, a fixed-size Eigen vector or
// matrix, or the JointInertia block (bound as its inertia and damping).
template <class Params, class M>
struct ParamField {
  const char* name;
  const char* unit;
  const char* doc;
  M Params::* member;
};

template <class Params, class M>
constexpr ParamField<Params, M> param(const char* name, M Params::* member, const char* unit,
                                      const char* doc) {
  return {name, unit, doc, member};
}

// A named parameter set (presets() returns a std::vector of these).
template <class Params>
struct Preset {
  std::string name;
  std::string doc;
  Params params;
};

template <class Plant, class = void>
struct has_presets : std::false_type {};
template <class Plant>
struct has_presets<Plant, std::void_t<decltype(Plant::presets())>> : std::true_type {};

// Applies f to every ParamField of Plant::param_fields().
template <class Plant, class F>
void for_each_param(F&& f) {
  std::apply([&](const auto&... field) { (f(field), ...); }, Plant::param_fields());
}

}  // namespace impedance_transfer
