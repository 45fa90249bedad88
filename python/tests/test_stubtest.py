"""mypy's stubtest: the stubs of the installed package against the module at run time (names,
signatures, positional-only and keyword arguments, final classes, constructors)."""

import os
import pathlib
import subprocess
import sys

import pytest

import solarsail

HERE = pathlib.Path(__file__).parent
ALLOWLIST = HERE / "stubtest_allowlist.txt"
CONFIG = HERE / "stubtest_mypy.ini"


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    # one mypy cache for both runs (the second reuses numpy's analysis)
    return tmp_path_factory.mktemp("stubtest")


def stubtest(tmp_path, *args):
    # run outside the checkout, so that the installed package (with the stubs it ships) is
    # what is imported and read, and with the mypy cache in the test's directory
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "MYPYPATH")}
    env["MYPY_CACHE_DIR"] = str(tmp_path / "mypy_cache")
    proc = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", *args],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    return proc.returncode, proc.stdout + proc.stderr


def test_installed_package_is_the_one_checked():
    # the stubs read are those next to the imported package
    assert pathlib.Path(solarsail.__file__).with_name("_native.pyi").exists()


def test_native_stub_matches_the_module(cache):
    # no allowlist: every difference of _native.pyi from the extension module fails
    code, out = stubtest(cache, "solarsail._native")
    assert code == 0, out


def test_package_stubs_match_the_package(cache):
    # every module of the package; the allowlist's entries are commented, and one that is no
    # longer reported fails the run too (stubtest's default)
    code, out = stubtest(
        cache, "solarsail", "--allowlist", str(ALLOWLIST), "--mypy-config-file", str(CONFIG)
    )
    assert code == 0, out
