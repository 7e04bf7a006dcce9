"""A cheap, exactly solvable stand-in for the hitting task, for MWAL tests.

Damped double integrator x = (q, qdot), x_{t+1} = A x_t + B u_t (exact zero-order hold),
bases psi = ((q_N - q*)^2, (qdot_N - v*)^2, dt sum u_t^2): the cost w' psi is a positive
definite quadratic in the control sequence U whose minimiser solves one linear system
(scipy.linalg.solve), so the forward problem of MWAL is solved exactly. (The hitting task's
-qdot_N basis is linear and unbounded below without the command box, so the quadratic
stand-in (qdot_N - v*)^2 keeps the test problem well posed.)
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from impedance_transfer.mwal import ForwardResult


class LQHitting:
    def __init__(
        self,
        T: int = 18,
        dt: float = 0.01,
        inertia: float = 1.0,
        damping: float = 0.5,
        q_target: float = np.deg2rad(30.0),
        v_target: float = 2.0,
    ):
        Ac = np.array([[0.0, 1.0], [0.0, -damping / inertia]])
        Bc = np.array([[0.0], [1.0 / inertia]])
        M = scipy.linalg.expm(np.block([[Ac, Bc], [np.zeros((1, 3))]]) * dt)
        self.A, self.B = M[:2, :2], M[:2, 2:]
        self.T, self.dt, self.q_target, self.v_target = T, dt, q_target, v_target
        # x_N = A^T x0 + G U, G[:, t] = A^(T-1-t) B
        self.G = np.hstack([np.linalg.matrix_power(self.A, T - 1 - t) @ self.B for t in range(T)])
        self.AT = np.linalg.matrix_power(self.A, T)

    def rollout(self, x0: np.ndarray, U: np.ndarray) -> np.ndarray:
        X = np.empty((self.T + 1, 2))
        X[0] = x0
        for t in range(self.T):
            X[t + 1] = self.A @ X[t] + self.B[:, 0] * U[t, 0]
        return X

    def bases(self, states: np.ndarray, controls: np.ndarray) -> np.ndarray:
        qN, qdN = states[:, -1, 0], states[:, -1, 1]
        return np.stack(
            [
                (qN - self.q_target) ** 2,
                (qdN - self.v_target) ** 2,
                self.dt * np.sum(controls[..., 0] ** 2, axis=1),
            ],
            axis=1,
        )

    def optimal(self, w: np.ndarray, x0: np.ndarray) -> np.ndarray:
        """Exact minimiser U (T, 1) of w' psi from x0 (w3 > 0 makes it strictly convex)."""
        g1, g2 = self.G[0], self.G[1]
        c = self.AT @ x0
        H = 2.0 * (
            w[0] * np.outer(g1, g1) + w[1] * np.outer(g2, g2) + w[2] * self.dt * np.eye(self.T)
        )
        rhs = -2.0 * (w[0] * (c[0] - self.q_target) * g1 + w[1] * (c[1] - self.v_target) * g2)
        return scipy.linalg.solve(H, rhs, assume_a="pos").reshape(self.T, 1)

    def demonstrations(self, w: np.ndarray, x0: np.ndarray):
        U = np.stack([self.optimal(w, x) for x in x0])
        X = np.stack([self.rollout(x, u) for x, u in zip(x0, U)])
        return X, U

    def forward(self, weights: np.ndarray, x0: np.ndarray, warm_start) -> ForwardResult:
        X, U = [], []
        for w, x in zip(weights, x0):
            u = self.optimal(w, x)
            U.append(u)
            X.append(self.rollout(x, u))
        X, U = np.stack(X), np.stack(U)
        return ForwardResult(psi=self.bases(X, U), states=X, controls=U, warm_start=U)
