// The torque law shared by the two-link arms with one one-joint actuator per
// joint (MaccepaArm, QbMoveArm): joint j is driven by (u_j, u_{2+j}) and its
// torque depends on q_j only through the deflection u_j - q_j, so the torque's
// Jacobians are diagonal with dtau_j/dq_j = -dtau_j/du_j, and dtau/dqdot = 0.
#pragma once

#include "impedance_transfer/plant.hpp"

namespace impedance_transfer {

// tau and its Jacobians from the joints' law `partials(j, q_j, u_j, u_{2+j},
// &dtau_j/du_j, &dtau_j/du_{2+j})`, which returns tau_j (step_jacobians.hpp).
template <class T, class Partials>
Vec<T, 2> diagonal_arm_torque(const Vec<T, 2>& q, const Vec<T, 4>& u, const Partials& partials,
                              Mat<T, 2, 2>* tq, Mat<T, 2, 2>* tv, Mat<T, 2, 4>* tu) {
  Vec<T, 2> tau;
  tq->setZero();
  tv->setZero();
  tu->setZero();
  for (int j = 0; j < 2; ++j) {
    tau[j] = partials(j, q[j], u[j], u[2 + j], &(*tu)(j, j), &(*tu)(j, 2 + j));
    (*tq)(j, j) = -(*tu)(j, j);
  }
  return tau;
}

}  // namespace impedance_transfer
