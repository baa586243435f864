"""Names shared by whoever enqueues a task and whoever recovers it: the worker's RQ jobs, enqueued by
dotted name so the app never imports the worker, and the RQ job id of a task queued alone. The queue
(`app.jobs.queue`) and the storage layer (which requeues lost tasks) both use them."""

RUN_TASK = "worker.jobs.run_task"
RUN_TASKS = "worker.jobs.run_tasks"


def lone_job_id(task_id: str, attempt: int) -> str:
    """The RQ job id of a task queued alone (a bundle takes its first task's: `app.jobs.queue`)."""
    return f"{task_id}-{attempt}"
