"""The container files, checked by reading them (no Docker engine needed): docker-compose.yml and
the Dockerfile agree with each other and with the code they start."""

from __future__ import annotations

import importlib
import importlib.util
import json
import re
import shlex
import tomllib
from dataclasses import dataclass, field
from fnmatch import fnmatch
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
SERVICES = {"api", "worker", "migrate", "redis", "postgres"}
APP_SERVICES = ("api", "worker", "migrate")
API_COMMAND = ["uvicorn", "app.main:app", "--host", "0.0.0.0", "--port", "8000"]
API_PORT = 8000


# --- reading the files -----------------------------------------------------------------------


@dataclass
class Stage:
    base: str
    name: str | None
    instructions: list[tuple[str, str]] = field(default_factory=list)

    def all(self, keyword: str) -> list[str]:
        return [args for kw, args in self.instructions if kw == keyword]

    def last(self, keyword: str) -> str | None:
        found = self.all(keyword)
        return found[-1] if found else None


def dockerfile_stages(text: str) -> list[Stage]:
    """The stages of a Dockerfile, each with its (KEYWORD, arguments) in order."""
    logical, current = [], ""
    for raw in text.splitlines():
        line = raw.strip()
        if not current and (not line or line.startswith("#")):
            continue
        if current and line.startswith("#"):
            continue  # comment lines inside a continued instruction are dropped by Docker
        if line.endswith("\\"):
            current += line[:-1] + " "
            continue
        logical.append(current + line)
        current = ""
    stages: list[Stage] = []
    for line in logical:
        keyword, _, args = line.partition(" ")
        keyword, args = keyword.upper(), args.strip()
        if keyword == "FROM":
            parts = args.split()
            parts = [p for p in parts if not p.startswith("--platform")]
            name = parts[2] if len(parts) >= 3 and parts[1].upper() == "AS" else None
            stages.append(Stage(base=parts[0], name=name))
        elif stages:
            stages[-1].instructions.append((keyword, args))
    return stages


def exec_form(args: str) -> list[str]:
    """A CMD/ENTRYPOINT/HEALTHCHECK CMD argument as a list (JSON form, or split shell form)."""
    args = args.strip()
    return json.loads(args) if args.startswith("[") else shlex.split(args)


def env_of(stage: Stage) -> dict[str, str]:
    env: dict[str, str] = {}
    for args in stage.all("ENV"):
        for token in shlex.split(args):
            key, sep, value = token.partition("=")
            if sep:
                env[key] = value
    return env


def command_list(command) -> list[str]:
    return command if isinstance(command, list) else shlex.split(command)


def environment_of(service: dict) -> dict[str, str]:
    env = service.get("environment") or {}
    if isinstance(env, list):
        env = dict(item.partition("=")[::2] for item in env)
    return {str(k): str(v) for k, v in env.items()}


def healthcheck_command(healthcheck: dict) -> list[str]:
    test = healthcheck["test"]
    if isinstance(test, str):
        return ["CMD-SHELL", test]
    return list(test)


@pytest.fixture(scope="module")
def compose() -> dict:
    return yaml.safe_load((ROOT / "docker-compose.yml").read_text())


@pytest.fixture(scope="module")
def services(compose) -> dict:
    return compose["services"]


@pytest.fixture(scope="module")
def stages() -> list[Stage]:
    return dockerfile_stages((ROOT / "Dockerfile").read_text())


@pytest.fixture(scope="module")
def final(stages) -> Stage:
    return stages[-1]


@pytest.fixture(scope="module")
def pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text())


# --- docker-compose.yml ----------------------------------------------------------------------


def test_compose_has_exactly_the_five_services(services):
    assert set(services) == SERVICES, f"compose services are {sorted(services)}, expected {sorted(SERVICES)}"


@pytest.mark.parametrize("name", APP_SERVICES)
def test_app_services_run_the_image_built_from_the_dockerfile(services, name):
    service = services[name]
    build = service.get("build")
    assert build is not None, f"{name} has no build: it must run the image built from ./Dockerfile"
    context = build if isinstance(build, str) else build.get("context", ".")
    dockerfile = "Dockerfile" if isinstance(build, str) else build.get("dockerfile", "Dockerfile")
    assert Path(context) == Path("."), f"{name} builds from {context!r}, expected the repository root"
    assert (ROOT / context / dockerfile).is_file(), f"{name} builds from {dockerfile}, which does not exist"
    images = {services[s].get("image") for s in APP_SERVICES}
    assert len(images) == 1, f"api, worker and migrate must share one image name, found {images}"


def test_worker_runs_python_m_worker_which_exists(services):
    assert command_list(services["worker"]["command"]) == ["python", "-m", "worker"], (
        f"worker command is {services['worker']['command']!r}, expected python -m worker"
    )
    assert (ROOT / "worker" / "__main__.py").is_file(), "worker/__main__.py is missing"
    assert importlib.util.find_spec("worker.__main__") is not None, "worker.__main__ is not importable"


def test_worker_has_two_replicas(services):
    replicas = services["worker"].get("deploy", {}).get("replicas")
    assert replicas == 2, f"worker deploy.replicas is {replicas!r}, expected 2"


def test_api_command_and_port_agree_with_the_dockerfile(services, final):
    api = services["api"]
    command = command_list(api["command"]) if "command" in api else exec_form(final.last("CMD"))
    assert command == API_COMMAND, f"api runs {command}, expected {API_COMMAND}"
    assert exec_form(final.last("CMD")) == API_COMMAND, f"Dockerfile CMD is {final.last('CMD')}, expected {API_COMMAND}"
    published = [str(p) for p in api.get("ports", [])]
    assert any(p.split(":")[-1].split("/")[0] == str(API_PORT) for p in published), (
        f"api publishes {published}, expected container port {API_PORT}"
    )
    exposed = " ".join(final.all("EXPOSE")).split()
    assert str(API_PORT) in [e.split("/")[0] for e in exposed], f"Dockerfile EXPOSE {exposed}, expected {API_PORT}"


def test_app_main_has_the_asgi_app():
    from fastapi import FastAPI

    module = importlib.import_module("app.main")
    assert isinstance(getattr(module, "app", None), FastAPI), "app.main has no FastAPI attribute `app`"


def test_migrate_runs_damper_db_upgrade(services):
    assert command_list(services["migrate"]["command"]) == ["damper", "db", "upgrade"], (
        f"migrate command is {services['migrate']['command']!r}, expected damper db upgrade"
    )
    assert services["migrate"].get("restart", "no") == "no", "migrate runs once: it must not restart"


def test_damper_console_script_points_to_app_cli_main(pyproject):
    script = pyproject["project"]["scripts"].get("damper")
    assert script == "app.cli:main", f"pyproject [project.scripts] damper = {script!r}, expected app.cli:main"
    module, _, attr = script.partition(":")
    assert callable(getattr(importlib.import_module(module), attr)), f"{script} is not callable"


def test_app_cli_has_a_db_upgrade_command():
    from app import cli

    assert "db" in cli.SERVICE_COMMANDS, "app.cli.main does not route `db` to the service commands"
    args = cli._service_parser().parse_args(["db", "upgrade"])
    assert args.run is cli._db_upgrade, "`damper db upgrade` does not run app.cli._db_upgrade"


@pytest.mark.parametrize("name", APP_SERVICES)
def test_app_service_environment_is_made_of_settings_fields(services, name):
    from app.core.config import Settings

    fields = {f.lower() for f in Settings.model_fields}
    unknown = sorted(k for k in environment_of(services[name]) if k.lower() not in fields)
    assert not unknown, f"{name} sets {unknown}, which app.core.config.Settings does not read"


def test_app_services_use_postgres_and_redis(services):
    for name in APP_SERVICES:
        env = {k.upper(): v for k, v in environment_of(services[name]).items()}
        assert env.get("DATABASE_URL") == "postgresql+psycopg://damper:damper@postgres:5432/damper", (
            f"{name} DATABASE_URL is {env.get('DATABASE_URL')!r}"
        )
        assert env.get("REDIS_URL") == "redis://redis:6379/0", f"{name} REDIS_URL is {env.get('REDIS_URL')!r}"


@pytest.mark.parametrize("name", ["api", "worker"])
def test_api_and_worker_wait_for_healthy_stores_and_the_migration(services, name):
    depends = services[name].get("depends_on")
    assert isinstance(depends, dict), f"{name} depends_on must be the long form with conditions"
    expected = {"redis": "service_healthy", "postgres": "service_healthy", "migrate": "service_completed_successfully"}
    actual = {dep: (depends.get(dep) or {}).get("condition") for dep in expected}
    assert actual == expected, f"{name} depends_on conditions are {actual}, expected {expected}"


def test_migrate_waits_for_a_healthy_postgres(services):
    condition = (services["migrate"].get("depends_on") or {}).get("postgres", {}).get("condition")
    assert condition == "service_healthy", f"migrate depends on postgres with {condition!r}, expected service_healthy"


def test_redis_healthcheck_pings(services):
    assert services["redis"]["image"] == "redis:7-alpine"
    command = healthcheck_command(services["redis"]["healthcheck"])
    assert "redis-cli" in " ".join(command) and "ping" in command[-1], f"redis healthcheck is {command}"


def test_postgres_healthcheck_uses_pg_isready(services):
    assert services["postgres"]["image"] == "postgres:16-alpine"
    command = healthcheck_command(services["postgres"]["healthcheck"])
    assert "pg_isready" in " ".join(command), f"postgres healthcheck is {command}"


def test_postgres_credentials_match_database_url(services):
    env = environment_of(services["postgres"])
    url = environment_of(services["api"])["DATABASE_URL"]
    user, password, database = re.fullmatch(r"postgresql\+psycopg://([^:]+):([^@]+)@postgres:5432/(\w+)", url).groups()
    assert (env.get("POSTGRES_USER"), env.get("POSTGRES_PASSWORD"), env.get("POSTGRES_DB")) == (
        user,
        password,
        database,
    ), f"postgres environment {env} does not match DATABASE_URL {url}"


def test_api_healthcheck_hits_v1_health(services):
    command = healthcheck_command(services["api"]["healthcheck"])
    assert any(f":{API_PORT}/v1/health" in part for part in command), f"api healthcheck is {command}"


@pytest.mark.parametrize("name", ["worker", "migrate"])
def test_non_api_services_switch_off_the_image_healthcheck(services, name):
    # The image's HEALTHCHECK probes the API port; a worker or the migration would show unhealthy.
    healthcheck = services[name].get("healthcheck") or {}
    assert healthcheck.get("disable") is True, f"{name} must set healthcheck: disable: true"


def test_postgres_data_is_on_a_named_volume(compose, services):
    named = set(compose.get("volumes") or {})
    mounts = services["postgres"].get("volumes", [])
    sources = {
        str(m).split(":")[0] if isinstance(m, str) else m.get("source")
        for m in mounts
        if (str(m).split(":")[1] if isinstance(m, str) else m.get("target")) == "/var/lib/postgresql/data"
    }
    assert sources and sources <= named, (
        f"postgres data mounts {sources or 'nothing'} on /var/lib/postgresql/data; expected one of the named volumes "
        f"{sorted(named)}"
    )


# --- Dockerfile ------------------------------------------------------------------------------


def test_dockerfile_bases_are_python_311_slim(stages):
    names = {s.name for s in stages if s.name}
    external = [s.base for s in stages if s.base not in names]
    assert external and all(base == "python:3.11-slim" for base in external), (
        f"Dockerfile bases are {external}, expected python:3.11-slim"
    )


def test_dockerfile_runs_as_a_non_root_user(final):
    user = final.last("USER")
    assert user is not None, "the final stage has no USER: it would run as root"
    assert user.split(":")[0] not in ("root", "0"), f"the final stage runs as {user}"


def test_dockerfile_healthcheck_hits_v1_health_with_python(final):
    healthcheck = final.last("HEALTHCHECK")
    assert healthcheck is not None, "the final stage has no HEALTHCHECK"
    _, _, command = healthcheck.partition("CMD")
    command = exec_form(command)
    assert command[0] == "python", f"HEALTHCHECK runs {command[0]!r}; slim has no curl, use python"
    assert f":{API_PORT}/v1/health" in " ".join(command), f"HEALTHCHECK does not call /v1/health: {command}"


def test_dockerfile_environment(final):
    env = env_of(final)
    assert env.get("PYTHONUNBUFFERED") == "1", "ENV PYTHONUNBUFFERED=1 is missing"
    assert env.get("NUMBA_CACHE_DIR", "").startswith("/tmp/"), (
        "NUMBA_CACHE_DIR must be a writable directory (under /tmp): the installed package is read-only"
    )
    assert final.last("WORKDIR") == "/app", f"WORKDIR is {final.last('WORKDIR')}, expected /app"


def test_dockerfile_gives_numba_a_thread_safe_layer(final):
    # Without libgomp (absent from slim) numba uses "workqueue", which aborts the API process when
    # two requests solve at once; "threadsafe" makes a missing libgomp an error at the first solve.
    assert env_of(final).get("NUMBA_THREADING_LAYER") in ("threadsafe", "omp", "safe", "tbb"), (
        "set ENV NUMBA_THREADING_LAYER=threadsafe: the default falls back to the workqueue layer"
    )
    assert any("libgomp1" in run for run in final.all("RUN")), "the runtime stage must install libgomp1 (OpenMP)"


def test_dockerfile_installs_the_project_not_editable(stages):
    runs = [run for stage in stages for run in stage.all("RUN")]
    installs = [run for run in runs if re.search(r"pip install\b[^&;]*--no-cache-dir[^&;]*\s\.(\s|$)", run)]
    assert installs, f"no `pip install --no-cache-dir .` in {runs}"
    assert not any(re.search(r"pip install\b[^&;]*\s(-e|--editable)\b", run) for run in runs), "install is editable"


def test_dockerfile_copies_what_the_install_needs(stages):
    copied = set()
    for stage in stages:
        for args in stage.all("COPY"):
            parts = [p for p in shlex.split(args) if not p.startswith("--")]
            if any(a.startswith("--from") for a in shlex.split(args)):
                continue
            copied.update(Path(p).as_posix().rstrip("/") for p in parts[:-1])
    missing = {"pyproject.toml", "README.md", "app", "worker"} - copied
    assert not missing, f"the Dockerfile does not COPY {sorted(missing)} (pyproject's readme and packages)"


def _dockerignore_rules() -> list[tuple[bool, re.Pattern]]:
    rules = []
    for raw in (ROOT / ".dockerignore").read_text().splitlines():
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        negate = line.startswith("!")
        pattern = line.lstrip("!").strip().strip("/")
        regex = ""
        i = 0
        while i < len(pattern):
            if pattern.startswith("**/", i):
                regex += "(?:.*/)?"
                i += 3
            elif pattern.startswith("**", i):
                regex += ".*"
                i += 2
            elif pattern[i] == "*":
                regex += "[^/]*"
                i += 1
            elif pattern[i] == "?":
                regex += "[^/]"
                i += 1
            else:
                regex += re.escape(pattern[i])
                i += 1
        rules.append((negate, re.compile(regex + "$")))
    return rules


def dockerignored(path: str) -> bool:
    """Docker's rule: the last matching line decides; a line matching a parent folder matches."""
    parts = path.split("/")
    candidates = ["/".join(parts[:n]) for n in range(1, len(parts) + 1)]
    excluded = False
    for negate, regex in _dockerignore_rules():
        if any(regex.match(c) for c in candidates):
            excluded = not negate
    return excluded


def test_dockerignore_keeps_the_sources_and_drops_the_rest():
    needed = [
        "pyproject.toml",
        "README.md",
        "app/main.py",
        "app/storage/migrations/alembic.ini",
        "app/storage/migrations/script.py.mako",
        "worker/__main__.py",
    ]
    needed += [p.relative_to(ROOT).as_posix() for p in (ROOT / "app/storage/migrations/versions").glob("*.py")]
    dropped = [p for p in needed if dockerignored(p)]
    assert not dropped, f".dockerignore leaves out {dropped}, which the image needs"
    kept = [
        p
        for p in [
            ".git/config",
            ".venv/bin/python",
            "tests/conftest.py",
            "var/damper.db",
            "app/__pycache__/main.cpython-311.pyc",
            ".env",
        ]
        if not dockerignored(p)
    ]
    assert not kept, f".dockerignore lets {kept} into the build context"


def test_package_data_ships_every_migration_file(pyproject):
    # The image installs the project non-editable: Alembic's files must be package data.
    patterns = pyproject["tool"]["setuptools"]["package-data"].get("app.storage", [])
    base = ROOT / "app" / "storage"
    files = [
        p.relative_to(base).as_posix()
        for p in (base / "migrations").rglob("*")
        if p.is_file() and "__pycache__" not in p.parts
    ]
    unshipped = [
        f for f in files if not any(fnmatch(f, pattern) and f.count("/") == pattern.count("/") for pattern in patterns)
    ]
    assert not unshipped, f"pyproject package-data of app.storage {patterns} leaves out {unshipped}"


def test_the_image_and_the_venv_install_the_locked_versions(stages):
    """Both installs take the lock files' exact versions with their hashes, and each lock pins every
    dependency that pyproject.toml names (a dependency added without ./scripts/lock fails here)."""
    runs = [run for stage in stages for run in stage.all("RUN")]
    assert any(re.search(r"pip install\b[^&;]*--require-hashes[^&;]*-r requirements\.lock", run) for run in runs), runs
    assert any(re.search(r"pip install\b[^&;]*--no-deps[^&;]*\s\.(\s|$)", run) for run in runs), runs
    copied = {part for stage in stages for args in stage.all("COPY") for part in args.split()}
    assert "requirements.lock" in copied, "the Dockerfile does not COPY requirements.lock"
    venv = (ROOT / "scripts" / "venv.sh").read_text()
    assert re.search(r"pip install\b[^\n]*--require-hashes[^\n]*-r requirements-dev\.lock", venv), venv

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    for lock_name, names in (
        ("requirements.lock", project["dependencies"]),
        ("requirements-dev.lock", [d for extra in ("test", "dev") for d in project["optional-dependencies"][extra]]),
    ):
        lock = (ROOT / lock_name).read_text()
        pinned = {
            canonical(line.split("==")[0]) for line in lock.splitlines() if "==" in line and not line.startswith(" ")
        }
        wanted = {canonical(re.split(r"[\[<>=!~ ;]", spec, maxsplit=1)[0]) for spec in names}
        assert wanted <= pinned, f"{lock_name} lacks {sorted(wanted - pinned)}: run ./scripts/lock"
        unhashed = [
            line
            for line in lock.splitlines()
            if "==" in line and "--hash" not in line and not line.rstrip().endswith("\\")
        ]
        assert not unhashed, f"{lock_name} has pins without hashes: {unhashed[:3]}"


def canonical(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()
