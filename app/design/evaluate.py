"""Forces at peak velocity for many configurations in one batched solve.

At the peak velocity of a dyno sine x = A sin(w t) the rod is at midstroke (x = 0) and its
acceleration is zero, so the passage flow is not changing either: the force there is the
quasi-static solution at (x = 0, v = v_peak, a = 0). One two-sample-per-point motion therefore
gives the peak-velocity diagram (thesis section 2.3) of a configuration exactly, without solving
whole cycles."""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from app.physics import MotionArrays, SolverOptions, kernel
from app.physics.solver import solve_rows


def point_motion(velocities_m_s: npt.NDArray[np.float64]) -> MotionArrays:
    """Independent steps at the given signed speeds, at midstroke with no acceleration."""
    n = velocities_m_s.size
    return MotionArrays(
        t_s=np.arange(n, dtype=np.float64) * 1e-3,
        x_m=np.zeros(n),
        v_m_s=np.asarray(velocities_m_s, dtype=float),
        a_m_s2=np.zeros(n),
        periodic=False,
        cycles=1.0,
    )


def peak_forces_n(
    rows: npt.NDArray[np.float64], velocities_m_s: npt.NDArray[np.float64], options: SolverOptions | None = None
) -> npt.NDArray[np.float64]:
    """Force without the static force [N] of every configuration row (N, ROW_SIZE) at every signed
    speed; shape (N, speeds). The rows must be packed without fluid inertia (quasi-static)."""
    steps = solve_rows(rows, point_motion(velocities_m_s), store_steps=True, options=options).steps
    assert steps is not None  # asked for with store_steps=True
    forces: npt.NDArray[np.float64] = steps[:, :, kernel.O_FORCE_NET]
    return forces


def weighted_rms_n(
    forces_n: npt.NDArray[np.float64], target_n: npt.NDArray[np.float64], weights: npt.NDArray[np.float64]
) -> npt.NDArray[np.float64]:
    """Weighted RMS error of each configuration against the target points [N]."""
    error = forces_n - target_n[None, :]
    rms: npt.NDArray[np.float64] = np.sqrt(np.sum(weights[None, :] * error**2, axis=1) / np.sum(weights))
    return rms
