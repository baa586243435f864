"""The `damper` command's service side: help naming every command, an absolute default database,
and a database that cannot be used reported in one line naming DATABASE_URL (no traceback)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from app import cli
from app.core.config import Settings, default_data_dir

ROOT = Path(__file__).resolve().parents[2]


def test_help_lists_every_command(capsys):
    """Guards against `damper --help` listing only the physics commands (db, keys and openapi were
    missing)."""
    assert cli.main(["--help"]) == 0
    shown = capsys.readouterr().out
    for command in ("presets", "show", "solve", "sweep", *cli.SERVICE_COMMANDS):
        assert f"\n    {command} " in shown, command


def test_the_default_database_is_an_absolute_path_under_the_data_directory(monkeypatch, tmp_path):
    """Guards against the relative default (sqlite:///./var/damper.db) that made every command run
    outside the repository's root open an empty database of its own."""
    monkeypatch.delenv("DATABASE_URL", raising=False)
    monkeypatch.delenv("DATA_DIR", raising=False)
    assert default_data_dir() == ROOT / "var"  # tests run from a source checkout
    assert Settings().database_url == f"sqlite:///{ROOT / 'var' / 'damper.db'}"
    monkeypatch.setenv("DATA_DIR", str(tmp_path / "data"))
    assert Settings().database_url == f"sqlite:///{tmp_path / 'data' / 'damper.db'}"
    monkeypatch.setenv("DATABASE_URL", "sqlite:////elsewhere/x.db")
    assert Settings().database_url == "sqlite:////elsewhere/x.db"


@pytest.mark.parametrize(
    "url, words",
    [
        ("sqlite:///{tmp}/empty.db", "run `damper db upgrade` first"),
        ("postgresql+psycopg://nobody@127.0.0.1:1/none", "check DATABASE_URL"),
    ],
)
def test_a_database_that_cannot_be_used_is_one_line_naming_database_url(tmp_path, url, words):
    """Guards against `damper keys create` printing SQLAlchemy's traceback (run outside the
    repository's root, it met an empty ./var/damper.db)."""
    url = url.format(tmp=tmp_path)
    env = {**os.environ, "DATABASE_URL": url, "PYTHONPATH": str(ROOT)}
    done = subprocess.run(
        [sys.executable, "-m", "app.cli", "keys", "create", "--team", "t"],
        cwd=tmp_path,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == cli.EXIT_DATABASE
    assert done.stdout == "" and "Traceback" not in done.stderr
    (line,) = done.stderr.strip().splitlines()
    assert line.startswith(f"damper: error: the database at DATABASE_URL={url} cannot be used (")
    assert words in line
