"""Fixtures of the service tests; the stack itself is built in :mod:`tests.service.live`."""

from __future__ import annotations

import pytest

from .live import POSTGRES_URL, REDIS_URL, make_stack, postgres_reachable, redis_reachable

BACKENDS = ["sqlite", pytest.param("postgresql", marks=pytest.mark.postgres)]


@pytest.fixture(scope="session", params=BACKENDS)
def stack(request, tmp_path_factory):
    """One stack per database backend, shared by the tests that do not break it."""
    if not redis_reachable():
        pytest.fail(f"no Redis at {REDIS_URL}: start one (see README) or set TEST_REDIS_URL")
    if request.param == "postgresql" and not postgres_reachable():
        pytest.skip(f"no PostgreSQL at {POSTGRES_URL}")
    stack, cleanup = make_stack(
        tmp_path_factory.mktemp(request.param),
        request.param,
        SWEEP_CHUNK_CONFIGURATIONS="4",
        MAX_STEPS_PER_SOLVE="50000",
        MAX_SWEEP_CONFIGURATIONS="50000",
        MAX_BODY_BYTES="2000000",
        MAX_UPLOAD_BYTES="2000000",
        API_KEY_CACHE_S="0.5",
    )
    try:
        stack.start_api()
        stack.start_worker()
        stack.start_worker()
        stack.wait_ready(workers=2)
        yield stack
    finally:
        stack.stop()
        cleanup()


@pytest.fixture
def lone_stack(tmp_path, request):
    """A stack of its own (API + one worker) whose worker the test may kill; ``request.param``
    holds extra settings (indirect parametrisation)."""
    extra = getattr(request, "param", {})
    stack, cleanup = make_stack(
        tmp_path,
        **{
            "TASK_MAX_ATTEMPTS": "2",
            "SWEEP_CHUNK_CONFIGURATIONS": "100000",
            "MAX_SWEEP_STEP_SOLVES": "100000000",
            **extra,
        },
    )
    try:
        stack.start_api()
        stack.start_worker()
        stack.wait_ready(1)
        yield stack
    finally:
        stack.stop()
        cleanup()
