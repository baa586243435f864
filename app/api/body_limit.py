"""ASGI middleware that refuses bodies beyond MAX_BODY_BYTES with 413, whether or not the client
sent a Content-Length, before the application reads them."""

from __future__ import annotations

from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.api.errors import PROBLEM_JSON
from app.services.problems import problem


class BodySizeLimit:
    def __init__(
        self, app: ASGIApp, max_body_bytes: int, upload_paths: tuple[str, ...] = (), max_upload_bytes: int = 0
    ) -> None:
        self.app = app
        self.max_body_bytes = max_body_bytes
        self.upload_paths = upload_paths
        self.max_upload_bytes = max_upload_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        limit, name = self.max_body_bytes, "MAX_BODY_BYTES"
        if scope.get("path") in self.upload_paths:
            limit, name = self.max_upload_bytes + 64_000, "MAX_UPLOAD_BYTES"  # room for the multipart framing
        headers = dict(scope.get("headers") or [])
        declared = headers.get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            return await self._refuse(scope, send, limit, name)
        seen = 0
        refused = started = False

        async def counted() -> Message:
            # Past the limit the application is told the client left (http.disconnect) instead of
            # being handed an exception: FastAPI's body reader turns any exception into a 400
            # "error parsing the body", the multipart parser too; its answer is then dropped for ours.
            nonlocal seen, refused
            if refused:
                return {"type": "http.disconnect"}
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > limit:
                    refused = True
                    return {"type": "http.disconnect"}
            return message

        async def unless_refused(message: Message) -> None:
            nonlocal started
            if not refused:
                started = started or message["type"] == "http.response.start"
                await send(message)

        try:
            await self.app(scope, counted, unless_refused)
        except Exception:
            if not refused:
                raise
        if refused and not started:
            await self._refuse(scope, send, limit, name)

    async def _refuse(self, scope: Scope, send: Send, limit: int, name: str) -> None:
        import json

        body = json.dumps(
            problem(
                413,
                "payload-too-large",
                "Request body too large",
                f"the body exceeds {name} = {limit} bytes",
                scope.get("path"),
                limit=name,
            )
        ).encode()
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [(b"content-type", PROBLEM_JSON.encode()), (b"content-length", str(len(body)).encode())],
            }
        )
        await send({"type": "http.response.body", "body": body})
