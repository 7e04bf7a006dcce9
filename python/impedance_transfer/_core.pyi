"""
C++ core of impedance_transfer: plants, impedance, dynamics (Eigen, exact AD derivatives)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BasisKind', 'CostBasis', 'CoupledVsaArm', 'CoupledVsaArmDynamics', 'CoupledVsaArmParams', 'CoupledVsaArmServoDynamics', 'CoupledVsaArmTracker', 'EdinburghSEA', 'EdinburghSEADynamics', 'EdinburghSEAParams', 'EdinburghSEAServoDynamics', 'EdinburghSEATracker', 'EquilibriumResult', 'HandForceField', 'HumanArm', 'HumanArmDynamics', 'HumanArmParams', 'HumanArmTracker', 'HumanWrist', 'HumanWristDynamics', 'HumanWristParams', 'HumanWristTracker', 'IdealVSA', 'IdealVSA2', 'IdealVSA2Dynamics', 'IdealVSA2Params', 'IdealVSA2Tracker', 'IdealVSADynamics', 'IdealVSAParams', 'IdealVSAServoDynamics', 'IdealVSATracker', 'IlqgHistory', 'IlqgProblemSpec', 'IlqgResult', 'IlqgSettings', 'IlqgStatus', 'ImpedanceResult', 'Integrator', 'KktColumns', 'KktExpansion', 'MAX_SERVO_ALPHA', 'Maccepa', 'MaccepaArm', 'MaccepaArmDynamics', 'MaccepaArmParams', 'MaccepaArmServoDynamics', 'MaccepaArmTracker', 'MaccepaDynamics', 'MaccepaParams', 'MaccepaServoDynamics', 'MaccepaTracker', 'NewtonSettings', 'OpenLoopSolution', 'OpenLoopSpec', 'OpenLoopStatus', 'PLANTS', 'ParamInfo', 'PlantInfo', 'PlantRole', 'QbMove', 'QbMoveArm', 'QbMoveArmDynamics', 'QbMoveArmParams', 'QbMoveArmServoDynamics', 'QbMoveArmTracker', 'QbMoveDynamics', 'QbMoveParams', 'QbMoveServoDynamics', 'QbMoveTracker', 'SignalInfo', 'SolveStatus', 'StateImpedanceResult', 'TRACKER_FLAGS', 'TRACKER_MAX_GAIN', 'TRACKER_MAX_NORMALISED_ERROR', 'TorqueDerivatives', 'TrackerResult', 'TrackerSettings', 'TrackerStepInfo', 'VsaPendulum', 'ilqg_solve', 'kkt_expansion', 'open_loop_cost', 'open_loop_solve']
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
    
      hand_terminal_squared_error
    
      hand_terminal_velocity
    
      hand_running_squared_error
    """
    __members__: typing.ClassVar[dict[str, BasisKind]]  # value = {'terminal_squared_error': <BasisKind.terminal_squared_error: 0>, 'terminal_negative': <BasisKind.terminal_negative: 1>, 'running_squared_error': <BasisKind.running_squared_error: 2>, 'command_squared': <BasisKind.command_squared: 3>, 'command_rate_squared': <BasisKind.command_rate_squared: 4>, 'torque_squared': <BasisKind.torque_squared: 5>, 'hand_terminal_squared_error': <BasisKind.hand_terminal_squared_error: 6>, 'hand_terminal_velocity': <BasisKind.hand_terminal_velocity: 7>, 'hand_running_squared_error': <BasisKind.hand_running_squared_error: 8>}
    command_rate_squared: typing.ClassVar[BasisKind]  # value = <BasisKind.command_rate_squared: 4>
    command_squared: typing.ClassVar[BasisKind]  # value = <BasisKind.command_squared: 3>
    hand_running_squared_error: typing.ClassVar[BasisKind]  # value = <BasisKind.hand_running_squared_error: 8>
    hand_terminal_squared_error: typing.ClassVar[BasisKind]  # value = <BasisKind.hand_terminal_squared_error: 6>
    hand_terminal_velocity: typing.ClassVar[BasisKind]  # value = <BasisKind.hand_terminal_velocity: 7>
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
class CoupledVsaArm:
    """
    Two-link arm with six exponential elastic units along the human's muscle lines (bi-articular pair): full joint stiffness
    """
    Dynamics = CoupledVsaArmDynamics
    ServoDynamics = CoupledVsaArmServoDynamics
    Tracker = CoupledVsaArmTracker
    def __init__(self, params: CoupledVsaArmParams) -> None:
        ...
    def endpoint_stiffness(self, q: typing.Any, K_q: typing.Any, force: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Endpoint stiffness K_x = J^-T (K_q - K_g) J^-1 (2, 2) [N/m] at joint angles q with
        joint stiffness K_q and hand force F (K_g = d(J' F)/dq; zero when unloaded).
        Raises ValueError where J is singular.
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def hand(self, q: typing.Any) -> typing.Any:
        """
        hand position x(q): (2,) or (N, 2) [m]
        """
    def hand_jacobian(self, q: typing.Any) -> typing.Any:
        """
        hand Jacobian J(q) = dx/dq: (2, 2) or (N, 2, 2) [m/rad]
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def mass_matrix(self, q: typing.Any) -> typing.Any:
        """
        inertia matrix M(q): (2, 2) or (N, 2, 2) [kg m^2]
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    def params(self) -> CoupledVsaArmParams:
        """
        Parameters (a copy)
        """
class CoupledVsaArmDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 6
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: CoupledVsaArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> CoupledVsaArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class CoupledVsaArmParams:
    """
    Parameters of CoupledVsaArm: Two-link arm with six exponential elastic units along the human's muscle lines (bi-articular pair): full joint stiffness
    """
    def __init__(self) -> None:
        ...
    @property
    def A(self) -> typing.Any:
        """
        unit moment arms (6, 2), HumanArm's muscle order [m]
        """
    @A.setter
    def A(self, arg1: typing.Any) -> None:
        ...
    @property
    def I1(self) -> float:
        """
        upper-arm inertia about its centre of mass [kg m^2]
        """
    @I1.setter
    def I1(self, arg1: typing.Any) -> None:
        ...
    @property
    def I2(self) -> float:
        """
        forearm inertia about its centre of mass [kg m^2]
        """
    @I2.setter
    def I2(self, arg1: typing.Any) -> None:
        ...
    @property
    def L1(self) -> float:
        """
        upper-arm length [m]
        """
    @L1.setter
    def L1(self, arg1: typing.Any) -> None:
        ...
    @property
    def L2(self) -> float:
        """
        forearm length (elbow to hand) [m]
        """
    @L2.setter
    def L2(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg1(self) -> float:
        """
        shoulder to upper-arm centre of mass [m]
        """
    @Lg1.setter
    def Lg1(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg2(self) -> float:
        """
        elbow to forearm centre of mass [m]
        """
    @Lg2.setter
    def Lg2(self, arg1: typing.Any) -> None:
        ...
    @property
    def a(self) -> float:
        """
        exponential stiffening coefficient [1/m]
        """
    @a.setter
    def a(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping B (2, 2) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        unit stiffness when unstretched [N/m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Any) -> None:
        ...
    @property
    def m1(self) -> float:
        """
        upper-arm mass [kg]
        """
    @m1.setter
    def m1(self, arg1: typing.Any) -> None:
        ...
    @property
    def m2(self) -> float:
        """
        forearm mass [kg]
        """
    @m2.setter
    def m2(self, arg1: typing.Any) -> None:
        ...
    @property
    def q_c(self) -> typing.Any:
        """
        posture at which relaxed units are unstretched [rad]
        """
    @q_c.setter
    def q_c(self, arg1: typing.Any) -> None:
        ...
    @property
    def rho(self) -> float:
        """
        motor drum radius [m]
        """
    @rho.setter
    def rho(self, arg1: typing.Any) -> None:
        ...
    @property
    def theta_max(self) -> float:
        """
        motor command upper bound [rad]
        """
    @theta_max.setter
    def theta_max(self, arg1: typing.Any) -> None:
        ...
class CoupledVsaArmServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 6
    NX: typing.ClassVar[int] = 16
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: CoupledVsaArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> CoupledVsaArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class CoupledVsaArmTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 6
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class EdinburghSEA:
    """
    Edinburgh SEA, eq. (8): two antagonistic servo levers pulling the link through springs
    """
    Dynamics = EdinburghSEADynamics
    ServoDynamics = EdinburghSEAServoDynamics
    Tracker = EdinburghSEATracker
    def __init__(self, params: EdinburghSEAParams) -> None:
        ...
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: EdinburghSEA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> EdinburghSEA:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class EdinburghSEAParams:
    """
    Parameters of EdinburghSEA: Edinburgh SEA, eq. (8): two antagonistic servo levers pulling the link through springs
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
    def L(self, arg1: typing.Any) -> None:
        ...
    @property
    def a(self) -> float:
        """
        link attachment radius [m]
        """
    @a.setter
    def a(self, arg1: typing.Any) -> None:
        ...
    @property
    def d(self) -> float:
        """
        vertical offset of the lever pivots [m]
        """
    @d.setter
    def d(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def h(self) -> float:
        """
        horizontal offset of the lever pivots [m]
        """
    @h.setter
    def h(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        spring constant [N/m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Any) -> None:
        ...
    @property
    def s0(self) -> float:
        """
        spring rest length [m]
        """
    @s0.setter
    def s0(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_max(self) -> float:
        """
        servo command upper bound [rad]
        """
    @u_max.setter
    def u_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_min(self) -> float:
        """
        servo command lower bound [rad]
        """
    @u_min.setter
    def u_min(self, arg1: typing.Any) -> None:
        ...
class EdinburghSEAServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: EdinburghSEA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> EdinburghSEA:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class EdinburghSEATracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class EquilibriumResult:
    """
    Equilibrium solves (eq. 14), one per command row
    """
    @property
    def converged(self) -> typing.Any:
        """
        whether each row reached the residual tolerance (a singular stiffness counts)
        """
    @property
    def iterations(self) -> typing.Any:
        """
        Newton iterations per row
        """
    @property
    def q0(self) -> typing.Any:
        """
        equilibrium q0: a float for one command of a one-joint plant, else (P,), (N,) or (N, P) [rad]
        """
    @property
    def residual(self) -> typing.Any:
        """
        |tau(q0) + tau_ext|_inf per row [N m]
        """
    @property
    def status(self) -> typing.Any:
        """
        SolveStatus per row
        """
class HandForceField:
    """
    Hand force field F = K_f (x - origin) + B_f xdot [N] acting on an arm's hand; K_f = beta n n'
    is the divergent field of Burdet et al. (2001) (n the unit normal of the reach).
    """
    def __init__(self, stiffness: typing.Any = None, damping: typing.Any = None, origin: typing.Any = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def force(self, x: typing.Any, xdot: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        F(x, xdot) (2,) [N]
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        B_f (2, 2) [N s/m]
        """
    @property
    def origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        origin of the field (2,) [m]
        """
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        K_f (2, 2) [N/m]
        """
class HumanArm:
    """
    Six-muscle two-link human arm (Katayama & Kawato 1993), the muscle law of eqs. (26)-(29)
    """
    ServoDynamics = None
    Dynamics = HumanArmDynamics
    Tracker = HumanArmTracker
    def __init__(self, params: HumanArmParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def endpoint_stiffness(self, q: typing.Any, K_q: typing.Any, force: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Endpoint stiffness K_x = J^-T (K_q - K_g) J^-1 (2, 2) [N/m] at joint angles q with
        joint stiffness K_q and hand force F (K_g = d(J' F)/dq; zero when unloaded).
        Raises ValueError where J is singular.
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def hand(self, q: typing.Any) -> typing.Any:
        """
        hand position x(q): (2,) or (N, 2) [m]
        """
    def hand_jacobian(self, q: typing.Any) -> typing.Any:
        """
        hand Jacobian J(q) = dx/dq: (2, 2) or (N, 2, 2) [m/rad]
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def mass_matrix(self, q: typing.Any) -> typing.Any:
        """
        inertia matrix M(q): (2, 2) or (N, 2, 2) [kg m^2]
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    def params(self) -> HumanArmParams:
        """
        Parameters (a copy)
        """
class HumanArmDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 6
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: HumanArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> HumanArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class HumanArmParams:
    """
    Parameters of HumanArm: Six-muscle two-link human arm (Katayama & Kawato 1993), the muscle law of eqs. (26)-(29)
    """
    @staticmethod
    def without_damping() -> HumanArmParams:
        """
        muscle damping b0 = g_b = 0
        """
    def __init__(self) -> None:
        ...
    @property
    def A(self) -> typing.Any:
        """
        moment arms (M, P), flexor first [m]
        """
    @A.setter
    def A(self, arg1: typing.Any) -> None:
        ...
    @property
    def I1(self) -> float:
        """
        upper-arm inertia about its centre of mass [kg m^2]
        """
    @I1.setter
    def I1(self, arg1: typing.Any) -> None:
        ...
    @property
    def I2(self) -> float:
        """
        forearm inertia about its centre of mass [kg m^2]
        """
    @I2.setter
    def I2(self, arg1: typing.Any) -> None:
        ...
    @property
    def L1(self) -> float:
        """
        upper-arm length [m]
        """
    @L1.setter
    def L1(self, arg1: typing.Any) -> None:
        ...
    @property
    def L2(self) -> float:
        """
        forearm length (elbow to hand) [m]
        """
    @L2.setter
    def L2(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg1(self) -> float:
        """
        shoulder to upper-arm centre of mass [m]
        """
    @Lg1.setter
    def Lg1(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg2(self) -> float:
        """
        elbow to forearm centre of mass [m]
        """
    @Lg2.setter
    def Lg2(self, arg1: typing.Any) -> None:
        ...
    @property
    def b0(self) -> float:
        """
        muscle base damping [N s/m]
        """
    @b0.setter
    def b0(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping B (2, 2) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_b(self) -> float:
        """
        muscle damping gain [N s/m]
        """
    @g_b.setter
    def g_b(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_k(self) -> float:
        """
        muscle stiffness gain [N/m]
        """
    @g_k.setter
    def g_k(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_r(self) -> typing.Any:
        """
        rest-length gain per muscle (M,) [m]
        """
    @g_r.setter
    def g_r(self, arg1: typing.Any) -> None:
        ...
    @property
    def k0(self) -> float:
        """
        muscle base stiffness [N/m]
        """
    @k0.setter
    def k0(self, arg1: typing.Any) -> None:
        ...
    @property
    def m1(self) -> float:
        """
        upper-arm mass [kg]
        """
    @m1.setter
    def m1(self, arg1: typing.Any) -> None:
        ...
    @property
    def m2(self) -> float:
        """
        forearm mass [kg]
        """
    @m2.setter
    def m2(self, arg1: typing.Any) -> None:
        ...
    @property
    def pretension(self) -> typing.Any:
        """
        l_(q=0) - l_0 per muscle (M,) [m]
        """
    @pretension.setter
    def pretension(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_max(self) -> float:
        """
        activation upper bound []
        """
    @u_max.setter
    def u_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_min(self) -> float:
        """
        activation lower bound []
        """
    @u_min.setter
    def u_min(self, arg1: typing.Any) -> None:
        ...
class HumanArmTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 6
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class HumanWrist:
    """
    Two-muscle human wrist, eqs. (25)-(29): Kelvin-Voigt flexor and extensor
    """
    ServoDynamics = None
    Dynamics = HumanWristDynamics
    Tracker = HumanWristTracker
    def __init__(self, params: HumanWristParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: HumanWrist, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> HumanWrist:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class HumanWristParams:
    """
    Parameters of HumanWrist: Two-muscle human wrist, eqs. (25)-(29): Kelvin-Voigt flexor and extensor
    """
    @staticmethod
    def full_muscle_model() -> HumanWristParams:
        """
        with command-dependent damping b0 = 54.1, g_b = 108.1 N s/m (Sec. IV-C)
        """
    def __init__(self) -> None:
        ...
    @property
    def A(self) -> typing.Any:
        """
        moment arms (M, P), flexor first [m]
        """
    @A.setter
    def A(self, arg1: typing.Any) -> None:
        ...
    @property
    def b0(self) -> float:
        """
        muscle base damping [N s/m]
        """
    @b0.setter
    def b0(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_b(self) -> float:
        """
        muscle damping gain [N s/m]
        """
    @g_b.setter
    def g_b(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_k(self) -> float:
        """
        muscle stiffness gain [N/m]
        """
    @g_k.setter
    def g_k(self, arg1: typing.Any) -> None:
        ...
    @property
    def g_r(self) -> typing.Any:
        """
        rest-length gain per muscle (M,) [m]
        """
    @g_r.setter
    def g_r(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def k0(self) -> float:
        """
        muscle base stiffness [N/m]
        """
    @k0.setter
    def k0(self, arg1: typing.Any) -> None:
        ...
    @property
    def pretension(self) -> typing.Any:
        """
        l_(q=0) - l_0 per muscle (M,) [m]
        """
    @pretension.setter
    def pretension(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_max(self) -> float:
        """
        activation upper bound []
        """
    @u_max.setter
    def u_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def u_min(self) -> float:
        """
        activation lower bound []
        """
    @u_min.setter
    def u_min(self, arg1: typing.Any) -> None:
        ...
class HumanWristTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class IdealVSA:
    """
    Ideal VSA, eq. (6): tau = k (q0 - q), u = (q0, k) set directly
    """
    Dynamics = IdealVSADynamics
    ServoDynamics = IdealVSAServoDynamics
    Tracker = IdealVSATracker
    def __init__(self, params: IdealVSAParams) -> None:
        ...
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    Two independent ideal VSA joints, eq. (6): u = (q0_1, q0_2, k_1, k_2)
    """
    ServoDynamics = None
    Dynamics = IdealVSA2Dynamics
    Tracker = IdealVSA2Tracker
    def __init__(self, params: IdealVSA2Params) -> None:
        ...
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: IdealVSA2, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA2:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class IdealVSA2Params:
    """
    Parameters of IdealVSA2: Two independent ideal VSA joints, eq. (6): u = (q0_1, q0_2, k_1, k_2)
    """
    def __init__(self) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_max(self) -> float:
        """
        stiffness command upper bound [N m/rad]
        """
    @k_max.setter
    def k_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        stiffness command lower bound [N m/rad]
        """
    @k_min.setter
    def k_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def q0_max(self) -> float:
        """
        equilibrium command range +-q0_max [rad]
        """
    @q0_max.setter
    def q0_max(self, arg1: typing.Any) -> None:
        ...
class IdealVSA2Tracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 4
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class IdealVSADynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: IdealVSA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class IdealVSAParams:
    """
    Parameters of IdealVSA: Ideal VSA, eq. (6): tau = k (q0 - q), u = (q0, k) set directly
    """
    def __init__(self) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_max(self) -> float:
        """
        stiffness command upper bound [N m/rad]
        """
    @k_max.setter
    def k_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def k_min(self) -> float:
        """
        stiffness command lower bound [N m/rad]
        """
    @k_min.setter
    def k_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def q0_max(self) -> float:
        """
        equilibrium command range +-q0_max [rad]
        """
    @q0_max.setter
    def q0_max(self, arg1: typing.Any) -> None:
        ...
class IdealVSAServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: IdealVSA, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> IdealVSA:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class IdealVSATracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class IlqgHistory:
    """
    Per-iteration history of an ILQG solve
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]]:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    @property
    def accepted(self) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        accepted step size (above 1: an iLQR longer step), 0 if rejected
        """
    @property
    def cost(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (expected) cost after each iteration
        """
    @property
    def expected_reduction(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def gradient(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        projected gradient at the start
        """
    @property
    def mu(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        regulariser of the backward pass
        """
class IlqgProblemSpec:
    """
    Problem of an ILQG solve besides the model and the start state
    """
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
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        command box lower (NU,); empty: the plant's
        """
    @lower.setter
    def lower(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def noise_additive(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (NU,) or one value
        """
    @noise_additive.setter
    def noise_additive(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def noise_multiplicative(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @noise_multiplicative.setter
    def noise_multiplicative(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def u_previous(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        u_{-1} for command-rate costs
        """
    @u_previous.setter
    def u_previous(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @upper.setter
    def upper(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class IlqgResult:
    """
    ILQG solution: the closed-loop policy u = clamp(controls[t] + gains[t] (x - states[t]))
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], tuple, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], tuple, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], IlqgStatus, int, tuple[float, float, float, float, float, float], int, int, bool, IlqgHistory]:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def policy(self, t: typing.SupportsInt | typing.SupportsIndex, x: typing.Any, lower: typing.Any = None, upper: typing.Any = None) -> typing.Any:
        """
        Closed-loop command at step t for states x (NX,) or (B, NX), clamped to [lower, upper]
        (default: the solve's command box)
        """
    @property
    def backward_failures(self) -> int:
        ...
    @property
    def controls(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, NU)
        """
    @property
    def converged(self) -> bool:
        ...
    @property
    def cost(self) -> float:
        """
        deterministic cost of the nominal trajectory
        """
    @property
    def dt(self) -> float:
        """
        time step [s]
        """
    @property
    def expected_cost(self) -> float:
        """
        cost + noise term: the second-order expected cost of the policy controls[t] + gains[t] (x - states[t]) under the noise
        """
    @property
    def feedforward(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, NU)
        """
    @property
    def gains(self) -> numpy.ndarray:
        """
        (N, NU, NX) feedback gains L_t
        """
    @property
    def gains_previous_command(self) -> typing.Any:
        """
        (N, NU, NU) gains on u_{t-1} with a command-rate cost, else None
        """
    @property
    def history(self) -> IlqgHistory:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        command box of the policy
        """
    @property
    def mu(self) -> float:
        ...
    @property
    def noise_updates(self) -> int:
        """
        outer updates of the noise weights, with minimise_expected_cost also its gradients (0 without noise)
        """
    @property
    def noise_weights(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, NU) weights W of the expected cost: expected_cost = cost + sum W (a + m u)^2 (zeros without noise)
        """
    @property
    def projected_gradient(self) -> float:
        ...
    @property
    def psi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        per-basis values (MWAL, eqs. 20-23)
        """
    @property
    def second_order(self) -> bool:
        """
        the mode the solve ended in: DDP (True) or iLQR (False)
        """
    @property
    def solve_time_s(self) -> float:
        ...
    @property
    def states(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, NX)
        """
    @property
    def status(self) -> IlqgStatus:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class IlqgSettings:
    """
    ILQG solver settings (ilqg.hpp)
    """
    def __getstate__(self) -> tuple[typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any]:
        ...
    @typing.overload
    def __init__(self, *, max_iterations: typing.SupportsInt | typing.SupportsIndex = 200, cost_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-12, gradient_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-09, second_order: bool | None = None, mu_init: typing.SupportsFloat | typing.SupportsIndex = 1e-06, mu_min: typing.SupportsFloat | typing.SupportsIndex = 1e-10, mu_max: typing.SupportsFloat | typing.SupportsIndex = 10000000000.0, mu_factor: typing.SupportsFloat | typing.SupportsIndex = 1.6, gauss_newton_mu: typing.SupportsFloat | typing.SupportsIndex = 100.0, max_extension: typing.SupportsFloat | typing.SupportsIndex = 8.0, line_search_steps: typing.SupportsInt | typing.SupportsIndex = 12, line_search_factor: typing.SupportsFloat | typing.SupportsIndex = 0.5, armijo: typing.SupportsFloat | typing.SupportsIndex = 0.0001, max_stall: typing.SupportsInt | typing.SupportsIndex = 20, box_qp_iterations: typing.SupportsInt | typing.SupportsIndex = 50, minimise_expected_cost: bool = False) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs: typing.Any) -> None:
        """
        Keyword construction from any Python values (errors name the setting)
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def as_dict(self) -> dict:
        """
        The settings as a dict of plain values
        """
    @property
    def armijo(self) -> float:
        """
        accept if actual >= armijo * predicted decrease
        """
    @armijo.setter
    def armijo(self, arg1: typing.Any) -> None:
        ...
    @property
    def box_qp_iterations(self) -> int:
        """
        box QP iteration bound
        """
    @box_qp_iterations.setter
    def box_qp_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def cost_tolerance(self) -> float:
        """
        relative cost change after a full step, or (iLQR) predicted decrease of the full step with mu below mu_min
        """
    @cost_tolerance.setter
    def cost_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def gauss_newton_mu(self) -> float:
        """
        iLQR: a backward pass failing at mu >= this is retried with the cost's Gauss-Newton Hessian
        """
    @gauss_newton_mu.setter
    def gauss_newton_mu(self, arg1: typing.Any) -> None:
        ...
    @property
    def gradient_tolerance(self) -> float:
        """
        projected gradient inf-norm
        """
    @gradient_tolerance.setter
    def gradient_tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def line_search_factor(self) -> float:
        """
        f
        """
    @line_search_factor.setter
    def line_search_factor(self, arg1: typing.Any) -> None:
        ...
    @property
    def line_search_steps(self) -> int:
        """
        step sizes 1, f, f^2, ...
        """
    @line_search_steps.setter
    def line_search_steps(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_extension(self) -> float:
        """
        iLQR: after a full step that beat its predicted decrease, one longer step along it (alpha up to this) is tried; 1 turns it off
        """
    @max_extension.setter
    def max_extension(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        iteration budget
        """
    @max_iterations.setter
    def max_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_stall(self) -> int:
        """
        rejected iterations at mu_max before stalled
        """
    @max_stall.setter
    def max_stall(self, arg1: typing.Any) -> None:
        ...
    @property
    def minimise_expected_cost(self) -> bool:
        """
        with noise: minimise Phi(U) with W(U)'s dependence on U, from the fixed point
        """
    @minimise_expected_cost.setter
    def minimise_expected_cost(self, arg1: typing.Any) -> None:
        ...
    @property
    def mu_factor(self) -> float:
        """
        schedule factor (Tassa et al. 2012)
        """
    @mu_factor.setter
    def mu_factor(self, arg1: typing.Any) -> None:
        ...
    @property
    def mu_init(self) -> float:
        """
        initial Levenberg-Marquardt regulariser on Q_uu
        """
    @mu_init.setter
    def mu_init(self, arg1: typing.Any) -> None:
        ...
    @property
    def mu_max(self) -> float:
        """
        cap of mu
        """
    @mu_max.setter
    def mu_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def mu_min(self) -> float:
        """
        below this mu is set to 0
        """
    @mu_min.setter
    def mu_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def second_order(self) -> bool | None:
        """
        True: DDP (second-order dynamics terms); False: iLQR; None: by rule for the plant and cost (docs/ilqg-modes.md)
        """
    @second_order.setter
    def second_order(self, arg1: typing.Any) -> None:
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
class ImpedanceResult:
    """
    Equilibrium impedance per command row (eqs. 14-17); vec is column-major
    """
    @property
    def J_k(self) -> typing.Any:
        """
        (N, P*P, S) d vec(K) / du
        """
    @property
    def J_q0(self) -> typing.Any:
        """
        (N, P, S) d q0 / du
        """
    @property
    def K(self) -> typing.Any:
        """
        (N, P, P) [N m/rad]
        """
    @property
    def iterations(self) -> typing.Any:
        """
        (N,)
        """
    @property
    def q0(self) -> typing.Any:
        """
        (N, P) [rad]
        """
    @property
    def residual(self) -> typing.Any:
        """
        (N,) [N m]
        """
    @property
    def status(self) -> typing.Any:
        """
        SolveStatus per row
        """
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
class KktColumns:
    """
    First-order optimality conditions of a demonstration, linear in the cost weights (inverse_kkt.hpp)
    """
    @property
    def gradient(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N NU, I) dpsi_i/dU, row t NU + k
        """
    @property
    def mu(self) -> float:
        """
        regulariser of the gains
        """
    @property
    def noise(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N NU, I) noise-term columns at the gains of the weights (0 without noise)
        """
    @property
    def noise_ok(self) -> bool:
        """
        Q_uu of the policy positive definite at some rung of the ladder
        """
    @property
    def noise_weights(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, NU) W(U; w)
        """
    @property
    def psi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (I,) per-basis values of the rollout
        """
    @property
    def states(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N+1, NX) rollout of U from x0
        """
class KktExpansion:
    """
    The expansion of a demonstration for its KKT columns (inverse_kkt.hpp)
    """
    def columns(self, weights: typing.Any = None) -> KktColumns:
        """
        KktColumns; weights (one per basis) give the noise columns' gains
        """
class Maccepa:
    """
    MACCEPA, eq. (7): u1 sets the equilibrium lever, u2 the spring pretension
    """
    Dynamics = MaccepaDynamics
    ServoDynamics = MaccepaServoDynamics
    Tracker = MaccepaTracker
    def __init__(self, params: MaccepaParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
class MaccepaArm:
    """
    Two-link arm with a MACCEPA (eq. 7) per joint: u = (u1_s, u1_e, u2_s, u2_e), diagonal K
    """
    Dynamics = MaccepaArmDynamics
    ServoDynamics = MaccepaArmServoDynamics
    Tracker = MaccepaArmTracker
    def __init__(self, params: MaccepaArmParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def endpoint_stiffness(self, q: typing.Any, K_q: typing.Any, force: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Endpoint stiffness K_x = J^-T (K_q - K_g) J^-1 (2, 2) [N/m] at joint angles q with
        joint stiffness K_q and hand force F (K_g = d(J' F)/dq; zero when unloaded).
        Raises ValueError where J is singular.
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def hand(self, q: typing.Any) -> typing.Any:
        """
        hand position x(q): (2,) or (N, 2) [m]
        """
    def hand_jacobian(self, q: typing.Any) -> typing.Any:
        """
        hand Jacobian J(q) = dx/dq: (2, 2) or (N, 2, 2) [m/rad]
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def mass_matrix(self, q: typing.Any) -> typing.Any:
        """
        inertia matrix M(q): (2, 2) or (N, 2, 2) [kg m^2]
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    def params(self) -> MaccepaArmParams:
        """
        Parameters (a copy)
        """
class MaccepaArmDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: MaccepaArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> MaccepaArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class MaccepaArmParams:
    """
    Parameters of MaccepaArm: Two-link arm with a MACCEPA (eq. 7) per joint: u = (u1_s, u1_e, u2_s, u2_e), diagonal K
    """
    def __init__(self) -> None:
        ...
    @property
    def B(self) -> float:
        """
        lever arm on the joint [m]
        """
    @B.setter
    def B(self, arg1: typing.Any) -> None:
        ...
    @property
    def C(self) -> float:
        """
        lever length on the equilibrium motor [m]
        """
    @C.setter
    def C(self, arg1: typing.Any) -> None:
        ...
    @property
    def I1(self) -> float:
        """
        upper-arm inertia about its centre of mass [kg m^2]
        """
    @I1.setter
    def I1(self, arg1: typing.Any) -> None:
        ...
    @property
    def I2(self) -> float:
        """
        forearm inertia about its centre of mass [kg m^2]
        """
    @I2.setter
    def I2(self, arg1: typing.Any) -> None:
        ...
    @property
    def L1(self) -> float:
        """
        upper-arm length [m]
        """
    @L1.setter
    def L1(self, arg1: typing.Any) -> None:
        ...
    @property
    def L2(self) -> float:
        """
        forearm length (elbow to hand) [m]
        """
    @L2.setter
    def L2(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg1(self) -> float:
        """
        shoulder to upper-arm centre of mass [m]
        """
    @Lg1.setter
    def Lg1(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg2(self) -> float:
        """
        elbow to forearm centre of mass [m]
        """
    @Lg2.setter
    def Lg2(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping B (2, 2) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa(self) -> typing.Any:
        """
        spring constants (shoulder, elbow) [N/m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Any) -> None:
        ...
    @property
    def m1(self) -> float:
        """
        upper-arm mass [kg]
        """
    @m1.setter
    def m1(self, arg1: typing.Any) -> None:
        ...
    @property
    def m2(self) -> float:
        """
        forearm mass [kg]
        """
    @m2.setter
    def m2(self, arg1: typing.Any) -> None:
        ...
    @property
    def r(self) -> float:
        """
        pretension drum radius [m]
        """
    @r.setter
    def r(self, arg1: typing.Any) -> None:
        ...
    @property
    def u1_lower(self) -> typing.Any:
        """
        lever command lower bounds [rad]
        """
    @u1_lower.setter
    def u1_lower(self, arg1: typing.Any) -> None:
        ...
    @property
    def u1_upper(self) -> typing.Any:
        """
        lever command upper bounds [rad]
        """
    @u1_upper.setter
    def u1_upper(self, arg1: typing.Any) -> None:
        ...
    @property
    def u2_max(self) -> float:
        """
        pretension command upper bound [rad]
        """
    @u2_max.setter
    def u2_max(self, arg1: typing.Any) -> None:
        ...
class MaccepaArmServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 12
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: MaccepaArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> MaccepaArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class MaccepaArmTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 4
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class MaccepaDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: Maccepa, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> Maccepa:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class MaccepaParams:
    """
    Parameters of Maccepa: MACCEPA, eq. (7): u1 sets the equilibrium lever, u2 the spring pretension
    """
    def __init__(self) -> None:
        ...
    @property
    def B(self) -> float:
        """
        lever arm on the joint [m]
        """
    @B.setter
    def B(self, arg1: typing.Any) -> None:
        ...
    @property
    def C(self) -> float:
        """
        lever length on motor 1 [m]
        """
    @C.setter
    def C(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa(self) -> float:
        """
        spring constant [N/m]
        """
    @kappa.setter
    def kappa(self, arg1: typing.Any) -> None:
        ...
    @property
    def r(self) -> float:
        """
        pretension drum radius [m]
        """
    @r.setter
    def r(self, arg1: typing.Any) -> None:
        ...
    @property
    def u1_max(self) -> float:
        """
        equilibrium motor range +-u1_max [rad]
        """
    @u1_max.setter
    def u1_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def u2_max(self) -> float:
        """
        pretension motor upper bound [rad]
        """
    @u2_max.setter
    def u2_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def u2_min(self) -> float:
        """
        pretension motor lower bound [rad]
        """
    @u2_min.setter
    def u2_min(self, arg1: typing.Any) -> None:
        ...
class MaccepaServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: Maccepa, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> Maccepa:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class MaccepaTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class NewtonSettings:
    """
    Settings of the equilibrium Newton solve
    """
    def __getstate__(self) -> tuple[typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any]:
        ...
    @typing.overload
    def __init__(self, *, max_iterations: typing.SupportsInt | typing.SupportsIndex = 50, residual_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-13, step_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-15, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.5, max_backtracks: typing.SupportsInt | typing.SupportsIndex = 30, singular_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs: typing.Any) -> None:
        """
        Keyword construction from any Python values (errors name the setting)
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def as_dict(self) -> dict:
        """
        The settings as a dict of plain values
        """
    @property
    def max_backtracks(self) -> int:
        """
        line-search halvings per iteration
        """
    @max_backtracks.setter
    def max_backtracks(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        """
        iteration bound
        """
    @max_iterations.setter
    def max_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_step(self) -> float:
        """
        trust radius on |dq|_inf [rad]
        """
    @max_step.setter
    def max_step(self, arg1: typing.Any) -> None:
        ...
    @property
    def residual_tol(self) -> float:
        """
        |tau + tau_ext|_inf [N m] for convergence
        """
    @residual_tol.setter
    def residual_tol(self, arg1: typing.Any) -> None:
        ...
    @property
    def singular_tol(self) -> float:
        """
        smallest stiffness eigenvalue treated as nonsingular
        """
    @singular_tol.setter
    def singular_tol(self, arg1: typing.Any) -> None:
        ...
    @property
    def step_tol(self) -> float:
        """
        |dq|_inf [rad] of a stalled step
        """
    @step_tol.setter
    def step_tol(self, arg1: typing.Any) -> None:
        ...
class OpenLoopSolution:
    """
    An open-loop plan and its sample-average cost
    """
    @property
    def controls(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N, NU) the plan
        """
    @property
    def converged(self) -> bool:
        ...
    @property
    def cost(self) -> float:
        """
        Phi: the sample-average cost at the plan
        """
    @property
    def evaluations(self) -> int:
        """
        values of Phi
        """
    @property
    def gradients(self) -> int:
        """
        adjoint gradients of Phi
        """
    @property
    def hessian_products(self) -> int:
        """
        Gauss-Newton products (CG)
        """
    @property
    def iterations(self) -> int:
        ...
    @property
    def nominal_cost(self) -> float:
        """
        cost of the noise-free rollout
        """
    @property
    def projected_gradient(self) -> float:
        ...
    @property
    def sample_costs(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (K,) cost of each sampled rollout
        """
    @property
    def solve_time_s(self) -> float:
        ...
    @property
    def states(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (N + 1, NX) its noise-free rollout
        """
    @property
    def status(self) -> OpenLoopStatus:
        ...
class OpenLoopSpec:
    """
    Problem of an open-loop solve besides the model, x0, draws
    """
    def __init__(self) -> None:
        ...
    @property
    def bases(self) -> list[CostBasis]:
        ...
    @bases.setter
    def bases(self, arg0: collections.abc.Sequence[CostBasis]) -> None:
        ...
    @property
    def clamp(self) -> bool:
        """
        the executed command saturates at the box
        """
    @clamp.setter
    def clamp(self, arg0: bool) -> None:
        ...
    @property
    def cost_tolerance(self) -> float:
        """
        relative decrease of Phi that, three steps in a row, also converges
        """
    @cost_tolerance.setter
    def cost_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
    def force_noise(self) -> float:
        """
        sigma_f [N] of a random hand force per step (arms), draws force_eps
        """
    @force_noise.setter
    def force_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def gradient_tolerance(self) -> float:
        """
        projected gradient inf-norm
        """
    @gradient_tolerance.setter
    def gradient_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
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
        running costs times dt
        """
    @integrate_running.setter
    def integrate_running(self, arg0: bool) -> None:
        ...
    @property
    def lower(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        command box lower (NU,); empty: the plant's
        """
    @lower.setter
    def lower(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def noise_additive(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        a: (NU,) or one value
        """
    @noise_additive.setter
    def noise_additive(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def noise_multiplicative(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        m: (NU,) or one value
        """
    @noise_multiplicative.setter
    def noise_multiplicative(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    @property
    def upper(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @upper.setter
    def upper(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
class OpenLoopStatus:
    """
    Termination status of an open-loop solve
    
    Members:
    
      converged
    
      max_iterations
    
      stalled
    
      diverged
    """
    __members__: typing.ClassVar[dict[str, OpenLoopStatus]]  # value = {'converged': <OpenLoopStatus.converged: 0>, 'max_iterations': <OpenLoopStatus.max_iterations: 1>, 'stalled': <OpenLoopStatus.stalled: 2>, 'diverged': <OpenLoopStatus.diverged: 3>}
    converged: typing.ClassVar[OpenLoopStatus]  # value = <OpenLoopStatus.converged: 0>
    diverged: typing.ClassVar[OpenLoopStatus]  # value = <OpenLoopStatus.diverged: 3>
    max_iterations: typing.ClassVar[OpenLoopStatus]  # value = <OpenLoopStatus.max_iterations: 1>
    stalled: typing.ClassVar[OpenLoopStatus]  # value = <OpenLoopStatus.stalled: 2>
    @typing.overload
    def __eq__(self, other: OpenLoopStatus) -> bool:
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
    def __ne__(self, other: OpenLoopStatus) -> bool:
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
class ParamInfo:
    """
    One plant parameter: name, unit, doc, default, shape
    """
    @property
    def default(self) -> typing.Any:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def shape(self) -> tuple:
        ...
    @property
    def unit(self) -> str:
        ...
class PlantInfo:
    """
    The registry entry of one plant (plants.hpp)
    """
    def __repr__(self) -> str:
        ...
    @property
    def NF(self) -> int:
        """
        number of features (q0, vech K)
        """
    @property
    def P(self) -> int:
        """
        number of joints
        """
    @property
    def S(self) -> int:
        """
        number of commands
        """
    @property
    def class_name(self) -> str:
        """
        Python class name
        """
    @property
    def commands(self) -> list[SignalInfo]:
        ...
    @property
    def feature_names(self) -> list[str]:
        ...
    @property
    def has_hand(self) -> bool:
        """
        a two-link arm: M(q), hand kinematics, endpoint stiffness
        """
    @property
    def has_servo(self) -> bool:
        """
        servo-lag dynamics available
        """
    @property
    def name(self) -> str:
        """
        unique snake_case name
        """
    @property
    def params(self) -> list[ParamInfo]:
        ...
    @property
    def presets(self) -> list[str]:
        """
        names of the preset parameter sets
        """
    @property
    def role(self) -> PlantRole:
        ...
    @property
    def summary(self) -> str:
        ...
class PlantRole:
    """
    Whether a plant models a human demonstrator or a robot
    
    Members:
    
      human
    
      robot
    """
    __members__: typing.ClassVar[dict[str, PlantRole]]  # value = {'human': <PlantRole.human: 0>, 'robot': <PlantRole.robot: 1>}
    human: typing.ClassVar[PlantRole]  # value = <PlantRole.human: 0>
    robot: typing.ClassVar[PlantRole]  # value = <PlantRole.robot: 1>
    @typing.overload
    def __eq__(self, other: PlantRole) -> bool:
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
    def __ne__(self, other: PlantRole) -> bool:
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
class QbMove:
    """
    qbmove-style antagonistic joint: tau = 2 k cosh(a d) sinh(a (r - q)), u = (r, d)
    """
    Dynamics = QbMoveDynamics
    ServoDynamics = QbMoveServoDynamics
    Tracker = QbMoveTracker
    def __init__(self, params: QbMoveParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    def params(self) -> QbMoveParams:
        """
        Parameters (a copy)
        """
class QbMoveArm:
    """
    Two-link arm with a qbmove-style antagonistic joint per joint: u = (r_s, r_e, d_s, d_e)
    """
    Dynamics = QbMoveArmDynamics
    ServoDynamics = QbMoveArmServoDynamics
    Tracker = QbMoveArmTracker
    def __init__(self, params: QbMoveArmParams) -> None:
        ...
    def closed_form_equilibrium(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium q0(u) in closed form (docs/models.md)
        """
    def closed_form_stiffness(self, u: typing.Any) -> typing.Any:
        """
        Equilibrium stiffness K(u) in closed form (docs/models.md)
        """
    def endpoint_stiffness(self, q: typing.Any, K_q: typing.Any, force: typing.Any = None) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Endpoint stiffness K_x = J^-T (K_q - K_g) J^-1 (2, 2) [N/m] at joint angles q with
        joint stiffness K_q and hand force F (K_g = d(J' F)/dq; zero when unloaded).
        Raises ValueError where J is singular.
        """
    def equilibrium(self, u: typing.Any, q_init: typing.Any = None, qdot: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> EquilibriumResult:
        """
        Equilibrium q0(u) solving tau(q0, qdot, u) + tau_ext = 0 by safeguarded Newton (eq. 14),
        u (S,) or (N, S) inside the command box, q_init warm start (default: the plant's guess).
        Returns an EquilibriumResult.
        """
    def hand(self, q: typing.Any) -> typing.Any:
        """
        hand position x(q): (2,) or (N, 2) [m]
        """
    def hand_jacobian(self, q: typing.Any) -> typing.Any:
        """
        hand Jacobian J(q) = dx/dq: (2, 2) or (N, 2, 2) [m/rad]
        """
    def impedance(self, u: typing.Any, q_init: typing.Any = None, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> ImpedanceResult:
        """
        Equilibrium impedance per command (eqs. 14-17): an ImpedanceResult with q0, K,
        J_q0 = dq0/du, J_k = d vec(K)/du (implicit function theorem), status, iterations, residual.
        """
    def impedance_at_state(self, x: typing.Any, u: typing.Any, tau_ext: typing.Any = None, settings: NewtonSettings = ...) -> StateImpedanceResult:
        """
        Impedance along states x = (q, qdot) as eqs. (14)-(17) define it: q0 solves
        tau(q0, qdot, u) + tau_ext = 0, K and J_k at the current q, P_q0 = dq0/dx,
        P_k = d vec(K)/dx. Returns a StateImpedanceResult.
        """
    def mass_matrix(self, q: typing.Any) -> typing.Any:
        """
        inertia matrix M(q): (2, 2) or (N, 2, 2) [kg m^2]
        """
    def ranges(self, grid_points: typing.SupportsInt | typing.SupportsIndex = 0, refine_iterations: typing.SupportsInt | typing.SupportsIndex = 60) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        Admissible feature ranges over the command box: (lower, upper), each (NF,) for
        phi = (q0, vech(K)). Grid search (corners included) refined by projected gradient.
        """
    def stiffness_at(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Stiffness K = -dtau/dq (eq. 15) at the given states: (P, P) or (N, P, P) [N m/rad]
        """
    def torque(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> typing.Any:
        """
        Joint torque tau(q, qdot, u) [N m] (positive drives q up); q, qdot (P,) or (N, P), u (S,)
        or (N, S); a single row broadcasts. A float for one point of a one-joint plant.
        """
    def torque_derivatives(self, q: typing.Any, qdot: typing.Any, u: typing.Any) -> TorqueDerivatives:
        """
        Exact first and mixed second torque derivatives at (q, qdot, u): a TorqueDerivatives.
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
    def params(self) -> QbMoveArmParams:
        """
        Parameters (a copy)
        """
class QbMoveArmDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 4
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: QbMoveArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> QbMoveArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class QbMoveArmParams:
    """
    Parameters of QbMoveArm: Two-link arm with a qbmove-style antagonistic joint per joint: u = (r_s, r_e, d_s, d_e)
    """
    def __init__(self) -> None:
        ...
    @property
    def I1(self) -> float:
        """
        upper-arm inertia about its centre of mass [kg m^2]
        """
    @I1.setter
    def I1(self, arg1: typing.Any) -> None:
        ...
    @property
    def I2(self) -> float:
        """
        forearm inertia about its centre of mass [kg m^2]
        """
    @I2.setter
    def I2(self, arg1: typing.Any) -> None:
        ...
    @property
    def L1(self) -> float:
        """
        upper-arm length [m]
        """
    @L1.setter
    def L1(self, arg1: typing.Any) -> None:
        ...
    @property
    def L2(self) -> float:
        """
        forearm length (elbow to hand) [m]
        """
    @L2.setter
    def L2(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg1(self) -> float:
        """
        shoulder to upper-arm centre of mass [m]
        """
    @Lg1.setter
    def Lg1(self, arg1: typing.Any) -> None:
        ...
    @property
    def Lg2(self) -> float:
        """
        elbow to forearm centre of mass [m]
        """
    @Lg2.setter
    def Lg2(self, arg1: typing.Any) -> None:
        ...
    @property
    def a(self) -> float:
        """
        exponential stiffness coefficient [1/rad]
        """
    @a.setter
    def a(self, arg1: typing.Any) -> None:
        ...
    @property
    def d_max(self) -> typing.Any:
        """
        pretension command upper bounds [rad]
        """
    @d_max.setter
    def d_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping B (2, 2) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def k(self) -> float:
        """
        torque coefficient of each elastic element [N m]
        """
    @k.setter
    def k(self, arg1: typing.Any) -> None:
        ...
    @property
    def m1(self) -> float:
        """
        upper-arm mass [kg]
        """
    @m1.setter
    def m1(self, arg1: typing.Any) -> None:
        ...
    @property
    def m2(self) -> float:
        """
        forearm mass [kg]
        """
    @m2.setter
    def m2(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_lower(self) -> typing.Any:
        """
        equilibrium command lower bounds [rad]
        """
    @r_lower.setter
    def r_lower(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_upper(self) -> typing.Any:
        """
        equilibrium command upper bounds [rad]
        """
    @r_upper.setter
    def r_upper(self, arg1: typing.Any) -> None:
        ...
class QbMoveArmServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 4
    NX: typing.ClassVar[int] = 12
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: QbMoveArm, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def hand_position(self, x: typing.Any) -> typing.Any:
        """
        hand position (2,) or (N, 2) [m] along states x
        """
    def hand_velocity(self, x: typing.Any) -> typing.Any:
        """
        hand velocity (2,) or (N, 2) [m/s] along states x
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def force_field(self) -> HandForceField:
        """
        hand force field F_ext(x, xdot) acting through J(q)' F_ext (a HandForceField)
        """
    @force_field.setter
    def force_field(self, arg1: HandForceField) -> None:
        ...
    @property
    def plant(self) -> QbMoveArm:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class QbMoveArmTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 5
    P: typing.ClassVar[int] = 2
    S: typing.ClassVar[int] = 4
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class QbMoveDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 2
    has_servo: typing.ClassVar[bool] = False
    def __init__(self, plant: QbMove, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> QbMove:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class QbMoveParams:
    """
    Parameters of QbMove: qbmove-style antagonistic joint: tau = 2 k cosh(a d) sinh(a (r - q)), u = (r, d)
    """
    def __init__(self) -> None:
        ...
    @property
    def a(self) -> float:
        """
        exponential stiffness coefficient [1/rad]
        """
    @a.setter
    def a(self, arg1: typing.Any) -> None:
        ...
    @property
    def d_max(self) -> float:
        """
        pretension command upper bound [rad]
        """
    @d_max.setter
    def d_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def damping(self) -> typing.Any:
        """
        joint viscous damping b (P, P) [N m s/rad]
        """
    @damping.setter
    def damping(self, arg1: typing.Any) -> None:
        ...
    @property
    def inertia(self) -> typing.Any:
        """
        link inertia I (P, P) [kg m^2]
        """
    @inertia.setter
    def inertia(self, arg1: typing.Any) -> None:
        ...
    @property
    def k(self) -> float:
        """
        torque coefficient of each elastic element [N m]
        """
    @k.setter
    def k(self, arg1: typing.Any) -> None:
        ...
    @property
    def r_max(self) -> float:
        """
        equilibrium command range +-r_max [rad]
        """
    @r_max.setter
    def r_max(self, arg1: typing.Any) -> None:
        ...
class QbMoveServoDynamics:
    """
    State-space joint dynamics xdot = f(x, u) of I qddot + b qdot = tau + tau_ext (eq. 25/30);
    with servo lag x also holds the motor positions and velocities. Inputs x (NX,) or (N, NX),
    u (NU,) or (N, NU); a single row broadcasts and one point in gives one point out.
    """
    NU: typing.ClassVar[int] = 2
    NX: typing.ClassVar[int] = 6
    has_servo: typing.ClassVar[bool] = True
    def __init__(self, plant: QbMove, servo_alpha: typing.SupportsFloat | typing.SupportsIndex = 25.0) -> None:
        ...
    def actuator_torque(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        actuator torque tau along (x, u) -> (N, P) [N m]
        """
    def f(self, x: typing.Any, u: typing.Any) -> typing.Any:
        """
        xdot = f(x, u)
        """
    def f_jacobians(self, x: typing.Any, u: typing.Any) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (f, df/dx (N, NX, NX), df/du (N, NX, NU)), exact
        """
    def rollout(self, x0: typing.Any, U: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        Open-loop simulation: states (T+1, NX) under commands U (T, NU)
        """
    def step(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> typing.Any:
        """
        x_{t+1} with zero-order hold on u over dt [s]
        """
    def step_jacobians(self, x: typing.Any, u: typing.Any, dt: typing.SupportsFloat | typing.SupportsIndex, method: Integrator = ...) -> tuple[typing.Any, typing.Any, typing.Any]:
        """
        (x_{t+1}, A = dx_{t+1}/dx_t (N, NX, NX), B = dx_{t+1}/du_t (N, NX, NU)), exact
        """
    @property
    def plant(self) -> QbMove:
        ...
    @property
    def servo_alpha(self) -> float:
        """
        servo bandwidth alpha [1/s]
        """
    @property
    def tau_ext(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        constant external joint torque (P,) [N m]
        """
    @tau_ext.setter
    def tau_ext(self, arg1: typing.Any) -> None:
        ...
class QbMoveTracker:
    """
    Resolved equilibrium & stiffness tracker, eq. (18), for one plant (tracker.hpp).
    Features phi = (q0, vech(K)) in robot units; internally normalised by the ranges.
    """
    NF: typing.ClassVar[int] = 2
    P: typing.ClassVar[int] = 1
    S: typing.ClassVar[int] = 2
    def __init__(self, plant: typing.Any, ranges_lower: typing.Any, ranges_upper: typing.Any, settings: typing.Any = None) -> None:
        ...
    def invalidate(self) -> None:
        """
        Forget the warm start (the next step solves from scratch)
        """
    def reset(self, u: typing.Any) -> None:
        """
        Full equilibrium solve at u: the warm start of the next step
        """
    @typing.overload
    def step(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        One control period without argument checks: command u (S,), target phi (NF,) ->
        (u_next (S,), TrackerStepInfo). Never raises on NaN: the status flags say what happened.
        """
    @typing.overload
    def step(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        The same, for other array-likes (lists, integer arrays); a wrong type or shape
        raises an error naming the argument and its shape.
        """
    def step_checked(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], TrackerStepInfo]:
        """
        As step, but raises ValueError (naming the argument) on a wrong shape, a non-finite
        value or a command outside the box.
        """
    @typing.overload
    def step_status(self, u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], phi_target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        As step, returning only (u_next, status) (lower overhead)
        """
    @typing.overload
    def step_status(self, u: typing.Any, phi_target: typing.Any) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
        """
        The same, for other array-likes; a wrong type or shape names the argument.
        """
    def track(self, phi_target: typing.Any, u_init: typing.Any, simulate: typing.Any = False, servo: typing.Any = False, x0: typing.Any = None, servo_alpha: typing.Any = 25.0, method: typing.Any = ...) -> TrackerResult:
        """
        Run the tracker over targets (T, NF) from u_init (S,) on a copy (this object's warm
        start is untouched), GIL released; with simulate, co-simulate the joint dynamics (with
        servo lag if servo) from x0 (default: at rest at the equilibrium of u_init). Returns a
        TrackerResult.
        """
    @property
    def preferred_command(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved preferred command of the nullspace objective
        """
    @property
    def priority(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        per feature: 0 = not tracked, 1 = primary, 2 = secondary
        """
    @property
    def rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        resolved |u_dot| limit per command (inf = unlimited)
        """
    @property
    def settings(self) -> TrackerSettings:
        ...
class SignalInfo:
    """
    A named signal: name, unit, meaning
    """
    def __repr__(self) -> str:
        ...
    @property
    def doc(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def unit(self) -> str:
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
class StateImpedanceResult:
    """
    Impedance along states (eqs. 14-17 with the state's velocity); vec is column-major
    """
    @property
    def J_k(self) -> typing.Any:
        """
        (N, P*P, S)
        """
    @property
    def J_q0(self) -> typing.Any:
        """
        (N, P, S)
        """
    @property
    def K(self) -> typing.Any:
        """
        (N, P, P) at the state
        """
    @property
    def P_k(self) -> typing.Any:
        """
        (N, P*P, 2P) d vec(K) / dx
        """
    @property
    def P_q0(self) -> typing.Any:
        """
        (N, P, 2P) d q0 / dx
        """
    @property
    def iterations(self) -> typing.Any:
        """
        (N,)
        """
    @property
    def q0(self) -> typing.Any:
        """
        (N, P) [rad]
        """
    @property
    def residual(self) -> typing.Any:
        """
        (N,)
        """
    @property
    def status(self) -> typing.Any:
        """
        SolveStatus per row
        """
class TorqueDerivatives:
    """
    Exact torque derivatives (forward-mode AD); second derivatives are vec(d(dtau/dq)/dz)
    """
    @property
    def d2tau_dq2(self) -> typing.Any:
        """
        (N, P*P, P)
        """
    @property
    def d2tau_dqdqdot(self) -> typing.Any:
        """
        (N, P*P, P)
        """
    @property
    def d2tau_dqdu(self) -> typing.Any:
        """
        (N, P*P, S)
        """
    @property
    def dtau_dq(self) -> typing.Any:
        """
        (N, P, P)
        """
    @property
    def dtau_dqdot(self) -> typing.Any:
        """
        (N, P, P)
        """
    @property
    def dtau_du(self) -> typing.Any:
        """
        (N, P, S)
        """
    @property
    def tau(self) -> typing.Any:
        """
        (N, P) [N m]
        """
class TrackerResult:
    """
    A tracked trajectory: u[t] is the command held over period t, phi[t] its features;
    u[0] = u_init, u[t + 1] = step(u[t], phi_target[t]); x[t + 1] is the state after period t.
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], float, int, bool]:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def flagged(self, flag: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.bool], "[m, 1]"]:
        """
        (T,) whether each period's status has `flag` set
        """
    @property
    def P(self) -> int:
        ...
    @property
    def dt(self) -> float:
        """
        control period [s]
        """
    @property
    def error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (T, NF) normalised target - phi
        """
    @property
    def k(self) -> typing.Any:
        """
        stiffness vech(K) at each command: (T,) for one joint, else (T, P(P+1)/2)
        """
    @property
    def newton_iterations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.int32], "[m, 1]"]:
        """
        (T,)
        """
    @property
    def phi(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (T, NF) features (q0, vech K) at u[t], robot units
        """
    @property
    def q(self) -> typing.Any:
        """
        simulated joint position (T+1,) or (T+1, P) [rad], or None
        """
    @property
    def q0(self) -> typing.Any:
        """
        equilibrium at each command: (T,) for one joint, else (T, P) [rad]
        """
    @property
    def servo(self) -> bool:
        """
        x includes the servo states
        """
    @property
    def sigma_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (T,)
        """
    @property
    def status(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        """
        (T,) TrackerFlag bits
        """
    @property
    def t(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        time of each period [s]
        """
    @property
    def u(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (T, S) commands
        """
    @property
    def u_after(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (T, S) the command once target t is processed: u[1:] then u_next
        """
    @property
    def u_next(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        (S,) command after the last period
        """
    @property
    def x(self) -> typing.Any:
        """
        (T+1, NX) simulated states, or None
        """
class TrackerSettings:
    """
    Settings of the eq. (18) tracker (checked against the plant when a tracker is built).
    rate_limit: empty = unlimited, one value or S values [command unit/s]; features / low_priority:
    feature names (empty = all tracked); preferred_command: empty = box centre.
    """
    def __getstate__(self) -> tuple[typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any, typing.Any]:
        ...
    @typing.overload
    def __init__(self, *, kappa_p: typing.SupportsFloat | typing.SupportsIndex = 50.0, dt: typing.SupportsFloat | typing.SupportsIndex = 0.001, rate_limit: typing.Any = [], features: typing.Any = [], low_priority: typing.Any = [], nullspace_gain: typing.SupportsFloat | typing.SupportsIndex = 0.0, preferred_command: typing.Any = [], dls_epsilon: typing.SupportsFloat | typing.SupportsIndex = 0.01, dls_lambda_max: typing.SupportsFloat | typing.SupportsIndex = 0.05, dls_error_gain: typing.SupportsFloat | typing.SupportsIndex = 0.5, newton_iterations: typing.SupportsInt | typing.SupportsIndex = 3, newton_backtracks: typing.SupportsInt | typing.SupportsIndex = 4, newton_tol: typing.SupportsFloat | typing.SupportsIndex = 1e-13) -> None:
        ...
    @typing.overload
    def __init__(self, **kwargs: typing.Any) -> None:
        """
        Keyword construction from any Python values (errors name the setting)
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
    def as_dict(self) -> dict:
        """
        The settings as a dict of plain values
        """
    @property
    def dls_epsilon(self) -> float:
        """
        singular-value threshold of the damping rule
        """
    @dls_epsilon.setter
    def dls_epsilon(self, arg1: typing.Any) -> None:
        ...
    @property
    def dls_error_gain(self) -> float:
        """
        Levenberg-Marquardt error term gain
        """
    @dls_error_gain.setter
    def dls_error_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def dls_lambda_max(self) -> float:
        """
        damping at sigma_min = 0
        """
    @dls_lambda_max.setter
    def dls_lambda_max(self, arg1: typing.Any) -> None:
        ...
    @property
    def dt(self) -> float:
        """
        control period [s]
        """
    @dt.setter
    def dt(self, arg1: typing.Any) -> None:
        ...
    @property
    def features(self) -> list[str]:
        """
        tracked feature names: None/[] all
        """
    @features.setter
    def features(self, arg1: typing.Any) -> None:
        ...
    @property
    def kappa_p(self) -> float:
        """
        feedback gain of r_dot [1/s] (Sec. III-A)
        """
    @kappa_p.setter
    def kappa_p(self, arg1: typing.Any) -> None:
        ...
    @property
    def low_priority(self) -> list[str]:
        """
        features resolved in the nullspace of the others
        """
    @low_priority.setter
    def low_priority(self, arg1: typing.Any) -> None:
        ...
    @property
    def newton_backtracks(self) -> int:
        """
        halvings per Newton step
        """
    @newton_backtracks.setter
    def newton_backtracks(self, arg1: typing.Any) -> None:
        ...
    @property
    def newton_iterations(self) -> int:
        """
        Newton steps per control period
        """
    @newton_iterations.setter
    def newton_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def newton_tol(self) -> float:
        """
        equilibrium residual accepted [N m]
        """
    @newton_tol.setter
    def newton_tol(self, arg1: typing.Any) -> None:
        ...
    @property
    def nullspace_gain(self) -> float:
        """
        gain toward the preferred command [1/s]
        """
    @nullspace_gain.setter
    def nullspace_gain(self, arg1: typing.Any) -> None:
        ...
    @property
    def preferred_command(self) -> list[float]:
        """
        preferred command of the nullspace objective: None/[] the box centre, or S values
        """
    @preferred_command.setter
    def preferred_command(self, arg1: typing.Any) -> None:
        ...
    @property
    def rate_limit(self) -> list[float]:
        """
        max |u_dot| per command [command unit/s]: None/[] unlimited, one value or S values
        """
    @rate_limit.setter
    def rate_limit(self, arg1: typing.Any) -> None:
        ...
class TrackerStepInfo:
    """
    Diagnostics of one tracker step
    """
    def __getstate__(self) -> tuple[int, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], float, float, float, int]:
        ...
    def __setstate__(self, arg0: tuple) -> None:
        ...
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
    def rollout(self, x0: typing.Any, U: typing.Any) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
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
def ilqg_solve(dynamics: VsaPendulum, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSADynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: MaccepaDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: EdinburghSEADynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: HumanWristDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: QbMoveDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSA2Dynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: HumanArmDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: MaccepaArmDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: QbMoveArmDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: CoupledVsaArmDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: IdealVSAServoDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: MaccepaServoDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: EdinburghSEAServoDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def ilqg_solve(dynamics: QbMoveServoDynamics, x0: typing.Any, problem: IlqgProblemSpec, u_init: list = [], method: Integrator = ..., threads: typing.SupportsInt | typing.SupportsIndex = 1) -> list[IlqgResult]:
    """
    ILQG solve from each start state (rows of x0, (B, NX)) with one warm start (N, NU) for
    all or one per start state in u_init; C++ threads (threads <= 0: all cores; those beyond
    one per start state go to the gradient of minimise_expected_cost), GIL released.
    Returns a list of IlqgResult.
    """
@typing.overload
def kkt_expansion(dynamics: IdealVSADynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: MaccepaDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: EdinburghSEADynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: HumanWristDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: QbMoveDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: IdealVSA2Dynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: HumanArmDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: MaccepaArmDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: QbMoveArmDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: CoupledVsaArmDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: IdealVSAServoDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: MaccepaServoDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: EdinburghSEAServoDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def kkt_expansion(dynamics: QbMoveServoDynamics, x0: typing.Any, U: typing.Any, problem: IlqgProblemSpec, method: Integrator = ...) -> KktExpansion:
    """
    The expansion of one demonstration (x0 (NX,), U (N, NU)) under the problem's bases, box
    and noise that its KKT columns need (inverse_kkt.hpp); KktExpansion.columns(weights)
    gives the per-basis command gradients and, with noise, the noise term's columns at the
    gains of the weights.
    """
@typing.overload
def open_loop_cost(dynamics: IdealVSADynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: IdealVSA2Dynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: MaccepaDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: EdinburghSEADynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: HumanWristDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: QbMoveDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: HumanArmDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: MaccepaArmDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: QbMoveArmDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_cost(dynamics: CoupledVsaArmDynamics, x0: typing.Any, U: typing.Any, spec: OpenLoopSpec, eps: typing.Any, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> tuple[float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
    """
    (Phi, dPhi/dU (N, NU), per-sample costs (K,)) of the commands U (N, NU).
    """
@typing.overload
def open_loop_solve(dynamics: IdealVSADynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: IdealVSA2Dynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: MaccepaDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: EdinburghSEADynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: HumanWristDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: QbMoveDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: HumanArmDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: MaccepaArmDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: QbMoveArmDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
@typing.overload
def open_loop_solve(dynamics: CoupledVsaArmDynamics, x0: typing.Any, spec: OpenLoopSpec, eps: typing.Any, u_init: typing.Any = None, method: Integrator = ..., substeps: typing.SupportsInt | typing.SupportsIndex = 1, threads: typing.SupportsInt | typing.SupportsIndex = 1, force_eps: typing.Any = ...) -> OpenLoopSolution:
    """
    Minimises the sample average of the cost over the draws eps (K, N, NU) of the
    executed commands clamp(u + (a + m u) eps) from x0, open loop (open_loop.hpp).
    """
MAX_SERVO_ALPHA: float = 10000.0
PLANTS: list  # value = [PlantInfo(ideal_vsa), PlantInfo(ideal_vsa_2dof), PlantInfo(maccepa), PlantInfo(edinburgh_sea), PlantInfo(human_wrist), PlantInfo(qbmove), PlantInfo(human_arm), PlantInfo(maccepa_arm), PlantInfo(qbmove_arm), PlantInfo(coupled_vsa_arm)]
TRACKER_FLAGS: dict = {'box_active': 1, 'rate_limited': 2, 'damped': 4, 'not_converged': 8, 'non_finite_target': 16, 'non_finite_command': 32, 'non_finite_impedance': 64, 'target_saturated': 128, 'non_finite_step': 256, 'non_finite_state': 512}
TRACKER_MAX_GAIN: float = 1000000.0
TRACKER_MAX_NORMALISED_ERROR: float = 1000.0
