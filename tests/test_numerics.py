"""numpy's AVX-512 loops off: the compiled kernels match their numpy references and the recorded traces
repeat on every x86 machine (an AVX-512 machine failed both before, by one bit)."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from hylear_sumo import config, numerics


def test_the_feature_names_follow_the_numpy_release():
    assert numerics.disabled_features("2.4.6") == config.NUMPY_DISABLED_CPU_FEATURES
    assert numerics.disabled_features("3.0.0rc1") == config.NUMPY_DISABLED_CPU_FEATURES
    assert numerics.disabled_features("1.26.4") == config.NUMPY_DISABLED_CPU_FEATURES_BEFORE_2_4
    assert "AVX512_SKX" in config.NUMPY_DISABLED_CPU_FEATURES_BEFORE_2_4
    import numpy as np

    assert numerics.installed_numpy_version() == np.__version__  # read without importing numpy


def test_this_process_and_a_fresh_one_run_without_the_avx512_loops():
    assert not numerics.avx512_loops_active()
    code = "import numpy, hylear_sumo.numerics as n; print(n.avx512_loops_active())"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_apply_sets_the_variable_only_before_numpy_and_keeps_the_users(monkeypatch):
    monkeypatch.delenv("NPY_DISABLE_CPU_FEATURES", raising=False)
    monkeypatch.delenv("NPY_ENABLE_CPU_FEATURES", raising=False)
    numerics.apply()  # numpy is imported in this process: too late, nothing set
    assert "NPY_DISABLE_CPU_FEATURES" not in os.environ
    monkeypatch.delitem(sys.modules, "numpy")
    numerics.apply()
    assert os.environ["NPY_DISABLE_CPU_FEATURES"].split()[0] in (
        config.NUMPY_DISABLED_CPU_FEATURES[0],
        config.NUMPY_DISABLED_CPU_FEATURES_BEFORE_2_4[0],
    )
    monkeypatch.setenv("NPY_DISABLE_CPU_FEATURES", "AVX512_SPR")
    numerics.apply()
    assert os.environ["NPY_DISABLE_CPU_FEATURES"] == "AVX512_SPR"


def test_a_numpy_imported_first_with_its_avx512_loops_is_warned_of(monkeypatch):
    monkeypatch.delenv("NPY_DISABLE_CPU_FEATURES", raising=False)
    monkeypatch.setattr(numerics, "avx512_loops_active", lambda: True)
    with pytest.warns(RuntimeWarning, match="AVX-512"):
        numerics.check()
    monkeypatch.setattr(numerics, "avx512_loops_active", lambda: False)
    numerics.check()  # nothing to say
