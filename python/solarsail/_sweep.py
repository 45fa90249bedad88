"""Many LEO missions at once: :func:`sweep`."""

from __future__ import annotations

import concurrent.futures as _cf
import sys
from typing import Any, Callable, Iterable, List, Optional, Union

from . import _native
from ._errors import InvalidInputError

__all__ = ["sweep"]

_EXECUTORS = "None, a concurrent.futures.Executor or a dask.distributed.Client"


def _run(mission: Any) -> Any:
    """``mission.run()`` (a module-level function, so that workers can unpickle it)."""
    return mission.run()


def _is_dask_client(executor: Any) -> bool:
    """Duck-typed: a ``distributed.Client`` (dask is not imported to find out)."""
    module = type(executor).__module__ or ""
    return module.split(".")[0] == "distributed" and all(
        callable(getattr(executor, name, None)) for name in ("submit", "map", "gather")
    )


def _progress_callback(progress: Any, total: int) -> Optional[Callable[[int, int], Any]]:
    if progress is None or progress is False:
        return None
    if progress is True:
        try:
            from tqdm.auto import tqdm  # type: ignore[import-not-found]
        except ImportError:
            def line(done: int, total: int) -> None:
                end = "\n" if done == total else ""
                print(f"\rsweep: {done}/{total} missions", end=end, file=sys.stderr, flush=True)

            return line
        bar = tqdm(total=total, unit="mission", desc="sweep")

        def tick(done: int, total: int) -> None:
            bar.update(done - bar.n)
            if done == total:
                bar.close()

        return tick
    if callable(progress):
        return progress
    raise InvalidInputError(
        f"invalid `progress`: expected None, True (a tqdm bar if tqdm is installed, else a line on "
        f"stderr) or a callable progress(done, total), got {type(progress).__name__}"
    )


def sweep(
    missions: Iterable[Any],
    executor: Any = None,
    *,
    progress: Union[None, bool, Callable[[int, int], Any]] = None,
) -> List[Any]:
    """The runs of many missions, in the order given: ``[m.run() for m in missions]``, each
    result bit-identical to the mission run alone.

    ``missions`` is an iterable of :class:`Mission`. ``executor`` chooses where they run:

    * ``None`` (the default): in this process on every core (rayon's pool, sized by
      ``RAYON_NUM_THREADS``), one mission to a task, with the GIL released.
    * A :class:`concurrent.futures.Executor`: ``executor.submit(m.run)`` for each mission
      (a ``ProcessPoolExecutor`` pickles the missions and their results; on Linux prefer
      ``mp_context=multiprocessing.get_context("spawn")`` in a process that has already run
      threaded work).
    * A ``dask.distributed.Client``: ``client.map(run, missions, pure=False)`` and
      ``client.gather``. To run on a cluster, start ``dask scheduler`` on one machine and
      ``dask worker tcp://scheduler:8786`` on each worker (every worker needs the same
      ``solarsail`` installed), then::

          from dask.distributed import Client
          client = Client("tcp://scheduler:8786")
          results = ss.sweep(missions, executor=client)

      (``Client(LocalCluster(...))`` does the same on one machine.)

    ``progress``: ``None`` (nothing), ``True`` (a tqdm bar if tqdm is installed, else a
    counter line on stderr) or a callable ``progress(done, total)`` called on this thread
    after each mission finishes. An exception it raises (or a KeyboardInterrupt) stops the
    sweep and is raised; in-process runs under way are then stopped at their next progress
    step.

    Raises :class:`InvalidInputError` naming ``missions`` (not an iterable of Mission),
    ``executor`` or ``progress`` (of another type); a mission whose run fails raises its
    error (in-process, its argument named ``missions[k]....``).
    """
    if isinstance(missions, (str, bytes)) or not hasattr(missions, "__iter__"):
        raise InvalidInputError(
            f"invalid `missions`: expected an iterable of Mission, got {type(missions).__name__}"
        )
    items = list(missions)
    for k, m in enumerate(items):
        if not isinstance(m, _native.Mission):
            raise InvalidInputError(f"invalid `missions[{k}]`: expected a Mission, got {type(m).__name__}")
    dask = executor is not None and _is_dask_client(executor)
    if not (executor is None or dask or isinstance(executor, _cf.Executor)):
        raise InvalidInputError(f"invalid `executor`: expected {_EXECUTORS}, got {type(executor).__name__}")
    tick = _progress_callback(progress, len(items))
    if not items:
        return []
    if executor is None:
        return _native._run_missions(items, tick)
    if dask:
        futures = executor.map(_run, items, pure=False)
        if tick is not None:
            from distributed import as_completed  # given a Client: distributed is installed

            for done, _ in enumerate(as_completed(futures), start=1):
                tick(done, len(items))
        return list(executor.gather(futures))
    futures = [executor.submit(_run, m) for m in items]
    try:
        if tick is not None:
            for done, _ in enumerate(_cf.as_completed(futures), start=1):
                tick(done, len(items))
        return [f.result() for f in futures]
    except BaseException:
        for f in futures:
            f.cancel()
        raise
