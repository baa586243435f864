"""The body of an RFC 9457 problem detail, a plain dict: the one shape every error of the service
takes, built here so that the storage layer (a task that ran out of attempts) and the problem table
(`app.services.problems`) make the same body."""

from __future__ import annotations

from typing import Any

TYPE_BASE = "https://damper.example/problems/"


def problem(
    status: int, slug: str, title: str, detail: str, instance: str | None = None, **extra: object
) -> dict[str, Any]:
    body: dict[str, Any] = {"type": TYPE_BASE + slug, "title": title, "status": status, "detail": detail}
    if instance:
        body["instance"] = instance
    body.update(extra)
    return body
