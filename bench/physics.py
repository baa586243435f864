"""Physics core benchmarks (issue 2). Run by hand: `python bench/physics.py [a b c d e]`; prints figures.

(a) one 1000-step cycle of the preset with viscous and inertia effects, after warm-up (target <= 5 ms)
(b) sweep throughput, 10,000 configurations x 500 steps, quasi-static and with inertia
    (target >= 1,000,000 step-solves per second on 2 cores)
(c) the same cycle as (a) solved by a plain per-step scipy.optimize.fsolve on the thesis system,
    and the speed ratio (target >= 200x)
(d) peak memory (max RSS of a fresh process) of the 10,000 x 500 sweep asking only for summaries
    (target < 2 GB)
(e) cost of a monitor (progress callback): a 200,000-step solve (MAX_STEPS_PER_SOLVE) with and
    without inertia, and the (b) sweep, each with and without a monitor, runs alternated; the
    longest gap between two calls (target: overhead < 2 %, a call at least every ~0.2 s)
(f) the (a) cycle with smooth friction (effects.friction = "smooth", issue 13 item 6) against
    Coulomb friction, runs alternated (no target of its own; issue 13's is <= 2 ms with every effect on)
"""

from __future__ import annotations

import resource
import statistics
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.physics import AdjusterSettings, Effects, SineMotion, kernel, load_preset, preset_data, simulate, thesis_system  # noqa: E402  # noqa: E402
from app.physics.packing import pack  # noqa: E402
from app.physics.solver import solve_rows  # noqa: E402
from app.physics.sweep import SweepSpec, run_sweep  # noqa: E402

CYCLE = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=1000)
SWEEP_MOTION = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=1, steps_per_cycle=500)
SWEEP_SPEC = SweepSpec(
    vary={
        "settings.ls_compression_clicks": list(range(20)),
        "settings.hs_compression_turns": [0.0, 1.0, 2.0, 3.0, 4.0],
        "settings.ls_rebound_clicks": list(range(20)),
        "settings.hs_rebound_turns": [0.0, 1.0, 2.0, 3.0, 4.0],
    },
    mode="grid",
)


def _median_ms(fn, repeats: int) -> float:
    fn()  # warm-up (compiled code loaded, caches filled)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def bench_cycle() -> float:
    damper = load_preset("cane-creek-double-barrel")
    settings, effects = AdjusterSettings(), Effects(viscous=True, inertia=True)
    row, arrays = pack(damper, settings, effects), CYCLE.sample()
    solve_ms = _median_ms(lambda: solve_rows(row, arrays), 300)
    full_ms = _median_ms(lambda: simulate(damper, settings, CYCLE, effects), 300)
    print(
        f"(a) 1000-step cycle, viscous + inertia: solve {solve_ms:.3f} ms, "
        f"simulate() with packing and result arrays {full_ms:.3f} ms (target <= 5 ms)"
    )
    return solve_ms


def bench_sweep() -> None:
    data = preset_data("cane-creek-double-barrel")
    n_steps = SWEEP_MOTION.cycles * SWEEP_MOTION.steps_per_cycle
    run_sweep(data, AdjusterSettings(), Effects(), SWEEP_MOTION, SweepSpec(vary={"settings.hs_compression_turns": [1]}))
    for label, effects in (
        ("quasi-static", Effects(viscous=True, inertia=False)),
        ("with inertia", Effects(viscous=True, inertia=True)),
    ):
        start = time.perf_counter()
        result = run_sweep(data, AdjusterSettings(), effects, SWEEP_MOTION, SWEEP_SPEC)
        total = time.perf_counter() - start
        n_cfg = len(result.summaries)
        solves = n_cfg * n_steps
        print(
            f"(b) sweep {n_cfg} x {n_steps} {label}: solve {result.solve_time_s:.3f} s = "
            f"{solves / result.solve_time_s:,.0f} step-solves/s; end to end with validation and packing "
            f"{total:.3f} s = {solves / total:,.0f} step-solves/s (target >= 1,000,000)"
        )


def bench_fsolve(compiled_ms: float) -> None:
    damper = load_preset("cane-creek-double-barrel")
    effects = Effects(viscous=True, inertia=True)
    row, arrays = pack(damper, AdjusterSettings(), effects), CYCLE.sample()
    reference = solve_rows(row, arrays).steps[0]
    dt = float(arrays.t_s[1] - arrays.t_s[0])
    start = time.perf_counter()
    u = np.array([0.0, 1e-5, 1e-7, 0.0, 4.6e5, 4.6e5, 4.6e5])
    q_prev, direction_prev, worst, stalled = None, 0.0, 0.0, 0
    for k in range(arrays.steps):
        v = float(arrays.v_m_s[k])
        inertia_on = q_prev is not None
        step = thesis_system.step_inputs(
            row, v, float(arrays.x_m[k]), float(arrays.a_m_s2[k]), q_prev or 0.0, dt, inertia_on, kernel.CLOSED
        )
        if step.direction != direction_prev:
            u = np.array([0.0, 1e-5, 1e-7, 0.0, step.p_known_pa, step.p_known_pa, step.p_known_pa])
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            u, _ = thesis_system.solve_step_fsolve(step, u)
        stalled += bool(caught)
        q_prev = step.direction * (u[thesis_system.Q_V] + u[thesis_system.Q_B])
        direction_prev = step.direction
        chamber = kernel.O_P_C if (step.twin and step.direction > 0) else kernel.O_P_R
        scale = abs(reference[k, kernel.O_P_C] - reference[k, kernel.O_P_R]) + 1e3
        worst = max(worst, abs(u[thesis_system.P_X] - reference[k, chamber]) / scale)
    elapsed_ms = 1e3 * (time.perf_counter() - start)
    print(
        f"(c) same cycle by per-step fsolve on the thesis system: {elapsed_ms:.1f} ms; "
        f"speed ratio {elapsed_ms / compiled_ms:,.0f}x (target >= 200x); "
        f"largest chamber-pressure difference {worst:.2e} of the piston pressure difference; fsolve stalled "
        f"at {stalled} step(s) (zero flow at reversal, where sqrt(dP) has no derivative)"
    )


def bench_memory() -> None:
    code = (
        f"import resource, sys; sys.path.insert(0, {str(ROOT)!r})\n"
        "from bench.physics import SWEEP_MOTION, SWEEP_SPEC\n"
        "from app.physics import AdjusterSettings, Effects, preset_data\n"
        "from app.physics.sweep import run_sweep\n"
        "r = run_sweep(preset_data('cane-creek-double-barrel'), AdjusterSettings(), Effects(), SWEEP_MOTION, SWEEP_SPEC)\n"
        "print(len(r.summaries), resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    n_cfg, max_rss_kib = (int(v) for v in out.stdout.split())
    print(
        f"(d) peak memory of the {n_cfg}-configuration summary-only sweep: max RSS {max_rss_kib / 1024:.0f} MiB "
        f"(target < 2048 MiB)"
    )


class _Gaps:
    """A monitor that records the longest wall time between two of its calls [s]."""

    def __init__(self) -> None:
        self.last = time.perf_counter()
        self.longest_s = 0.0
        self.calls = 0

    def __call__(self, fraction: float) -> None:
        now = time.perf_counter()
        self.longest_s = max(self.longest_s, now - self.last)
        self.last = now
        self.calls += 1


def _alternated(plain, watched, repeats: int) -> tuple[float, float, float, float, _Gaps]:
    """Median wall and process CPU times [s] of plain() and of watched(monitor), run in turn so
    that load on the shared machine falls on both alike; and the gaps of the last monitored run.
    (CPU time is the steadier figure on a loaded machine; with 2 threads it includes the time a
    thread spins waiting for the other.)"""
    plain_s, watched_s, plain_cpu, watched_cpu, gaps = [], [], [], [], _Gaps()
    for _ in range(repeats):
        start, cpu = time.perf_counter(), time.process_time()
        plain()
        plain_s.append(time.perf_counter() - start)
        plain_cpu.append(time.process_time() - cpu)
        gaps = _Gaps()
        start, cpu = time.perf_counter(), time.process_time()
        watched(gaps)
        watched_s.append(time.perf_counter() - start)
        watched_cpu.append(time.process_time() - cpu)
    median = statistics.median
    return median(plain_s), median(watched_s), median(plain_cpu), median(watched_cpu), gaps


def _cost(label: str, plain: float, watched: float, plain_cpu: float, watched_cpu: float, gaps: _Gaps) -> str:
    return (
        f"(e) {label}: wall {1e3 * plain:.1f} ms plain, {1e3 * watched:.1f} ms with a monitor "
        f"({100 * (watched / plain - 1):+.1f} %); CPU {1e3 * plain_cpu:.1f} / {1e3 * watched_cpu:.1f} ms "
        f"({100 * (watched_cpu / plain_cpu - 1):+.1f} %); {gaps.calls} calls, longest gap {1e3 * gaps.longest_s:.1f} ms"
    )


def bench_monitor() -> None:
    damper = load_preset("cane-creek-double-barrel")
    long = SineMotion(amplitude_m=0.013, frequency_hz=3.2, cycles=40, steps_per_cycle=5000)
    for label, effects in (("quasi-static", Effects(inertia=False)), ("with inertia", Effects(inertia=True))):
        simulate(damper, AdjusterSettings(), long, effects)  # warm-up
        figures = _alternated(
            lambda effects=effects: simulate(damper, AdjusterSettings(), long, effects),
            lambda m, effects=effects: simulate(damper, AdjusterSettings(), long, effects, monitor=m),
            15,
        )
        print(_cost(f"simulate {long.steps:,} steps {label}", *figures))
    data = preset_data("cane-creek-double-barrel")
    quasi_static = Effects(viscous=True, inertia=False)
    figures = _alternated(
        lambda: run_sweep(data, AdjusterSettings(), quasi_static, SWEEP_MOTION, SWEEP_SPEC),
        lambda m: run_sweep(data, AdjusterSettings(), quasi_static, SWEEP_MOTION, SWEEP_SPEC, monitor=m),
        5,
    )
    print(_cost("sweep 10000 x 500 quasi-static end to end", *figures))


def bench_smooth_friction() -> None:
    damper = load_preset("cane-creek-double-barrel")
    arrays = CYCLE.sample()
    rows = {
        law: pack(damper, AdjusterSettings(), Effects(viscous=True, inertia=True, friction=law))
        for law in ("coulomb", "smooth")
    }
    times: dict[str, list[float]] = {law: [] for law in rows}
    for row in rows.values():
        solve_rows(row, arrays)  # warm-up
    for _ in range(300):
        for law, row in rows.items():
            start = time.perf_counter()
            solve_rows(row, arrays)
            times[law].append(time.perf_counter() - start)
    coulomb_ms, smooth_ms = (1e3 * statistics.median(times[law]) for law in ("coulomb", "smooth"))
    full_ms = _median_ms(
        lambda: simulate(damper, AdjusterSettings(), CYCLE, Effects(viscous=True, inertia=True, friction="smooth")),
        300,
    )
    print(
        f"(f) 1000-step cycle, viscous + inertia + smooth friction: solve {smooth_ms:.3f} ms "
        f"(Coulomb {coulomb_ms:.3f} ms, {100 * (smooth_ms / coulomb_ms - 1):+.1f} %), simulate() {full_ms:.3f} ms"
    )


def main() -> None:
    which = set(sys.argv[1:]) or {"a", "b", "c", "d", "e", "f"}
    compiled_ms = bench_cycle() if ("a" in which or "c" in which) else None
    if "b" in which:
        bench_sweep()
    if "c" in which:
        bench_fsolve(compiled_ms)
    if "d" in which:
        bench_memory()
    if "e" in which:
        bench_monitor()
    if "f" in which:
        bench_smooth_friction()
    print(f"machine: {resource.getpagesize()}-byte pages, numba threads {__import__('numba').get_num_threads()}")


if __name__ == "__main__":
    main()
