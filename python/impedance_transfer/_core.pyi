"""
C++ core of impedance_transfer: plants, impedance, dynamics (Eigen, exact AD derivatives)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BasisKind', 'CostBasis', 'EdinburghSEA', 'EdinburghSEADynamics', 'EdinburghSEAParams', 'EdinburghSEAServoDynamics', 'EdinburghSEATracker', 'HumanWrist', 'HumanWristDynamics', 'HumanWristParams', 'HumanWristTracker', 'IdealVSA', 'IdealVSA2', 'IdealVSA2Dynamics', 'IdealVSA2Params', 'IdealVSA2Tracker', 'IdealVSADynamics', 'IdealVSAParams', 'IdealVSAServoDynamics', 'IdealVSATracker', 'IlqgArgs', 'IlqgSettings', 'IlqgStatus', 'Integrator', 'Maccepa', 'MaccepaDynamics', 'MaccepaParams', 'MaccepaServoDynamics', 'MaccepaTracker', 'NewtonSettings', 'SolveStatus', 'TRACKER_FLAGS', 'TrackerStepInfo', 'VsaPendulum', 'ilqg_solve']
class BasisKind:
    """
    Cost basis functions (cost.hpp)
    
    Members:
    
      terminal_squared_error
    
      terminal_negative
    
      running_squared_error
    
      command_squared
    
      command_rate_squared
    
      torque_squared
    """
    __members__: typing.ClassVar[dict[str, BasisKind]]  # value = {'terminal_squared_error': <BasisKind.terminal_squared_error: 0>, 'terminal_negative': <BasisKind.terminal_negative: 1>, 'running_squared_error': <BasisKind.running_squared_error: 2>, 'command_squared': <BasisKind.command_squared: 3>, 'command_rate_squared': <BasisKind.command_rate_squared: 4>, 'torque_squared': <BasisKind.torque_squared: 5>}
    command_rate_squared: typing.ClassVar[BasisKind]  # value = <BasisKind.command_rate_squared: 4>
    command_squared: typing.ClassVar[BasisKind]  # value = <BasisKind.command_squared: 3>
    running_squared_error: typing.ClassVar[BasisKind]  # value = <BasisKind.running_squared_error: 2>
    terminal_negative: typing.ClassVar[BasisKind]  # value = <BasisKind.terminal_negative: 1>
    terminal_squared_error: typing.ClassVar[BasisKind]  # value = <BasisKind.terminal_squared_error: 0>
    torque_squared: typing.ClassVar[BasisKind]  # value = <BasisKind.torque_squared: 5>
    @typing.overload
    def __eq__(self, other: BasisKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: BasisKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CostBasis:
    """
    One weighted cost basis: kind, index, target, weight
    """
    kind: BasisKind
    def __init__(self, kind: BasisKind, index: typing.SupportsInt | typing.SupportsIndex = 0, target: typing.SupportsFloat | typing.SupportsIndex = 0.0, weight: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    @property
    def index(self) -> int:
        ...
    @index.setter
    def index(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target(self) -> float:
        ...
    @target.setter
    def target(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def weight(self) -> float:
        ...
    @weight.setter
    def weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EdinburghSEA:
    """
    Edinburgh SEA, eq. (8)
    """
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'edinburgh_sea'
    def __init__(self, params: EdinburghSEAParams) -> None:
        ...
    def equilibrium(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, qdot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).
        u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with
        q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].
        """
    def impedance(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),
        J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,
        residual.
        """
    def impedance_at_state(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),
        P_k = d vec(K)/dx (N, P*P, 2P).
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)
        """
    def torque(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)
        """
    def torque_derivatives(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> dict:
        """
        Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with
        column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).
        """
    @property
    def command_lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower corner of the admissible command box, shape (S,)
        """
    @property
    def command_upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper corner of the admissible command box, shape (S,)
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b, shape (P, P) [N m s/rad]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I, shape (P, P) [kg m^2]
        """
    @property
    def params(self) -> EdinburghSEAParams:
        """
        Parameters (a copy)
        """
class EdinburghSEADynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: EdinburghSEA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> EdinburghSEA:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class EdinburghSEAParams:
    """
    Parameters of the Edinburgh SEA (eq. 8)
    """
    @staticmethod
    def hardware() -> EdinburghSEAParams:
        """
        Howard's lab device geometry
        """
    def __init__(self) -> None:
        ...
    @property
    def L(self) -> float:
        """
        servo lever length [m]
        """
    @L.setter
    def L(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def a(self) -> float:
        """
        link attachment radius [m]
        """
    @a.setter
    def a(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def d(self) -> float:
        """
        vertical offset of the lever pivots [m]
        """
    @d.setter
    def d(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def h(self) -> float:
        """
        horizontal offset of the lever pivots [m]
        """
    @h.setter
    def h(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        spring constant [N/m]
        """
    @kappa.setter
    def kappa(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def s0(self) -> float:
        """
        spring rest length [m]
        """
    @s0.setter
    def s0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u_max(self) -> float:
        """
        servo command upper bound [rad]
        """
    @u_max.setter
    def u_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u_min(self) -> float:
        """
        servo command lower bound [rad]
        """
    @u_min.setter
    def u_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class EdinburghSEAServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: EdinburghSEA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> EdinburghSEA:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class EdinburghSEATracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: EdinburghSEA, ranges_lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ranges_upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], kappa_p: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, rate_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], priority: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 1]"], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex, preferred_command: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex, newton_iterations: typing.SupportsInt | typing.SupportsIndex, newton_backtracks: typing.SupportsInt | typing.SupportsIndex, newton_tol: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).
        Never raises on NaN: the status flags say what happened.
        """
    def step_checked(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box (what Tracker.step in Python calls).
        """
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    def track(self, phi_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], simulate: bool = False, servo: bool = False, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0, method: Integrator = ...) -> dict:
        """
        Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm
        start is untouched), GIL released. Returns dict: u (T, S) command of each period,
        phi (T, NF) features at that command, error (T, NF) normalised, status (T,),
        newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint
        dynamics driven by u (with servo lag if servo) when simulate, else None.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class HumanWrist:
    """
    Two-muscle human wrist, eqs. (25)-(29)
    """
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'human_wrist'
    def __init__(self, params: HumanWristParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[1, 1]"]:
        """
        eq. (31)
        """
    def closed_form_stiffness(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[1, 1]"]:
        """
        eq. (32)
        """
    def equilibrium(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, qdot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).
        u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with
        q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].
        """
    def impedance(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),
        J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,
        residual.
        """
    def impedance_at_state(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),
        P_k = d vec(K)/dx (N, P*P, 2P).
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)
        """
    def torque(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)
        """
    def torque_derivatives(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> dict:
        """
        Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with
        column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).
        """
    @property
    def command_lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower corner of the admissible command box, shape (S,)
        """
    @property
    def command_upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper corner of the admissible command box, shape (S,)
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b, shape (P, P) [N m s/rad]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I, shape (P, P) [kg m^2]
        """
    @property
    def params(self) -> HumanWristParams:
        """
        Parameters (a copy)
        """
class HumanWristDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: HumanWrist, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> HumanWrist:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class HumanWristParams:
    """
    Parameters of the two-muscle wrist (eqs. 25-29)
    """
    def __init__(self) -> None:
        ...
    @property
    def A(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        moment arms (M, P) [m], flexor first
        """
    @A.setter
    def A(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def b0(self) -> float:
        """
        muscle base damping [N s/m]
        """
    @b0.setter
    def b0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def g_b(self) -> float:
        """
        muscle damping gain [N s/m]
        """
    @g_b.setter
    def g_b(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g_k(self) -> float:
        """
        muscle stiffness gain [N/m]
        """
    @g_k.setter
    def g_k(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def g_r(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        rest-length gain per muscle (M,) [m]
        """
    @g_r.setter
    def g_r(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def k0(self) -> float:
        """
        muscle base stiffness [N/m]
        """
    @k0.setter
    def k0(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pretension(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        l_(q=0) - l_0 per muscle (M,) [m]
        """
    @pretension.setter
    def pretension(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def u_max(self) -> float:
        """
        activation upper bound
        """
    @u_max.setter
    def u_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u_min(self) -> float:
        """
        activation lower bound
        """
    @u_min.setter
    def u_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class HumanWristTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: HumanWrist, ranges_lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ranges_upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], kappa_p: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, rate_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], priority: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 1]"], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex, preferred_command: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex, newton_iterations: typing.SupportsInt | typing.SupportsIndex, newton_backtracks: typing.SupportsInt | typing.SupportsIndex, newton_tol: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).
        Never raises on NaN: the status flags say what happened.
        """
    def step_checked(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box (what Tracker.step in Python calls).
        """
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    def track(self, phi_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], simulate: bool = False, servo: bool = False, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0, method: Integrator = ...) -> dict:
        """
        Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm
        start is untouched), GIL released. Returns dict: u (T, S) command of each period,
        phi (T, NF) features at that command, error (T, NF) normalised, status (T,),
        newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint
        dynamics driven by u (with servo lag if servo) when simulate, else None.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class IdealVSA:
    """
    Ideal VSA, eq. (6): tau_i = k_i (q0_i - q_i), u = (q0_1..q0_P, k_1..k_P)
    """
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'ideal_vsa'
    def __init__(self, params: IdealVSAParams) -> None:
        ...
    def equilibrium(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, qdot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).
        u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with
        q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].
        """
    def impedance(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),
        J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,
        residual.
        """
    def impedance_at_state(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),
        P_k = d vec(K)/dx (N, P*P, 2P).
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)
        """
    def torque(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)
        """
    def torque_derivatives(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> dict:
        """
        Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with
        column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).
        """
    @property
    def command_lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower corner of the admissible command box, shape (S,)
        """
    @property
    def command_upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper corner of the admissible command box, shape (S,)
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b, shape (P, P) [N m s/rad]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I, shape (P, P) [kg m^2]
        """
    @property
    def params(self) -> IdealVSAParams:
        """
        Parameters (a copy)
        """
class IdealVSA2:
    """
    Ideal VSA, eq. (6): tau_i = k_i (q0_i - q_i), u = (q0_1..q0_P, k_1..k_P)
    """
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 4
    name: typing.ClassVar[str] = 'ideal_vsa'
    def __init__(self, params: IdealVSA2Params) -> None:
        ...
    def equilibrium(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, qdot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).
        u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with
        q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].
        """
    def impedance(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),
        J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,
        residual.
        """
    def impedance_at_state(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),
        P_k = d vec(K)/dx (N, P*P, 2P).
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)
        """
    def torque(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)
        """
    def torque_derivatives(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> dict:
        """
        Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with
        column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).
        """
    @property
    def command_lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower corner of the admissible command box, shape (S,)
        """
    @property
    def command_upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper corner of the admissible command box, shape (S,)
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b, shape (P, P) [N m s/rad]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I, shape (P, P) [kg m^2]
        """
    @property
    def params(self) -> IdealVSA2Params:
        """
        Parameters (a copy)
        """
class IdealVSA2Dynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: IdealVSA2, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA2:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class IdealVSA2Params:
    """
    Parameters of the ideal VSA (eq. 6)
    """
    def __init__(self) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def k_max(self) -> float:
        """
        stiffness command upper bound [N m/rad]
        """
    @k_max.setter
    def k_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        stiffness command lower bound [N m/rad]
        """
    @k_min.setter
    def k_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q0_max(self) -> float:
        """
        equilibrium command range +-q0_max [rad]
        """
    @q0_max.setter
    def q0_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IdealVSA2Tracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 4
    def __init__(self, plant: IdealVSA2, ranges_lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ranges_upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], kappa_p: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, rate_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], priority: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 1]"], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex, preferred_command: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex, newton_iterations: typing.SupportsInt | typing.SupportsIndex, newton_backtracks: typing.SupportsInt | typing.SupportsIndex, newton_tol: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).
        Never raises on NaN: the status flags say what happened.
        """
    def step_checked(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box (what Tracker.step in Python calls).
        """
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    def track(self, phi_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], simulate: bool = False, servo: bool = False, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0, method: Integrator = ...) -> dict:
        """
        Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm
        start is untouched), GIL released. Returns dict: u (T, S) command of each period,
        phi (T, NF) features at that command, error (T, NF) normalised, status (T,),
        newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint
        dynamics driven by u (with servo lag if servo) when simulate, else None.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class IdealVSADynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: IdealVSA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class IdealVSAParams:
    """
    Parameters of the ideal VSA (eq. 6)
    """
    def __init__(self) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def k_max(self) -> float:
        """
        stiffness command upper bound [N m/rad]
        """
    @k_max.setter
    def k_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        stiffness command lower bound [N m/rad]
        """
    @k_min.setter
    def k_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def q0_max(self) -> float:
        """
        equilibrium command range +-q0_max [rad]
        """
    @q0_max.setter
    def q0_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IdealVSAServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: IdealVSA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class IdealVSATracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: IdealVSA, ranges_lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ranges_upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], kappa_p: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, rate_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], priority: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 1]"], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex, preferred_command: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex, newton_iterations: typing.SupportsInt | typing.SupportsIndex, newton_backtracks: typing.SupportsInt | typing.SupportsIndex, newton_tol: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).
        Never raises on NaN: the status flags say what happened.
        """
    def step_checked(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box (what Tracker.step in Python calls).
        """
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    def track(self, phi_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], simulate: bool = False, servo: bool = False, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0, method: Integrator = ...) -> dict:
        """
        Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm
        start is untouched), GIL released. Returns dict: u (T, S) command of each period,
        phi (T, NF) features at that command, error (T, NF) normalised, status (T,),
        newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint
        dynamics driven by u (with servo lag if servo) when simulate, else None.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class IlqgArgs:
    """
    Problem description of an ILQG solve (besides model, x0)
    """
    command_rate: bool
    settings: IlqgSettings
    def __init__(self) -> None:
        ...
    @property
    def bases(self) -> list[CostBasis]:
        ...
    @bases.setter
    def bases(self, arg0: collections.abc.Sequence[CostBasis]) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        time step [s]
        """
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def horizon(self) -> int:
        """
        number of steps N
        """
    @horizon.setter
    def horizon(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def integrate_running(self) -> bool:
        """
        running costs times dt (True) or plain per-step sums (False)
        """
    @integrate_running.setter
    def integrate_running(self, arg0: bool) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        """
        command box lower (NU,) or None: the plant's
        """
    @lower.setter
    def lower(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
    @property
    def noise_additive(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        ...
    @noise_additive.setter
    def noise_additive(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
    @property
    def noise_multiplicative(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        ...
    @noise_multiplicative.setter
    def noise_multiplicative(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
    @property
    def u_init(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"] | None:
        """
        (N, NU) warm start or None (box midpoint)
        """
    @u_init.setter
    def u_init(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None) -> None:
        ...
    @property
    def u_previous(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        """
        u_{-1} for command-rate costs
        """
    @u_previous.setter
    def u_previous(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"] | None:
        ...
    @upper.setter
    def upper(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None) -> None:
        ...
class IlqgSettings:
    """
    ILQG solver settings (ilqg.hpp)
    """
    second_order: bool
    def __init__(self) -> None:
        ...
    @property
    def armijo(self) -> float:
        ...
    @armijo.setter
    def armijo(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def box_qp_iterations(self) -> int:
        ...
    @box_qp_iterations.setter
    def box_qp_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def cost_tolerance(self) -> float:
        ...
    @cost_tolerance.setter
    def cost_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gradient_tolerance(self) -> float:
        ...
    @gradient_tolerance.setter
    def gradient_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def line_search_factor(self) -> float:
        ...
    @line_search_factor.setter
    def line_search_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def line_search_steps(self) -> int:
        ...
    @line_search_steps.setter
    def line_search_steps(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_stall(self) -> int:
        ...
    @max_stall.setter
    def max_stall(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_factor(self) -> float:
        ...
    @mu_factor.setter
    def mu_factor(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_init(self) -> float:
        ...
    @mu_init.setter
    def mu_init(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_max(self) -> float:
        ...
    @mu_max.setter
    def mu_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mu_min(self) -> float:
        ...
    @mu_min.setter
    def mu_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class IlqgStatus:
    """
    Termination status of an ILQG solve
    
    Members:
    
      converged
    
      max_iterations
    
      stalled
    
      diverged
    """
    __members__: typing.ClassVar[dict[str, IlqgStatus]]  # value = {'converged': <IlqgStatus.converged: 0>, 'max_iterations': <IlqgStatus.max_iterations: 1>, 'stalled': <IlqgStatus.stalled: 2>, 'diverged': <IlqgStatus.diverged: 3>}
    converged: typing.ClassVar[IlqgStatus]  # value = <IlqgStatus.converged: 0>
    diverged: typing.ClassVar[IlqgStatus]  # value = <IlqgStatus.diverged: 3>
    max_iterations: typing.ClassVar[IlqgStatus]  # value = <IlqgStatus.max_iterations: 1>
    stalled: typing.ClassVar[IlqgStatus]  # value = <IlqgStatus.stalled: 2>
    @typing.overload
    def __eq__(self, other: IlqgStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: IlqgStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Integrator:
    """
    Time discretisation of xdot = f(x, u)
    
    Members:
    
      euler
    
      rk4
    """
    __members__: typing.ClassVar[dict[str, Integrator]]  # value = {'euler': <Integrator.euler: 0>, 'rk4': <Integrator.rk4: 1>}
    euler: typing.ClassVar[Integrator]  # value = <Integrator.euler: 0>
    rk4: typing.ClassVar[Integrator]  # value = <Integrator.rk4: 1>
    @typing.overload
    def __eq__(self, other: Integrator) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: Integrator) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class Maccepa:
    """
    MACCEPA, eq. (7)
    """
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    name: typing.ClassVar[str] = 'maccepa'
    def __init__(self, params: MaccepaParams) -> None:
        ...
    def closed_form_stiffness(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
        """
        k at equilibrium: kappa B C r u2 / (C - B)
        """
    def equilibrium(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, qdot: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14).
        u (N, S); q_init (N, P) warm start (default: the plant's guess); returns dict with
        q0 (N, P), status (N,) SolveStatus codes, iterations (N,), residual (N,) [N m].
        """
    def impedance(self, u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], q_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"] | None = None, tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Equilibrium impedance per command row: q0 (N, P), K (N, P, P), J_q0 = dq0/du (N, P, S),
        J_k = d vec(K)/du (N, P*P, S) through q0(u) (implicit function theorem), status, iterations,
        residual.
        """
    def impedance_at_state(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], tau_ext: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, settings: NewtonSettings = ...) -> dict:
        """
        Impedance along states x = (q, qdot) (N, 2P) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx (N, P, 2P),
        P_k = d vec(K)/dx (N, P*P, 2P).
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (P + P(P+1)/2,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> numpy.typing.NDArray[numpy.float64]:
        """
        Stiffness K = -dtau/dq (eq. 15) at rows q (N, P), qdot (N, P), u (N, S) -> (N, P, P)
        """
    def torque(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Joint torque tau(q, qdot, u) [N m] for rows q (N, P), qdot (N, P), u (N, S) -> (N, P)
        """
    def torque_derivatives(self, q: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], qdot: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> dict:
        """
        Exact derivatives (forward-mode AD). Second derivatives are vec(d(dtau/dq)/dz) with
        column-major vec: d2tau_dq2 (N, P*P, P), d2tau_dqdqdot (N, P*P, P), d2tau_dqdu (N, P*P, S).
        """
    @property
    def command_lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        lower corner of the admissible command box, shape (S,)
        """
    @property
    def command_upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        upper corner of the admissible command box, shape (S,)
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b, shape (P, P) [N m s/rad]
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I, shape (P, P) [kg m^2]
        """
    @property
    def params(self) -> MaccepaParams:
        """
        Parameters (a copy)
        """
class MaccepaDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: Maccepa, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> Maccepa:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class MaccepaParams:
    """
    Parameters of the MACCEPA (eq. 7)
    """
    def __init__(self) -> None:
        ...
    @property
    def B(self) -> float:
        """
        lever arm on the joint [m]
        """
    @B.setter
    def B(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def C(self) -> float:
        """
        lever length on motor 1 [m]
        """
    @C.setter
    def C(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, n]"]) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        spring constant [N/m]
        """
    @kappa.setter
    def kappa(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def r(self) -> float:
        """
        pretension drum radius [m]
        """
    @r.setter
    def r(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u1_max(self) -> float:
        """
        equilibrium motor range +-u1_max [rad]
        """
    @u1_max.setter
    def u1_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2_max(self) -> float:
        """
        pretension motor upper bound [rad]
        """
    @u2_max.setter
    def u2_max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def u2_min(self) -> float:
        """
        pretension motor lower bound [rad]
        """
    @u2_min.setter
    def u2_min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MaccepaServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30); with servo lag x also holds the motor positions and velocities
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: Maccepa, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        actuator torque tau along rows of (x, u) -> (N, P)
        """
    def f(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        xdot = f(x, u) for rows x (N, NX), u (N, NU)
        """
    def f_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        x_{t+1} for rows x (N, NX), u (N, NU) with zero-order hold over dt [s]
        """
    def step_jacobians(self, x: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> Maccepa:
        ...
    @property
    def servo_alpha(self) -> float:
        ...
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class MaccepaTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: Maccepa, ranges_lower: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], ranges_upper: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], kappa_p: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex, rate_limit: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], priority: typing.Annotated[numpy.typing.ArrayLike, numpy.int32, "[m, 1]"], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex, preferred_command: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex, newton_iterations: typing.SupportsInt | typing.SupportsIndex, newton_backtracks: typing.SupportsInt | typing.SupportsIndex, newton_tol: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period: command u (S,), target phi (NF,) -> (u_next (S,), StepInfo).
        Never raises on NaN: the status flags say what happened.
        """
    def step_checked(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box (what Tracker.step in Python calls).
        """
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    def track(self, phi_target: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], u_init: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], simulate: bool = False, servo: bool = False, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0, method: Integrator = ...) -> dict:
        """
        Run the tracker over targets (T, NF) from u_init (S,), on a copy (this object's warm
        start is untouched), GIL released. Returns dict: u (T, S) command of each period,
        phi (T, NF) features at that command, error (T, NF) normalised, status (T,),
        newton_iterations (T,), sigma_min (T,), u_next (S,), and x (T+1, NX) from the joint
        dynamics driven by u (with servo lag if servo) when simulate, else None.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class NewtonSettings:
    """
    Settings of the equilibrium Newton solve
    """
    def __init__(self) -> None:
        ...
    @property
    def max_backtracks(self) -> int:
        ...
    @max_backtracks.setter
    def max_backtracks(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_step(self) -> float:
        ...
    @max_step.setter
    def max_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def residual_tol(self) -> float:
        ...
    @residual_tol.setter
    def residual_tol(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def singular_tol(self) -> float:
        ...
    @singular_tol.setter
    def singular_tol(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def step_tol(self) -> float:
        ...
    @step_tol.setter
    def step_tol(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SolveStatus:
    """
    Outcome of an iterative solve
    
    Members:
    
      converged
    
      max_iterations
    
      stalled
    
      singular
    
      non_finite
    """
    __members__: typing.ClassVar[dict[str, SolveStatus]]  # value = {'converged': <SolveStatus.converged: 0>, 'max_iterations': <SolveStatus.max_iterations: 1>, 'stalled': <SolveStatus.stalled: 2>, 'singular': <SolveStatus.singular: 3>, 'non_finite': <SolveStatus.non_finite: 4>}
    converged: typing.ClassVar[SolveStatus]  # value = <SolveStatus.converged: 0>
    max_iterations: typing.ClassVar[SolveStatus]  # value = <SolveStatus.max_iterations: 1>
    non_finite: typing.ClassVar[SolveStatus]  # value = <SolveStatus.non_finite: 4>
    singular: typing.ClassVar[SolveStatus]  # value = <SolveStatus.singular: 3>
    stalled: typing.ClassVar[SolveStatus]  # value = <SolveStatus.stalled: 2>
    @typing.overload
    def __eq__(self, other: SolveStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SolveStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TrackerStepInfo:
    """
    Diagnostics of one tracker step
    """
    @property
    def damping(self) -> float:
        """
        DLS damping lambda used
        """
    @property
    def error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        normalised target - phi (0 for untracked features)
        """
    @property
    def newton_iterations(self) -> int:
        ...
    @property
    def phi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        features (q0, vech K) at the input command
        """
    @property
    def residual(self) -> float:
        """
        equilibrium residual [N m]
        """
    @property
    def sigma_min(self) -> float:
        """
        smallest singular value of normalised J
        """
    @property
    def status(self) -> int:
        """
        TrackerFlag bit set (0 = tracking normally)
        """
    @property
    def u_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        applied command rate [command unit/s]
        """
class VsaPendulum:
    """
    Benchmark VSA pendulum: I qddot = -mgl sin q - b qdot + (k0 + u2)(u1 - q), explicit Euler
    """
    def __init__(self) -> None:
        ...
    def rollout(self, x0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], U: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        states (T+1, 2) under commands U (T, 2)
        """
    @property
    def base_stiffness(self) -> float:
        ...
    @base_stiffness.setter
    def base_stiffness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> float:
        ...
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def dt(self) -> float:
        ...
    @dt.setter
    def dt(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gravity_torque(self) -> float:
        ...
    @gravity_torque.setter
    def gravity_torque(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia(self) -> float:
        ...
    @inertia.setter
    def inertia(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @lower.setter
    def lower(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @upper.setter
    def upper(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
@typing.overload
def ilqg_solve(dynamics: VsaPendulum, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSADynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSA2Dynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: MaccepaDynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: EdinburghSEADynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: HumanWristDynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSAServoDynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: MaccepaServoDynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
@typing.overload
def ilqg_solve(dynamics: EdinburghSEAServoDynamics, x0: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]", "flags.c_contiguous"], args: IlqgArgs, method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list:
    """
    ILQG solve for each start state (rows of x0, shape (B, NX)); returns a list of dicts with
    states (N+1, NX), controls (N, NU), gains L (N, NU, NX) (u = u_t + L_t (x - x_t)),
    feedforward (N, NU), cost, expected_cost, psi (per basis), iterations, status, mu,
    projected_gradient, backward_failures, solve_time_s, history (dict of arrays).
    With command_rate the state is augmented by the previous command (NX + NU columns).
    """
TRACKER_FLAGS: dict = {'box_active': 1, 'rate_limited': 2, 'damped': 4, 'not_converged': 8, 'non_finite_target': 16, 'non_finite_command': 32, 'non_finite_impedance': 64}
