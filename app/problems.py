"""RFC 9457 problem-details bodies (plain dicts; no web framework imports, so the storage layer
and the workers build the same bodies the API sends)."""

from __future__ import annotations

TYPE_BASE = "https://damper.example/problems/"


def problem(status: int, slug: str, title: str, detail: str, instance: str | None = None, **extra) -> dict:
    body = {"type": TYPE_BASE + slug, "title": title, "status": status, "detail": detail}
    if instance:
        body["instance"] = instance
    body.update(extra)
    return body
