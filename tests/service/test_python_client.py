"""The generated Python client (openapi/python-client/, made by `scripts/client`) against the live
stack, through the client alone: presets, a solve checked against the physics core, a dyno upload
and its summary, problem responses parsed into their fields; and the committed client is exactly
what the pinned generator makes of the committed OpenAPI document."""

from __future__ import annotations

import filecmp
import importlib.metadata
import os
import subprocess
import sys
import tempfile
import time
from io import BytesIO
from pathlib import Path

import httpx
import numpy as np
import pytest
import yaml

from app.core.read_limits import DEFAULT_LIMITS
from app.physics import AdjusterSettings, SineMotion, load_preset, preset_data, preset_names, simulate
from app.services.uploads import dyno_summary

from .test_dyno_api import slider_crank_log

ROOT = Path(__file__).resolve().parents[2]
CLIENT = ROOT / "openapi" / "python-client"
CONFIG = ROOT / "openapi" / "client-config.yaml"
DOCUMENT = ROOT / "openapi" / "openapi.json"

# The client is imported from the repository's own tree rather than installed by the test extra: an
# extra cannot name a path relative to the project, and this way the test drives the committed code,
# never a stale installed copy of it.
if str(CLIENT) not in sys.path:
    sys.path.append(str(CLIENT))

from damper_client import AuthenticatedClient  # noqa: E402
from damper_client import models as api  # noqa: E402
from damper_client.api.dyno_files import get_dyno_file, upload_dyno_file  # noqa: E402
from damper_client.api.jobs import get_job  # noqa: E402
from damper_client.api.presets import list_presets  # noqa: E402
from damper_client.api.simulations import create_simulation, get_simulation_result  # noqa: E402
from damper_client.types import UNSET, File  # noqa: E402

PRESET = "cane-creek-double-barrel"
MOTION = {"amplitude_m": 0.013, "frequency_hz": 3.2, "steps_per_cycle": 200}
ENDED = {api.JobOutStatus.SUCCEEDED, api.JobOutStatus.FAILED, api.JobOutStatus.CANCELED}
PROBLEM_JSON = "application/problem+json"


@pytest.fixture
def client(stack):
    """A client of a team of its own (its uploads meet no other test's as duplicates); an answer
    the document does not list raises instead of parsing to None."""
    with AuthenticatedClient(
        base_url=stack.base_url,
        token=stack.key("python-client"),
        timeout=httpx.Timeout(60.0),
        raise_on_unexpected_status=True,
    ) as client:
        yield client


def test_presets_are_listed(client):
    response = list_presets.sync_detailed(client=client)
    assert response.status_code == 200
    assert all(isinstance(p, api.PresetSummary) for p in response.parsed)
    assert [p.name for p in response.parsed] == preset_names()
    assert {p.name: p.architecture for p in response.parsed} == {
        name: preset_data(name)["architecture"] for name in preset_names()
    }


def test_a_solve_through_the_client_matches_the_physics_core(client):
    body = api.SimulationCreate(
        damper=api.PresetRef(preset=PRESET),
        motion=api.SineMotion(**MOTION),
        settings=api.AdjusterSettings(hs_compression_turns=3),
    )
    created = create_simulation.sync_detailed(client=client, body=body)
    assert created.status_code == 202, created.content
    job = created.parsed
    assert isinstance(job, api.JobOut) and created.headers["location"] == f"/v1/jobs/{job.id}"

    deadline = time.monotonic() + 60
    while job.status not in ENDED and time.monotonic() < deadline:
        job = get_job.sync(job.id, client=client, wait=10.0)
    assert job.status == api.JobOutStatus.SUCCEEDED, job.error
    assert job.progress == 1.0 and job.finished_at >= job.started_at >= job.created_at
    assert job.links["result"] == f"/v1/simulations/{job.id}/result"

    result = get_simulation_result.sync(job.id, client=client)
    assert isinstance(result, api.SimulationResultOut) and result.job_id == job.id
    local = simulate(load_preset(PRESET), AdjusterSettings(hs_compression_turns=3), SineMotion(**MOTION))
    np.testing.assert_allclose(result.arrays["force_n"], local.force_n, rtol=1e-12)
    assert result.summary["peak_compression_force_n"] == pytest.approx(
        local.summary["peak_compression_force_n"], rel=1e-12
    )
    assert result.provenance.inputs["settings"]["hs_compression_turns"] == 3

    # the CSV alternative, which the operation functions cannot parse, through the client's own httpx
    # client (as the README says): same auth, same base URL
    as_csv = client.get_httpx_client().get(job.links["result"], params={"format": "csv"})
    assert as_csv.status_code == 200 and as_csv.headers["content-type"].startswith("text/csv")
    rows = [line for line in as_csv.text.splitlines() if line and not line.startswith("#")]
    assert len(rows) == 1 + MOTION["steps_per_cycle"]  # names row + one per step


def test_a_dyno_upload_and_its_summary(client):
    content = slider_crank_log(preset_data(PRESET), AdjusterSettings(), 0.8, cycles=5)
    upload = api.DynoFileUpload(
        file=File(payload=BytesIO(content), file_name="ccdb_0p8hz.csv", mime_type="text/csv"),
        position_unit=api.DynoFileUploadPositionUnit.MM,
    )
    created = upload_dyno_file.sync_detailed(client=client, body=upload)
    assert created.status_code == 201, created.content
    assert isinstance(created.parsed, api.DynoFileOut)
    assert created.headers["location"] == f"/v1/dyno-files/{created.parsed.id}"

    stored = get_dyno_file.sync(created.parsed.id, client=client)
    assert isinstance(stored, api.DynoFileOut)
    assert stored.kind == api.DynoFileOutKind.TIME_SERIES and stored.filename == "ccdb_0p8hz.csv"
    assert stored.size_bytes == len(content) and stored.metadata["Rig"] == "slider-crank"
    with tempfile.NamedTemporaryFile(suffix=".csv") as f:
        f.write(content)
        f.flush()
        local = dyno_summary(f.name, "ccdb_0p8hz.csv", {"position_unit": "mm"}, DEFAULT_LIMITS)
    assert stored.samples == local["samples"]
    assert stored.detected["separator"] == local["detected"]["separator"] == "comma"
    assert stored.detected["position_offset_m"] == pytest.approx(local["detected"]["position_offset_m"], rel=1e-12)
    served, computed = (
        stored.characterisation["peak_velocity_diagram"],
        local["characterisation"]["peak_velocity_diagram"],
    )
    for name in ("frequency_hz", "stroke_m", "compression_force_n", "rebound_force_n"):
        assert served[name] == pytest.approx(computed[name], rel=1e-12), name
    assert served["static_force_n"] == pytest.approx(computed["static_force_n"], rel=1e-12)
    # and what the synthetic log was made to be (slider crank of 26 mm stroke at 0.8 Hz)
    assert served["frequency_hz"][0] == pytest.approx(0.8, rel=1e-3)
    assert served["stroke_m"][0] == pytest.approx(0.026, rel=1e-3)

    again = upload_dyno_file.sync_detailed(
        client=client,
        body=api.DynoFileUpload(
            file=File(payload=BytesIO(content), file_name="same bytes.csv", mime_type="text/csv"),
            position_unit=api.DynoFileUploadPositionUnit.MM,  # the same options: a duplicate
        ),
    )
    assert again.status_code == 409 and isinstance(again.parsed, api.Problem)
    # a member of the problem's own type survives the parse beside the standard ones
    assert again.parsed.additional_properties["existing_id"] == stored.id


def test_problems_parse_into_their_fields(client):
    missing = get_job.sync_detailed("no-such-job", client=client)
    assert missing.status_code == 404 and missing.headers["content-type"] == PROBLEM_JSON
    problem = missing.parsed
    assert isinstance(problem, api.Problem)
    assert problem.status == 404 and problem.title and problem.type_ and "no-such-job" in problem.detail

    unknown = create_simulation.sync_detailed(
        client=client,
        body=api.SimulationCreate(damper=api.PresetRef(preset="no-such-preset"), motion=api.SineMotion(**MOTION)),
    )
    assert unknown.status_code == 422 and unknown.headers["content-type"] == PROBLEM_JSON
    assert isinstance(unknown.parsed, api.Problem) and unknown.parsed.status == 422
    assert PRESET in unknown.parsed.detail  # the known names are offered

    # FastAPI's own validation answer: the field paths arrive as parsed issues
    invalid = create_simulation.sync_detailed(
        client=client,
        body=api.SimulationCreate(
            damper=api.PresetRef(preset=PRESET), motion=api.SineMotion(**{**MOTION, "frequency_hz": -1.0})
        ),
    )
    assert invalid.status_code == 422 and isinstance(invalid.parsed, api.Problem)
    assert invalid.parsed.errors is not UNSET
    assert all(isinstance(issue, api.ValidationIssue) for issue in invalid.parsed.errors)
    assert any(issue.loc[-1] == "frequency_hz" for issue in invalid.parsed.errors)


def _generate(output: Path) -> subprocess.CompletedProcess:
    """What `scripts/client` runs, into ``output``; the config's post hooks call ruff by name."""
    bin_dir = str(Path(sys.executable).parent)
    env = {**os.environ, "PATH": bin_dir + os.pathsep + os.environ.get("PATH", "")}
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "openapi_python_client",
            "generate",
            "--path",
            str(DOCUMENT),
            "--config",
            str(CONFIG),
            "--custom-template-path",
            str(ROOT / "openapi" / "client-templates"),
            "--meta",
            "pdm",
            "--fail-on-warning",
            "--output-path",
            str(output),
        ],
        env=env,
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )


def _tree(root: Path) -> set[Path]:
    """Files of a client tree, less the bytecode that importing it leaves."""
    return {p.relative_to(root) for p in root.rglob("*") if p.is_file() and "__pycache__" not in p.parts}


def test_the_committed_client_is_what_the_generator_makes(tmp_path):
    pytest.importorskip("openapi_python_client", reason="openapi-python-client (test extra) is not installed")
    fresh = tmp_path / "python-client"
    run = _generate(fresh)
    assert run.returncode == 0, f"the generator failed or warned:\n{run.stdout}\n{run.stderr}"
    committed, generated = _tree(CLIENT), _tree(fresh)
    versions = (
        f"openapi-python-client {importlib.metadata.version('openapi-python-client')}, "
        f"ruff {importlib.metadata.version('ruff')}"
    )
    hint = f"run scripts/client (made here with {versions}; pyproject.toml pins both)"
    assert committed == generated, (
        f"files only in the committed client: {sorted(map(str, committed - generated))}; "
        f"only in a fresh one: {sorted(map(str, generated - committed))}: {hint}"
    )
    differing = [str(p) for p in sorted(committed) if not filecmp.cmp(CLIENT / p, fresh / p, shallow=False)]
    assert not differing, f"these files differ from a fresh generation: {differing}: {hint}"


def test_every_name_override_still_names_a_generated_class():
    """An override whose key no longer matches a class the generator derives (a schema renamed,
    a union reordered) is dropped silently, and the public name falls back to a derived one."""
    overrides = yaml.safe_load(CONFIG.read_text())["class_overrides"]
    models = CLIENT / "damper_client" / "models"
    for key, override in overrides.items():
        module = models / f"{override['module_name']}.py"
        assert module.is_file(), f"{key}: no {module.relative_to(ROOT)}"
        assert (
            f"\nclass {override['class_name']}(" in module.read_text()
            or f"\nclass {override['class_name']}:" in module.read_text()
        ), f"{key}: no class {override['class_name']}"
        assert hasattr(api, override["class_name"]), f"{key}: {override['class_name']} not exported by the models"
