"""Helper of test_run.py: a synthetic optimisation that SIGKILLs itself at a chosen
event, or resumes the folder when it holds a checkpoint.

    python tests/optimize/_kill_runner.py OUT METHOD ITERATIONS EVENT ITERATION
"""
import os
import signal
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from coman_model.optimize.evaluate import SyntheticSettings  # noqa: E402
from coman_model.optimize.executors import SerialExecutor  # noqa: E402
from coman_model.optimize.run import CHECKPOINT, Optimization, make_optimizer  # noqa: E402

SETTINGS = SyntheticSettings(function="rastrigin", dim=3, noise_amp=0.5)


def build(out, method):
    space = SETTINGS.space()
    if (Path(out) / CHECKPOINT).exists():
        return Optimization.resume(out)
    opt = make_optimizer(method, space.dim, 6, seed=11)
    return Optimization(out, SETTINGS, space, opt, evals=2, seed=11).start()


def main(out, method, iterations, event, at):
    opt = build(out, method)

    def kill(name, iteration):
        if name == event and iteration == int(at):
            os.kill(os.getpid(), signal.SIGKILL)

    opt.on_event = kill
    opt.run(int(iterations), SerialExecutor(), progress=False)


if __name__ == "__main__":
    main(*sys.argv[1:6])
