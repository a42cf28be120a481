"""CMA-ES (Hansen's `cma` package, as in SCONE and Song & Geyer 2015) with the same
ask/tell interface as :class:`coman_model.optimize.pso.PSO`.

The search runs in the unit cube of the parameter space (the Table 5.2 bounds mapped
to [0, 1], so one step size sigma fits every parameter); the bounds are handled by
`cma`'s ``BoundTransform`` (the evaluated points are inside [0, 1]).

Reproducibility: `cma` draws its samples with its ``randn`` option, by default a bound
method of numpy's global RandomState; pickling it would pickle a detached copy of the
global state. The wrapper gives `cma` a RandomState of its own (seeded) as ``randn``,
and also keeps the global state `cma` may touch elsewhere as its own attribute,
swapped in around every ask/tell. So an optimizer object pickled in a checkpoint
continues exactly the same sample sequence, in this or another process.
"""
from __future__ import annotations

import numpy as np


class CMAES:
    """Ask/tell CMA-ES in [0, 1]^dim.

    popsize: population (lambda); seed: int (> 0 used as cma's seed); x0: start mean in
    the unit cube (default the centre 0.5); sigma0: initial step size in unit-cube units
    (the "initial spread", default 0.2); options: extra `cma` options.
    """
    method = "cmaes"

    def __init__(self, dim, popsize=16, seed=0, x0=None, sigma0=0.2, options=None):
        import cma
        self.dim, self.n = int(dim), int(popsize)
        self.sigma0 = float(sigma0)
        x0 = np.full(self.dim, 0.5) if x0 is None else np.clip(np.asarray(x0, float), 0.0, 1.0)
        opts = {"popsize": self.n, "bounds": [0.0, 1.0], "seed": int(seed) + 1,
                "verbose": -9, "verb_log": 0, "verb_disp": 0, "tolfun": 0.0,
                "tolflatfitness": 10**9, "tolstagnation": 10**9, "tolx": 0.0,
                "tolfunhist": 0.0, "maxiter": np.inf}
        self._rs = np.random.RandomState(int(seed) + 1)
        opts["randn"] = self._rs.randn
        opts.update(options or {})
        saved = np.random.get_state()
        try:
            self.es = cma.CMAEvolutionStrategy(x0, self.sigma0, opts)
            self._np_state = np.random.get_state()
        finally:
            np.random.set_state(saved)
        self.g_best = x0.copy()
        self.g_loss = np.inf
        self.iteration = 0
        self._asked = None

    def _swap(self, fn):
        saved = np.random.get_state()
        np.random.set_state(self._np_state)
        try:
            return fn()
        finally:
            self._np_state = np.random.get_state()
            np.random.set_state(saved)

    def ask(self) -> np.ndarray:
        X = np.array(self._swap(self.es.ask), dtype=float)
        self._asked = X
        return np.clip(X, 0.0, 1.0)

    def tell(self, X, losses) -> None:
        if self._asked is None:
            raise RuntimeError("CMAES.tell without ask")
        f = np.asarray(losses, dtype=float)
        if f.shape != (self.n,):
            raise ValueError("CMAES.tell: losses do not match the last ask")
        f = np.where(np.isfinite(f), f, np.finfo(float).max)
        asked = self._asked
        self._swap(lambda: self.es.tell(list(asked), f.tolist()))
        j = int(np.argmin(f))
        if f[j] < self.g_loss:
            self.g_loss = float(f[j])
            self.g_best = np.clip(np.asarray(X, float)[j], 0.0, 1.0).copy()
        self.iteration += 1
        self._asked = None

    @property
    def sigma(self) -> float:
        return float(self.es.sigma)

    @property
    def best(self):
        return self.g_best.copy(), self.g_loss

    def describe(self) -> dict:
        return dict(method="cmaes", popsize=self.n, sigma0=self.sigma0,
                    bound_handling="cma BoundTransform on [0, 1]")
