"""What a reader process loads (app.services.reader_tasks.READER_MODULES, the fork server's
preload): the readers only. The compiled solver (numba, LLVM), the web framework and the SQL layer
would each stay resident in every reader and push the 1,000,000-sample parse past its 500 MB budget
(bench/dyno.py: 385 MB with the readers alone, about 500 MB with numba)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

PROBE = """
import importlib, json, sys
sys.path.insert(0, {root!r})
from app.services.reader_tasks import READER_MODULES
for name in READER_MODULES:
    importlib.import_module(name)
{extra}
print(json.dumps(sorted({{m.split('.')[0] for m in sys.modules}})))
"""

HEAVY = {"numba", "llvmlite", "fastapi", "starlette", "sqlalchemy", "matplotlib", "redis", "rq"}


def _top_level_modules(extra: str = "") -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", PROBE.format(root=str(ROOT), extra=extra)], capture_output=True, text=True, check=True
    )
    return set(json.loads(out.stdout))


def test_the_readers_preload_no_solver_web_framework_or_sql():
    loaded = _top_level_modules()
    assert "numpy" in loaded and "openpyxl" in loaded  # the probe does import the readers
    assert not loaded & HEAVY, sorted(loaded & HEAVY)


def test_reading_a_dyno_file_and_a_setup_sheet_s_cells_loads_no_solver():
    """Parsing and characterising a log, and the sheet reader's modules, stay light after use."""
    extra = (
        "from app.dyno.pipeline import read\n"
        "rows = '\\n'.join(f'{i / 1000:.3f},{10 * (i % 400) / 400:.4f},{i % 7}' for i in range(3000))\n"
        "read(('Time [s],Position [mm],Force [N]\\n' + rows).encode(), 'x.csv')\n"
        "import app.sheets.read, app.physics.travel"
    )
    loaded = _top_level_modules(extra)
    assert not loaded & {"numba", "llvmlite", "fastapi", "sqlalchemy"}, sorted(loaded & HEAVY)


def test_the_physics_package_still_gives_every_name():
    """The lazy package attributes resolve to the same objects as the submodules' (and dir lists them)."""
    import app.physics as physics
    from app.physics import solver

    assert physics.simulate is solver.simulate
    assert {"simulate", "MotionArrays", "load_preset"} <= set(dir(physics))
    with pytest.raises(AttributeError, match="no_such_name"):
        physics.no_such_name  # noqa: B018
