"""A real stack for the service tests: migrated database (SQLite file, and PostgreSQL where one is
reachable), a real Redis, the API under uvicorn and `python -m worker` processes, all started here.

PostgreSQL: TEST_POSTGRES_URL (default postgresql+psycopg://postgres@127.0.0.1:5432/test); each
stack creates and drops its own database there. Redis: TEST_REDIS_URL (default
redis://127.0.0.1:6379/15); each stack uses its own queue name.
"""

from __future__ import annotations

import contextlib
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import httpx

ROOT = Path(__file__).resolve().parents[2]
POSTGRES_URL = os.environ.get("TEST_POSTGRES_URL", "postgresql+psycopg://postgres@127.0.0.1:5432/test")
REDIS_URL = os.environ.get("TEST_REDIS_URL", "redis://127.0.0.1:6379/15")
FAST_RECOVERY = {
    "TASK_HEARTBEAT_INTERVAL_S": "0.3",
    "TASK_HEARTBEAT_TIMEOUT_S": "2.5",
    "REAPER_INTERVAL_S": "0.5",
    "REDIS_TIMEOUT_S": "1.0",
}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def postgres_reachable() -> bool:
    import psycopg

    try:
        with psycopg.connect(POSTGRES_URL.replace("postgresql+psycopg", "postgresql"), connect_timeout=2):
            return True
    except psycopg.Error:
        return False


def redis_reachable(url: str = REDIS_URL) -> bool:
    import redis

    try:
        return bool(redis.Redis.from_url(url, socket_connect_timeout=1).ping())
    except redis.RedisError:
        return False


@dataclass
class Stack:
    """Processes and coordinates of one running service stack."""

    env: dict[str, str]
    tmp: Path
    base_url: str = ""
    api: subprocess.Popen | None = None
    workers: list[subprocess.Popen] = field(default_factory=list)
    keys: dict[str, str] = field(default_factory=dict)

    def run(self, *args: str) -> str:
        out = subprocess.run(
            [sys.executable, "-m", "app.cli", *args],
            env=self.env,
            cwd=ROOT,
            capture_output=True,
            text=True,
            check=True,
            timeout=120,
        )
        return out.stdout

    def key(self, team: str) -> str:
        if team not in self.keys:
            self.keys[team] = self.run("keys", "create", "--team", team).strip().splitlines()[-1]
        return self.keys[team]

    def client(self, team: str = "alpha", **kwargs) -> httpx.Client:
        return httpx.Client(
            base_url=self.base_url, headers={"Authorization": f"Bearer {self.key(team)}"}, timeout=60, **kwargs
        )

    def _spawn(self, args: list[str], log_name: str) -> subprocess.Popen:
        with open(self.tmp / f"{log_name}.log", "ab") as log:  # the child keeps its own descriptor
            return subprocess.Popen(args, env=self.env, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)

    def start_api(self) -> None:
        port = free_port()
        self.base_url = f"http://127.0.0.1:{port}"
        self.api = self._spawn(
            [sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port", str(port)], "api"
        )
        wait_for(lambda: _get(self.base_url + "/v1/health") == 200, 60, "the API to answer /v1/health")

    def start_worker(self) -> subprocess.Popen:
        worker = self._spawn([sys.executable, "-m", "worker"], f"worker{len(self.workers)}")
        self.workers.append(worker)
        return worker

    def wait_ready(self, workers: int = 1) -> None:
        key = self.key("alpha")

        def ready() -> bool:
            try:
                r = httpx.get(self.base_url + "/v1/ready", headers={"Authorization": f"Bearer {key}"}, timeout=5)
            except httpx.HTTPError:
                return False
            return r.status_code == 200 and r.json()["workers"] >= workers

        wait_for(ready, 90, f"{workers} live worker(s)")

    def kill_worker(self, worker: subprocess.Popen) -> None:
        worker.send_signal(signal.SIGKILL)
        worker.wait(10)
        self.workers.remove(worker)

    def stop(self) -> None:
        for proc in [*self.workers, self.api]:
            if proc is not None and proc.poll() is None:
                proc.terminate()
        for proc in [*self.workers, self.api]:
            if proc is not None:
                try:
                    proc.wait(15)
                except subprocess.TimeoutExpired:
                    proc.kill()
                    proc.wait(15)


def _get(url: str) -> int | None:
    try:
        return httpx.get(url, timeout=2).status_code
    except httpx.HTTPError:
        return None


def wait_for(condition, timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return
        time.sleep(0.1)
    raise TimeoutError(f"timed out after {timeout_s} s waiting for {what}")


def _database(kind: str, tmp: Path):
    """(url, cleanup) of a fresh, empty database of the given kind."""
    if kind == "sqlite":
        return f"sqlite:///{tmp / 'damper.db'}", lambda: None
    import psycopg

    name = f"damper_test_{uuid.uuid4().hex[:12]}"
    admin = POSTGRES_URL.replace("postgresql+psycopg", "postgresql")
    with psycopg.connect(admin, autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')

    def drop() -> None:
        with psycopg.connect(admin, autocommit=True) as conn:
            conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')

    return POSTGRES_URL.rsplit("/", 1)[0] + f"/{name}", drop


def make_stack(tmp: Path, kind: str = "sqlite", redis_url: str = REDIS_URL, **settings: str):
    url, cleanup = _database(kind, tmp)
    env = {
        **os.environ,
        "DATABASE_URL": url,
        "REDIS_URL": redis_url,
        "QUEUE_NAME": f"test-{uuid.uuid4().hex[:8]}",
        "PYTHONPATH": str(ROOT),
        **FAST_RECOVERY,
        **settings,
    }
    stack = Stack(env=env, tmp=tmp)
    stack.run("db", "upgrade")
    return stack, cleanup


@contextlib.contextmanager
def running_stack(workers: int, kind: str = "sqlite", **settings: str) -> Iterator[Stack]:
    """A stack in a temporary folder with the API and `workers` workers, all ready (the
    benchmarks use it); the logs' last lines are printed if anything fails, and everything is
    stopped and removed on the way out."""
    with tempfile.TemporaryDirectory(prefix="damper-stack-") as tmp:
        stack, cleanup = make_stack(Path(tmp), kind, **settings)
        try:
            stack.start_api()
            for _ in range(workers):
                stack.start_worker()
            stack.wait_ready(workers=workers)
            yield stack
        except BaseException:
            for log in sorted(Path(tmp).glob("*.log")):
                tail = log.read_text(errors="replace").splitlines()[-15:]
                print(f"--- last lines of {log.name}:", *tail, sep="\n    ", file=sys.stderr)
            raise
        finally:
            stack.stop()
            cleanup()


class RedisServer:
    """A private redis-server (no persistence, so a restart is empty) that a test may stop and
    start; stopping it is a SIGKILL, as a crashed or OOM-killed Redis would go."""

    def __init__(self, tmp_path: Path) -> None:
        self.port = free_port()
        self.tmp_path = tmp_path
        self.process: subprocess.Popen | None = None

    @property
    def url(self) -> str:
        return f"redis://127.0.0.1:{self.port}/0"

    def client(self):
        import redis

        return redis.Redis(port=self.port, socket_connect_timeout=1, socket_timeout=5)

    def start(self) -> None:
        self.process = subprocess.Popen(
            [
                "redis-server",
                "--port",
                str(self.port),
                "--bind",
                "127.0.0.1",
                "--save",
                "",
                "--appendonly",
                "no",
                "--dir",
                str(self.tmp_path),
            ],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        import redis

        wait_for(lambda: _pings(redis.Redis(port=self.port, socket_connect_timeout=0.2)), 20, "redis-server")

    def stop(self) -> None:
        if self.process and self.process.poll() is None:
            self.process.kill()
            self.process.wait(10)


def _pings(client) -> bool:
    import redis

    try:
        return bool(client.ping())
    except redis.RedisError:
        return False


def migrated_settings(tmp: Path, name: str, **overrides):
    """Settings of an in-process test (no stack): a migrated SQLite file in ``tmp``, the test Redis
    and a queue of its own named after the test module; ``overrides`` are Settings fields."""
    import pytest

    from app.core.config import Settings
    from app.storage.migrate import upgrade

    if not redis_reachable(REDIS_URL):
        pytest.fail(f"no Redis at {REDIS_URL}")
    url = f"sqlite:///{tmp / 'damper.db'}"
    upgrade(url)
    return Settings(database_url=url, redis_url=REDIS_URL, queue_name=f"test-{name}-{uuid.uuid4().hex}", **overrides)
