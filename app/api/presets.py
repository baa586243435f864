from __future__ import annotations

from fastapi import APIRouter

from app.api.deps import TeamDep
from app.api.errors import problem_responses
from app.physics import DamperInputError, DamperParameters, load_preset, preset_names
from app.services.problems import NotFound

from ..schemas.dampers import PresetSummary

router = APIRouter(prefix="/v1/presets", tags=["presets"])


@router.get("", operation_id="listPresets", responses=problem_responses(401), summary="Named parameter sets")
def list_presets(_team: TeamDep) -> list[PresetSummary]:
    return [
        PresetSummary(name=name, title=(p := load_preset(name)).name, architecture=p.architecture)
        for name in preset_names()
    ]


@router.get(
    "/{name}",
    operation_id="getPreset",
    responses=problem_responses(401, 404, 422),
    summary="A preset's full parameters",
)
def get_preset(name: str, _team: TeamDep) -> DamperParameters:
    try:
        return load_preset(name)
    except DamperInputError as exc:
        raise NotFound(str(exc)) from None
