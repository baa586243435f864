"""The hostile uploads of issue 10 against a real stack: for each attack and endpoint the status,
the problem's ``limit``, the wall time, and the API process's memory (RSS before, the highest RSS
sampled every 20 ms during the request, and the kernel's high-water mark VmHWM after).

Run by hand: `.venv/bin/python bench/uploads.py` (about a minute; starts and stops its own stack:
SQLite, one worker, MAX_UPLOAD_BYTES = 100 MB, other settings as the defaults). To measure an older
commit, copy this file and tests/attack_files.py into a worktree of it and run it there.

The API is killed when its RSS passes --kill-rss-mb (default 3000), as the earlier code needed on
a shared machine; the row then says so and a new API is started for the next attack.
"""

from __future__ import annotations

import argparse
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from tests import attack_files as A  # noqa: E402
from tests.service.live import running_stack  # noqa: E402

ENDPOINTS = {"dyno": "/v1/dyno-files", "sheet": "/v1/setup-sheets"}


def rss_kib(pid: int, field: str = "VmRSS") -> int:
    try:
        with open(f"/proc/{pid}/status") as status:
            for line in status:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except FileNotFoundError:
        pass
    return 0


class Watch:
    """Samples the API's RSS while a request runs; kills the API beyond ``kill_kib``."""

    def __init__(self, stack, kill_kib: int) -> None:
        self.stack, self.kill_kib = stack, kill_kib
        self.peak_kib, self.killed = 0, False
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def _run(self) -> None:
        pid = self.stack.api.pid
        while not self._stop.wait(0.02):
            rss = rss_kib(pid)
            self.peak_kib = max(self.peak_kib, rss)
            if rss > self.kill_kib and not self.killed:
                self.killed = True
                self.stack.api.kill()

    def __enter__(self):
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join()


def post(stack, path: str, name: str, content, timeout_s: float):
    """POST one file; ``content`` is its bytes, or a zero-argument callable giving (chunks, headers)
    of a multipart body streamed as it is made (the 200 MB upload)."""
    start = time.perf_counter()
    try:
        with httpx.Client(
            base_url=stack.base_url, headers={"Authorization": f"Bearer {stack.key('alpha')}"}, timeout=timeout_s
        ) as client:
            if callable(content):
                chunks, headers = content()
                r = client.post(path, content=chunks, headers=headers)
            else:
                r = client.post(path, files={"file": (name, content)})
        limit = r.json().get("limit") if r.headers.get("content-type", "").endswith("json") else None
        outcome = (str(r.status_code), limit or (r.json().get("title") if r.status_code >= 400 else ""))
    except httpx.HTTPError as exc:  # the API died under the request: that is the figure
        outcome = ("no answer", type(exc).__name__)
    return outcome, time.perf_counter() - start


def attacks():
    yield "xlsx declaring A1:XFD1048576", [("dim.xlsx", A.declared_dimension_xlsx())]
    yield "setup sheet with a cell at XFD20000", [("far.xlsx", A.far_cell_sheet_xlsx())]
    yield "zip bomb: one 2 GiB inline string", [("bomb.xlsx", A.inline_string_bomb_xlsx())]
    yield "CSV of 1,000,000 columns", [("wide.csv", A.wide_csv(1_000_000))]
    yield "setup-sheet CSV of 18,279 columns", [("wide-sheet.csv", A.wide_csv(18_279))]
    yield (
        "three ~94 MB dyno CSVs at once",
        [(f"long{i}.csv", A.long_dyno_csv(94_000_000, tag=str(i))) for i in range(3)],
    )
    yield "a 200 MB upload, chunked (no Content-Length)", [("huge.csv", huge_upload(declared=False))]
    yield "a 200 MB upload with its Content-Length", [("huge.csv", huge_upload(declared=True))]
    yield "a good log: 1,000,000 samples (33 MB)", [("good.csv", good_log())]


def huge_upload(declared: bool, total_bytes: int = 200_000_000):
    """The body of a 200 MB dyno CSV, made as it is sent (neither this script nor the API holds it)."""

    def make():
        headers = A.multipart_headers()
        if declared:
            headers["Content-Length"] = str(sum(len(c) for c in A.streamed_multipart(total_bytes)))
        return A.streamed_multipart(total_bytes), headers

    return make


def good_log() -> bytes:
    """The 1,000,000-sample log of bench/dyno.py, which must still be read (and stored)."""
    import tempfile

    from bench.dyno import write_log

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "log.csv"
        write_log(path)
        return path.read_bytes()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kill-rss-mb", type=float, default=3000.0)
    parser.add_argument("--timeout-s", type=float, default=60.0)
    args = parser.parse_args()
    kill_kib = int(args.kill_rss_mb * 1024)
    rows = []
    with running_stack(1, MAX_UPLOAD_BYTES="100000000") as stack:
        # the first upload starts what serves uploads; a file of its own, so no attack answers 409
        stack.client().post(ENDPOINTS["dyno"], files={"file": ("warm.csv", b"t [s],x [mm],F [N]\n0,1,2\n")})
        for title, files in attacks():
            for endpoint, path in ENDPOINTS.items():
                if stack.api.poll() is not None:
                    stack.start_api()
                pid = stack.api.pid
                before = rss_kib(pid)
                with Watch(stack, kill_kib) as watch, ThreadPoolExecutor(len(files)) as pool:
                    results = list(pool.map(lambda f, path=path: post(stack, path, f[0], f[1], args.timeout_s), files))
                hwm = rss_kib(pid, "VmHWM")
                statuses = ", ".join(sorted({f"{s} {what}".strip() for (s, what), _ in results}))
                slowest = max(t for _, t in results)
                killed = f" (API killed past {args.kill_rss_mb:.0f} MB)" if watch.killed else ""
                rows.append(
                    (title, endpoint, statuses + killed, slowest, before / 1024, watch.peak_kib / 1024, hwm / 1024)
                )
                print(f"{title} -> {endpoint}: {statuses}{killed}, {slowest:.2f} s", file=sys.stderr)
    print(
        "| attack | endpoint | status (limit) | time [s] | API RSS before [MB] | API RSS peak [MB] | VmHWM after [MB] |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for title, endpoint, status, seconds, before, peak, hwm in rows:
        print(f"| {title} | {endpoint} | {status} | {seconds:.2f} | {before:.0f} | {peak:.0f} | {hwm:.0f} |")


if __name__ == "__main__":
    main()
