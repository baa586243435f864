# Sourced by the scripts: make .venv with the exact versions of requirements-dev.lock (hashes checked),
# then the project itself (editable, no dependencies of its own to resolve). Reinstalls only when
# pyproject.toml or the lock is newer than the last install. scripts/lock rewrites the lock.
VENV="${VENV:-.venv}"
PYTHON="${PYTHON:-python3}"
if [ ! -x "$VENV/bin/python" ]; then
  "$PYTHON" -m venv "$VENV"
fi
if [ ! -f "$VENV/.installed" ] || [ pyproject.toml -nt "$VENV/.installed" ] || [ requirements-dev.lock -nt "$VENV/.installed" ]; then
  "$VENV/bin/python" -m pip install --quiet --upgrade pip
  "$VENV/bin/python" -m pip install --quiet --require-hashes -r requirements-dev.lock
  "$VENV/bin/python" -m pip install --quiet --no-deps -e .
  touch "$VENV/.installed"
fi
