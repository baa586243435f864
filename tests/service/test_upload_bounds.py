"""No upload takes the API down (issue 10): each hostile file of the attack on both upload
endpoints answers 413 or 422 naming the limit, with the API process's memory flat (its RSS
sampled every 10 ms around the request); and the reader pool's own bounds (time, memory,
waiting line) hold and end in the service's errors.

The live tests run on a stack of their own (SQLite, MAX_UPLOAD_BYTES = 100 MB, the other bounds
at their defaults); the pool tests run the pool in this process.
"""

from __future__ import annotations

import threading
import time
from concurrent.futures import ThreadPoolExecutor

import httpx
import pytest

from app.api.errors import busy_response
from app.core.bounded_pool import BoundedPool, BudgetExceeded, PoolBusy
from app.services.problems import LimitExceeded, PayloadTooLarge
from app.services.uploads import ReadersBusy, run_reader
from tests import attack_files as A

from .live import make_stack, redis_reachable

FLAT_RSS_BYTES = 64 * 2**20
"""Growth of the API's RSS that still counts as flat [bytes]; the attacks drove it past 3.2 GB."""


@pytest.fixture(scope="module")
def stack(tmp_path_factory):
    if not redis_reachable():
        pytest.fail("no Redis: start one (see README) or set TEST_REDIS_URL")
    stack, cleanup = make_stack(tmp_path_factory.mktemp("bounds"), "sqlite", MAX_UPLOAD_BYTES="100000000")
    try:
        stack.start_api()
        yield stack
    finally:
        stack.stop()
        cleanup()


@pytest.fixture(scope="module")
def client(stack):
    with httpx.Client(
        base_url=stack.base_url, headers={"Authorization": f"Bearer {stack.key('alpha')}"}, timeout=120
    ) as client:
        warm = client.post("/v1/dyno-files", files={"file": ("warm.csv", "t [s],x [mm],F [N]\n0,1,2\n")})
        assert warm.status_code == 422  # one sample: read (by a started reader) and refused
        yield client


class RssPeak:
    """The highest RSS of a process while the block runs, and its RSS before [bytes]."""

    def __init__(self, pid: int) -> None:
        self.pid, self.peak = pid, 0
        self._stop = threading.Event()

    def rss(self) -> int:
        with open(f"/proc/{self.pid}/status") as status:
            return next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmRSS:"))

    def _sample(self) -> None:
        while not self._stop.wait(0.01):
            self.peak = max(self.peak, self.rss())

    def __enter__(self):
        self.before = self.peak = self.rss()
        self._thread = threading.Thread(target=self._sample, daemon=True)
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()
        self.peak = max(self.peak, self.rss())


def _post(client, path: str, name: str, content: bytes) -> httpx.Response:
    return client.post(path, files={"file": (name, content)})


DYNO, SHEET = "/v1/dyno-files", "/v1/setup-sheets"
ATTACKS = {
    "far_cell": (
        A.far_cell_sheet_xlsx,
        "far.xlsx",
        {DYNO: (422, "MAX_FILE_COLUMNS"), SHEET: (422, "MAX_FILE_COLUMNS")},
    ),
    "inline_bomb": (
        A.inline_string_bomb_xlsx,
        "bomb.xlsx",
        {DYNO: (413, "MAX_XLSX_UNCOMPRESSED_BYTES"), SHEET: (413, "MAX_XLSX_UNCOMPRESSED_BYTES")},
    ),
    "million_columns": (
        lambda: A.wide_csv(1_000_000),
        "wide.csv",
        {DYNO: (422, "MAX_FILE_COLUMNS"), SHEET: (422, "MAX_FILE_COLUMNS")},
    ),
    "sheet_columns": (
        lambda: A.wide_csv(18_279),
        "wide.csv",
        {DYNO: (422, "MAX_FILE_COLUMNS"), SHEET: (422, "MAX_FILE_COLUMNS")},
    ),
}


@pytest.mark.parametrize("path", [DYNO, SHEET])
@pytest.mark.parametrize("attack", list(ATTACKS))
def test_attack_refused_naming_limit_memory_flat(stack, client, attack, path):
    """Guards against the uploads that drove the API past 3.2 GB until it was killed (far cell,
    zip bomb) or held it for seconds (1,000,000 columns) or gave a 500 (18,279 sheet columns)."""
    build, name, expected = ATTACKS[attack]
    content = build()
    with RssPeak(stack.api.pid) as memory:
        r = _post(client, path, name, content)
    status, limit = expected[path]
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    assert r.json()["limit"] == limit and limit in r.json()["detail"]
    assert memory.peak - memory.before < FLAT_RSS_BYTES, (memory.before, memory.peak)
    assert stack.api.poll() is None


def test_declared_dimension_read_as_its_cells(stack, client):
    """Guards against the 6 KB XLSX declaring A1:XFD1048576: read as the 200 samples it holds
    (dyno file stored) and, as a setup sheet, refused for what it lacks, not for its size."""
    content = A.declared_dimension_xlsx()
    with RssPeak(stack.api.pid) as memory:
        dyno = _post(client, DYNO, "dim.xlsx", content)
        sheet = _post(client, SHEET, "dim.xlsx", content)
    assert dyno.status_code == 201, dyno.text
    assert dyno.json()["samples"] == 200
    assert sheet.status_code == 422 and "missing required column 'setup'" in sheet.json()["detail"]
    assert memory.peak - memory.before < FLAT_RSS_BYTES


def test_three_large_logs_at_once(stack, client):
    """Guards against three ~94 MB dyno uploads at once (37 s each and 2.6 GB in the API): each
    is refused by its row count in its reader, and the API never holds its rows."""
    files = [A.long_dyno_csv(94_000_000, tag=str(i)) for i in range(3)]
    with RssPeak(stack.api.pid) as memory, ThreadPoolExecutor(3) as pool:
        answers = list(pool.map(lambda c: _post(client, DYNO, "long.csv", c), files))
    assert [(r.status_code, r.json()["limit"]) for r in answers] == [(422, "MAX_DYNO_ROWS")] * 3
    assert memory.peak - memory.before < FLAT_RSS_BYTES, (memory.before, memory.peak)
    sheet = _post(client, SHEET, "long.csv", files[0])
    assert (sheet.status_code, sheet.json()["limit"]) == (413, "MAX_BODY_BYTES")


@pytest.mark.parametrize("declared", [True, False], ids=["content-length", "chunked"])
def test_a_200_mb_upload_is_refused_without_being_held(stack, client, declared):
    """A 200 MB body past MAX_UPLOAD_BYTES (100 MB) answers 413 naming it, with the API's memory
    flat: with a Content-Length before a byte is read, chunked by counting the stream."""
    total = 200_000_000
    headers = A.multipart_headers()
    if declared:
        headers["Content-Length"] = str(sum(len(c) for c in A.streamed_multipart(total)))
    with RssPeak(stack.api.pid) as memory:
        r = client.post(DYNO, content=A.streamed_multipart(total), headers=headers)
    assert r.status_code == 413, r.text
    assert r.json()["limit"] == "MAX_UPLOAD_BYTES"
    assert memory.peak - memory.before < FLAT_RSS_BYTES, (memory.before, memory.peak)
    assert stack.api.poll() is None


def test_a_good_file_after_the_attacks(client):
    """The readers that refused the attacks (or were replaced) still read a good log."""
    rows = A.dyno_rows(150)
    content = A._archive([A.SHEET_HEAD.format(dimension="A1:C151"), A.sheet_rows_xml(rows), A.SHEET_TAIL], "Log")
    r = _post(client, DYNO, "fresh.xlsx", content)
    assert r.status_code == 201 and r.json()["samples"] == 150


# --- the pool itself (in this process) ---------------------------------------------------------


def nap(seconds: float) -> float:
    time.sleep(seconds)
    return seconds


def allocate(megabytes: int) -> int:
    return len(bytearray(megabytes * 2**20))


def _started(timeout_s: float) -> BoundedPool:
    pool = BoundedPool(
        workers=1,
        queue_max=1,
        timeout_s=timeout_s,
        memory_bytes=900_000_000,
        preload=["tests.service.test_upload_bounds"],
    )
    pool.start()
    return pool


@pytest.fixture
def pool():
    pool = _started(timeout_s=1.0)
    yield pool
    pool.stop()


@pytest.fixture
def patient_pool():
    """Tasks of a second never reach its time budget, however loaded the machine."""
    pool = _started(timeout_s=60.0)
    yield pool
    pool.stop()


def test_pool_kills_and_replaces_a_reader_past_its_time(pool):
    """A reader past PARSE_TIMEOUT_S is killed and replaced: the next task runs."""
    with pytest.raises(BudgetExceeded, match=r"PARSE_TIMEOUT_S = 1.0 s") as caught:
        pool.run(nap, 30)
    assert caught.value.limit == "PARSE_TIMEOUT_S"
    assert pool.run(nap, 0) == 0


def test_pool_memory_budget_and_recovery(pool):
    """An allocation beyond PARSE_MEMORY_BYTES fails in the reader, not in the API; the reader
    then serves the next task."""
    assert pool.run(allocate, 50) == 50 * 2**20
    with pytest.raises(BudgetExceeded) as caught:
        pool.run(allocate, 1500)
    assert caught.value.limit == "PARSE_MEMORY_BYTES"
    assert pool.run(allocate, 50) == 50 * 2**20


def test_pool_refuses_beyond_its_waiting_line(patient_pool):
    """With every reader busy and the line full, one more task is refused at once."""
    pool = patient_pool
    with ThreadPoolExecutor(2) as threads:
        running = [threads.submit(pool.run, nap, 2.0) for _ in range(2)]  # one runs, one waits
        deadline = time.monotonic() + 10
        while pool.admitted < 2 and time.monotonic() < deadline:
            time.sleep(0.005)
        with pytest.raises(PoolBusy) as caught:
            pool.run(nap, 0)
        assert caught.value.retry_after_s >= 1
        assert [f.result() for f in running] == [2.0, 2.0]
    assert pool.admitted == 0


def test_bounds_become_service_errors_naming_the_setting(pool):
    """Time and memory budgets, and a full line, leave the pool as the service's problems."""
    with pytest.raises(LimitExceeded) as timed_out:
        run_reader(pool, nap, 30)
    assert timed_out.value.extra["limit"] == "PARSE_TIMEOUT_S"
    with pytest.raises(PayloadTooLarge) as too_big:
        run_reader(pool, allocate, 1500)
    assert too_big.value.extra["limit"] == "PARSE_MEMORY_BYTES"
    busy = ReadersBusy("all busy", limit="PARSE_QUEUE_MAX", retry_after_s=8)
    response = busy_response(busy, "/v1/dyno-files")
    assert response.status_code == 503 and response.headers["Retry-After"] == "8"
