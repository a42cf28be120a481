"""Horizontal pushes on the trunk (report s.7.1.3 kind of perturbation).

:func:`push_ext_forces` is the plant's ``ext_forces`` hook (ground contacts) plus a
constant horizontal force on one model point (default ``trunk_com``, the trunk's centre
of mass) during ``[t_start, t_start + duration)``. Its settings sit in a small block
appended to the walking ``user`` array (offsets below), so the compiled hook takes no
extra argument.

======  ==========================================================
PUSH0   q-independent settings: point index, t_start [s], t_stop [s],
        force along x [N] (forward +), force along y [N]
======  ==========================================================
"""
from __future__ import annotations

from numba import njit

from . import interface, plant

PUSH0 = plant.EXTRA0 + interface.WALK_EXTRA
PU_POINT, PU_T0, PU_T1, PU_FX, PU_FY = range(5)
PUSH_W = 5


def push_spec(force=0.0, t_start=5.0, duration=0.1, point="trunk_com", lateral=0.0):
    """Checked push settings: force [N] forward (+) or backward (-), lateral [N] along y,
    from t_start [s] for duration [s], on the model point `point`."""
    if duration < 0.0 or t_start < 0.0:
        raise ValueError(f"push: t_start and duration must be >= 0 (got {t_start}, {duration})")
    return dict(force=float(force), t_start=float(t_start), duration=float(duration),
                point=str(point), lateral=float(lateral))


def setup_push(user, eq, push: dict) -> None:
    """Fill the push block of a user array made with extra=interface.WALK_EXTRA + PUSH_W."""
    p = push_spec(**push)
    if p["point"] not in eq.points:
        raise ValueError(f"push: model {eq.name} has no point {p['point']!r}")
    if user.size < PUSH0 + PUSH_W:
        raise ValueError("user array too small for the push block")
    user[PUSH0 + PU_POINT] = eq.point_index(p["point"])
    user[PUSH0 + PU_T0] = p["t_start"]
    user[PUSH0 + PU_T1] = p["t_start"] + p["duration"]
    user[PUSH0 + PU_FX] = p["force"]
    user[PUSH0 + PU_FY] = p["lateral"]


@njit(cache=True)
def push_ext_forces(t, P, R, V, OM, ux, user, F):
    """Ground contact forces (plant_ext_forces), plus the push while it lasts."""
    plant.plant_ext_forces(t, P, R, V, OM, ux, user, F)
    if user[PUSH0 + PU_T0] <= t < user[PUSH0 + PU_T1]:
        i = int(user[PUSH0 + PU_POINT])
        F[i, 0] += user[PUSH0 + PU_FX]
        F[i, 1] += user[PUSH0 + PU_FY]
