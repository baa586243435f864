"""Random valid dampers (issue 13, item 7). Run by hand: `python bench/valid_box.py [N] [SEED] [VARIANT]`.

Draws dampers from the whole valid box of DamperParameters, with the sampler of
tests/physics/test_valid_box.py, each with settings anywhere in its adjusters' ranges and a slow
and a fast sine, until N of them (default 10,000) have passed validation; prints how many
validation refused (by field), how many simulated, the convergence failures (target 0) and the time.
VARIANT ``curtain`` draws each case with the curtain's laminar law on (test_valid_box.with_curtain_discharge).
"""

from __future__ import annotations

import collections
import re
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from app.physics import ConvergenceError  # noqa: E402
from tests.physics.test_valid_box import NumpyDraw, run_case, sample_case, with_curtain_discharge  # noqa: E402

VARIANTS = {"none": None, "curtain": with_curtain_discharge}


def main(n: int = 10_000, seed: int = 13, variant: str = "none") -> int:
    u = NumpyDraw(np.random.default_rng(seed))
    refused: collections.Counter[str] = collections.Counter()
    failures: list[str] = []
    errors: list[str] = []
    simulated = 0
    start = time.perf_counter()
    drawn = 0
    while simulated + len(failures) + len(errors) < n:
        i, drawn = drawn, drawn + 1
        case = sample_case(u)
        extra = VARIANTS[variant]
        if extra is not None:
            case = extra(u, case)
        try:
            refusal = run_case(*case)
        except ConvergenceError as error:
            failures.append(f"#{i}: {error}")
            continue
        except Exception as error:  # counted and printed: the box must raise nothing else
            errors.append(f"#{i}: {type(error).__name__}: {error}")
            continue
        if refusal is None:
            simulated += 1
        else:
            refused[re.sub(r"\.\d+$", ".<index>", refusal.field)] += 1
    elapsed = time.perf_counter() - start
    print(
        f"{drawn} random dampers drawn (seed {seed}, variant {variant}) until {n} passed validation, in {elapsed:.1f} s"
    )
    print(f"refused at validation: {sum(refused.values())}")
    for field, count in refused.most_common():
        print(f"  {count:6d}  {field}")
    print(f"simulated (a slow and a fast sine each): {simulated}")
    print(f"convergence failures: {len(failures)}")
    for line in failures[:20]:
        print("  " + line)
    print(f"other errors: {len(errors)}")
    for line in errors[:20]:
        print("  " + line)
    return 1 if failures or errors else 0


if __name__ == "__main__":
    args = [int(arg) for arg in sys.argv[1:3]]
    sys.exit(main(*args, *sys.argv[3:4]))
