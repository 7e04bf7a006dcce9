// Shared helpers of the binding files: array-like inputs to row batches,
// outputs that keep the caller's shape (a single point in, a single point
// out), C++ arrays exposed to NumPy without a copy, and keyword constructors
// of settings structs whose defaults come from the C++ struct. Only the
// bindings include pybind11; the checks themselves live in the core.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

#include "impedance_transfer/batch.hpp"

namespace impedance_transfer::bindings {

namespace py = pybind11;

// A batch input and whether the caller passed a single point.
struct Rows {
  RowMatrix m;
  bool single = false;
};

// Converts an array-like of shape (d,), (N, d), or a scalar or (N,) when
// d = 1, to rows (N, d). Complex and non-numeric input is rejected, naming
// the argument; finiteness is checked by the core.
inline py::array_t<double> as_float_array(py::handle obj, const char* name) {
  if (py::isinstance<py::array_t<double>>(obj)) {  // fast path: already float64
    auto a = py::reinterpret_borrow<py::array_t<double>>(obj);
    if (a.flags() & py::array::c_style) return a;
  }
  py::array a;
  try {
    a = py::array::ensure(obj);
  } catch (py::error_already_set&) {
    a = py::array();
  }
  if (!a) {
    PyErr_Clear();
    throw InvalidArgument(std::string(name) + " must be a float array, got " +
                          std::string(py::str(py::repr(obj))));
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
    throw InvalidArgument(std::string(name) + " must hold real numbers, got dtype " +
                          std::string(py::str(a.dtype())));
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

inline Rows to_rows(py::handle obj, Eigen::Index d, const char* name) {
  const py::array_t<double> a = as_float_array(obj, name);
  auto shape = [&] {
    std::string s = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
    return s + (a.ndim() == 1 ? ",)" : ")");
  };
  Rows r;
  const double* p = a.data();
  if (a.ndim() == 0 && d == 1) {
    r.m = RowMatrix::Constant(1, 1, p[0]);
    r.single = true;
  } else if (a.ndim() == 1 && a.shape(0) == d) {
    r.m = Eigen::Map<const RowMatrix>(p, 1, d);
    r.single = true;
  } else if (a.ndim() == 1 && d == 1) {
    r.m = Eigen::Map<const RowMatrix>(p, a.shape(0), 1);
  } else if (a.ndim() == 2 && a.shape(1) == d) {
    r.m = Eigen::Map<const RowMatrix>(p, a.shape(0), d);
  } else {
    throw InvalidArgument(std::string(name) + " must have shape (" + std::to_string(d) +
                          ",) or (N, " + std::to_string(d) + "), got " + shape());
  }
  return r;
}

// A flat vector of `size` values (a scalar is accepted when size = 1); none -> empty.
inline Eigen::VectorXd to_vector(py::handle obj, const char* name, Eigen::Index size) {
  if (obj.is_none()) return {};
  const Rows r = to_rows(obj, size, name);
  if (!r.single)
    throw InvalidArgument(std::string(name) + " must have " + std::to_string(size) +
                          " elements, got " + std::to_string(r.m.size()));
  return r.m.row(0).transpose();
}

// Any 1-D array-like as a vector (its length is checked by the core).
inline Eigen::VectorXd to_flat(py::handle obj, const char* name) {
  const py::array_t<double> a = as_float_array(obj, name);
  if (a.ndim() != 1)
    throw InvalidArgument(std::string(name) + " must be one-dimensional, got " +
                          std::to_string(a.ndim()) + " dimensions");
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

// NumPy view of a row-major matrix owned by `owner` (no copy); drop_first
// returns row 0 alone (a single point), column 0 alone with flat.
inline py::array matrix_view(const RowMatrix& m, py::handle owner, bool drop_first = false,
                             bool flat = false) {
  const py::ssize_t r = m.rows(), c = m.cols(), s = sizeof(double);
  py::array a(py::dtype::of<double>(), {r, c}, {c * s, s}, m.data(), owner);
  if (flat) a = a[py::make_tuple(py::ellipsis(), 0)];
  if (drop_first) a = a[py::int_(0)];
  return a;
}

inline py::array stack_view(const MatrixStack& m, py::handle owner, bool drop_first = false) {
  const py::ssize_t s = sizeof(double);
  py::array a(py::dtype::of<double>(), {m.n, m.rows, m.cols}, {m.rows * m.cols * s, m.cols * s, s},
              m.data.data(), owner);
  if (drop_first) a = a[py::int_(0)];
  return a;
}

template <class V>
py::array vector_view(const V& v, py::handle owner, bool drop_first = false) {
  using T = typename V::Scalar;
  py::array a(py::dtype::of<T>(), {static_cast<py::ssize_t>(v.size())},
              {static_cast<py::ssize_t>(sizeof(T))}, v.data(), owner);
  if (drop_first) a = a[py::int_(0)];
  return a;
}

// Per-joint output rows (N, P): a float for one point of a one-joint plant,
// (P,) for one point, (N,) for a batch of a one-joint plant, else (N, P).
inline py::object joint_output(RowMatrix rows, bool single) {
  if (single && rows.cols() == 1) return py::float_(rows(0, 0));
  if (single) return py::cast(Eigen::VectorXd(rows.row(0).transpose()));
  if (rows.cols() == 1) return py::cast(Eigen::VectorXd(rows.col(0)));
  return py::cast(std::move(rows));
}

// A class constant as a static property: a function pointer, whose type is
// the same for every class and value.
template <class V, V Value>
V static_value(py::object) {
  return Value;
}

// Releases the GIL for batch loops over more than a few rows (for a single
// row the release costs more than it frees).
class ReleaseGil {
 public:
  explicit ReleaseGil(Eigen::Index rows) {
    if (rows > 64) release_.emplace();
  }

 private:
  std::optional<py::gil_scoped_release> release_;
};

// A batch result and whether the inputs were single points (then every
// per-row field drops its first axis).
template <class T>
struct Shaped {
  T value;
  bool single = false;
};

// Binds a per-row field of a Shaped<T> result as a NumPy view.
template <class T, class Get>
void def_rows(py::class_<Shaped<T>>& c, const char* name, Get get, const char* doc) {
  c.def_property_readonly(
      name,
      [get](py::object self) -> py::object {
        const Shaped<T>& s = self.cast<const Shaped<T>&>();
        const auto& field = get(s.value);
        using F = std::decay_t<decltype(field)>;
        if constexpr (std::is_same_v<F, MatrixStack>)
          return stack_view(field, self, s.single);
        else if constexpr (std::is_same_v<F, RowMatrix>)
          return matrix_view(field, self, s.single);
        else if constexpr (std::is_same_v<F, std::vector<SolveStatus>>)
          return s.single ? py::cast(field[0]) : py::cast(field);
        else
          return vector_view(field, self, s.single);
      },
      doc);
}

// A Python value converted to a field's C++ type, or an error naming the
// field ("TrackerSettings.newton_iterations must be an int ...") instead of
// pybind11's "incompatible function arguments": an integer out of the C++
// range is a ValueError, any other mismatch a TypeError.
template <class T>
const char* type_label() {
  if constexpr (std::is_same_v<T, bool>)
    return "a bool";
  else if constexpr (std::is_same_v<T, std::optional<bool>>)
    return "a bool or None";
  else if constexpr (std::is_integral_v<T>)
    return "an int";
  else if constexpr (std::is_floating_point_v<T>)
    return "a float";
  else
    return "a value of the field's type";
}

// Python's bool or NumPy's (numpy.bool, named bool_ before NumPy 2); Python
// counts a bool as an int.
inline bool is_bool(py::handle v) {
  if (py::isinstance<py::bool_>(v)) return true;
  const std::string name = py::str(py::type::handle_of(v).attr("__name__"));
  return name == "bool" || name == "bool_";
}

template <class T>
T named_cast(py::handle v, const std::string& where) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // an exact integer (no float, no bool), within the C++ range
    if (!is_bool(v) && (py::isinstance<py::int_>(v) || PyIndex_Check(v.ptr()))) {
      const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
      if (!i) throw py::error_already_set();
      try {
        return i.cast<T>();
      } catch (py::cast_error&) {
        throw InvalidArgument(
            where + " must be an int in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
            std::to_string(std::numeric_limits<T>::max()) + "], got " + std::string(py::str(i)));
      }
    }
  } else if constexpr (std::is_same_v<T, std::optional<bool>>) {
    // a tri-state setting: None, or a bool (no truth value of another type)
    if (v.is_none()) return std::nullopt;
    if (is_bool(v)) return v.cast<bool>();
  } else if constexpr (std::is_floating_point_v<T>) {
    // a real number, not a bool
    if (!is_bool(v)) {
      try {
        return v.cast<T>();
      } catch (py::cast_error&) {
      }
    }
  } else {
    try {
      return v.cast<T>();
    } catch (py::cast_error&) {
    }
  }
  throw py::type_error(where + " must be " + type_label<T>() + ", got " +
                       std::string(py::str(py::repr(v))) + " (" +
                       std::string(py::str(py::type::handle_of(v).attr("__name__"))) + ")");
}

// Keyword-only constructor and read-write fields of a settings struct:
// def_settings(cls, field("max_iterations", &S::max_iterations, "doc"), ...).
// The keyword defaults are those of a value-initialised S, so each default
// exists once, in C++. A field may take another Python type A and convert it
// (e.g. one float for a per-command vector); the conversion gets the field's
// qualified name for its error messages.
template <class S, class M, class A = M>
struct Field {
  const char* name;
  M S::* member;
  const char* doc;
  M (*convert)(const A&, const std::string&) = nullptr;

  M from(const A& a, const std::string& where) const {
    if constexpr (std::is_same_v<A, M>)
      return a;
    else
      return convert(a, where);
  }
  // Any Python value: converted, or an error naming the field.
  M from_object(py::handle v, const std::string& where) const {
    if constexpr (std::is_same_v<A, M>)
      return named_cast<M>(v, where);
    else
      return convert(py::reinterpret_borrow<py::object>(v), where);
  }
};
template <class S, class M>
Field<S, M> field(const char* name, M S::* member, const char* doc) {
  return {name, member, doc};
}
template <class S, class M, class A>
Field<S, M, A> field(const char* name, M S::* member, const char* doc,
                     M (*convert)(const A&, const std::string&)) {
  return {name, member, doc, convert};
}

// One float (the same for every entry), None (empty) or a sequence of floats.
inline std::vector<double> values_or_scalar(const py::object& v, const std::string& where) {
  if (v.is_none()) return {};
  if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v))
    return {named_cast<double>(v, where)};
  const py::array_t<double> a = as_float_array(v, where.c_str());
  return std::vector<double>(a.data(), a.data() + a.size());
}

// None (empty), one name, or a sequence of names.
inline std::vector<std::string> names_or_none(const py::object& v, const std::string& where) {
  if (v.is_none()) return {};
  if (py::isinstance<py::str>(v)) return {v.cast<std::string>()};
  if (!py::isinstance<py::iterable>(v))
    throw py::type_error(where + " must be a feature name or a sequence of names, got " +
                         std::string(py::str(py::repr(v))));
  std::vector<std::string> out;
  for (py::handle item : v) {
    if (!py::isinstance<py::str>(item))
      throw py::type_error(where + ": feature names must be strings, got " +
                           std::string(py::str(py::repr(item))));
    out.push_back(item.cast<std::string>());
  }
  return out;
}

// A number argument of a typed signature that refuses a bool, which pybind11's
// int and float casters take (a Python bool is an int).
template <class T>
struct NoBool {
  T value{};
};
template <class T>
using typed_arg_t =
    std::conditional_t<std::is_arithmetic_v<T> && !std::is_same_v<T, bool>, NoBool<T>, T>;
template <class T>
const T& unwrap(const NoBool<T>& v) {
  return v.value;
}
template <class T>
const T& unwrap(const T& v) {
  return v;
}

template <class S>
std::string settings_name() {
  return std::string(py::str(py::type::of<S>().attr("__name__")));
}

template <class S, class... M, class... A>
void def_settings(py::class_<S>& c, Field<S, M, A>... f) {
  const S d{};
  // The typed signature documents each setting's type and default; its number
  // arguments refuse a bool (NoBool), so such a call falls through to the next.
  c.def(py::init([f...](const typed_arg_t<A>&... v) {
          S s{};
          const std::string cls = settings_name<S>() + ".";
          ((s.*(f.member) = f.from(unwrap(v), cls + f.name)), ...);
          return s;
        }),
        py::kw_only(), (py::arg(f.name) = py::cast(d.*(f.member)))...);
  // Reached when the typed signature does not match: the same construction
  // from any Python values, with errors that name the setting and the value.
  c.def(py::init([f...](const py::kwargs& kw) {
          S s{};
          const std::string cls = settings_name<S>();
          for (const auto& item : kw) {
            const std::string key = py::str(item.first);
            bool found = false;
            ((key == f.name
                  ? (s.*(f.member) = f.from_object(item.second, cls + "." + f.name), found = true)
                  : false),
             ...);
            if (!found) {
              std::string valid;
              ((valid += (valid.empty() ? "" : ", ") + std::string(f.name)), ...);
              throw py::type_error(cls + ": unknown setting '" + key + "'; valid: " + valid);
            }
          }
          return s;
        }),
        "Keyword construction from any Python values (errors name the setting)");
  (c.def_property(
       f.name, [f](const S& s) { return s.*(f.member); },
       [f](S& s, py::handle v) {
         s.*(f.member) = f.from_object(v, settings_name<S>() + "." + f.name);
       },
       f.doc),
   ...);
  c.def(
      "as_dict",
      [f...](const S& s) {
        py::dict out;
        ((out[f.name] = py::cast(s.*(f.member))), ...);
        return out;
      },
      "The settings as a dict of plain values");
  c.def("__repr__", [f...](const S& s) {
    std::string r = settings_name<S>() + "(";
    bool first = true;
    ((r += (first ? "" : ", ") + std::string(f.name) + "=" +
           std::string(py::str(py::repr(py::cast(s.*(f.member))))),
      first = false),
     ...);
    return r + ")";
  });
  c.def(py::pickle([f...](const S& s) { return py::make_tuple(py::cast(s.*(f.member))...); },
                   [f...](const py::tuple& t) {
                     S s;
                     std::size_t i = 0;
                     ((s.*(f.member) = t[i++].template cast<M>()), ...);
                     return s;
                   }));
}

}  // namespace impedance_transfer::bindings

namespace pybind11::detail {
template <class T>
struct type_caster<impedance_transfer::bindings::NoBool<T>> {
  PYBIND11_TYPE_CASTER(impedance_transfer::bindings::NoBool<T>, make_caster<T>::name);
  bool load(handle src, bool convert) {
    if (impedance_transfer::bindings::is_bool(src)) return false;
    make_caster<T> inner;
    if (!inner.load(src, convert)) return false;
    value.value = cast_op<T>(inner);
    return true;
  }
  static handle cast(const impedance_transfer::bindings::NoBool<T>& v, return_value_policy policy,
                     handle parent) {
    return make_caster<T>::cast(v.value, policy, parent);
  }
};
}  // namespace pybind11::detail
