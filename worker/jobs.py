"""Worker jobs. A job takes a task id, loads its inputs from the database, calls the physics,
and writes the results in the same transaction that marks the task done: a result is either
complete and visible, or absent. Redis only carried the id."""

from __future__ import annotations

import ctypes
import logging
import threading
from collections.abc import Sequence

from rq.timeouts import JobTimeoutException, UnixSignalDeathPenalty

from app.config import Settings, get_settings
from app.job_events import publish_job_event
from app.jobs.kinds import TaskRun, kind_of
from app.physics import ConvergenceError
from app.problems import TaskTimedOut, internal_problem, problem_body
from app.storage import repo
from app.storage.db import session_scope
from app.storage.models import Task

log = logging.getLogger(__name__)


class _Discard(Exception):
    """The task was canceled or reaped while it ran: roll its results back."""


class TaskWithdrawn(BaseException):
    """Raised in the worker's main thread when its task was canceled or reaped while it ran, so
    the computation stops instead of finishing for nobody. A BaseException, so that no
    ``except Exception`` in the physics takes it for a failure of its own."""


def run_task(task_id: str, waiting: Sequence[str] = ()) -> str:
    """Run one task; returns what happened (``succeeded``, ``failed``, ``skipped``, ``discarded``).
    ``waiting``: the tasks after it in its bundle, stamped as taken when it is claimed."""
    try:
        return _run_task(task_id, waiting)
    except TaskWithdrawn:
        log.info("task %s was canceled or reaped while it ran; stopped", task_id)
        return "discarded"


def run_tasks(task_ids: list[str]) -> list[str]:
    """Run a bundle (`app.queue`): its tasks one after another, each with its own JOB_TIMEOUT_S and
    its own outcome, as if each were an RQ job of its own. A task that raises does not stop the
    ones after it; the first such error is raised again at the end, for RQ's failed registry.
    Each claim stamps the tasks still waiting, so a worker that dies mid-bundle leaves them to
    the reaper (`repo.reap_lost_tasks`), which queues them again."""
    settings = get_settings()
    outcomes: list[str] = []
    first_error: Exception | None = None
    for i, tid in enumerate(task_ids):
        try:
            with UnixSignalDeathPenalty(settings.job_timeout_s, JobTimeoutException, job_id=tid):
                outcomes.append(run_task(tid, task_ids[i + 1:]))
        except Exception as exc:  # run_task recorded the task failed (or the reaper will find it)
            log.exception("task %s of a bundle raised", tid)
            outcomes.append("failed")
            first_error = first_error or exc
    if first_error is not None:
        raise first_error
    return outcomes


def _run_task(task_id: str, waiting: Sequence[str]) -> str:
    settings = get_settings()
    with session_scope(settings.database_url) as session:
        task = repo.claim_task(session, task_id)
        # Last, after the claim's job lock: it touches other jobs' tasks without their job locks, and
        # any writer that waits for it (a cancel, a reaper) then waits for nothing this one holds.
        repo.mark_taken(session, waiting)
        if task is None:
            return "skipped"
        kind_name, request, team_id = repo.job_inputs(session, task.job_id)
    start = task.start
    run = TaskRun(settings, task.job_id, team_id, task.start, task.stop)
    with _Heartbeat(settings, task_id):
        try:
            kind = kind_of(kind_name)  # an unknown kind fails the job, readably
            inputs = kind.load(request)
            outcome = kind.compute(run, inputs)
        except JobTimeoutException:
            timed_out = TaskTimedOut(f"the task exceeded JOB_TIMEOUT_S = {settings.job_timeout_s} s",
                                     limit="JOB_TIMEOUT_S", value=settings.job_timeout_s)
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


def failure_problem(exc: BaseException, job_id: str, first_configuration: int = 0) -> dict:
    """The problem body a task's error leaves on its job: the API's own (`app.problems`), with the
    job as its instance; LookupError for an error the table does not map."""
    body = problem_body(exc, job_path(job_id))
    if isinstance(exc, ConvergenceError):  # a sweep chunk counts its configurations from its first
        body["configuration"] = first_configuration + exc.configuration
    return body


def _fail(settings: Settings, task_id: str, error: dict) -> str:
    with session_scope(settings.database_url) as session:
        task = session.get(Task, task_id)
        repo.fail_task(session, task, error)
    publish_job_event(settings, repo.job_of_task(task_id))
    return "failed"


class _Heartbeat:
    """Reports the task alive every TASK_HEARTBEAT_INTERVAL_S while it runs. When a beat finds the
    task no longer running (canceled, or reaped after missed beats), it raises TaskWithdrawn in
    the thread that runs the task: Python code stops at its next instruction, compiled code
    (a numba chunk, a LAPACK call) when it returns."""

    def __init__(self, settings: Settings, task_id: str) -> None:
        self.settings, self.task_id = settings, task_id
        self.stopping = threading.Event()
        self.owner = threading.get_ident()
        self._armed = True
        self._arm_lock = threading.Lock()
        self.thread = threading.Thread(target=self._run, name=f"heartbeat-{task_id}", daemon=True)

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc_info):
        with self._arm_lock:  # from here on the task's thread is never interrupted
            self._armed = False
        self.stopping.set()
        self.thread.join()

    def _run(self) -> None:
        while not self.stopping.wait(self.settings.task_heartbeat_interval_s):
            try:
                with session_scope(self.settings.database_url) as session:
                    still_ours = repo.beat(session, self.task_id)
            except Exception as exc:  # a missed beat is retried next interval
                log.warning("heartbeat of %s failed: %s", self.task_id, exc)
                continue
            if not still_ours:
                self._withdraw()
                return

    def _withdraw(self) -> None:
        with self._arm_lock:
            if self._armed:
                self._armed = False
                ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(self.owner),
                                                           ctypes.py_object(TaskWithdrawn))
