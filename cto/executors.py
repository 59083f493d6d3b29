"""Where the jobs of a sweep run: processes on this machine, or a Dask distributed cluster.

Both run one picklable function over picklable jobs and yield ``(index, result)`` as each job
finishes, so callers can show progress and still put results back in job order. The function
decides what a job and a result are (a sweep passes small dataclasses); an executor only moves
them. Whichever executor runs a job, the same function runs on the same data, so the results
are the same.
"""

from __future__ import annotations

import multiprocessing
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from types import TracebackType
from typing import Any, Self

from cto.errors import CtoError, MissingExtra

Job = Any
JobResult = Any


class Executor(ABC):
    """Runs jobs; use as a context manager so workers and connections are released."""

    @abstractmethod
    def run(self, fn: Callable[[Job], JobResult], jobs: Sequence[Job]) -> Iterator[tuple[int, JobResult]]:
        """``fn(jobs[i])`` for every i, yielded as ``(i, result)`` in the order they finish."""

    @abstractmethod
    def close(self) -> None:
        """Release workers or connections."""

    def __enter__(self) -> Self:
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None, tb: TracebackType | None) -> None:
        self.close()


class LocalPool(Executor):
    """``workers`` processes on this machine, started fresh (``spawn``) so that nothing of the
    parent (threads of a progress display, solver state) is inherited. One worker runs the jobs
    in this process instead: no start-up cost, and tracebacks stay local."""

    def __init__(self, workers: int) -> None:
        if workers < 1:
            raise CtoError(f"the number of workers must be at least 1, got {workers}")
        context = multiprocessing.get_context("spawn")
        self._pool = ProcessPoolExecutor(workers, mp_context=context) if workers > 1 else None

    def run(self, fn: Callable[[Job], JobResult], jobs: Sequence[Job]) -> Iterator[tuple[int, JobResult]]:
        if self._pool is None:
            for i, job in enumerate(jobs):
                yield i, fn(job)
            return
        futures = {self._pool.submit(fn, job): i for i, job in enumerate(jobs)}
        try:
            for future in as_completed(futures):
                yield futures[future], future.result()
        except BaseException:  # Ctrl-C or a failed job: the running jobs stop with it
            self._terminate()
            raise

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)

    def _terminate(self) -> None:
        """Kill the workers now (``shutdown`` would wait for their running jobs). The pool's
        process table is private; Python 3.14's ``terminate_workers`` does the same."""
        assert self._pool is not None
        for process in list(getattr(self._pool, "_processes", {}).values()):
            process.terminate()
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskCluster(Executor):
    """The workers of a Dask distributed scheduler at ``address`` (``tcp://HOST:8786``).

    Workers import cto themselves and must see the problem files and the output folder at the
    same paths (a shared file system), as the jobs name files, not their contents.
    """

    def __init__(self, address: str, timeout: float = 10.0) -> None:
        try:
            from distributed import Client  # imported only when a cluster is asked for
        except ModuleNotFoundError as e:
            raise MissingExtra("a Dask cluster (--scheduler)", "dask", e.name) from None

        try:
            self._client = Client(address, timeout=timeout)
        except (OSError, TimeoutError, ValueError) as e:
            raise CtoError(f"cannot connect to the Dask scheduler at {address} ({e})") from None

    def run(self, fn: Callable[[Job], JobResult], jobs: Sequence[Job]) -> Iterator[tuple[int, JobResult]]:
        from distributed import as_completed as finished

        futures = self._client.map(fn, list(jobs), pure=False)
        index = {future.key: i for i, future in enumerate(futures)}
        for future in finished(futures):
            yield index[future.key], future.result()

    def close(self) -> None:
        self._client.close()


def executor(workers: int, scheduler: str | None = None) -> Executor:
    """The Dask cluster at ``scheduler`` if one is named, else a local pool of ``workers``."""
    return DaskCluster(scheduler) if scheduler else LocalPool(workers)
