"""Names of worker jobs, enqueued by dotted name so the app never imports the worker."""

RUN_TASK = "worker.jobs.run_task"
RUN_TASKS = "worker.jobs.run_tasks"


def lone_job_id(task_id: str, attempt: int) -> str:
    """The RQ job id of a task queued alone (a bundle takes its first task's: `app.queue`)."""
    return f"{task_id}-{attempt}"
