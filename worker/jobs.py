"""Worker jobs. A job takes a task id, loads its inputs from the database as its kind's typed
model, runs the kind's computation (`app.jobs.kinds`) with a monitor that records progress and
stops a withdrawn task between chunks of its work, and writes the results in the same
transaction that marks the task done: a result is either complete and visible, or absent. A
failure leaves the problem body the API would answer (`app.services.problems`). Redis only carried the id."""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Sequence
from typing import Any

from rq.timeouts import JobTimeoutException, UnixSignalDeathPenalty

from app.core.config import Settings, get_settings
from app.jobs.events import publish_job_event
from app.jobs.kinds import TaskRun, kind_of
from app.physics import ConvergenceError
from app.services.problems import TaskTimedOut, internal_problem, problem_body
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Task

log = logging.getLogger(__name__)


class _Discard(Exception):
    """The task was canceled or reaped while it ran: roll its results back."""


class TaskWithdrawn(BaseException):
    """Raised by a task's monitor, between two chunks of its work, once the task was canceled or
    reaped while it ran, so the computation stops instead of finishing for nobody. A
    BaseException, so that no ``except Exception`` in the physics takes it for a failure of its own."""


class _TaskLog:
    """What the start and end lines of a task name (one line each: `run_task`)."""

    def __init__(self, task_id: str) -> None:
        self.task_id, self.job_id, self.kind = task_id, repo.job_of_task(task_id), "-"
        self.started = time.monotonic()

    def start(self, kind: str) -> None:
        self.kind = kind
        log.info("task start: job %s task %s kind %s", self.job_id, self.task_id, kind)

    def end(self, outcome: str) -> None:
        log.info(
            "task end: job %s task %s kind %s outcome %s duration %.3f s",
            self.job_id,
            self.task_id,
            self.kind,
            outcome,
            time.monotonic() - self.started,
        )


def run_task(task_id: str, waiting: Sequence[str] = ()) -> str:
    """Run one task; returns what happened (``succeeded``, ``failed``, ``skipped``, ``discarded``).
    ``waiting``: the tasks after it in its bundle, stamped as taken when it is claimed. Logs the
    task's start (once claimed) and its end with outcome and duration."""
    record = _TaskLog(task_id)
    outcome = "failed"  # what the end line says should the task raise
    try:
        outcome = _run_task(task_id, waiting, record)
    except TaskWithdrawn:
        log.info("task %s was canceled or reaped while it ran; stopped", task_id)
        outcome = "discarded"
    except JobTimeoutException:  # a bundle's own timer fired outside the computation
        outcome = "timed out"
        raise
    finally:
        record.end(outcome)
    return outcome


def run_tasks(task_ids: list[str]) -> list[str]:
    """Run a bundle (`app.jobs.queue`): its tasks one after another, each with its own JOB_TIMEOUT_S and
    its own outcome, as if each were an RQ job of its own. A task that raises does not stop the
    ones after it; the first such error is raised again at the end, for RQ's failed registry.
    Each claim stamps the tasks still waiting, so a worker that dies mid-bundle leaves them to
    the reaper (`repo.reap_lost_tasks`), which queues them again."""
    settings = get_settings()
    outcomes: list[str] = []
    first_error: Exception | None = None
    for i, tid in enumerate(task_ids):
        try:
            # rq's death penalty carries no annotations
            with UnixSignalDeathPenalty(settings.job_timeout_s, JobTimeoutException, job_id=tid):  # type: ignore[no-untyped-call]
                outcomes.append(run_task(tid, task_ids[i + 1 :]))
        except Exception as exc:  # run_task recorded the task failed (or the reaper will find it)
            log.exception("task %s of a bundle raised", tid)
            outcomes.append("failed")
            first_error = first_error or exc
    if first_error is not None:
        raise first_error
    return outcomes


def _run_task(task_id: str, waiting: Sequence[str], record: _TaskLog) -> str:
    settings = get_settings()
    with session_scope(settings.database_url) as session:
        task = repo.claim_task(session, task_id)
        # Last, after the claim's job lock: it touches other jobs' tasks without their job locks, and
        # any writer that waits for it (a cancel, a reaper) then waits for nothing this one holds.
        repo.mark_taken(session, waiting)
        if task is None:
            return "skipped"
        kind_name, request, team_id = repo.job_inputs(session, task.job_id)
    record.start(kind_name)
    start = task.start
    with _Heartbeat(settings, task_id) as heartbeat:
        run = TaskRun(settings, task.job_id, team_id, task.start, task.stop, monitor=heartbeat.monitor)
        try:
            kind = kind_of(kind_name)  # an unknown kind fails the job, readably
            inputs = kind.load(request)
            outcome = kind.compute(run, inputs)
            heartbeat.monitor(1.0)  # a task withdrawn during its last chunk stops before it saves
        except JobTimeoutException:
            timed_out = TaskTimedOut(
                f"the task exceeded JOB_TIMEOUT_S = {settings.job_timeout_s} s",
                limit="JOB_TIMEOUT_S",
                value=settings.job_timeout_s,
            )
            return _fail(settings, task_id, problem_body(timed_out, job_path(task.job_id)))
        except Exception as exc:
            try:
                error = failure_problem(exc, task.job_id, start)
            except LookupError:  # not an error of the table: a bug, for RQ's failed registry too
                _fail(settings, task_id, internal_problem(job_path(task.job_id), f"{type(exc).__name__}: {exc}"))
                raise
            return _fail(settings, task_id, error)
    try:
        with session_scope(settings.database_url) as session:
            repo.lock_job(session, task.job_id)
            kind.save(session, run, inputs, outcome)
            if not repo.finish_task(session, task):
                raise _Discard
    except _Discard:
        return "discarded"
    publish_job_event(settings, task.job_id)
    return "succeeded"


def job_path(job_id: str) -> str:
    return f"/v1/jobs/{job_id}"


def failure_problem(exc: BaseException, job_id: str, first_configuration: int = 0) -> dict[str, Any]:
    """The problem body a task's error leaves on its job: the API's own (`app.services.problems`), with the
    job as its instance; LookupError for an error the table does not map."""
    body = problem_body(exc, job_path(job_id))
    if isinstance(exc, ConvergenceError):  # a sweep chunk counts its configurations from its first
        body["configuration"] = first_configuration + exc.configuration
    return body


def _fail(settings: Settings, task_id: str, error: dict[str, Any]) -> str:
    with session_scope(settings.database_url) as session:
        task = session.get(Task, task_id)
        assert task is not None  # the task this worker is running: its row outlives the run
        repo.fail_task(session, task, error)
    publish_job_event(settings, repo.job_of_task(task_id))
    return "failed"


class _Heartbeat:
    """Reports the task alive, with the fraction of it done, every TASK_HEARTBEAT_INTERVAL_S while
    it runs. When a beat finds the task no longer running (canceled, or reaped after missed
    beats), it sets a flag that :meth:`monitor` raises TaskWithdrawn on, in the task's own thread,
    at the next pause between chunks of the work: never an asynchronous exception, which could
    land inside a commit, a lock or a ``finally``."""

    def __init__(self, settings: Settings, task_id: str) -> None:
        self.settings, self.task_id = settings, task_id
        self.stopping = threading.Event()
        self.withdrawn = threading.Event()
        self.fraction = 0.0
        """Of the task done [-], 0 to 1, as its monitor last heard (a float: written atomically)."""
        self.thread = threading.Thread(target=self._run, name=f"heartbeat-{task_id}", daemon=True)

    def __enter__(self) -> _Heartbeat:
        self.thread.start()
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.stopping.set()
        self.thread.join()

    def monitor(self, fraction: float) -> None:
        """The task's monitor: called between chunks of its work with the fraction done [-]."""
        self.fraction = min(1.0, max(self.fraction, float(fraction)))
        if self.withdrawn.is_set():
            raise TaskWithdrawn

    def _run(self) -> None:
        while not self.stopping.wait(self.settings.task_heartbeat_interval_s):
            try:
                with session_scope(self.settings.database_url) as session:
                    still_ours = repo.beat(session, self.task_id, progress=self.fraction)
            except Exception as exc:  # a missed beat is retried next interval
                log.warning("heartbeat of %s failed: %s", self.task_id, exc)
                continue
            if not still_ours:
                self.withdrawn.set()
                return
