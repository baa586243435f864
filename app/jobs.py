"""Names of worker jobs, enqueued by dotted name so the app never imports the worker."""

RUN_TASK = "worker.jobs.run_task"
RUN_TASKS = "worker.jobs.run_tasks"
