"""The Charts sheet of a result: force against velocity of every setup, one series each
(compression at positive velocity and force, rebound at negative), over a data block on the
same sheet."""

from __future__ import annotations

from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.workbook import Workbook

from .evaluate import SheetResult
from .layout import CHARTS_SHEET
from .workbook import style_header


def add_charts_sheet(book: Workbook, result: SheetResult) -> None:
    """Replace any Charts sheet by the data block (signed velocity, force per setup) and the chart."""
    if CHARTS_SHEET in book.sheetnames:
        book.remove(book[CHARTS_SHEET])
    sheet = book.create_sheet(CHARTS_SHEET)
    options = result.options
    v_unit, f_unit = options.velocity_unit, options.force_unit
    sheet.append([f"velocity [{v_unit}]", *(f"{s.setup} [{f_unit}]" for s in result.setups)])
    style_header(sheet, 1, 1, 1 + len(result.setups))
    velocities = [-v for v in reversed(options.velocities)] + list(options.velocities)
    for k, velocity in enumerate(velocities):
        cells = []
        for setup in result.setups:
            if velocity < 0:
                header = _force_header(result, "F_reb@", options.velocities[len(options.velocities) - 1 - k])
            else:
                header = _force_header(result, "F_comp@", velocity)
            cells.append(setup.cells[header])
        sheet.append([velocity, *cells])
    last = 1 + len(velocities)
    chart = ScatterChart()
    chart.title = "Damper force against velocity (peak-velocity diagram)"
    chart.style = 13
    chart.scatterStyle = "lineMarker"
    chart.x_axis.title = f"velocity [{v_unit}] (compression +, rebound -)"
    chart.y_axis.title = f"force [{f_unit}]"
    chart.x_axis.delete = False
    chart.y_axis.delete = False
    chart.height, chart.width = 12, 22
    x_values = Reference(sheet, min_col=1, min_row=2, max_row=last)
    for index in range(2, 2 + len(result.setups)):
        values = Reference(sheet, min_col=index, min_row=1, max_row=last)
        series = Series(values, x_values, title_from_data=True)
        series.marker.symbol = "circle"
        chart.series.append(series)
    sheet.add_chart(chart, f"{sheet.cell(row=1, column=len(result.setups) + 3).column_letter}2")


def _force_header(result: SheetResult, prefix: str, velocity: float) -> str:
    options = result.options
    return f"{prefix}{velocity:g} {options.velocity_unit} [{options.force_unit}]"
