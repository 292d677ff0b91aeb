"""Shared fixtures. libsumo runs one simulation per process, so the tests share one Session."""

from __future__ import annotations

import pytest

from hylear_sumo.sim.session import Session


@pytest.fixture(scope="session")
def session():
    s = Session()
    yield s
    s.close()
