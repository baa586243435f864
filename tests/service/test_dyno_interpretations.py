"""A stored dyno file read again with other options (issue 12, item 8): the bytes are stored once per
team and hash, each reading is a dyno file of its own, and correlations keep the reading they named.
Through the running service on both backends, and the migration that moved the bytes out of
``dyno_files``, from a database made at the revision before it."""

from __future__ import annotations

import json

import pytest
from sqlalchemy import text

from app.physics import AdjusterSettings, preset_data
from app.storage import repo
from app.storage.db import get_engine, session_scope
from tests.dyno.direction_samples import sample

from .live import POSTGRES_URL, _database, postgres_reachable
from .test_api import wait
from .test_dyno_api import PRESET, slider_crank_log, upload


def _log(seed: int) -> bytes:
    """A 1.6 Hz slider-crank log, force in N with the gas force in it; each seed its own bytes."""
    return slider_crank_log(preset_data(PRESET), AdjusterSettings(), 1.6, cycles=5, seed=seed)


def _reread(client, file_id: str, **options):
    return client.post(f"/v1/dyno-files/{file_id}/interpretations", json=options)


def _interpretations(client, file_id: str) -> list[dict]:
    response = client.get(f"/v1/dyno-files/{file_id}/interpretations")
    assert response.status_code == 200, response.text
    return response.json()["items"]


def _static_force_n(body: dict) -> float:
    return body["characterisation"]["static_friction"]["static_force_n"]


def _team_id(stack, team: str) -> str:
    with session_scope(stack.env["DATABASE_URL"], write=False) as session:
        found = repo.team_for_key(session, stack.key(team))
        assert found is not None
        return found.id


def _stored_bytes(stack, team: str, sha256: str) -> int:
    """How many copies of these bytes the team's database holds."""
    with session_scope(stack.env["DATABASE_URL"], write=False) as session:
        return session.execute(
            text("SELECT COUNT(*) FROM dyno_contents WHERE team_id = :team AND content_sha256 = :sha"),
            {"team": _team_id(stack, team), "sha": sha256},
        ).scalar_one()


def test_a_stored_file_read_again_with_other_options_is_a_new_dyno_file(stack):
    content = _log(seed=11)
    with stack.client("reread-a") as client:
        first = upload(client, "ccdb_1p6hz.csv", content).json()
        assert first["interpretation_of"] is None
        assert first["hints"]["force_positive"] == "auto" and first["hints"]["scale"] is None

        # the rig's load cell read at half its gain: the same bytes, another reading
        halved = _reread(client, first["id"], scale={"force": 0.5})
        assert halved.status_code == 201, halved.text
        body = halved.json()
        assert halved.headers["location"] == f"/v1/dyno-files/{body['id']}" and body["id"] != first["id"]
        assert body["interpretation_of"] == first["id"]
        assert body["hints"]["scale"] == {"force": 0.5}
        assert (body["filename"], body["content_sha256"], body["size_bytes"]) == (
            first["filename"],
            first["content_sha256"],
            first["size_bytes"],
        )
        # every force of the reading is halved, so is the static (gas) force estimated from them
        assert _static_force_n(body) == pytest.approx(0.5 * _static_force_n(first), rel=1e-12)
        assert client.get(f"/v1/dyno-files/{body['id']}").json() == body
        assert client.get(f"/v1/dyno-files/{body['id']}/content").content == content

        listed = _interpretations(client, body["id"])
        assert [i["id"] for i in listed] == [first["id"], body["id"]]
        assert [i["interpretation_of"] for i in listed] == [None, first["id"]]
        assert listed == _interpretations(client, first["id"])
        assert {f["id"] for f in client.get("/v1/dyno-files").json()["items"]} == {first["id"], body["id"]}
        assert _stored_bytes(stack, "reread-a", first["content_sha256"]) == 1


def test_the_same_options_again_are_a_duplicate_naming_the_interpretation(stack):
    with stack.client("reread-b") as client:
        first = upload(client, "log.csv", _log(seed=12)).json()
        scaled = _reread(client, first["id"], scale={"force": 2.0}).json()

        again = _reread(client, first["id"], scale={"force": 2})  # 2 and 2.0 are one factor
        assert again.status_code == 409, again.text
        assert again.json()["existing_id"] == scaled["id"]
        assert again.json()["location"] == f"/v1/dyno-files/{scaled['id']}"
        assert scaled["id"] in again.json()["detail"]

        # the defaults written out are the options the upload was read with
        defaults = _reread(client, scaled["id"], sign_convention="auto", force_positive="auto", columns=None)
        assert defaults.status_code == 409 and defaults.json()["existing_id"] == first["id"]

        # sign_convention is the older name of force_positive: the same reading under either name
        old_name = _reread(client, first["id"], sign_convention="compression_positive")
        assert old_name.status_code == 201, old_name.text
        new_name = _reread(client, first["id"], force_positive="compression")
        assert new_name.status_code == 409 and new_name.json()["existing_id"] == old_name.json()["id"]
        assert len(_interpretations(client, first["id"])) == 3


def test_an_upload_of_stored_bytes_with_other_options_is_an_interpretation_of_them(stack):
    """Once a 409 whatever the options; now only with the same options."""
    log = sample(1.6, "extension", "compression")  # a rig whose position grows as the rod comes out
    content = log.text.encode()
    with stack.client("reread-c") as client:
        detected = upload(client, "inverted.csv", content)
        assert detected.status_code == 201, detected.text
        first = detected.json()
        same = upload(client, "inverted again.csv", content)
        assert same.status_code == 409 and same.json()["existing_id"] == first["id"]

        given = upload(client, "inverted, told.csv", content, position_increases="extension")
        assert given.status_code == 201, given.text
        body = given.json()
        assert body["interpretation_of"] == first["id"] and body["filename"] == "inverted, told.csv"
        assert body["hints"]["position_increases"] == "extension"
        assert body["detected"]["direction"]["position_increases"]["source"] == "hint"
        assert first["detected"]["direction"]["position_increases"]["source"] == "detected"
        told_again = upload(client, "x.csv", content, position_increases="extension")
        assert told_again.status_code == 409 and told_again.json()["existing_id"] == body["id"]

        # a JSON re-read and a form upload with the same options are one reading
        by_json = _reread(client, first["id"], position_increases="extension")
        assert by_json.status_code == 409 and by_json.json()["existing_id"] == body["id"]
        assert _stored_bytes(stack, "reread-c", first["content_sha256"]) == 1


@pytest.mark.parametrize(
    ("options", "loc"),
    [
        ({"time_unit": "h"}, ["body", "time_unit"]),
        ({"sign_convention": "compression_positive", "force_positive": "extension"}, ["body", "force_positive"]),
        ({"units": {"force": "parsec"}}, ["body", "units"]),
        ({"scale": {"force": 0}}, ["body", "scale"]),
        ({"columns": {"speed": 2}}, ["body", "columns", "speed"]),
        ({"sample_rate_hz": 1e9}, ["body", "sample_rate_hz"]),
        ({"sample_rate_hz": -500}, ["body", "sample_rate_hz"]),
        ({"timeunit": "ms"}, ["body", "timeunit"]),
    ],
)
def test_a_bad_option_answers_422_naming_its_field_and_stores_nothing(stack, options, loc):
    with stack.client("reread-d") as client:
        files = client.get("/v1/dyno-files").json()["items"]
        file_id = files[0]["id"] if files else upload(client, "log.csv", _log(seed=13)).json()["id"]
        response = _reread(client, file_id, **options)
        assert response.status_code == 422, response.text
        assert response.json()["errors"][0]["loc"][: len(loc)] == loc
        assert len(_interpretations(client, file_id)) == 1


def test_a_non_finite_option_is_refused_before_any_reading(stack):
    with stack.client("reread-d") as client:
        files = client.get("/v1/dyno-files").json()["items"]
        file_id = files[0]["id"] if files else upload(client, "log.csv", _log(seed=13)).json()["id"]
        body = '{"offset": {"force": NaN}}'
        response = client.post(
            f"/v1/dyno-files/{file_id}/interpretations", content=body, headers={"Content-Type": "application/json"}
        )
        assert response.status_code == 422, response.text
        assert response.json()["errors"][0]["loc"] == ["body", "offset", "force"]


@pytest.mark.parametrize(
    ("options", "line", "column"),
    [
        ({"columns": {"force": 7}}, 4, 7),  # the names row is line 4 of three columns
        ({"columns": {"position": "Time [s]", "time": "Position [mm]"}}, 4, 2),  # mm is no time unit
    ],
)
def test_options_that_cannot_read_the_file_answer_422_naming_line_and_column(stack, options, line, column):
    with stack.client("reread-e") as client:
        files = client.get("/v1/dyno-files").json()["items"]
        file_id = files[0]["id"] if files else upload(client, "log.csv", _log(seed=14)).json()["id"]
        response = _reread(client, file_id, **options)
        assert response.status_code == 422, response.text
        problem = response.json()
        assert (problem["line"], problem["column"]) == (line, column)
        assert f"line {line}" in problem["detail"]
        assert len(_interpretations(client, file_id)) == 1


def test_unknown_file_and_another_teams_file_are_404(stack):
    with stack.client("reread-f") as owner, stack.client("reread-g") as other:
        file_id = upload(owner, "log.csv", _log(seed=15)).json()["id"]
        assert _reread(owner, "0" * 32, scale={"force": 2.0}).status_code == 404
        assert _reread(other, file_id, scale={"force": 2.0}).status_code == 404
        assert other.get(f"/v1/dyno-files/{file_id}/interpretations").status_code == 404
        assert len(_interpretations(owner, file_id)) == 1


def test_correlations_keep_the_interpretation_they_named(stack):
    content = _log(seed=16)
    correlate = {"damper": {"preset": PRESET}, "effects": {"inertia": False}}
    with stack.client("reread-h") as client:
        a = upload(client, "ccdb.csv", content).json()
        on_a = wait(
            client, client.post("/v1/correlations", json={"dyno_file_id": a["id"], **correlate}).json()["id"], 90
        )
        assert on_a["status"] == "succeeded", on_a
        before = client.get(f"/v1/correlations/{on_a['id']}").json()

        b = _reread(client, a["id"], scale={"force": 0.5}).json()
        on_b = wait(
            client, client.post("/v1/correlations", json={"dyno_file_id": b["id"], **correlate}).json()["id"], 90
        )
        assert on_b["status"] == "succeeded", on_b
        result_b = client.get(f"/v1/correlations/{on_b['id']}").json()
        # the worker read B's bytes with B's options: half the measured force, far from the model
        assert result_b["measured_static_force_n"] == pytest.approx(0.5 * before["measured_static_force_n"], rel=1e-12)
        assert result_b["overall"]["rmse_n"] > 5 * before["overall"]["rmse_n"]

        after = client.get(f"/v1/correlations/{on_a['id']}").json()
        assert after == before and after["provenance"]["dyno_file_id"] == a["id"]
        report = client.get(f"/v1/correlations/{on_a['id']}/report")
        assert report.status_code == 200 and a["id"] in report.text and b["id"] not in report.text
        listed = client.get("/v1/correlations", params={"dyno_file_id": a["id"]}).json()["items"]
        assert [c["id"] for c in listed] == [on_a["id"]]

        assert client.delete(f"/v1/dyno-files/{b['id']}").status_code == 204
        assert client.get(f"/v1/dyno-files/{a['id']}").json() == a
        assert client.get(f"/v1/dyno-files/{a['id']}/content").content == content
        assert client.get(f"/v1/correlations/{on_a['id']}").json() == before
        again = client.post("/v1/correlations", json={"dyno_file_id": a["id"], **correlate}).json()
        again = wait(client, again["id"], 90)
        assert again["status"] == "succeeded", again
        assert client.get(f"/v1/correlations/{again['id']}").json()["overall"] == before["overall"]


def test_the_bytes_stay_while_an_interpretation_reads_them(stack):
    content = _log(seed=17)
    with stack.client("reread-i") as client:
        a = upload(client, "ccdb.csv", content).json()
        b = _reread(client, a["id"], scale={"force": 0.5}).json()
        c = _reread(client, a["id"], scale={"force": 2.0}).json()
        sha = a["content_sha256"]

        # the oldest goes: the next oldest takes its place, the bytes stay
        assert client.delete(f"/v1/dyno-files/{a['id']}").status_code == 204
        assert client.get(f"/v1/dyno-files/{b['id']}/content").content == content
        assert [(i["id"], i["interpretation_of"]) for i in _interpretations(client, c["id"])] == [
            (b["id"], None),
            (c["id"], b["id"]),
        ]
        assert client.get(f"/v1/dyno-files/{b['id']}").json()["interpretation_of"] is None
        assert _stored_bytes(stack, "reread-i", sha) == 1

        # A's options are free again: an upload with them reads the stored bytes, linked to B
        readded = upload(client, "ccdb.csv", content)
        assert readded.status_code == 201, readded.text
        assert readded.json()["interpretation_of"] == b["id"]
        assert _static_force_n(readded.json()) == pytest.approx(_static_force_n(a), rel=1e-12)

        for file_id in (b["id"], readded.json()["id"]):
            assert client.delete(f"/v1/dyno-files/{file_id}").status_code == 204
        assert _stored_bytes(stack, "reread-i", sha) == 1
        assert client.delete(f"/v1/dyno-files/{c['id']}").status_code == 204
        assert _stored_bytes(stack, "reread-i", sha) == 0
        assert client.get(f"/v1/dyno-files/{c['id']}/interpretations").status_code == 404
        fresh = upload(client, "ccdb.csv", content).json()
        assert fresh["interpretation_of"] is None and _stored_bytes(stack, "reread-i", sha) == 1


def test_the_bytes_of_two_teams_are_their_own(stack):
    content = _log(seed=18)
    with stack.client("reread-j") as one, stack.client("reread-k") as two:
        mine = upload(one, "log.csv", content).json()
        theirs = upload(two, "log.csv", content)
        assert theirs.status_code == 201 and theirs.json()["interpretation_of"] is None
        assert one.delete(f"/v1/dyno-files/{mine['id']}").status_code == 204
        assert two.get(f"/v1/dyno-files/{theirs.json()['id']}/content").content == content


def test_the_same_new_bytes_uploaded_at_once_are_stored_once(stack):
    """Two uploads of bytes the team does not have yet, parsed side by side: with other options
    both are read and share one copy; with the same options one is the other's duplicate."""
    from concurrent.futures import ThreadPoolExecutor

    def both(team: str, content: bytes, options: list[dict]) -> list:
        with stack.client(team) as first, stack.client(team) as second, ThreadPoolExecutor(2) as pool:
            return list(pool.map(lambda c, o: upload(c, "log.csv", content, **o), [first, second], options))

    content = _log(seed=19)
    other = both("reread-l", content, [{}, {"position_increases": "compression"}])
    assert [r.status_code for r in other] == [201, 201], [r.text for r in other]
    ids = {r.json()["id"] for r in other}
    assert {r.json()["interpretation_of"] for r in other} - ids == {None}  # one names the other
    assert _stored_bytes(stack, "reread-l", other[0].json()["content_sha256"]) == 1

    same = both("reread-m", content, [{}, {}])
    assert sorted(r.status_code for r in same) == [201, 409], [r.text for r in same]
    created, duplicate = sorted(same, key=lambda r: r.status_code)
    assert duplicate.json()["existing_id"] == created.json()["id"]
    assert _stored_bytes(stack, "reread-m", created.json()["content_sha256"]) == 1


def test_a_stored_file_over_a_lowered_upload_bound_is_not_read_again(tmp_path):
    """MAX_UPLOAD_BYTES lowered after the upload: the stored bytes are refused before they are
    loaded or a reader is asked (no pool is given: using one would fail)."""
    from app.core.config import Settings
    from app.services.dyno import reinterpret_dyno_file
    from app.services.problems import PayloadTooLarge
    from app.storage.migrate import upgrade

    url = f"sqlite:///{tmp_path / 'damper.db'}"
    upgrade(url)
    content = _log(seed=20)
    with session_scope(url) as session:
        team = repo.team_for_key(session, repo.create_api_key(session, "alpha")).id
        file_id = repo.create_dyno_file(session, team, "log.csv", content, {}, {"kind": "time_series"}).id
    settings = Settings(database_url=url, max_upload_bytes=len(content) - 1)
    with pytest.raises(PayloadTooLarge) as refused:
        reinterpret_dyno_file(settings, None, team, file_id, {"scale": {"force": 2.0}})  # type: ignore[arg-type]
    assert refused.value.extra["limit"] == "MAX_UPLOAD_BYTES" and str(len(content)) in str(refused.value)


# --- the migration, from a database made at the revision before it --------------------------------


@pytest.fixture(params=["sqlite", pytest.param("postgresql", marks=pytest.mark.postgres)])
def database_url(request, tmp_path):
    if request.param == "postgresql" and not postgres_reachable():
        pytest.skip(f"no PostgreSQL at {POSTGRES_URL}")
    url, drop = _database(request.param, tmp_path)
    yield url
    get_engine(url).dispose()
    drop()


def test_the_migration_moves_the_bytes_without_loss_and_back(database_url):
    from alembic import command

    from app.storage.migrate import alembic_config, upgrade

    upgrade(database_url, "0005")
    engine = get_engine(database_url)
    stored = bytes(range(256)) * 40 + b"\x00\r\n\xff"  # every byte value, NULs and a CR LF among them
    hints = {"sign_convention": "auto", "force_unit": "lbf"}
    with engine.begin() as connection:
        connection.execute(text("INSERT INTO teams (id, name, created_at) VALUES ('t' , 'alpha', CURRENT_TIMESTAMP)"))
        connection.execute(
            text(
                "INSERT INTO dyno_files (id, team_id, filename, content_sha256, size_bytes, content, hints, summary, "
                "created_at) VALUES ('f1', 't', 'old.csv', :sha, :size, :content, :hints, :summary, CURRENT_TIMESTAMP)"
            ),
            {
                "sha": repo.sha256_hex(stored),
                "size": len(stored),
                "content": stored,
                "hints": json.dumps(hints),
                "summary": json.dumps({"kind": "time_series", "samples": 3}),
            },
        )

    upgrade(database_url)
    with session_scope(database_url) as session:
        row = repo.get_dyno_file(session, "t", "f1")
        assert row is not None and row.interpretation_of is None and row.hints == hints
        assert repo.dyno_content_bytes(session, row.content_id) == stored
        assert repo.find_dyno_content(session, "t", repo.sha256_hex(stored)).id == row.content_id
        # the old one-row-per-hash constraint is gone: a second reading of the same bytes fits
        second = repo.create_dyno_file(session, "t", "old.csv", stored, {}, {"kind": "time_series", "samples": 3})
        assert second.content_id == row.content_id and second.interpretation_of == "f1"

    with pytest.raises(RuntimeError, match="1 dyno file"):
        command.downgrade(alembic_config(database_url), "0005")
    with session_scope(database_url) as session:
        repo.delete_dyno_file(session, repo.get_dyno_file(session, "t", second.id))
    command.downgrade(alembic_config(database_url), "0005")
    with engine.connect() as connection:
        back = connection.execute(text("SELECT id, content FROM dyno_files")).all()
    assert [(r[0], bytes(r[1])) for r in back] == [("f1", stored)]
