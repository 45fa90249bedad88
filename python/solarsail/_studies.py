"""The studies of paper 001 §V built from :class:`Mission`: Table 1 (:func:`table1`)."""

from __future__ import annotations

import math
from concurrent.futures import Executor, ThreadPoolExecutor
import os
from typing import Any, Callable, Dict, List, Optional

from ._errors import InvalidInputError
from ._native import Mission, _paper_table1

__all__ = ["table1", "PAPER_TABLE1"]

PAPER_TABLE1: List[Dict[str, Any]] = _paper_table1()
"""Table 1 of paper 001 as printed: dicts ``altitude_km``, ``a0_mm_s2``, ``di_deg``, ``da_km``,
``impact`` (True where the printed values are at Earth impact), by altitude then a0."""


def table1(
    days: float = 365.25,
    *,
    law: str = "paper",
    executor: Optional[Executor] = None,
    progress: Optional[Callable[[int, Dict[str, Any]], Any]] = None,
    **options: Any,
) -> List[Dict[str, Any]]:
    """The nine missions of Table 1 of paper 001 (start altitudes 500, 600, 700 km; a0 = 0.1,
    0.2, 0.3 mm/s²; circular equatorial starts; the conventions of
    :meth:`Mission.leo_inclination`), each run for ``days`` under ``law``, in parallel.

    ``options`` go to :meth:`Mission.leo_inclination` (``mode="averaged"``,
    ``shadow="cylindrical"``, ``attitude="held"``, ``rtol``, ...). The runs release the GIL; by
    default they share a thread pool as wide as the machine, or run on ``executor``.
    ``progress(k, cell)`` is called as each cell finishes (in completion order).

    Returns a list of dicts, in the order of :data:`PAPER_TABLE1`: ``altitude_km``,
    ``a0_mm_s2``, ``di_deg`` and ``da_km`` (final minus initial osculating inclination and
    semi-major axis), ``impact`` (the run ended at the surface), ``impact_day`` (or None),
    ``min_perigee_km`` and ``min_perigee_day``, ``final_e``, ``end``, and the printed values
    ``printed_di_deg``, ``printed_da_km``, ``printed_impact``.

    Raises :class:`InvalidInputError` naming ``days``, ``law``, ``executor`` or an option
    before anything runs.
    """
    if not isinstance(days, (int, float)) or isinstance(days, bool) or not math.isfinite(days) or days <= 0:
        raise InvalidInputError(f"invalid `days`: expected a finite duration > 0 days, got {days!r}")
    if executor is not None and not isinstance(executor, Executor):
        raise InvalidInputError(
            f"invalid `executor`: expected a concurrent.futures.Executor or None, got {type(executor).__name__}"
        )
    for key in ("altitude_m", "a0"):
        if key in options:
            raise InvalidInputError(f"invalid `{key}`: set by the table's cells, not an option")
    if progress is not None and not callable(progress):
        raise InvalidInputError(f"invalid `progress`: expected a callable or None, got {type(progress).__name__}")
    missions = [
        Mission.leo_inclination(
            altitude_m=c["altitude_km"] * 1e3, a0=c["a0_mm_s2"] * 1e-3, days=days, law=law, **options
        )
        for c in PAPER_TABLE1
    ]
    pool = executor or ThreadPoolExecutor(max_workers=max(1, min(len(missions), os.cpu_count() or 1)))
    try:
        futures = [pool.submit(m.run) for m in missions]
        done = []
        for k, (c, f) in enumerate(zip(PAPER_TABLE1, futures)):
            done.append(_cell(c, f.result()))
            if progress is not None:
                progress(k, done[-1])
    finally:
        if executor is None:
            pool.shutdown(wait=True)
    return done


def _cell(printed: Dict[str, Any], result: Any) -> Dict[str, Any]:
    s = result.summary
    day = 86400.0
    return {
        "altitude_km": printed["altitude_km"],
        "a0_mm_s2": printed["a0_mm_s2"],
        "di_deg": math.degrees(s["delta_i_rad"]),
        "da_km": s["delta_a_m"] / 1e3,
        "impact": s["end"] == "impact",
        "impact_day": None if s["impact_t_s"] is None else s["impact_t_s"] / day,
        "min_perigee_km": s["min_perigee_altitude_m"] / 1e3,
        "min_perigee_day": s["min_perigee_t_s"] / day,
        "final_e": s["final_e"],
        "end": s["end"],
        "printed_di_deg": printed["di_deg"],
        "printed_da_km": printed["da_km"],
        "printed_impact": printed["impact"],
    }
