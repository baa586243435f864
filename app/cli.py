"""The `damper` console script. Physics commands (presets, show, solve, sweep) and `export` need
nothing but the physics core; `db upgrade`, `keys create` and `openapi write` act on the service."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

SERVICE_COMMANDS = {
    "db": "database schema: `db upgrade` applies the migrations to DATABASE_URL",
    "keys": "API keys of the teams: `keys create --team T`, `keys list`, `keys revoke KEY`",
    "openapi": "the OpenAPI document: `openapi write [--output PATH]`",
}
EXPORT_COMMANDS = {
    "export": "a damper's force-velocity characteristic per setting: `export adams` (.dpr) or `export csv`",
}
EXIT_DATABASE = 3
"""Exit status of a service command whose database cannot be used as it is."""


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv in ([], ["-h"], ["--help"]):
        print(full_help())
        return 0 if argv else 2
    if argv[0] in EXPORT_COMMANDS:
        from app.core.version import MODEL_VERSION
        from app.exports.cli import main as export_main

        return export_main(argv[1:], model_version=MODEL_VERSION)
    if argv[0] not in SERVICE_COMMANDS:
        from app.physics.cli import main as physics_main

        return physics_main(argv)
    from app.storage.db import UNUSABLE_DATABASE

    args = _service_parser().parse_args(argv)
    try:
        code: int = args.run(args)  # the subcommand's function, set by _service_parser
        return code
    except UNUSABLE_DATABASE as exc:
        return _database_error(exc)


def full_help() -> str:
    """The physics commands' help, then the service commands: `damper --help` names every command."""
    from app.physics.cli import build_parser

    lines = [build_parser().format_help().rstrip(), "", "export commands (see `damper export --help`):"]
    lines += [f"    {name:<9} {text}" for name, text in EXPORT_COMMANDS.items()]
    lines += ["", "service commands (see `damper COMMAND --help`):"]
    lines += [f"    {name:<9} {text}" for name, text in SERVICE_COMMANDS.items()]
    return "\n".join(lines)


def _database_error(exc: Exception) -> int:
    """One line naming DATABASE_URL and what to do, instead of SQLAlchemy's traceback."""
    from app.core.config import get_settings

    url = get_settings().database_url
    reason = str(getattr(exc, "orig", None) or exc).strip().splitlines()[0]
    hint = (
        "run `damper db upgrade` first, or set DATABASE_URL to the service's database"
        if "no such table" in reason or "does not exist" in reason
        else "check DATABASE_URL (and that the database server is running)"
    )
    print(f"damper: error: the database at DATABASE_URL={url} cannot be used ({reason}): {hint}", file=sys.stderr)
    return EXIT_DATABASE


def _service_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="damper", description="Service administration.")
    commands = parser.add_subparsers(dest="command", required=True)
    db = commands.add_parser("db", help=SERVICE_COMMANDS["db"]).add_subparsers(dest="action", required=True)
    db.add_parser("upgrade", help="apply the migrations (DATABASE_URL)").set_defaults(run=_db_upgrade)
    keys = commands.add_parser("keys", help=SERVICE_COMMANDS["keys"]).add_subparsers(dest="action", required=True)
    create = keys.add_parser("create", help="print a new API key for a team, alone on its last line")
    create.add_argument("--team", required=True, help="team name (created if new)")
    create.set_defaults(run=_keys_create)
    revoke = keys.add_parser("revoke", help="revoke a key (the API stops taking it within API_KEY_CACHE_S)")
    revoke.add_argument("key", help="the key, or its first 12 characters as `keys list` shows them")
    revoke.set_defaults(run=_keys_revoke)
    keys.add_parser("list", help="every key: prefix, team, created, revoked").set_defaults(run=_keys_list)
    spec = commands.add_parser("openapi", help=SERVICE_COMMANDS["openapi"]).add_subparsers(dest="action", required=True)
    write = spec.add_parser("write", help="write the OpenAPI document")
    write.add_argument("--output", default="openapi/openapi.json")
    write.set_defaults(run=_openapi_write)
    return parser


def _db_upgrade(args: argparse.Namespace) -> int:
    from app.core.config import get_settings
    from app.storage.migrate import upgrade

    upgrade(get_settings().database_url)
    print("database is at the latest schema")
    return 0


def _keys_create(args: argparse.Namespace) -> int:
    from app.core.config import get_settings
    from app.storage import repo
    from app.storage.db import session_scope

    with session_scope(get_settings().database_url) as session:
        key = repo.create_api_key(session, args.team)
    print(f"new API key for team {args.team!r} (shown once; only its hash is stored):")
    print(key)
    return 0


def _keys_revoke(args: argparse.Namespace) -> int:
    from app.core.config import get_settings
    from app.storage import repo
    from app.storage.db import session_scope

    with session_scope(get_settings().database_url) as session:
        revoked = repo.revoke_api_key(session, args.key)
    if revoked == 0:
        print(f"damper: no live key starts with {args.key[:12]!r}", file=sys.stderr)
        return 2
    print(f"revoked {revoked} key(s) starting with {args.key[:12]!r}")
    return 0


def _keys_list(args: argparse.Namespace) -> int:
    from app.core.config import get_settings
    from app.storage import repo
    from app.storage.db import session_scope

    with session_scope(get_settings().database_url, write=False) as session:
        for prefix, team, created, revoked in repo.list_api_keys(session):
            print(
                f"{prefix}  {team}  created {created:%Y-%m-%d %H:%M}  "
                f"{'revoked ' + format(revoked, '%Y-%m-%d %H:%M') if revoked else 'live'}"
            )
    return 0


def openapi_document() -> dict[str, Any]:
    from app.main import create_app

    return create_app(run_reaper=False).openapi()


def _openapi_write(args: argparse.Namespace) -> int:
    path = Path(args.output)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(openapi_document(), indent=2, sort_keys=True) + "\n")
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
