"""Constant-velocity Kalman filter over many tracks at once: state (x, y, vx, vy) per row."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

# Measurement picks the position out of the state.
H = np.array([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]])


def predict(x: Array, p: Array, dt: Array, accel_std: float) -> tuple[Array, Array]:
    """Advance states (n, 4) and covariances (n, 4, 4) by per-track `dt` (n,) seconds, with
    white-noise acceleration of standard deviation `accel_std` (m/s^2) on each axis."""
    n = x.shape[0]
    f = np.broadcast_to(np.eye(4), (n, 4, 4)).copy()
    f[:, 0, 2] = dt
    f[:, 1, 3] = dt
    x_new = x.copy()
    x_new[:, :2] += x[:, 2:] * dt[:, None]
    q = accel_std**2
    dt2 = dt * dt
    qm = np.zeros((n, 4, 4))
    for pos, vel in ((0, 2), (1, 3)):
        qm[:, pos, pos] = q * dt2 * dt2 / 4
        qm[:, pos, vel] = qm[:, vel, pos] = q * dt2 * dt / 2
        qm[:, vel, vel] = q * dt2
    p_new = f @ p @ f.transpose(0, 2, 1) + qm
    return x_new, p_new


def innovation_cov(p: Array, meas_var: float | Array) -> Array:
    """(n, 2, 2) covariance of position measurements (variance per axis: one value, or one
    per row) against predicted states."""
    return p[:, :2, :2] + np.reshape(meas_var, (-1, 1, 1)) * np.eye(2)


def update(x: Array, p: Array, z: Array, meas_var: float | Array) -> tuple[Array, Array]:
    """Fold position measurements z (n, 2) of variance `meas_var` (one, or one per row)
    into states (n, 4) and covariances (n, 4, 4)."""
    meas_var = np.reshape(meas_var, (-1, 1, 1))
    s = innovation_cov(p, meas_var)
    gain = p[:, :, :2] @ np.linalg.inv(s)
    x_new = x + (gain @ (z - x[:, :2])[:, :, None])[:, :, 0]
    i_kh = np.eye(4) - gain @ H
    # Joseph form keeps the covariance symmetric and positive definite.
    p_new = i_kh @ p @ i_kh.transpose(0, 2, 1) + meas_var * gain @ gain.transpose(0, 2, 1)
    return x_new, p_new
