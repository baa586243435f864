"""Setup-sheet benchmark of issue 5. Run by hand: `python bench/sheets.py`; prints figures.

A 4-corner sheet (the template's FL/FR/RL/RR rows on the Cane Creek preset, 5 report velocities)
end to end through the service: upload to the filled XLSX downloaded; target < 2 s."""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.sheets import template_xlsx  # noqa: E402
from tests.service.live import running_stack  # noqa: E402

XLSX = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet"


def main() -> None:
    sheet = template_xlsx()
    with running_stack(2) as stack:
        times = []
        with stack.client() as client:
            for _ in range(12):
                start = time.perf_counter()
                job_id = client.post("/v1/setup-sheets", files={"file": ("car.xlsx", sheet, XLSX)}).json()["id"]
                job = client.get(f"/v1/jobs/{job_id}", params={"wait": 30}).json()
                filled = client.get(f"/v1/setup-sheets/{job_id}/result")
                times.append(time.perf_counter() - start)
                assert job["status"] == "succeeded" and filled.status_code == 200, job
        warm = times[2:]
        print(
            f"4-corner setup sheet end to end (upload, job, filled XLSX {len(filled.content) / 1e3:.0f} kB): "
            f"first {times[0]:.3f} s, then median {statistics.median(warm):.3f} s, max {max(warm):.3f} s "
            f"over {len(warm)} (target < 2 s)"
        )


if __name__ == "__main__":
    main()
