"""ASGI middleware that refuses bodies beyond MAX_BODY_BYTES with 413, whether or not the client
sent a Content-Length, before the application reads them."""

from __future__ import annotations

from .errors import PROBLEM_JSON, problem


class BodySizeLimit:
    def __init__(self, app, max_body_bytes: int) -> None:
        self.app = app
        self.max_body_bytes = max_body_bytes

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        headers = dict(scope.get("headers") or [])
        declared = headers.get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > self.max_body_bytes:
            return await self._refuse(scope, send)
        seen = 0

        async def counted():
            nonlocal seen
            message = await receive()
            if message["type"] == "http.request":
                seen += len(message.get("body", b""))
                if seen > self.max_body_bytes:
                    raise _TooLarge
            return message

        try:
            await self.app(scope, counted, send)
        except _TooLarge:
            await self._refuse(scope, send)

    async def _refuse(self, scope, send):
        import json

        body = json.dumps(problem(413, "payload-too-large", "Request body too large",
                                  f"the body exceeds MAX_BODY_BYTES = {self.max_body_bytes} bytes",
                                  scope.get("path"), limit="MAX_BODY_BYTES")).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", PROBLEM_JSON.encode()), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})


class _TooLarge(Exception):
    pass
