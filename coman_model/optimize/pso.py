"""Particle swarm optimisation exactly as the report's equations 5.1-5.4.

Report chapter 5.1 (after Kennedy & Eberhart 1995 and Clerc & Kennedy 2002, the
constriction form)::

    v_ij(t+1) = chi [ v_ij(t) + R1 phi1 (P_ij - x_ij(t)) + R2 phi2 (P_b - x_ij(t)) ]   (5.1)
    chi = 2 kappa / |2 - phi - sqrt(phi^2 - 4 phi)|                                   (5.2)
    phi = phi1 + phi2 > 4                                                              (5.3)
    x_ij(t) = x_ij(t-1) + v_ij(t)                                                      (5.4)

i: dimension, j: particle; P_ij: the particle's best position, P_b: the best position
of the whole swarm (fully connected neighbourhood, report s.5.3.1); R1, R2: uniform in
[0, 1], drawn anew for every particle, dimension and iteration.

Choices the report leaves open (stated here, fixed by the arguments):

* start: positions uniform inside the bounds (report: "randomly spread over the whole
  search space"), or, with a warm start, uniform in ``x0 +- spread/2`` (unit cube)
  clipped to the bounds, particle 0 exactly at x0; initial velocities zero.
* bound handling ("absorb"): a coordinate leaving the box is put on the bound it
  crossed and its velocity component set to zero, so every evaluated position is
  inside the bounds.
* synchronous update: the whole swarm is evaluated, then bests, velocities and
  positions are updated (batch ask/tell).
* minimisation of a loss (the walk optimiser passes minus the fitness); a best is
  replaced only by a strictly lower loss.

The swarm lives in the unit cube of :class:`coman_model.optimize.space.ParameterSpace`
(equivalent to the parameters' own units: the update is per dimension and affine).
"""
from __future__ import annotations

import math

import numpy as np


def constriction(phi1: float, phi2: float, kappa: float = 1.0) -> float:
    """chi of equation 5.2; phi = phi1 + phi2 must exceed 4 (equation 5.3)."""
    phi = phi1 + phi2
    if not phi > 4.0:
        raise ValueError(f"PSO needs phi1 + phi2 > 4 (equation 5.3), got {phi}")
    if not 0.0 < kappa <= 1.0:
        raise ValueError(f"PSO kappa must be in (0, 1], got {kappa}")
    return 2.0 * kappa / abs(2.0 - phi - math.sqrt(phi * phi - 4.0 * phi))


class PSO:
    """Ask/tell PSO in the unit cube [0, 1]^dim.

    n_particles: swarm size; seed: int seed of the numpy Generator (PCG64) that draws the
    start and R1, R2; phi1, phi2, kappa: equations 5.1-5.3 (defaults 2.05, 2.05, 1:
    chi = 0.7298, Clerc & Kennedy's standard); x0: optional warm start (unit cube);
    spread: width of the start box around x0 (unit cube, default 1: the whole box).
    """
    method = "pso"

    def __init__(self, dim, n_particles=60, seed=0, phi1=2.05, phi2=2.05, kappa=1.0,
                 x0=None, spread=1.0):
        if n_particles < 1:
            raise ValueError("PSO needs at least one particle")
        self.dim, self.n = int(dim), int(n_particles)
        self.phi1, self.phi2, self.kappa = float(phi1), float(phi2), float(kappa)
        self.chi = constriction(phi1, phi2, kappa)
        self.rng = np.random.Generator(np.random.PCG64(seed))
        if x0 is None:
            self.x = self.rng.uniform(0.0, 1.0, (self.n, self.dim))
        else:
            x0 = np.clip(np.asarray(x0, dtype=float), 0.0, 1.0)
            half = 0.5 * float(spread)
            lo, hi = np.clip(x0 - half, 0.0, 1.0), np.clip(x0 + half, 0.0, 1.0)
            self.x = lo + self.rng.uniform(0.0, 1.0, (self.n, self.dim)) * (hi - lo)
            self.x[0] = x0
        self.v = np.zeros((self.n, self.dim))
        self.p_best = self.x.copy()
        self.p_loss = np.full(self.n, np.inf)
        self.g_best = self.x[0].copy()
        self.g_loss = np.inf
        self.iteration = 0
        self._asked = False

    def ask(self) -> np.ndarray:
        """(n_particles, dim) positions to evaluate (a copy)."""
        self._asked = True
        return self.x.copy()

    def tell(self, X, losses) -> None:
        """Losses of the positions of the last ask; then equations 5.1 and 5.4."""
        if not self._asked:
            raise RuntimeError("PSO.tell without ask")
        X = np.asarray(X, dtype=float)
        f = np.asarray(losses, dtype=float)
        if X.shape != self.x.shape or f.shape != (self.n,):
            raise ValueError("PSO.tell: positions/losses do not match the last ask")
        f = np.where(np.isfinite(f), f, np.inf)
        better = f < self.p_loss
        self.p_best[better] = X[better]
        self.p_loss[better] = f[better]
        j = int(np.argmin(self.p_loss))
        if self.p_loss[j] < self.g_loss:
            self.g_loss = float(self.p_loss[j])
            self.g_best = self.p_best[j].copy()
        r1 = self.rng.uniform(0.0, 1.0, X.shape)
        r2 = self.rng.uniform(0.0, 1.0, X.shape)
        v = self.chi * (self.v + r1 * self.phi1 * (self.p_best - X)
                        + r2 * self.phi2 * (self.g_best - X))        # (5.1)
        x = X + v                                                    # (5.4)
        out = (x < 0.0) | (x > 1.0)                                  # absorb at the bounds
        self.x = np.clip(x, 0.0, 1.0)
        v[out] = 0.0
        self.v = v
        self.iteration += 1
        self._asked = False

    @property
    def best(self):
        """(unit-cube position, loss) of the best evaluation so far."""
        return self.g_best.copy(), self.g_loss

    def describe(self) -> dict:
        return dict(method="pso", particles=self.n, phi1=self.phi1, phi2=self.phi2,
                    kappa=self.kappa, chi=self.chi, bound_handling="absorb")
