"""Finding jobs again without their ids (issue 14, item 6): the team's jobs by kind, status and
damper, each with its result's link; another team sees none of them; a filter outside its values
answers 422 naming it."""

from __future__ import annotations

from app.physics import preset_data

from .test_api import PRESET, wait

MOTION = {"kind": "sine", "amplitude_m": 0.01, "frequency_hz": 2.0, "cycles": 1, "steps_per_cycle": 200}


def test_jobs_are_listed_by_kind_status_and_damper(stack):
    with stack.client("lists-a") as client:
        damper = client.post("/v1/dampers", json={"name": "listed", "parameters": preset_data(PRESET)})
        assert damper.status_code == 201, damper.text
        saved = damper.json()["id"]
        by_preset = client.post("/v1/simulations", json={"damper": {"preset": PRESET}, "motion": MOTION}).json()
        by_saved = client.post("/v1/simulations", json={"damper": {"id": saved}, "motion": MOTION}).json()
        done = [wait(client, job["id"]) for job in (by_preset, by_saved)]
        everything = client.get("/v1/jobs").json()
        simulations = client.get("/v1/jobs", params={"kind": "simulation", "status": "succeeded"}).json()["items"]
        of_saved = client.get("/v1/jobs", params={"damper_id": saved}).json()["items"]
        of_preset = client.get("/v1/jobs", params={"preset": PRESET}).json()["items"]
        failed = client.get("/v1/jobs", params={"status": "failed"}).json()["items"]
        paged = client.get("/v1/jobs", params={"limit": 1, "offset": 1}).json()
        bad_kind = client.get("/v1/jobs", params={"kind": "simulations"})
        bad_status = client.get("/v1/jobs", params={"status": "done"})
    with stack.client("lists-b") as other:
        theirs = other.get("/v1/jobs").json()["items"]
    assert [d["status"] for d in done] == ["succeeded", "succeeded"]
    ids = [by_preset["id"], by_saved["id"]]
    assert [j["id"] for j in everything["items"]] == ids  # oldest first
    assert [j["id"] for j in simulations] == ids
    assert [j["id"] for j in of_saved] == [by_saved["id"]] and of_saved[0]["damper"]["id"] == saved
    assert [j["id"] for j in of_preset] == [by_preset["id"]]
    assert failed == [] and theirs == []
    assert [j["id"] for j in paged["items"]] == [by_saved["id"]] and (paged["limit"], paged["offset"]) == (1, 1)
    assert everything["items"][0]["links"] == {
        "self": f"/v1/jobs/{by_preset['id']}",
        "result": f"/v1/simulations/{by_preset['id']}/result",
    }
    for answer, field in ((bad_kind, "kind"), (bad_status, "status")):
        assert answer.status_code == 422 and field in answer.text
