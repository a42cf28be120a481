"""The optimisation driver: kill at any point and resume gives the identical run;
local processes and a real dask.distributed LocalCluster give the serial results."""
import csv
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from coman_model.optimize.evaluate import SyntheticSettings
from coman_model.optimize.executors import DaskExecutor, ProcessExecutor, SerialExecutor
from coman_model.optimize.run import Optimization, make_optimizer, read_history

HERE = Path(__file__).resolve().parent
RUNNER = HERE / "_kill_runner.py"
sys.path.insert(0, str(HERE))
import _kill_runner  # noqa: E402

ITER = 6


def _reference(out, method, executor=None):
    opt = _kill_runner.build(out, method)
    opt.run(ITER, executor or SerialExecutor(), progress=False)
    return opt


def _rows(path, drop=()):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, c in enumerate(rows[0]) if c not in drop]
    return [[r[i] for i in keep] for r in rows]


def _same_run(a, b):
    assert (a / "evaluations.csv").read_bytes() == (b / "evaluations.csv").read_bytes()
    assert _rows(a / "history.csv", ("wall_time",)) == _rows(b / "history.csv", ("wall_time",))
    ja, jb = (json.loads((d / "best_params.json").read_text()) for d in (a, b))
    assert ja["params"] == jb["params"] and ja["fitness"] == jb["fitness"]
    oa, ob = Optimization.resume(a), Optimization.resume(b)
    assert oa.iteration == ob.iteration == ITER
    assert np.array_equal(oa.optimizer.ask(), ob.optimizer.ask())   # same optimizer state
    assert np.array_equal(oa.seed_rng.integers(0, 1 << 30, 4), ob.seed_rng.integers(0, 1 << 30, 4))


@pytest.mark.parametrize("method", ["pso", "cmaes"])
@pytest.mark.parametrize("event,at", [("evaluated", 2), ("logged", 3), ("checkpointed", 0)])
def test_kill_and_resume_is_identical(tmp_path, method, event, at):
    ref = tmp_path / "ref"
    _reference(ref, method)
    out = tmp_path / "killed"
    p = subprocess.run([sys.executable, str(RUNNER), str(out), method, str(ITER), event, str(at)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == -9, p.stderr          # really killed
    hist = read_history(out / "history.csv")
    # iterations 0..at-1 done; the rows of iteration `at` are on disk after 'logged'
    assert len(hist["iteration"]) == (at if event == "evaluated" else at + 1)
    opt = _kill_runner.build(out, method)        # resume: cuts the logs back
    assert opt.iteration == (at + 1 if event == "checkpointed" else at)
    assert len(read_history(out / "history.csv")["iteration"]) == opt.iteration
    opt.run(ITER, SerialExecutor(), progress=False)
    _same_run(ref, out)


def test_history_and_best(tmp_path):
    _reference(tmp_path, "pso")
    h = read_history(tmp_path / "history.csv")
    assert list(h["iteration"]) == list(range(ITER))
    assert np.all(np.diff(h["best_so_far"]) >= 0)
    assert np.array_equal(h["best_so_far"], np.maximum.accumulate(h["best_fitness"]))
    assert list(h["evaluations"]) == [6 * 2 * (i + 1) for i in range(ITER)]
    with open(tmp_path / "evaluations.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == ITER * 6 * 2
    # each candidate's fitness is the worst of its 2 runs; the best of them is in history
    fit = np.array([float(r["fitness"]) for r in rows]).reshape(ITER, 6, 2).min(axis=2)
    assert np.array_equal(fit.max(axis=1), h["best_fitness"])
    best = json.loads((tmp_path / "best_params.json").read_text())
    assert best["fitness"] == h["best_so_far"][-1]
    assert best["provenance"]["evaluations"] == ITER * 12 and best["provenance"]["method"] == "pso"
    # the logged terms are those of the evaluation function
    x = np.array([best["params"][f"x{i}"] for i in range(3)])
    r = [SyntheticSettings(function="rastrigin", dim=3, noise_amp=0.5).evaluate(x, s)["fitness"]
         for s in best["noise_seeds"]]
    assert min(r) == best["fitness"]
    assert sorted(run["fitness"] for run in best["runs"]) == sorted(r)


def test_new_run_refuses_a_folder_with_checkpoint(tmp_path):
    _reference(tmp_path, "pso")
    with pytest.raises(FileExistsError):
        _kill_runner.SETTINGS and Optimization(
            tmp_path, _kill_runner.SETTINGS, _kill_runner.SETTINGS.space(),
            make_optimizer("pso", 3, 6, 0)).start()


def test_process_pool_and_dask_localcluster_match_serial(tmp_path):
    distributed = pytest.importorskip("distributed")
    ref = tmp_path / "serial"
    _reference(ref, "cmaes")
    with ProcessExecutor(2) as ex:
        _reference(tmp_path / "pool", "cmaes", ex)
    assert _rows(ref / "evaluations.csv") == _rows(tmp_path / "pool" / "evaluations.csv")
    # a real scheduler and worker talking TCP on loopback (in this process: light)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  protocol="tcp://", host="127.0.0.1", scheduler_port=0,
                                  dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tcp://127.0.0.1:")
        with DaskExecutor(cluster.scheduler_address) as ex:     # as --scheduler ADDR
            _reference(tmp_path / "dask", "cmaes", ex)
    assert _rows(ref / "evaluations.csv") == _rows(tmp_path / "dask" / "evaluations.csv")


def test_resume_refuses_a_truncated_log(tmp_path):
    _reference(tmp_path, "pso")
    log = tmp_path / "evaluations.csv"
    log.write_bytes(log.read_bytes()[:-10])
    with pytest.raises(ValueError, match="shorter"):
        Optimization.resume(tmp_path)


def test_mean_over_seeds_ranks_candidates_by_the_mean_of_their_runs(tmp_path, monkeypatch):
    """With over_seeds="mean" a candidate's fitness, the one the optimizer is told and the
    history logs, is the mean of its K runs, not the worst (fitness.over_seeds)."""
    from coman_model.optimize import run as run_module
    settings = SyntheticSettings(function="rastrigin", dim=3, noise_amp=0.5, over_seeds="mean")
    space = settings.space()
    opt = Optimization(tmp_path, settings, space, make_optimizer("cmaes", 3, 6, seed=3),
                       evals=3, seed=3).start()
    told = []
    real = run_module.over_seeds
    monkeypatch.setattr(run_module, "over_seeds",
                        lambda f, how: told.append((how, real(f, how)[0])) or real(f, how))
    opt.run(2, SerialExecutor(), progress=False)
    with open(tmp_path / "evaluations.csv") as f:
        fit = np.array([float(r["fitness"]) for r in csv.DictReader(f)]).reshape(2, 6, 3)
    assert [how for how, _ in told] == ["mean", "mean"]
    np.testing.assert_allclose([v for _, v in told], fit.mean(axis=2), rtol=0, atol=1e-12)
    h = read_history(tmp_path / "history.csv")
    np.testing.assert_allclose(h["best_fitness"], fit.mean(axis=2).max(axis=1), rtol=0, atol=1e-12)
    assert not np.allclose(fit.mean(axis=2), fit.min(axis=2))   # the noise makes them differ


def test_resume_keeps_the_columns_of_a_log_begun_before_a_new_term(tmp_path, monkeypatch):
    """A run resumed after a fitness term was added (fitness.TERM_NAMES grew) logs the
    columns its evaluations.csv began with, so its rows stay aligned with the header."""
    opt = _kill_runner.build(tmp_path, "cmaes")
    opt.run(2, SerialExecutor(), progress=False)
    header = _rows(tmp_path / "evaluations.csv")[0]
    old = SyntheticSettings.term_names.fget
    monkeypatch.setattr(SyntheticSettings, "term_names",
                        property(lambda self: tuple(old(self)) + ("a_new_term",)))
    opt = Optimization.resume(tmp_path)
    opt.run(4, SerialExecutor(), progress=False)
    rows = _rows(tmp_path / "evaluations.csv")
    assert rows[0] == header and "a_new_term" not in header
    assert len(rows) > 1 + 2 * opt.evals and all(len(r) == len(header) for r in rows)
    # a new run logs the new term
    fresh = _kill_runner.build(tmp_path / "new", "cmaes")
    fresh.run(1, SerialExecutor(), progress=False)
    assert "a_new_term" in _rows(tmp_path / "new" / "evaluations.csv")[0]
