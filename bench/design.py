"""Design benchmark of issue 5. Run by hand: `python bench/design.py`; prints figures.

The full click grid of the Cane Creek preset (25 x 5 x 25 x 5 = 15,625 combinations) against a
10-point target, through the service with 2 workers (a stack of its own, as bench/service.py
starts one): POST /v1/designs to succeeded; target < 60 s. Also the same grid scored in-process.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.design.search import grid_size, grid_slice, score_configurations, settings_grid  # noqa: E402
from app.physics import AdjusterSettings, Effects, load_preset, preset_data  # noqa: E402
from tests.design.test_design import target_of  # noqa: E402
from tests.service.live import running_stack  # noqa: E402

PRESET = "cane-creek-double-barrel"


def main() -> None:
    target = target_of(
        load_preset(PRESET),
        AdjusterSettings(ls_compression_clicks=9, hs_compression_turns=1, ls_rebound_clicks=20, hs_rebound_turns=3),
    )
    data = preset_data(PRESET)
    grid = settings_grid(data)
    score_configurations(data, AdjusterSettings(), Effects(), target, grid_slice(grid, 0, 10))  # warm-up
    start = time.perf_counter()
    score_configurations(data, AdjusterSettings(), Effects(), target, grid_slice(grid, 0, grid_size(grid)))
    print(
        f"in-process: {grid_size(grid)} combinations x {len(target.forces_n())} points scored in "
        f"{time.perf_counter() - start:.2f} s"
    )
    with running_stack(2) as stack:
        with stack.client() as client:
            body = {"damper": {"preset": PRESET}, "target": target.model_dump(), "effects": {"inertia": False}}
            times = []
            for _ in range(3):
                start = time.perf_counter()
                job_id = client.post("/v1/designs", json=body).json()["id"]
                job = client.get(f"/v1/jobs/{job_id}", params={"wait": 120}).json()
                times.append(time.perf_counter() - start)
                assert job["status"] == "succeeded", job
            best = client.get(f"/v1/designs/{job_id}").json()["candidates"][0]
        print(
            f"service, 2 workers: full grid of {grid_size(grid)} against {len(target.forces_n())} points, "
            f"{job['tasks']} tasks: POST to succeeded {min(times):.2f} s best, {sorted(times)[1]:.2f} s median "
            f"(target < 60 s); best candidate {best['overrides']} at {best['rms_error_n']:.2e} N RMS"
        )


if __name__ == "__main__":
    main()
