// Exact derivatives of a discrete model's step (ilqg_models.hpp): the model's
// closed form where it has one, else forward-mode AD on its templated step.
#pragma once

#include <array>
#include <type_traits>
#include <utility>

#include "impedance_transfer/autodiff.hpp"
#include "impedance_transfer/jet2.hpp"
#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

// Whether a model provides closed-form step derivatives (ilqg_models.hpp):
// step_derivatives(x, u, A, B, F_zz) returning the next state.
template <class M>
using step_derivatives_result = decltype(std::declval<const M&>().step_derivatives(
    std::declval<const Vec<double, M::NX>&>(), std::declval<const Vec<double, M::NU>&>(),
    static_cast<Mat<double, M::NX, M::NX>*>(nullptr),
    static_cast<Mat<double, M::NX, M::NU>*>(nullptr),
    static_cast<std::array<Mat<double, M::NX + M::NU, M::NX + M::NU>, M::NX>*>(nullptr)));
template <class M, class = void>
struct has_step_derivatives : std::false_type {};
template <class M>
struct has_step_derivatives<M, std::void_t<step_derivatives_result<M>>>
    : std::is_convertible<step_derivatives_result<M>, Vec<double, M::NX>> {};

// Exact step derivatives: the model's closed form where it has one, else
// forward-mode AD (first order (A, B) in one pass, or with the second
// derivatives F_zz, z = (x, u), in one second-order pass, jet2.hpp). Each
// returns the step's value F(x, u) too (AD has it on the jets, a closed form
// returns it), so that a rollout that expands needs no second evaluation.
template <class Model>
struct StepDerivatives {
  static constexpr int NX = Model::NX, NU = Model::NU, NZ = NX + NU;
  using Hessians = std::array<Mat<double, NZ, NZ>, NX>;

  inline static Vec<double, NX> first(const Model& m, const Vec<double, NX>& x,
                                      const Vec<double, NU>& u, Mat<double, NX, NX>* A,
                                      Mat<double, NX, NU>* B) {
    if constexpr (has_step_derivatives<Model>::value) {
      return m.step_derivatives(x, u, A, B, nullptr);
    } else {
      return first_ad(m, x, u, A, B);
    }
  }
  inline static Vec<double, NX> second(const Model& m, const Vec<double, NX>& x,
                                       const Vec<double, NU>& u, Mat<double, NX, NX>* A,
                                       Mat<double, NX, NU>* B, Hessians* H) {
    if constexpr (has_step_derivatives<Model>::value) {
      return m.step_derivatives(x, u, A, B, H);
    } else {
      return second_ad(m, x, u, A, B, H);
    }
  }

  static Vec<double, NX> first_ad(const Model& m, const Vec<double, NX>& x,
                                  const Vec<double, NU>& u, Mat<double, NX, NX>* A,
                                  Mat<double, NX, NU>* B) {
    using D = Dual<double, NZ>;
    Vec<D, NX> xd;
    Vec<D, NU> ud;
    seed_state_command<D>(x, u, &xd, &ud);
    const Vec<D, NX> y = m.template step<D>(xd, ud);
    Vec<double, NX> value;
    for (int i = 0; i < NX; ++i) {
      value[i] = y[i].v;
      for (int j = 0; j < NX; ++j) (*A)(i, j) = y[i].d[j];
      for (int k = 0; k < NU; ++k) (*B)(i, k) = y[i].d[NX + k];
    }
    return value;
  }
  static Vec<double, NX> second_ad(const Model& m, const Vec<double, NX>& x,
                                   const Vec<double, NU>& u, Mat<double, NX, NX>* A,
                                   Mat<double, NX, NU>* B, Hessians* H) {
    using J = Jet2<NZ>;
    Vec<J, NX> xd;
    Vec<J, NU> ud;
    seed_state_command<J>(x, u, &xd, &ud);
    const Vec<J, NX> y = m.template step<J>(xd, ud);
    Vec<double, NX> value;
    for (int i = 0; i < NX; ++i) {
      value[i] = y[i].v;
      for (int j = 0; j < NX; ++j) (*A)(i, j) = y[i].g[j];
      for (int k = 0; k < NU; ++k) (*B)(i, k) = y[i].g[NX + k];
      int p = 0;
      for (int a = 0; a < NZ; ++a)
        for (int b = a; b < NZ; ++b, ++p) (*H)[i](a, b) = (*H)[i](b, a) = y[i].h[p];
    }
    return value;
  }
};

// Whether the derivatives cost about one step, so that ILQG expands along the
// line search's full-step rollout rather than after it (ilqg.hpp): true for a
// closed form, unless the model says otherwise (kCheapStepDerivatives, e.g.
// a closed form that wraps a base model's AD).
template <class M, class = void>
struct cheap_step_derivatives : has_step_derivatives<M> {};
template <class M>
struct cheap_step_derivatives<M, std::void_t<decltype(M::kCheapStepDerivatives)>>
    : std::bool_constant<M::kCheapStepDerivatives> {};

// The same for the second derivatives F_zz of DDP: as cheap as A, B unless the
// model says otherwise (kCheapSecondDerivatives).
template <class M, class = void>
struct cheap_second_derivatives : cheap_step_derivatives<M> {};
template <class M>
struct cheap_second_derivatives<M, std::void_t<decltype(M::kCheapSecondDerivatives)>>
    : std::bool_constant<M::kCheapSecondDerivatives> {};

}  // namespace impedance_transfer
