"""The linear vertical system of a train, as arrays for the kernels: M u'' + C u' + K u = g + B F."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["VerticalSystem"]


@dataclass(frozen=True, slots=True, eq=False)
class VerticalSystem:
    """A train's vertical DOFs (displacements [m], pitch rotations [rad]) with their matrices.

    M : (n,) diagonal masses [kg] and pitch inertias [kg m^2]; C, K : (n, n) damping [N s/m] and stiffness
    [N/m]; g : (n,) gravity forces [N] (negative: downward); wheel_dof : (n_w,) DOF index of each wheel's
    bounce; wheel_r : (n_w,) wheel positions in the moving frame [m], front to back; static_wheel_load :
    (n_w,) [N]; dof_body : (n,) name of the body each DOF belongs to (for mode labels); wheel_car,
    wheel_position : (n_w,) car index and position 1..4 within the car.
    """

    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    g: np.ndarray
    wheel_dof: np.ndarray
    wheel_r: np.ndarray
    static_wheel_load: np.ndarray
    dof_body: tuple[str, ...]
    wheel_car: np.ndarray
    wheel_position: np.ndarray

    @property
    def n(self) -> int:
        return self.M.size

    @property
    def n_wheels(self) -> int:
        return self.wheel_dof.size
