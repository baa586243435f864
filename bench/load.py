"""A lean HTTP/1.1 load generator for the submit-latency benchmark.

httpx's async client spent 2-8 ms of CPU a request on this 2-core machine, as much as the API it
measured, so the figures said more about the client than the service. Here each of N clients is
one keep-alive connection that writes a prepared request and reads the answer (status line,
Content-Length, body) with asyncio streams: about a tenth of the CPU. It speaks just enough
HTTP for this: the service answers with Content-Length, never chunked, to these requests.
"""

from __future__ import annotations

import asyncio
import json
import time
from collections import Counter
from dataclasses import dataclass, field
from urllib.parse import urlsplit


@dataclass
class LoadRun:
    latencies_s: list[float] = field(default_factory=list)
    sent_at_s: list[float] = field(default_factory=list)
    """When each answered request was sent, from the start of the run [s]."""
    ids: list[str] = field(default_factory=list)
    errors: Counter = field(default_factory=Counter)
    wall_s: float = 0.0
    client_cpu_s: float = 0.0
    most_in_flight: int = 0


def post_request(base_url: str, path: str, key: str, body: object) -> bytes:
    host = urlsplit(base_url).netloc
    payload = json.dumps(body).encode()
    head = (f"POST {path} HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {key}\r\n"
            f"Content-Type: application/json\r\nContent-Length: {len(payload)}\r\n\r\n")
    return head.encode() + payload


async def _read_answer(reader: asyncio.StreamReader) -> tuple[int, bytes]:
    head = await reader.readuntil(b"\r\n\r\n")
    lines = head.split(b"\r\n")
    status = int(lines[0].split(b" ", 2)[1])
    length = 0
    for line in lines[1:]:
        name, _, value = line.partition(b":")
        if name.strip().lower() == b"content-length":
            length = int(value)
    return status, await reader.readexactly(length)


async def closed_loop(base_url: str, request: bytes, total: int, clients: int, timeout_s: float,
                      expect: int = 202) -> LoadRun:
    """`clients` connections, each sending its next request when its last answer arrived, until
    `total` requests were sent in all."""
    url = urlsplit(base_url)
    run = LoadRun()
    todo = iter(range(total))
    in_flight = 0

    async def one_client() -> None:
        nonlocal in_flight
        reader, writer = await asyncio.open_connection(url.hostname, url.port)
        try:
            for _ in todo:
                in_flight += 1
                run.most_in_flight = max(run.most_in_flight, in_flight)
                start = time.perf_counter()
                try:
                    writer.write(request)
                    status, body = await _read_answer(reader)
                except (OSError, asyncio.IncompleteReadError, ValueError) as exc:
                    run.errors[type(exc).__name__] += 1
                    return
                finally:
                    in_flight -= 1
                elapsed = time.perf_counter() - start
                if status == expect:
                    run.latencies_s.append(elapsed)
                    run.sent_at_s.append(start - began)
                    run.ids.append(json.loads(body)["id"])
                else:
                    run.errors[f"HTTP {status}"] += 1
        finally:
            writer.close()

    cpu0, start = time.process_time(), time.perf_counter()
    began = start
    try:
        await asyncio.wait_for(asyncio.gather(*(one_client() for _ in range(clients))), timeout_s)
    except TimeoutError:
        run.errors[f"stopped after {timeout_s:.0f} s"] += 1
    run.wall_s = time.perf_counter() - start
    run.client_cpu_s = time.process_time() - cpu0
    return run
