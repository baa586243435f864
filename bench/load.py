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
    head = (
        f"POST {path} HTTP/1.1\r\nHost: {host}\r\nAuthorization: Bearer {key}\r\n"
        f"Content-Type: application/json\r\nContent-Length: {len(payload)}\r\n\r\n"
    )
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


@dataclass
class _Connection:
    """One keep-alive connection of a run: sends the request, records the answer in the run."""

    run: LoadRun
    request: bytes
    expect: int
    began: float
    reader: asyncio.StreamReader | None = None
    writer: asyncio.StreamWriter | None = None
    in_flight: list[int] = field(default_factory=lambda: [0])

    async def exchange(self, since: float, record: bool = True) -> bool:
        """Send once; latency counts from `since` (perf_counter) and is kept when `record`. False
        when the connection broke."""
        run, in_flight = self.run, self.in_flight
        in_flight[0] += 1
        run.most_in_flight = max(run.most_in_flight, in_flight[0])
        try:
            self.writer.write(self.request)
            status, body = await _read_answer(self.reader)
        except (OSError, asyncio.IncompleteReadError, ValueError) as exc:
            run.errors[type(exc).__name__] += 1
            return False
        finally:
            in_flight[0] -= 1
        if status == self.expect:
            run.ids.append(json.loads(body)["id"])
            if record:
                run.latencies_s.append(time.perf_counter() - since)
                run.sent_at_s.append(since - self.began)
        else:
            run.errors[f"HTTP {status}"] += 1
        return True


async def _drive(base_url: str, request: bytes, clients: int, timeout_s: float, expect: int, loop_body) -> LoadRun:
    """Open `clients` connections and run `await loop_body(connection, index)` on each at once."""
    url = urlsplit(base_url)
    run = LoadRun()
    began, cpu0 = time.perf_counter(), time.process_time()
    shared_in_flight = [0]

    async def one_client(index: int) -> None:
        reader, writer = await asyncio.open_connection(url.hostname, url.port)
        connection = _Connection(run, request, expect, began, reader, writer, shared_in_flight)
        try:
            await loop_body(connection, index)
        finally:
            writer.close()

    try:
        await asyncio.wait_for(asyncio.gather(*(one_client(i) for i in range(clients))), timeout_s)
    except TimeoutError:
        run.errors[f"stopped after {timeout_s:.0f} s"] += 1
    run.wall_s = time.perf_counter() - began
    run.client_cpu_s = time.process_time() - cpu0
    return run


async def open_loop(
    base_url: str,
    request: bytes,
    rate_per_s: float,
    duration_s: float,
    clients: int,
    timeout_s: float,
    expect: int = 202,
) -> LoadRun:
    """Requests at a fixed total rate, spread over `clients` connections: request k is due at
    k / rate, and its latency counts from when it was due, so a slow answer that delays the next
    send is charged to the next one too (no coordinated omission)."""
    total = int(rate_per_s * duration_s)

    async def paced(connection: _Connection, first: int) -> None:
        for k in range(first, total, clients):
            due = connection.began + k / rate_per_s
            await asyncio.sleep(max(0.0, due - time.perf_counter()))
            if not await connection.exchange(due):
                return

    return await _drive(base_url, request, clients, timeout_s, expect, paced)


async def closed_loop(
    base_url: str, request: bytes, total: int, clients: int, timeout_s: float, expect: int = 202, ramp_up_s: float = 0.0
) -> LoadRun:
    """`clients` connections, each sending its next request when its last answer arrived, until
    `total` requests were measured. Requests sent in the first `ramp_up_s` seconds are sent but not
    measured: they include the connections' first wave, all sent at the same instant, which the
    steady state of 50 clients never sees again."""
    counted = iter(range(total))

    async def back_to_back(connection: _Connection, _index: int) -> None:
        while True:
            since = time.perf_counter()
            if since - connection.began >= ramp_up_s and next(counted, None) is None:
                return
            if not await connection.exchange(since, record=since - connection.began >= ramp_up_s):
                return

    return await _drive(base_url, request, clients, timeout_s, expect, back_to_back)
