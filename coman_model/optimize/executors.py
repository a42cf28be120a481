"""Where the evaluations run: one interface, ``executor.map(fn, tasks) -> list``.

* :class:`SerialExecutor`: in this process (tests, ``--workers 1``);
* :class:`ProcessExecutor`: local worker processes (``--workers N``, default all
  cores), a ``concurrent.futures.ProcessPoolExecutor`` kept for the whole run, so every
  worker loads the model and the cached compiled loop once and then evaluates many
  candidates;
* :class:`DaskExecutor`: a ``dask.distributed`` cluster (``--scheduler tcp://HOST:PORT``,
  or a given ``Client``); its workers keep their processes too.

Results come back in task order whatever the executor, so an optimisation gives the
same numbers on any of them.
"""
from __future__ import annotations

import os


class SerialExecutor:
    """Evaluate in the calling process."""
    description = "serial"

    def map(self, fn, tasks):
        return [fn(t) for t in tasks]

    def close(self):
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class ProcessExecutor(SerialExecutor):
    """Local worker processes (spawned: no state inherited from the parent)."""

    def __init__(self, workers=None):
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor
        self.workers = int(workers or os.cpu_count() or 1)
        self.description = f"{self.workers} local processes"
        self._pool = ProcessPoolExecutor(max_workers=self.workers,
                                         mp_context=multiprocessing.get_context("spawn"))

    def map(self, fn, tasks):
        tasks = list(tasks)
        chunk = max(1, len(tasks) // (16 * self.workers))  # small: walk costs vary
        return list(self._pool.map(fn, tasks, chunksize=chunk))

    def close(self):
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor(SerialExecutor):
    """A dask.distributed cluster: address ``tcp://HOST:PORT`` of its scheduler, or an
    existing ``distributed.Client``."""

    def __init__(self, address=None, client=None):
        import distributed
        self._own = client is None
        self.client = client if client is not None else distributed.Client(address)
        self.description = f"dask {self.client.scheduler.address}"

    def map(self, fn, tasks):
        futures = self.client.map(fn, list(tasks), pure=False)
        return self.client.gather(futures)

    def close(self):
        if self._own:
            self.client.close()


def make_executor(workers=None, scheduler=None):
    """DaskExecutor for a scheduler address, else SerialExecutor for one worker, else
    ProcessExecutor (workers None: all cores)."""
    if scheduler:
        return DaskExecutor(scheduler)
    if workers is not None and int(workers) < 1:
        raise ValueError(f"--workers must be >= 1 (got {workers})")
    if workers == 1:
        return SerialExecutor()
    return ProcessExecutor(workers)


def run_walks(tasks, workers=None, scheduler=None, chunks=20, unit="walk"):
    """Results of run_task over `tasks` ((settings, x, seed) each, in order) on a new
    executor (:func:`make_executor`), closed at the end, with a tqdm bar advanced in
    about `chunks` batches: what the analysis tools (validate_gait, gait_sensitivity)
    run. Prints the number of walks and where they run first."""
    from tqdm import tqdm
    from .evaluate import run_task
    executor = make_executor(workers, scheduler)
    print(f"{len(tasks)} walks of {tasks[0][0].t_end:g} s on {executor.description} "
          f"(workers compile or load the walk loops first)" if tasks else "no walks",
          flush=True)
    results = []
    try:
        step = max(1, len(tasks) // chunks)
        with tqdm(total=len(tasks), unit=unit) as bar:
            for a in range(0, len(tasks), step):
                results += executor.map(run_task, tasks[a:a + step])
                bar.update(len(tasks[a:a + step]))
    finally:
        executor.close()
    return results
