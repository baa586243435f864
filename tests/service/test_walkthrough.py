"""The README's walk-through, run as the script it is against a live stack of its own.

The blocks of README.md fenced as ```` ```bash walkthrough ```` are concatenated in order and run
with bash from the checkout, as a newcomer would run them: ``damper keys create`` on the stack's
database, ``DAMPER_URL`` its API, the shipped sample dyno logs. A failure names the README line
that failed and shows the script's stderr; a run checks the figures the script prints.
"""

from __future__ import annotations

import math
import os
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from .live import REDIS_URL, make_stack, redis_reachable

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
FENCE = "```bash walkthrough"
WALKTHROUGH_TIMEOUT_S = 120
"""The whole script: it takes ~10 s on a stack with one worker; twelve times that is a hang."""
TRAP = "trap 'echo \"walkthrough failed at script line $LINENO: $BASH_COMMAND\" >&2' ERR"


@dataclass(frozen=True)
class Script:
    text: str
    readme_lines: list[int]  # README line of each script line, from script line 1

    def readme_line(self, script_line: int) -> int | None:
        return self.readme_lines[script_line - 1] if 1 <= script_line <= len(self.readme_lines) else None


def walkthrough(markdown: str, prologue: str = "") -> Script:
    """The script the README's walk-through blocks make, with ``prologue`` as its first line(s)."""
    lines = markdown.splitlines()
    body: list[str] = prologue.splitlines()
    origin: list[int] = [0] * len(body)
    inside = False
    for number, line in enumerate(lines, start=1):
        if not inside and line.strip() == FENCE:
            inside = True
        elif inside and line.strip() == "```":
            inside = False
        elif inside:
            body.append(line)
            origin.append(number)
    if inside:
        raise ValueError(f"README.md: a {FENCE} block is not closed")
    return Script("\n".join(body) + "\n", origin)


def run(script: Script, path: Path, env: dict[str, str]) -> str:
    """Run the script with bash from the checkout; its stdout, or a test failure naming the README
    command that failed (from the ERR trap of ``TRAP``) with the script's stderr and stdout."""
    path.write_text(script.text)
    try:
        done = subprocess.run(
            ["bash", str(path)],
            check=False,
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            timeout=WALKTHROUGH_TIMEOUT_S,
        )
    except subprocess.TimeoutExpired as exc:
        pytest.fail(
            f"the walk-through did not end within {WALKTHROUGH_TIMEOUT_S} s; its output so far:\n"
            f"{exc.stdout or ''}\n{exc.stderr or ''}"
        )
    if done.returncode != 0:
        failed = re.findall(r"walkthrough failed at script line (\d+): (.*)", done.stderr)
        where = ""
        if failed:
            line, command = failed[-1]
            # bash's $LINENO of a command written over several lines is its last line
            where = f" in the command ending on README.md line {script.readme_line(int(line))} (it ran: {command})"
        pytest.fail(
            f"the walk-through exited {done.returncode}{where}\n--- stderr:\n{done.stderr}\n--- stdout:\n{done.stdout}"
        )
    return done.stdout


def test_the_walkthrough_is_one_strict_bash_script():
    """Guards against examples that use variables they never set (`$DAMPER`, `$JOB`, `$FILE`): the
    blocks parse as one script that stops at the first failing command or unset variable."""
    script = walkthrough(README.read_text())
    assert script.text.splitlines()[0] == "set -euo pipefail"
    assert len([line for line in README.read_text().splitlines() if line.strip() == FENCE]) >= 5
    done = subprocess.run(["bash", "-n"], check=False, input=script.text, capture_output=True, text=True, timeout=30)
    assert done.returncode == 0, done.stderr
    for name in ("cane_creek_1p6hz.csv", "cane_creek_3p2hz.csv"):
        assert f"$SAMPLES/{name}" in script.text and (ROOT / "samples" / "dyno" / name).is_file()


def test_the_extraction_maps_script_lines_to_readme_lines():
    markdown = "intro\n```bash walkthrough\na=1\n```\ntext\n```bash\nnot this\n```\n```bash walkthrough\nb=2\n```\n"
    script = walkthrough(markdown, prologue="trap x ERR")
    assert script.text == "trap x ERR\na=1\nb=2\n"
    assert [script.readme_line(n) for n in (1, 2, 3, 4)] == [0, 3, 10, None]
    with pytest.raises(ValueError, match="not closed"):
        walkthrough("```bash walkthrough\na=1\n")


def test_a_failing_command_is_reported_with_its_readme_line(tmp_path):
    markdown = (
        "```bash walkthrough\nset -euo pipefail\necho one\n```\nprose\n\n"
        "```bash walkthrough\nfalse_or() { return 3; }\nfalse_or \\\n  now\necho never\n```\n"
    )
    script = walkthrough(markdown, prologue=TRAP)
    with pytest.raises(pytest.fail.Exception) as failed:
        run(script, tmp_path / "w.sh", dict(os.environ))
    message = str(failed.value)
    assert "exited 3 in the command ending on README.md line 10 (it ran: return 3)" in message, message
    assert "--- stdout:\none\n" in message and "never" not in message


@pytest.fixture
def walk_stack(tmp_path):
    """A stack of its own (SQLite, API and one worker): the walk-through creates a team, dampers and
    files, and deletes what it made at the end."""
    if not redis_reachable():
        pytest.fail(f"no Redis at {REDIS_URL}: start one (see README) or set TEST_REDIS_URL")
    stack, cleanup = make_stack(tmp_path)
    try:
        stack.start_api()
        stack.start_worker()
        stack.wait_ready(1)
        yield stack
    finally:
        stack.stop()
        cleanup()


def _printed(out: str, label: str) -> str:
    found = re.findall(rf"^{re.escape(label)}: (.+)$", out, re.MULTILINE)
    assert len(found) == 1, f"the walk-through printed {label!r} {len(found)} times:\n{out}"
    return found[0]


def _number(out: str, label: str) -> float:
    value = float(_printed(out, label))
    assert math.isfinite(value), f"{label}: {value}"
    return value


def test_the_readme_walkthrough_runs_top_to_bottom(walk_stack, tmp_path):
    for tool in ("curl", "jq"):
        if shutil.which(tool) is None:
            pytest.fail(f"the walk-through needs {tool}: install it (./scripts/test does, with apt)")
    script = walkthrough(README.read_text(), prologue=TRAP)
    # `damper` as the README's `.venv/bin/damper` is: this interpreter's app.cli, on the stack's database.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "damper").write_text(f'#!/bin/sh\nexec "{sys.executable}" -m app.cli "$@"\n')
    (bin_dir / "damper").chmod(0o755)
    (tmp_path / "tmp").mkdir()
    env = {
        **walk_stack.env,
        "DAMPER_URL": walk_stack.base_url,
        "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}",
        "TMPDIR": str(tmp_path / "tmp"),
    }
    out = run(script, tmp_path / "walkthrough.sh", env)

    assert _number(out, "simulation peak compression force [N]") > 0
    assert _printed(out, "sweep configurations") == "25"  # the 5 x 5 grid the block asks for
    assert _printed(out, "Adams/Car curve rows") == "9"  # 4 tests in compression, 4 in rebound, and (0, 0)
    assert _printed(out, "the same file again") == "409"
    assert re.search(r"^the original bytes are kept$", out, re.MULTILINE)
    rmse = _number(out, "correlation RMSE [N]")
    assert rmse > 0
    assert 0 < _number(out, "correlation R^2") <= 1
    before = [float(v) for v in _printed(out, "calibration RMSE before [N]").split()]
    after = [float(v) for v in _printed(out, "calibration RMSE after [N]").split()]
    assert len(before) == len(after) == 2
    assert all(a < b for a, b in zip(after, before, strict=True)), (before, after)
    versions = [int(v) for v in re.findall(r"^damper version (\d+): compression bleed coefficient", out, re.MULTILINE)]
    assert versions[0] == 1 and versions[1] > 1
    assert int(_printed(out, "design saved as damper version")) == versions[1] + 1
    assert _number(out, "series correlation RMSE [N]") > 0
    assert _printed(out, "setup sheet rows") == "3"
    assert _number(out, "vehicle damping ratio") > 0
    assert int(_printed(out, "calibration jobs found")) >= 1
    assert _printed(out, "calibration found again") == f"saved as version {versions[1]}"
    assert (
        _printed(out, "correlation after the deletes")
        == f"cane_creek_1p6hz.csv, RMSE {_printed(out, 'correlation RMSE [N]')} N"
    )
    assert out.splitlines()[-1].startswith("walk-through done")
