"""Rotor tests: run BLAS single-threaded (the dense problems are small; on a shared machine
threads only thrash — a 170-DOF eigenproblem took seconds with threads, milliseconds without)."""

from __future__ import annotations

import pytest

try:
    from threadpoolctl import threadpool_limits
except ImportError:  # pragma: no cover
    threadpool_limits = None


@pytest.fixture(autouse=True, scope="session")
def _single_thread_blas():
    if threadpool_limits is None:
        yield
        return
    with threadpool_limits(1):
        yield
