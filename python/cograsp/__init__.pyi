# Type stub of the cograsp package (the compiled part is cograsp._cograsp). Units: SI (rad, m, s, N, N m, W).
import os
from typing import Any, Callable, Literal, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str
PathLike = Union[str, os.PathLike[str]]
ArrayLike = npt.ArrayLike
Limit = Union[float, Sequence[float], npt.NDArray[np.float64]]

class PlanInfeasible(RuntimeError):
    """No feasible motion: the message names the path parameter s and the constraint."""

class CheckFailed(RuntimeError):
    """A table or SIL check failed (the CLI's exit code 1)."""

class Robot:
    """A serial chain from a URDF, with its drives' data when a drive file is given."""
    @staticmethod
    def from_urdf(urdf: PathLike, base: str, tip: str, drives: Optional[PathLike] = None) -> Robot: ...
    @property
    def name(self) -> str: ...
    @property
    def urdf(self) -> str: ...
    @property
    def drives(self) -> Optional[str]: ...
    @property
    def base(self) -> str: ...
    @property
    def tip(self) -> str: ...
    @property
    def joints(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def lower_rad(self) -> list[float]: ...
    @property
    def upper_rad(self) -> list[float]: ...
    @property
    def velocity_rad_s(self) -> list[float]: ...
    @property
    def effort_N_m(self) -> list[float]: ...
    def fk(self, q: ArrayLike) -> npt.NDArray[np.float64]:
        """Tip pose in the base frame at q [rad]: 4 x 4 homogeneous transform [m]."""
    def jacobian(self, q: ArrayLike) -> npt.NDArray[np.float64]:
        """6 x n geometric Jacobian at the tip origin, base-frame axes (rows vx vy vz [m/s], wx wy wz [rad/s])."""
    def rnea(self, q: ArrayLike, qd: Optional[ArrayLike] = None, qdd: Optional[ArrayLike] = None,
             gravity_m_s2: Optional[ArrayLike] = None) -> npt.NDArray[np.float64]:
        """Inverse dynamics: joint torques [N m] at q [rad], qd [rad/s], qdd [rad/s²]."""
    def mass_matrix(self, q: ArrayLike) -> npt.NDArray[np.float64]:
        """n x n joint-space mass matrix [kg m²]."""
    def gravity(self, q: ArrayLike, gravity_m_s2: Optional[ArrayLike] = None) -> npt.NDArray[np.float64]:
        """Holding torques [N m] at rest at q [rad]."""

class Scenario:
    """A validated scenario (docs/scenario.md): a cooperative grasp or a joint-space path."""
    @property
    def name(self) -> str: ...
    @property
    def mode(self) -> str: ...
    @property
    def file(self) -> Optional[str]: ...
    @property
    def yaml(self) -> str: ...
    @property
    def robots(self) -> int: ...
    @property
    def grid(self) -> tuple[int, int, int]: ...
    @property
    def period_s(self) -> float: ...

class Plan:
    """A time-optimal jerk-limited plan: duration, bounds, the trajectory at the controller period."""
    @property
    def scenario(self) -> Scenario: ...
    @property
    def duration(self) -> float:
        """t_e [s]."""
    @property
    def dp3_duration(self) -> float:
        """t_e of DP3's profile before the refinement [s]."""
    @property
    def lower_bound(self) -> Optional[float]:
        """Second-order (no jerk limits) time-optimal duration [s]."""
    @property
    def solve_time(self) -> float:
        """Wall-clock time of DP3 and its refinement [s]."""
    @property
    def sample_time(self) -> float: ...
    @property
    def bound_time(self) -> float: ...
    @property
    def period(self) -> float:
        """Sample period [s]."""
    @property
    def robots(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def segments(self) -> list[dict[str, Any]]:
        """Per profile segment: s, z, shape, duration_s, active (the binding constraint), ratio."""
    @property
    def t(self) -> npt.NDArray[np.float64]:
        """Sample times [s]."""
    @property
    def s(self) -> npt.NDArray[np.float64]: ...
    @property
    def sd(self) -> npt.NDArray[np.float64]:
        """ds/dt [1/s]."""
    @property
    def sdd(self) -> npt.NDArray[np.float64]: ...
    @property
    def sddd(self) -> npt.NDArray[np.float64]: ...
    @property
    def q(self) -> npt.NDArray[np.float64]:
        """Joint positions [rad], samples x joints·robots."""
    @property
    def qd(self) -> npt.NDArray[np.float64]:
        """[rad/s]"""
    @property
    def qdd(self) -> npt.NDArray[np.float64]:
        """[rad/s²]"""
    @property
    def qddd(self) -> npt.NDArray[np.float64]:
        """[rad/s³]"""
    @property
    def tau(self) -> npt.NDArray[np.float64]:
        """Joint torques [N m]."""
    @property
    def power(self) -> npt.NDArray[np.float64]:
        """Total drive power [W]."""
    @property
    def f_N(self) -> Optional[npt.NDArray[np.float64]]:
        """Contact normal forces [N], samples x robots (None without contacts)."""
    @property
    def f_T(self) -> Optional[npt.NDArray[np.float64]]:
        """Contact tangential forces [N]."""
    def sample(self, t: ArrayLike) -> dict[str, Any]:
        """The plan at time(s) t [s] in [0, duration]: t, s, sd, sdd, sddd, q, qd, qdd, qddd, tau, power, f_N, f_T."""
    def write(self, dir: PathLike, plots: bool = True, export_joint_trajectory: bool = False,
              time_scale: float = 1.0) -> dict[str, Any]:
        """The plan directory as `cograsp plan` writes it; returns plan.json's content."""
    def verify(self) -> dict[str, Any]:
        """`cograsp verify` on this plan: passed, worst, uses, report."""

def load_scenario(source: Union[PathLike, dict[str, Any]], base_dir: Optional[PathLike] = None) -> Scenario: ...
def plan(scenario: Scenario, grid: Optional[tuple[int, int, int]] = None, refine: bool = True, threads: int = 2,
         jerk_scale: float = 1.0, time_limit_s: float = 3600.0, progress: bool = False,
         smoothness: float = 1e-3) -> Plan: ...
def plan_joint_path(robot: Robot, waypoints: ArrayLike, v_max: Limit, a_max: Limit, j_max: Limit,
                    tau_max: Optional[Limit] = None, interpolation: str = "linear",
                    grid: Optional[tuple[int, int, int]] = None, period: float = 400e-6,
                    power_W: Optional[tuple[float, float]] = None, gravity_m_s2: Optional[ArrayLike] = None,
                    refine: bool = True, threads: int = 2, time_limit_s: float = 3600.0,
                    progress: bool = False) -> Plan: ...
def verify(plan_dir: PathLike) -> dict[str, Any]: ...
def compile_table(plan_dir: PathLike, position_tol: float = 1e-6, velocity_tol: float = 1e-4,
                  acceleration_tol: float = 1e-2, max_gap: int = 64, progress: bool = False) -> dict[str, Any]: ...
def sil(scenario: Union[PathLike, Scenario], plan_dir: PathLike, out: Optional[PathLike] = None, plots: bool = True,
        *, hold_s: float = 0.3, geometric_error_m: Optional[float] = None, error_seed: int = 20261214,
        friction: Optional[float] = None, object_mass_kg: Optional[float] = None, record: bool = False,
        time_limit_s: float = 3600.0, progress: bool = False,
        grasp_control: Optional[Literal["paper", "regulated"]] = None,
        plant: Optional[Literal["ideal", "realistic"]] = None,
        integration_tolerance: float = 1e-6) -> dict[str, Any]: ...
def sweep(scenario: Union[PathLike, Scenario], plan_dir: PathLike, runs: int, out: Optional[PathLike] = None,
          plots: bool = True, *, seed: int = 1, jobs: int = 0, shard: tuple[int, int] = (1, 1), hold_s: float = 0.3,
          geometric_error_m: Optional[float] = None, progress: bool = False) -> dict[str, Any]: ...
