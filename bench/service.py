"""Service benchmarks (issue 3). Run by hand: `python bench/service.py [latency e2e sweep]`; prints figures.

Each benchmark starts its own stack with `tests.service.live.make_stack` (a migrated SQLite file in a
temporary folder, the API under uvicorn with its default settings - one process -, `python -m worker`
processes on the Redis of TEST_REDIS_URL (default redis://127.0.0.1:6379/15) under a queue name of
its own) and stops everything it started, whatever happens. Every wait has a timeout; nothing is
asserted: each figure is printed beside its target, met or not.

(1) latency: submit latency of POST /v1/simulations (preset damper, 500-step sine) with 50
    concurrent clients, each sending its next request as soon as its last is answered, 1000
    requests measured after a 0.5 s ramp-up on the same connections (their first wave, all sent at
    one instant, is not the steady state), 2 workers running (target p99 < 50 ms); the same at steady
    rates below saturation; then the time the 2 workers need to drain what was submitted. The
    load comes from bench/load.py (keep-alive connections, ~0.1 ms of CPU a request).
    BENCH_API_PROCESSES=N runs N API processes (uvicorn's WEB_CONCURRENCY).
(2) e2e: one 500-step solve on an idle worker, from sending POST /v1/simulations to the job
    reported `succeeded`, by a ~2 ms poll loop and by the `?wait=` long poll; median of 30 runs
    after warm-up (target < 250 ms); where the time goes (job and RQ timestamps); the JSON result fetch
(3) sweep: a 10,000 x 500 sweep from POST /v1/sweeps to `succeeded` with 1 worker and with 2 workers
    (default WORKER_SOLVER_THREADS and SWEEP_CHUNK_CONFIGURATIONS), against the bare in-process
    `run_sweep` of the same batch (target: within 2x of the bare solver time on the same cores)
"""

from __future__ import annotations

import asyncio
import contextlib
import importlib.util
import itertools
import os
import signal
import statistics
import sys
import time
from collections import Counter
from datetime import UTC, datetime
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.core.config import Settings  # noqa: E402
from bench import load  # noqa: E402
from tests.service.live import REDIS_URL, redis_reachable  # noqa: E402
from tests.service.live import running_stack as live_stack  # noqa: E402

PRESET = "cane-creek-double-barrel"
MOTION = {"kind": "sine", "amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 500}
SIMULATION = {"damper": {"preset": PRESET}, "motion": MOTION}
VARY = {
    "settings.ls_compression_clicks": list(range(20)),
    "settings.hs_compression_turns": [0.0, 1.0, 2.0, 3.0, 4.0],
    "settings.ls_rebound_clicks": list(range(20)),
    "settings.hs_rebound_turns": [0.0, 1.0, 2.0, 3.0, 4.0],
}
SWEEP = {"damper": {"preset": PRESET}, "motion": MOTION, "vary": VARY, "mode": "grid"}
SWEEP_CONFIGURATIONS = 20 * 5 * 20 * 5
TERMINAL = ("succeeded", "failed", "canceled")

LATENCY_CLIENTS, LATENCY_WARMUP, LATENCY_REQUESTS, LATENCY_TIMEOUT_S = 50, 50, 1000, 180.0
LATENCY_RAMP_UP_S = 0.5
SEQUENTIAL_REQUESTS = 100
API_PROCESSES = int(os.environ.get("BENCH_API_PROCESSES", "1"))
OPEN_LOOP_RATES, OPEN_LOOP_S = (200, 400), 3.0
DRAIN_TIMEOUT_S = 300.0
E2E_WARMUP, E2E_RUNS, E2E_POLL_S, E2E_TIMEOUT_S, E2E_PAUSE_S = 5, 30, 0.002, 30.0, 0.05
SWEEP_RUNS, SWEEP_TIMEOUT_S = 5, 600.0


def _default(name: str) -> str:
    return str(Settings.model_fields[name].default)


# The service's own defaults, passed explicitly so neither the caller's environment nor the fast
# recovery timings of the test stacks change what is measured.
STACK_SETTINGS = {
    name.upper(): _default(name)
    for name in (
        "worker_solver_threads",
        "sweep_chunk_configurations",
        "task_heartbeat_interval_s",
        "task_heartbeat_timeout_s",
        "reaper_interval_s",
        "redis_timeout_s",
        "job_timeout_s",
    )
}
STACK_SETTINGS |= {
    "MAX_SWEEP_CONFIGURATIONS": str(max(SWEEP_CONFIGURATIONS, int(_default("max_sweep_configurations")))),
    "MAX_SWEEP_STEP_SOLVES": str(max(SWEEP_CONFIGURATIONS * 500, int(_default("max_sweep_step_solves")))),
}


# ------------------------------------------------------------------ helpers


def percentile_ms(values: list[float], q: float) -> float:
    return 1e3 * float(np.percentile(values, q))


def median_ms(values: list[float]) -> float:
    return 1e3 * statistics.median(values)


def cpu_s(pid: int) -> float | None:
    """User + system CPU time of a process [s], from /proc (None where there is no /proc)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def tree_cpu_s(pid: int) -> float | None:
    """CPU time [s] of a process and its children (uvicorn's worker processes with WEB_CONCURRENCY > 1)."""
    own = cpu_s(pid)
    if own is None:
        return None
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            parent = int(stat.read_text().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        if parent == pid:
            own += cpu_s(int(stat.parent.name)) or 0.0
    return own


def _cpu_ticks() -> tuple[int, int]:
    """(busy, total) jiffies of the whole machine so far, from /proc/stat."""
    values = [int(v) for v in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
    return sum(values[:8]) - values[3] - values[4], sum(values[:8])  # idle and iowait are not busy


def _busy_between(first: tuple[int, int], second: tuple[int, int]) -> float:
    return (os.cpu_count() or 1) * (second[0] - first[0]) / max(second[1] - first[1], 1)


def busy_cores(interval_s: float = 1.0) -> float | None:
    """Cores kept busy by anything on the machine over interval_s (None without /proc/stat)."""
    try:
        first = _cpu_ticks()
        time.sleep(interval_s)
        return _busy_between(first, _cpu_ticks())
    except OSError:
        return None


def print_machine_load(section: str) -> None:
    """Other work on the machine skews every figure here: say how much there is before measuring."""
    busy = busy_cores()
    warn = " - other work is running: figures below are skewed" if busy is not None and busy > 0.25 else ""
    print(
        f"{section} machine before measuring: {busy if busy is not None else float('nan'):.2f} of "
        f"{os.cpu_count()} cores busy over 1 s, load average {os.getloadavg()[0]:.2f}{warn}"
    )


def stamp(value: str | None) -> float | None:
    """Seconds since the epoch of an ISO time from the API."""
    return datetime.fromisoformat(value).timestamp() if value else None


def rq_stamps(redis, rq_job_id: str) -> dict[str, float | None]:
    """enqueued_at / started_at / ended_at of an RQ job [s since the epoch]."""
    from rq.job import Job as RqJob

    values = redis.hmget(RqJob.key_for(rq_job_id), ["enqueued_at", "started_at", "ended_at"])
    out = {}
    for name, raw in zip(("enqueued_at", "started_at", "ended_at"), values, strict=True):
        out[name] = (
            datetime.strptime(raw.decode(), "%Y-%m-%dT%H:%M:%S.%fZ").replace(tzinfo=UTC).timestamp() if raw else None
        )
    return out


def wait_job(client: httpx.Client, job_id: str, timeout_s: float, long_poll_s: float = 30.0) -> dict:
    """Long-poll a job until it ends or timeout_s passes; returns its last view."""
    deadline = time.monotonic() + timeout_s
    while True:
        left = deadline - time.monotonic()
        view = client.get(
            f"/v1/jobs/{job_id}", params={"wait": max(0.0, min(long_poll_s, left))}, timeout=long_poll_s + 30
        ).json()
        if view["status"] in TERMINAL or time.monotonic() >= deadline:
            return view


def running_stack(workers: int):
    """A stack with the API and `workers` workers on the service's default settings, all ready."""
    return live_stack(
        workers, os.environ.get("BENCH_DATABASE", "sqlite"), **STACK_SETTINGS, WEB_CONCURRENCY=str(API_PROCESSES)
    )


def stack_pids(stack) -> dict[str, int]:
    return {"api": stack.api.pid, **{f"worker{i}": w.pid for i, w in enumerate(stack.workers)}}


# ------------------------------------------------------------------ (1) submit latency


def _summary(lat: list[float]) -> str:
    return f"p50 {percentile_ms(lat, 50):.1f} ms, p99 {percentile_ms(lat, 99):.1f} ms, max {1e3 * max(lat):.1f} ms"


def _busy_cores_during(fn):
    """(fn(), cores busy on the whole machine while it ran)."""
    first = _cpu_ticks()
    out = fn()
    return out, _busy_between(first, _cpu_ticks())


def bench_latency(stack) -> None:
    key = stack.key("alpha")
    workers = len(stack.workers)
    request = load.post_request(stack.base_url, "/v1/simulations", key, SIMULATION)

    def closed(total: int, clients: int, ramp_up_s: float = 0.0) -> load.LoadRun:
        return asyncio.run(
            load.closed_loop(stack.base_url, request, total, clients, LATENCY_TIMEOUT_S, ramp_up_s=ramp_up_s)
        )

    ids: list[str] = []
    warm = closed(LATENCY_WARMUP, LATENCY_CLIENTS)
    sequential = closed(SEQUENTIAL_REQUESTS, 1)
    ids += warm.ids + sequential.ids
    print(
        f"(1) reference, 1 client one request at a time ({SEQUENTIAL_REQUESTS} requests, {workers} workers "
        f"busy with them): {_summary(sequential.latencies_s)}"
    )

    before = {name: tree_cpu_s(pid) for name, pid in stack_pids(stack).items()}
    run, busy = _busy_cores_during(lambda: closed(LATENCY_REQUESTS, LATENCY_CLIENTS, LATENCY_RAMP_UP_S))
    after = {name: tree_cpu_s(pid) for name, pid in stack_pids(stack).items()}
    ids += run.ids
    lat, n_ok = run.latencies_s, len(run.latencies_s)
    if not lat:
        print(f"(1) submit latency: no request succeeded; errors {dict(run.errors)}")
        return
    p99 = percentile_ms(lat, 99)
    print(
        f"(1) submit latency, {LATENCY_CLIENTS} clients each sending its next request when its last is answered: "
        f"{_summary(lat)}, mean {1e3 * statistics.fmean(lat):.1f} ms; "
        f"throughput {len(run.ids) / run.wall_s:.0f} req/s ({n_ok} x 202 measured of {LATENCY_REQUESTS} after a "
        f"{LATENCY_RAMP_UP_S:.1f} s ramp-up on the same connections, {len(run.ids)} in {run.wall_s:.2f} s; "
        f"most in flight {run.most_in_flight}; "
        f"errors {dict(run.errors) or 'none'}) (target p99 < 50 ms: {'met' if p99 < 50 else 'NOT met'})"
    )
    if None not in before.values() and None not in after.values():
        api_ms = 1e3 * (after["api"] - before["api"]) / len(run.ids)
        worker_s = sum(after[n] - before[n] for n in before if n != "api")
        print(
            f"(1) CPU during those {run.wall_s:.2f} s: {busy:.2f} of {os.cpu_count()} cores busy; API "
            f"{api_ms:.2f} ms a request, {workers} workers {worker_s:.2f} s, load-generating client "
            f"{1e3 * run.client_cpu_s / len(run.ids):.2f} ms a request; Little's law: {LATENCY_CLIENTS} in flight "
            f"at {len(run.ids) / run.wall_s:.0f} req/s wait "
            f"{1e3 * LATENCY_CLIENTS * run.wall_s / len(run.ids):.0f} ms on average"
        )

    for rate in OPEN_LOOP_RATES:
        paced = asyncio.run(
            load.open_loop(stack.base_url, request, rate, OPEN_LOOP_S, LATENCY_CLIENTS, LATENCY_TIMEOUT_S)
        )
        ids += paced.ids
        if paced.latencies_s:
            print(
                f"(1) submit latency at a steady {rate} req/s over {LATENCY_CLIENTS} connections for "
                f"{OPEN_LOOP_S:.0f} s (counted from when each was due): {_summary(paced.latencies_s)}; most in flight "
                f"{paced.most_in_flight}; errors {dict(paced.errors) or 'none'}"
            )
    last_submit = time.monotonic()

    # The backlog the submits left: every job must end, and how fast the workers clear it.
    statuses: Counter = Counter()
    deadline = time.monotonic() + DRAIN_TIMEOUT_S
    with stack.client() as client:
        for job_id in reversed(ids):  # the last submitted first: usually the last to end
            left = deadline - time.monotonic()
            if left <= 0:
                statuses["not ended in time"] += 1
                continue
            statuses[wait_job(client, job_id, left)["status"]] += 1
    drained = time.monotonic() - last_submit
    print(
        f"(1) the {len(ids)} submitted jobs: {dict(statuses)}; {workers} workers finished the backlog "
        f"{drained:.1f} s after the last submit"
    )


# ------------------------------------------------------------------ (2) end to end, one solve


def _one_e2e(client: httpx.Client, long_poll: bool) -> dict:
    wall0, start = time.time(), time.perf_counter()
    response = client.post("/v1/simulations", json=SIMULATION)
    submitted = time.perf_counter()
    if response.status_code != 202:
        return {"error": f"POST answered {response.status_code}: {response.text[:200]}"}
    job_id, polls = response.json()["id"], 0
    deadline = start + E2E_TIMEOUT_S
    while True:
        polls += 1
        if long_poll:
            view = client.get(f"/v1/jobs/{job_id}", params={"wait": E2E_TIMEOUT_S}).json()
        else:
            view = client.get(f"/v1/jobs/{job_id}").json()
        if view["status"] in TERMINAL or time.perf_counter() > deadline:
            break
        if not long_poll:
            time.sleep(E2E_POLL_S)
    done = time.perf_counter()
    if view["status"] != "succeeded":
        return {"error": f"job {job_id} ended {view['status']}: {view.get('error')}"}
    return {
        "id": job_id,
        "wall0": wall0,
        "submit_s": submitted - start,
        "e2e_s": done - start,
        "seen_wall": wall0 + (done - start),
        "polls": polls,
        "view": view,
    }


def _breakdown(runs: list[dict], redis) -> str:
    """Median of each stretch between the client's clock, the job's times and RQ's times [ms]."""
    parts: dict[str, list[float]] = {}
    for run in runs:
        view = run["view"]
        created, started, finished = (stamp(view[k]) for k in ("created_at", "started_at", "finished_at"))
        rq = rq_stamps(redis, f"{run['id']}_0-1")
        points = [
            ("POST sent", run["wall0"]),
            ("job row", created),
            ("RQ enqueued", rq["enqueued_at"]),
            ("RQ started", rq["started_at"]),
            ("task claimed", started),
            ("task finished", finished),
            ("RQ ended", rq["ended_at"]),
            ("client saw succeeded", run["seen_wall"]),
        ]
        for (a, ta), (b, tb) in itertools.pairwise(points):
            if ta is not None and tb is not None:
                parts.setdefault(f"{a} -> {b}", []).append(tb - ta)
    return "; ".join(f"{name} {median_ms(values):.1f}" for name, values in parts.items())


def bench_e2e(stack) -> None:
    import redis as redis_lib

    redis = redis_lib.Redis.from_url(stack.env["REDIS_URL"], socket_timeout=5)
    with stack.client() as client:
        for long_poll in (False, True):
            label = (
                f"long poll GET ?wait={E2E_TIMEOUT_S:.0f} (server re-reads every 50 ms)"
                if long_poll
                else f"poll loop, {1e3 * E2E_POLL_S:.0f} ms sleeps"
            )
            for _ in range(E2E_WARMUP):
                _one_e2e(client, long_poll)
                time.sleep(E2E_PAUSE_S)
            runs, errors = [], []
            for _ in range(E2E_RUNS):
                run = _one_e2e(client, long_poll)
                if "error" in run:
                    errors.append(run["error"])
                else:
                    runs.append(run)
                time.sleep(E2E_PAUSE_S)  # let the worker finish its RQ bookkeeping: the next job meets an idle one
            if not runs:
                print(f"(2) e2e, {label}: every run failed: {errors[:3]}")
                continue
            e2e = [r["e2e_s"] for r in runs]
            med = median_ms(e2e)
            print(
                f"(2) e2e one 500-step solve, {label}: median {med:.1f} ms, p90 {percentile_ms(e2e, 90):.1f} ms, "
                f"min {1e3 * min(e2e):.1f} ms, max {1e3 * max(e2e):.1f} ms over {len(runs)} runs after "
                f"{E2E_WARMUP} warm-up (POST alone median {median_ms([r['submit_s'] for r in runs]):.1f} ms; "
                f"median {statistics.median(r['polls'] for r in runs):.0f} GETs; failed runs {len(errors)}) "
                f"(target < 250 ms: {'met' if med < 250 else 'NOT met'})"
            )
            print(f"(2)   where the time goes (median ms): {_breakdown(runs, redis)}")
        fetch, sizes = [], []
        for run in runs:
            start = time.perf_counter()
            response = client.get(f"/v1/simulations/{run['id']}/result")
            fetch.append(time.perf_counter() - start)
            sizes.append(len(response.content))
        if not fetch:
            return
        print(
            f"(2) then GET /v1/simulations/{{id}}/result (JSON): median {median_ms(fetch):.1f} ms, "
            f"p90 {percentile_ms(fetch, 90):.1f} ms, {statistics.median(sizes) / 1e3:.0f} kB over {len(fetch)} results"
        )


# ------------------------------------------------------------------ (3) sweep


def bench_bare_sweep() -> dict:
    import numba

    from app.physics import AdjusterSettings, Effects, SineMotion, preset_data
    from app.physics.sweep import SweepSpec, run_sweep

    data, motion = preset_data(PRESET), SineMotion(**MOTION)
    spec = SweepSpec(vary=VARY, mode="grid")
    run_sweep(data, AdjusterSettings(), Effects(), motion, SweepSpec(vary={"settings.hs_compression_turns": [1]}))
    out = {}
    default_threads = numba.get_num_threads()
    for threads in sorted({default_threads, 1}, reverse=True):
        numba.set_num_threads(threads)
        try:
            start = time.perf_counter()
            result = run_sweep(data, AdjusterSettings(), Effects(), motion, spec)
            total = time.perf_counter() - start
        finally:
            numba.set_num_threads(default_threads)
        out[threads] = {"solve_s": result.solve_time_s, "total_s": total}
        print(
            f"(3) bare in-process run_sweep {len(result.summaries)} x 500, numba threads {threads}"
            f"{' (default)' if threads == default_threads else ''}: solve_time_s {result.solve_time_s:.3f} s, "
            f"total wall with validation, packing and summaries {total:.3f} s"
        )
    out["default_threads"] = default_threads
    return out


def _sweep_tasks(stack, job_id: str) -> list[tuple[float, float]]:
    """(started, finished) of each task of a sweep, read from the stack's own SQLite file."""
    import sqlite3

    path = stack.env["DATABASE_URL"].split("///", 1)[1]
    with contextlib.closing(sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=10)) as db:
        rows = db.execute(
            'SELECT started_at, finished_at FROM tasks WHERE job_id = ? ORDER BY "index"', (job_id,)
        ).fetchall()

    def parse(value: str) -> float:
        return datetime.fromisoformat(value).replace(tzinfo=UTC).timestamp()

    return [(parse(a), parse(b)) for a, b in rows if a and b]


def _one_sweep(stack, client: httpx.Client, redis) -> dict:
    start, wall0 = time.perf_counter(), time.time()
    response = client.post("/v1/sweeps", json=SWEEP, timeout=120)
    submit_s = time.perf_counter() - start
    if response.status_code != 202:
        return {"error": f"POST answered {response.status_code}: {response.text[:300]}"}
    job_id = response.json()["id"]
    view = wait_job(client, job_id, SWEEP_TIMEOUT_S)
    e2e = time.perf_counter() - start
    if view["status"] != "succeeded":
        return {"error": f"sweep {job_id} ended {view['status']} after {e2e:.1f} s: {view.get('error')}"}
    tasks = _sweep_tasks(stack, job_id)
    rq = [rq_stamps(redis, f"{job_id}_{i}-1") for i in range(view["tasks"])]
    return {
        "id": job_id,
        "e2e_s": e2e,
        "submit_s": submit_s,
        "tasks": view["tasks"],
        "wall0": wall0,
        "queue_s": stamp(view["started_at"]) - stamp(view["created_at"]),
        "run_s": stamp(view["finished_at"]) - stamp(view["started_at"]),
        "task_s": [b - a for a, b in tasks],
        "rq_to_claim_s": [a - r["started_at"] for (a, _), r in zip(tasks, rq, strict=True) if r["started_at"]],
        "finish_to_rq_end_s": [r["ended_at"] - b for (_, b), r in zip(tasks, rq, strict=True) if r["ended_at"]],
        "rq_busy_s": sum(r["ended_at"] - r["started_at"] for r in rq if r["started_at"] and r["ended_at"]),
    }


def bench_service_sweep(workers: int, bare: dict) -> float | None:
    import redis as redis_lib

    threads = STACK_SETTINGS["WORKER_SOLVER_THREADS"]
    chunk = int(STACK_SETTINGS["SWEEP_CHUNK_CONFIGURATIONS"])
    with running_stack(workers) as stack, stack.client() as client:
        redis = redis_lib.Redis.from_url(stack.env["REDIS_URL"], socket_timeout=5)
        runs, errors = [], []
        for attempt in range(1 + SWEEP_RUNS):  # the first warms each worker's sweep path up
            run = _one_sweep(stack, client, redis)
            if "error" in run:
                errors.append(run["error"])
                print(f"(3) sweep with {workers} worker(s), run {attempt}: {run['error']}")
                continue
            if attempt:
                runs.append(run)
            else:
                print(f"(3) sweep with {workers} worker(s), warm-up run: {run['e2e_s']:.2f} s end to end")
        if not runs:
            return None
        e2e = statistics.median(r["e2e_s"] for r in runs)
        last = runs[-1]
        task_s = last["task_s"]
        bare_default, bare_one = bare.get(bare["default_threads"]), bare.get(1)
        same_cores = bare_one if workers == 1 else bare_default
        ratio = e2e / same_cores["solve_s"]
        print(
            f"(3) sweep {SWEEP_CONFIGURATIONS} x 500 via POST /v1/sweeps, {workers} worker(s) x "
            f"WORKER_SOLVER_THREADS={threads}, SWEEP_CHUNK_CONFIGURATIONS={STACK_SETTINGS['SWEEP_CHUNK_CONFIGURATIONS']} "
            f"({last['tasks']} tasks): POST to succeeded median {e2e:.2f} s "
            f"(runs {', '.join(format(r['e2e_s'], '.2f') for r in runs)} s; POST alone {last['submit_s'] * 1e3:.0f} ms) = "
            f"{SWEEP_CONFIGURATIONS * 500 / e2e:,.0f} step-solves/s; "
            f"{ratio:.2f}x the bare solve_time_s on the same cores "
            f"({same_cores['solve_s']:.3f} s with {1 if workers == 1 else bare['default_threads']} numba thread(s)), "
            f"{e2e / same_cores['total_s']:.2f}x its total wall "
            f"(target within 2x: {'met' if ratio <= 2 else 'NOT met'})"
        )
        if workers != bare["default_threads"] and bare_default:
            print(
                f"(3)   against the bare default ({bare['default_threads']} numba threads) solve_time_s "
                f"{bare_default['solve_s']:.3f} s: {e2e / bare_default['solve_s']:.2f}x"
            )
        start = time.perf_counter()
        response = client.get(f"/v1/sweeps/{last['id']}/result", timeout=120)
        fetch_s = time.perf_counter() - start
        rows = response.json().get("rows", []) if response.status_code == 200 else []
        chunk_solve_s = {row["index"] // chunk: row["solve_time_s"] for row in rows}  # one solve per task
        if task_s and last["rq_to_claim_s"] and last["finish_to_rq_end_s"]:
            share = chunk / SWEEP_CONFIGURATIONS
            print(
                f"(3)   last run: job queued {1e3 * last['queue_s']:.0f} ms, first claim to succeeded "
                f"{last['run_s']:.2f} s; per task of {chunk} configurations (median): RQ start -> claim "
                f"{1e3 * statistics.median(last['rq_to_claim_s']):.1f} ms, claim -> finish (solve, packing, "
                f"{chunk} rows inserted) {1e3 * statistics.median(task_s):.0f} ms, finish -> RQ end (commit, RQ) "
                f"{1e3 * statistics.median(last['finish_to_rq_end_s']):.0f} ms; of the {sum(task_s):.2f} s of "
                f"claim -> finish, the compiled solves took {sum(chunk_solve_s.values()):.2f} s; RQ start -> end "
                f"summed over tasks {last['rq_busy_s']:.2f} s = {last['rq_busy_s'] / workers:.2f} s a worker "
                f"(bare 1 thread for {chunk} configurations: solve ~{1e3 * bare_one['solve_s'] * share:.0f} ms, "
                f"with packing ~{1e3 * bare_one['total_s'] * share:.0f} ms)"
            )
        print(
            f"(3)   GET /v1/sweeps/{{id}}/result (JSON, {len(rows)} rows, {len(response.content) / 1e6:.1f} MB): "
            f"{fetch_s:.2f} s"
        )
        return e2e


# ------------------------------------------------------------------ main


def main() -> None:
    which = set(sys.argv[1:]) or {"latency", "e2e", "sweep"}
    unknown = which - {"latency", "e2e", "sweep"}
    if unknown:
        sys.exit(f"unknown benchmark(s) {sorted(unknown)}; choose from latency, e2e, sweep")
    if not redis_reachable():
        sys.exit(f"no Redis at {REDIS_URL}: start one or set TEST_REDIS_URL")
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # so the stacks are stopped on kill too
    t0 = time.perf_counter()
    servers = [m for m in ("uvloop", "httptools") if importlib.util.find_spec(m)]
    print(
        f"machine: {os.cpu_count()} cores; API: uvicorn app.main:app, {API_PROCESSES} process(es), default settings "
        f"(loop/http 'auto': {', '.join(servers) or 'no uvloop/httptools installed, so asyncio + h11'}); "
        f"SQLite in a temp dir; Redis {REDIS_URL}; stack settings {STACK_SETTINGS}"
    )
    if which & {"latency", "e2e"}:
        print_machine_load("(1)(2)")
        with running_stack(2) as stack:
            print("(1)(2) stack: API + 2 workers")
            if "latency" in which:
                bench_latency(stack)
            if "e2e" in which:
                bench_e2e(stack)
    if "sweep" in which:
        print_machine_load("(3)")
        bare = bench_bare_sweep()
        one = bench_service_sweep(1, bare)
        two = bench_service_sweep(2, bare)
        if one and two:
            print(f"(3) speed-up 1 -> 2 workers: {one / two:.2f}x ({one:.2f} s -> {two:.2f} s)")
    print(f"bench/service.py took {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
