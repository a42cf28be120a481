"""PSO (report eqs 5.1-5.4) and the CMA-ES wrapper: formulas against a separate numpy
reference, bound handling, seeding, and minimisation of sphere and Rastrigin within
documented budgets.

Budgets (box [-5.12, 5.12]^d, unit-cube search, 10 seeds each):
  sphere d=5:     PSO 30 particles x 100 iterations -> f < 1e-5 on every seed;
                  CMA-ES popsize 12 x 100 iterations, sigma0 0.3 -> f < 1e-10.
  Rastrigin d=3:  PSO 40 particles x 150 iterations; CMA-ES popsize 50 x 100 iterations,
                  sigma0 0.5: global minimum (f < 1e-3) on at least 7 of 10 seeds, the
                  others in a neighbouring basin (f < 1.5; the next local minima are at
                  f = 0.995).
"""
import math
import pickle

import numpy as np
import pytest

from coman_model.optimize.cmaes import CMAES
from coman_model.optimize.evaluate import rastrigin, sphere
from coman_model.optimize.pso import PSO, constriction

HALF = 5.12


def _f(fun):
    return lambda U: np.array([fun((u - 0.5) * 2 * HALF) for u in U])


def _minimise(opt, f, iterations):
    for _ in range(iterations):
        X = opt.ask()
        opt.tell(X, f(X))
    return opt.best[1]


def test_constriction_eq_5_2():
    # phi = 4.1: chi = 2 / |2 - 4.1 - sqrt(4.1^2 - 4 x 4.1)| = 2 / (2.1 + sqrt(0.41))
    assert constriction(2.05, 2.05) == pytest.approx(2.0 / (2.1 + math.sqrt(0.41)), rel=1e-15)
    assert constriction(2.05, 2.05) == pytest.approx(0.729843788, rel=1e-9)
    assert constriction(2.5, 2.5, kappa=0.5) == pytest.approx(1.0 / (3.0 + math.sqrt(5.0)))
    with pytest.raises(ValueError, match="> 4"):
        constriction(2.0, 2.0)


def test_pso_update_is_eq_5_1_and_5_4():
    """One tell reproduced with an independent numpy loop on the same random draws."""
    opt = PSO(4, n_particles=5, seed=3)
    X0 = opt.ask()
    rng = np.random.Generator(np.random.PCG64(3))
    assert np.array_equal(X0, rng.uniform(0, 1, (5, 4)))   # uniform start in the box
    f0 = np.array([3.0, 1.0, 2.0, 5.0, 4.0])
    opt.tell(X0, f0)
    r1, r2 = rng.uniform(0, 1, (5, 4)), rng.uniform(0, 1, (5, 4))
    chi = 2.0 / abs(2.0 - 4.1 - math.sqrt(4.1 ** 2 - 4 * 4.1))
    expect_x = np.empty((5, 4))
    expect_v = np.empty((5, 4))
    for j in range(5):
        for i in range(4):
            v = chi * (0.0 + r1[j, i] * 2.05 * (X0[j, i] - X0[j, i])
                       + r2[j, i] * 2.05 * (X0[1, i] - X0[j, i]))
            x = X0[j, i] + v
            if x < 0.0 or x > 1.0:
                x, v = min(max(x, 0.0), 1.0), 0.0
            expect_x[j, i], expect_v[j, i] = x, v
    assert np.allclose(opt.x, expect_x, rtol=0, atol=1e-15)
    assert np.allclose(opt.v, expect_v, rtol=0, atol=1e-15)
    assert np.array_equal(opt.best[0], X0[1]) and opt.best[1] == 1.0


def test_pso_bounds_absorb():
    opt = PSO(3, n_particles=20, seed=1)
    for _ in range(30):
        X = opt.ask()
        assert X.min() >= 0.0 and X.max() <= 1.0
        opt.tell(X, -np.abs(X - 0.5).sum(1))   # drives particles into the corners
    X = opt.ask()
    on_bound = (X == 0.0) | (X == 1.0)
    assert on_bound.any()
    assert np.all(opt.v[on_bound] == 0.0)   # absorbed: the velocity component is zeroed


def test_pso_warm_start_spread():
    x0 = np.array([0.2, 0.5, 0.95])
    X = PSO(3, n_particles=50, seed=0, x0=x0, spread=0.1).ask()
    assert np.array_equal(X[0], x0)
    assert np.all(np.abs(X - x0) <= 0.05 + 1e-15) and X.max() <= 1.0


@pytest.mark.parametrize("cls", [PSO, CMAES])
def test_seeded_and_picklable(cls):
    runs = []
    for _ in range(2):
        opt = cls(4, 8, seed=5)
        _minimise(opt, _f(sphere), 3)
        opt = pickle.loads(pickle.dumps(opt))          # a checkpoint round trip
        np.random.seed(123)                            # unrelated global draws
        np.random.rand(10)
        _minimise(opt, _f(sphere), 3)
        runs.append(opt.ask())
    assert np.array_equal(runs[0], runs[1])
    assert not np.array_equal(runs[0], cls(4, 8, seed=6).ask())


def test_cmaes_samples_inside_box():
    opt = CMAES(5, popsize=20, seed=0, x0=np.full(5, 0.99), sigma0=0.5)
    for _ in range(5):
        X = opt.ask()
        assert X.shape == (20, 5) and X.min() >= 0.0 and X.max() <= 1.0
        opt.tell(X, _f(sphere)(X))


def test_sphere_budgets():
    for seed in range(10):
        assert _minimise(PSO(5, 30, seed=seed), _f(sphere), 100) < 1e-5
        assert _minimise(CMAES(5, 12, seed=seed, sigma0=0.3), _f(sphere), 100) < 1e-10


@pytest.mark.parametrize("make", [lambda s: (PSO(3, 40, seed=s), 150),
                                  lambda s: (CMAES(3, 50, seed=s, sigma0=0.5), 100)],
                         ids=["pso", "cmaes"])
def test_rastrigin_budgets(make):
    best = []
    for seed in range(10):
        opt, iters = make(seed)
        best.append(_minimise(opt, _f(rastrigin), iters))
    best = np.array(best)
    assert np.sum(best < 1e-3) >= 7, best
    assert best.max() < 1.5, best
