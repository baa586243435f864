"""Exports of a damper's force-velocity characteristic for vehicle-dynamics tools.

    characteristic.py  the characteristic: one peak-velocity curve per setting, from the physics
                       (`app.physics.diagrams.peak_velocity_diagram`), bounded before it is solved
    adams.py           an MSC Adams/Car damper property file (TeimOrbit, ``.dpr``)
    tables.py          the same characteristic as one CSV table (long form, a setting column)
    cli.py             ``damper export adams|csv``

Pure: imports only `app.physics`, numpy and the standard library (no web, SQL or queue), so the
command line, the API and the tests write the very same bytes.
"""

from .characteristic import (
    Characteristic,
    ExportLimits,
    SettingCurve,
    characteristic_from_diagrams,
    solve_characteristic,
)
from .errors import ExportError, ExportLimitExceeded

__all__ = [
    "Characteristic",
    "ExportError",
    "ExportLimitExceeded",
    "ExportLimits",
    "SettingCurve",
    "characteristic_from_diagrams",
    "solve_characteristic",
]
