"""Running jobs: the registry of job kinds (`kinds`), the typed models of their stored inputs
(`inputs`), dispatch through Redis and RQ (`queue`), the group-commit writer that accepts submits
(`writer`), the recovery of lost work (`reaper`) and the long-poll wake-ups (`events`). The names the
queue and the storage layer share live in `app.core.job_names`."""
