"""Dyno file parsing benchmark (issue 4). Run by hand: `python bench/dyno_parse.py [a b c d e]`; prints figures.

Each case is a generated 1,000,000-sample log (1.6 Hz sine, 13 mm, 1 kHz sampling) written to a
temporary file, then read and parsed by `app.dyno.parse.parse_dyno_file` in a fresh process, which
reports the best and median wall time of 3 parses and its peak memory (max RSS, which includes the
interpreter, numpy, the file's bytes and the previous parse's result). The issue's target is parse + characterise < 2 s and
< 500 MB; this script measures the parse alone.

(a) comma-separated, seconds, units in the header (the numpy.loadtxt fast path)
(b) semicolon-separated with decimal commas and a key/value preamble (fast path after the comma swap)
(c) as (a) with an event row every 10,000 lines (the chunked slow path)
(d) ISO date-time time column with microseconds (chunked slow path, numpy datetime64 parse)
(e) trailing separators on every line (fast path after stripping them)
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
N = 1_000_000

CHILD = r"""
import resource, statistics, sys, time
sys.path.insert(0, %r)
from app.dyno.parse import parse_dyno_file
content = open(sys.argv[1], "rb").read()
times = []
for _ in range(3):
    start = time.perf_counter()
    log = parse_dyno_file(content, sys.argv[1])
    times.append(time.perf_counter() - start)
    assert log.samples == %d, log.samples
print(min(times), statistics.median(times), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss, len(content))
"""


def _columns() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    t = np.arange(N) / 1000.0
    phase = 2 * np.pi * 1.6 * t
    v_rel = np.cos(phase)
    force = np.where(v_rel >= 0, 23 + 277 * np.abs(v_rel) ** 0.6, 23 - 273 * np.abs(v_rel) ** 0.6)
    return t, 13.0 * np.sin(phase), force


def make(case: str) -> str:
    t, x, f = _columns()
    if case == "d":
        base = np.datetime64("2024-05-01T10:15:02.123456")
        stamps = np.datetime_as_string(base + (t * 1e6).astype("timedelta64[us]"), unit="us")
        rows = [f"{s},{b:.4f},{c:.2f}" for s, b, c in zip(stamps, x, f, strict=True)]
        lines = ["Timestamp,Position (mm),Force (N)", *rows]
    else:
        rows = [f"{a:.4f},{b:.4f},{c:.2f}" for a, b, c in zip(t, x, f, strict=True)]
        lines = ["Time [s],Position [mm],Force [N]", *rows]
    if case == "b":
        lines = [
            "Test: CCDB rebound",
            "Operator;John",
            "Date;2024-05-01",
            "",
            *(line.replace(",", ";").replace(".", ",") for line in lines),
        ]
    if case == "c":
        for k in range(len(lines) - 10_000, 0, -10_000):
            lines.insert(k, f"# event {k}")
    if case == "e":
        lines = [line + "," for line in lines]
    return "\n".join(lines) + "\n"


LABELS = {
    "a": "comma, seconds (fast path)",
    "b": "semicolon + decimal comma + preamble",
    "c": "comma with 100 event rows (slow path)",
    "d": "ISO date-time time column (slow path)",
    "e": "trailing separators",
}


def main() -> None:
    if sys.argv[1:2] == ["--make"]:
        Path(sys.argv[3]).write_text(make(sys.argv[2]))
        return
    which = sys.argv[1:] or list(LABELS)
    with tempfile.TemporaryDirectory() as tmp:
        for case in which:
            start = time.perf_counter()
            path = Path(tmp) / f"dyno_{case}.csv"
            # generated in its own process: a child's max RSS on Linux starts from its parent's RSS
            subprocess.run([sys.executable, __file__, "--make", case, str(path)], check=True, cwd=ROOT)
            made = time.perf_counter() - start
            out = subprocess.run(
                [sys.executable, "-c", CHILD % (str(ROOT), N), str(path)],
                capture_output=True,
                text=True,
                check=True,
                cwd=ROOT,
            )
            best, median, max_rss_kib, size = out.stdout.split()
            print(
                f"({case}) {LABELS[case]}: {N:,} samples, {int(size) / 1e6:.1f} MB: parse best {float(best):.3f} s, "
                f"median {float(median):.3f} s; max RSS {int(max_rss_kib) / 1024:.0f} MiB "
                f"(generated in {made:.1f} s)"
            )


if __name__ == "__main__":
    main()
