"""What a job is, in one place: the registry of job kinds (`app.jobs.kinds`), the typed models of
their stored inputs (`app.jobs.inputs`), and here the names of the worker's RQ jobs, enqueued by
dotted name so the app never imports the worker. This module stays light (the queue and the
storage layer import it); the registry loads the libraries the kinds compute with."""

RUN_TASK = "worker.jobs.run_task"
RUN_TASKS = "worker.jobs.run_tasks"


def lone_job_id(task_id: str, attempt: int) -> str:
    """The RQ job id of a task queued alone (a bundle takes its first task's: `app.queue`)."""
    return f"{task_id}-{attempt}"
