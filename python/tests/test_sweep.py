"""ss.sweep: many missions in process (rayon), on a concurrent.futures executor or on dask,
each result bit-identical to the mission run alone; bad input refused by name."""

from __future__ import annotations

import multiprocessing
import re
import pickle
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import solarsail as ss

FIELDS = ("t", "a", "e", "i", "raan", "argp", "perigee_altitude", "acceleration_tnh")


def missions():
    """Short missions of every kind: the paper's law, the analytic laws, averaged, held."""
    return [
        ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=0.5, sample_days=0.1),
        ss.Mission.leo_inclination(altitude_m=600e3, a0=3e-4, days=0.4, law="srp_only", sample_days=0.1),
        ss.Mission.leo_inclination(altitude_m=800e3, a0=2e-4, days=0.5, law="no_drag", shadow="conical", j2=True),
        ss.Mission.leo_inclination(altitude_m=700e3, a0=2e-4, days=3.0, law="no_drag", mode="averaged"),
        ss.Mission.leo_inclination(altitude_m=500e3, a0=1e-4, days=0.3, attitude="held", hold_s=120.0),
    ]


def assert_bit_identical(a, b, where=""):
    assert type(a) is type(b) is ss.MissionResult, where
    for f in FIELDS:
        x, y = getattr(a, f), getattr(b, f)
        if x is None or y is None:
            assert x is None and y is None, f"{where} {f}"
            continue
        assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f"{where} {f}"
    assert a.summary == b.summary, where


@pytest.fixture(scope="module")
def serial():
    return [m.run() for m in missions()]


def test_missions_run_twice_are_bit_identical(serial):
    for k, (m, r) in enumerate(zip(missions(), serial)):
        assert_bit_identical(m.run(), r, f"mission {k}")


def test_mission_results_pickle(serial):
    for r in serial:
        assert_bit_identical(pickle.loads(pickle.dumps(r)), r)


def test_default_sweep_in_process_is_bit_identical(serial):
    calls = []
    out = ss.sweep(missions(), progress=lambda done, total: calls.append((done, total)))
    assert len(out) == len(serial)
    for k, (a, b) in enumerate(zip(out, serial)):
        assert_bit_identical(a, b, f"mission {k}")
    assert calls == [(k, len(serial)) for k in range(1, len(serial) + 1)]


def test_default_sweep_of_one_mission_object_listed_twice(serial):
    m = missions()[0]
    a, b = ss.sweep([m, m])
    assert_bit_identical(a, serial[0])
    assert_bit_identical(b, serial[0])


def test_thread_pool_sweep_is_bit_identical(serial):
    with ThreadPoolExecutor(max_workers=2) as ex:
        out = ss.sweep(missions(), executor=ex)
    for k, (a, b) in enumerate(zip(out, serial)):
        assert_bit_identical(a, b, f"mission {k}")


def test_process_pool_sweep_is_bit_identical(serial):
    calls = []
    ctx = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=2, mp_context=ctx) as ex:
        out = ss.sweep(missions(), executor=ex, progress=lambda d, t: calls.append(d))
    for k, (a, b) in enumerate(zip(out, serial)):
        assert_bit_identical(a, b, f"mission {k}")
    assert calls == list(range(1, len(serial) + 1))


def test_dask_sweep_is_bit_identical(serial):
    distributed = pytest.importorskip("distributed", reason="dask[distributed] is installed by scripts/env.sh")
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1",
                                       dashboard_address=None)
    try:
        with distributed.Client(cluster) as client:
            out = ss.sweep(missions(), executor=client)
            calls = []
            again = ss.sweep(missions()[:2], executor=client, progress=lambda d, t: calls.append((d, t)))
    finally:
        cluster.close()
    for k, (a, b) in enumerate(zip(out, serial)):
        assert_bit_identical(a, b, f"mission {k}")
    for a, b in zip(again, serial):
        assert_bit_identical(a, b)
    assert calls == [(1, 2), (2, 2)]


def test_empty_sweep_and_generators():
    assert ss.sweep([]) == []
    with ThreadPoolExecutor(max_workers=1) as ex:
        assert ss.sweep(iter([]), executor=ex) == []
    (r,) = ss.sweep(m for m in missions()[:1])
    assert r.summary["end"] == "completed"


def test_progress_true_without_tqdm_writes_a_line(capsys, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "tqdm", None)
    monkeypatch.setitem(sys.modules, "tqdm.auto", None)
    ss.sweep(missions()[:2], progress=True)
    assert capsys.readouterr().err.strip().endswith("sweep: 2/2 missions")


@pytest.mark.parametrize(
    "bad, name",
    [
        (3, "missions"),
        ("missions", "missions"),
        (None, "missions"),
        ([1.0], "missions[0]"),
        ([None], "missions[0]"),
    ],
)
def test_bad_missions_are_refused_by_name(bad, name):
    with pytest.raises(ss.InvalidInputError, match=re.escape(f"`{name}`")):
        ss.sweep(bad)


def test_a_mission_among_others_of_the_wrong_type_is_named():
    with pytest.raises(ss.InvalidInputError, match=r"`missions\[1\]`"):
        ss.sweep([missions()[0], ss.FlatPlate(2e-4, 25.79)])


@pytest.mark.parametrize("bad", [1, "dask", object(), ThreadPoolExecutor, [ThreadPoolExecutor()]])
def test_executors_of_the_wrong_type_are_refused_by_name(bad):
    with pytest.raises(ss.InvalidInputError, match="`executor`"):
        ss.sweep(missions()[:1], executor=bad)


def test_bad_progress_is_refused_by_name():
    with pytest.raises(ss.InvalidInputError, match="`progress`"):
        ss.sweep(missions()[:1], progress="yes")


def test_native_path_refuses_other_lists_by_name():
    with pytest.raises(ss.InvalidInputError, match=r"`missions\[0\]`"):
        ss._native._run_missions([1])
    with pytest.raises(ss.InvalidInputError, match="`missions`"):
        ss._native._run_missions((m for m in []))


def test_an_exception_in_progress_stops_the_sweep_and_is_raised():
    class Stop(Exception):
        pass

    def progress(done, total):
        raise Stop

    with pytest.raises(Stop):
        ss.sweep(missions()[:3], progress=progress)
    with ThreadPoolExecutor(max_workers=1) as ex, pytest.raises(Stop):
        ss.sweep(missions()[:3], executor=ex, progress=progress)


def test_results_keep_the_mission_order():
    ms = [ss.Mission.leo_inclination(altitude_m=h, a0=2e-4, days=d, law="srp_only")
          for h, d in [(700e3, 0.4), (500e3, 0.05), (650e3, 0.2)]]
    out = ss.sweep(ms)
    assert [r.summary["final_t_s"] for r in out] == [0.4 * 86400.0, 0.05 * 86400.0, 0.2 * 86400.0]
    assert np.isclose(out[1].a[0], ss.R_EARTH_PAPER_M + 500e3)
