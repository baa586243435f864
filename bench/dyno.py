"""Dyno benchmarks of issue 4. Run by hand: `python bench/dyno.py`; prints figures.

(1) parse and characterise a 1,000,000-sample log together, from the CSV bytes a rig would export
    (the multi-speed slider-crank log of bench/dyno_characterise.py, written as CSV with a
    temperature channel): wall time (target < 2 s) and peak memory (target < 500 MB), measured in
    a fresh process so the figure is the pipeline's own (max RSS without tracemalloc; its peak in a separate run)
(2) calibrate 4 parameters on 3 logs of 10 cycles each (synthesised from the model with noise,
    offset and slider-crank motion, as the round-trip test does), target < 30 s
"""

from __future__ import annotations

import io
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

PIPELINE = """
import resource, sys, time, tracemalloc
sys.path.insert(0, {root!r})
from app.dyno.pipeline import read
from app.services.reader_tasks import READER_MODULES
import importlib
for name in READER_MODULES:  # what a reader process of the service has loaded before its first file
    importlib.import_module(name)
content = open({path!r}, 'rb').read()
if {trace!r}:
    tracemalloc.start()
start = time.perf_counter()
log, characterisation = read(content, 'bench.csv')
elapsed = time.perf_counter() - start
peak = tracemalloc.get_traced_memory()[1] if {trace!r} else 0
print(log.samples, len(characterisation.segments), elapsed, peak, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)
"""


def write_log(path: Path) -> None:
    from bench.dyno_characterise import synthesise

    log = synthesise(1_000_000)
    out = io.StringIO()
    out.write("Time [s],Position [mm],Force [N],Temp (C)\n")
    np.savetxt(
        out,
        np.column_stack([log.t_s, log.x_m * 1e3 + 120.0, log.force_n, log.temperature_k - 273.15]),
        delimiter=",",
        fmt=["%.5f", "%.4f", "%.3f", "%.3f"],
    )
    path.write_text(out.getvalue())


def bench_pipeline(tmp: Path) -> None:
    path = tmp / "log_1e6.csv"
    write_log(path)

    def run(trace: bool) -> list[float]:
        code = PIPELINE.format(root=str(ROOT), path=str(path), trace=trace)
        out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split()
        return [float(v) for v in out]

    # time and RSS without tracemalloc, whose own bookkeeping costs time and memory; its peak apart
    runs = [run(trace=False) for _ in range(3)]
    traced = run(trace=True)
    samples, segments = int(runs[0][0]), int(runs[0][1])
    best = min(r[2] for r in runs)
    peak_mib = traced[3] / 2**20
    rss_mib = max(r[4] for r in runs) / 1024
    print(
        f"(1) parse + characterise {samples:,} samples ({path.stat().st_size / 1e6:.0f} MB CSV, {segments} segments):"
        f" best of 3 {best:.2f} s (target < 2 s); max RSS {rss_mib:.0f} MiB = {rss_mib * 2**20 / 1e6:.0f} MB with the "
        f"interpreter, the reader modules and the file's bytes (target < 500 MB); tracemalloc peak {peak_mib:.0f} MiB "
        f"(a separate run)"
    )


def bench_calibration() -> None:
    from app.dyno.calibrate import CalibrationCase, calibrate
    from app.dyno.pipeline import measured_run, read
    from app.physics import AdjusterSettings, Effects, preset_data
    from app.physics.paths import set_paths
    from tests.service.test_dyno_api import slider_crank_log

    truth = {
        "valves.compression.bleed_discharge_coefficient": 0.60,
        "valves.rebound.bleed_discharge_coefficient": 0.74,
        "valves.compression.orifice_discharge_coefficient": 0.60,
        "valves.compression.pressure_area_m2": 1.1e-4,
    }
    base = preset_data("cane-creek-double-barrel")
    base["friction_rebound_n"] = base["friction_compression_n"]
    runs = [
        (AdjusterSettings(), 1.6),
        (AdjusterSettings(ls_compression_clicks=6, ls_rebound_clicks=18), 0.8),
        (AdjusterSettings(hs_compression_turns=4, hs_rebound_turns=1), 3.2),
    ]
    files = [slider_crank_log(set_paths(base, truth), s, f, cycles=10, seed=i) for i, (s, f) in enumerate(runs)]
    start = time.perf_counter()
    cases = []
    for i, ((settings, _), content) in enumerate(zip(runs, files, strict=True)):
        _, characterisation = read(content, f"run{i}.csv")
        run = measured_run(characterisation)
        cases.append(CalibrationCase(run.motion, run.measured_net_force_n, settings))
    bounds = {p: ((0.4, 0.95) if "coefficient" in p else (5e-5, 2e-4)) for p in truth}
    result = calibrate(base, cases, bounds, Effects(inertia=False))
    elapsed = time.perf_counter() - start
    worst = max(abs(p.fitted / truth[p.path] - 1) for p in result.parameters)
    print(
        f"(2) calibrate 4 parameters on 3 logs of 10 cycles: {elapsed:.2f} s with parsing and characterising "
        f"(target < 30 s); {result.evaluations} evaluations; largest relative error of a fitted value "
        f"{100 * worst:.2f} %; RMSE after {', '.join(f'{m.rmse_n:.2f}' for m in result.after)} N"
    )


def main() -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        bench_pipeline(Path(tmp))
    bench_calibration()


if __name__ == "__main__":
    main()
