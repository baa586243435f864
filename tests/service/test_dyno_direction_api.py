"""The direction options of a dyno upload, through the running service."""

from __future__ import annotations

from tests.dyno.direction_samples import sample

from .test_dyno_api import upload


def test_position_direction_is_detected_and_can_be_given_on_upload(stack):
    log = sample(1.6, "extension", "compression")
    with stack.client("dyno-direction") as client:
        detected = upload(client, "inverted.csv", log.text.encode())
        assert detected.status_code == 201, detected.text
        body = detected.json()
        assert body["detected"]["direction"]["position_increases"]["value"] == "extension"
        assert body["detected"]["direction"]["position_increases"]["source"] == "detected"
        assert body["characterisation"]["static_friction"]["static_force_n"] > 0
        client.delete(f"/v1/dyno-files/{body['id']}")

        given = upload(client, "inverted.csv", log.text.encode(), position_increases="extension")
        assert given.status_code == 201, given.text
        direction = given.json()["detected"]["direction"]
        assert direction["position_increases"] == {
            "value": "extension",
            "source": "hint",
            "evidence": "position_increases='extension'",
            "applied": "position negated",
        }
        assert given.json()["detected"]["warnings"] == []

        both = upload(client, "other.csv", b"x", sign_convention="compression_positive", force_positive="extension")
        assert both.status_code == 422
        problem = both.json()
        assert problem["errors"][0]["loc"] == ["body", "force_positive"]
        assert "sign_convention='compression_positive' and force_positive='extension'" in problem["detail"]
        assert [f["id"] for f in client.get("/v1/dyno-files").json()["items"]] == [given.json()["id"]]
