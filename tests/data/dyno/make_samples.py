"""Regenerate the dyno sample files of this folder: `python tests/data/dyno/make_samples.py`.

Every layout the parser handles gets one small good file and one deliberately broken file (the
broken place is noted next to each below and pinned in tests/dyno/test_parse.py). All are made
here, by the project, from one synthetic test: a sine of 13 mm amplitude at 1.6 Hz (peak velocity
0.1307 m/s), sampled at 160 Hz so that the peaks fall on samples (25 and 75) for 2 cycles plus one
sample (201 rows). Force is a digressive damper with 23 N static gas force:
F = 23 + 277 (v / v_peak)^0.6 in compression (300 N at v_peak), 23 - 273 (|v| / v_peak)^0.6 in
rebound (-250 N at -v_peak). Sample k is at t = k / 160 s; in a file with one names row it is on
line k + 2.
"""

from __future__ import annotations

import datetime as dt
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
FREQ_HZ, RATE_HZ, CYCLES = 1.6, 160.0, 2
AMPLITUDE_MM = 13.0
LBF_N = 4.4482216152605
N = int(CYCLES * RATE_HZ / FREQ_HZ) + 1

T_S = np.arange(N) / RATE_HZ
PHASE = 2 * np.pi * FREQ_HZ * T_S
V_REL = np.cos(PHASE)  # v / v_peak
X_MM = AMPLITUDE_MM * np.sin(PHASE)
V_MM_S = AMPLITUDE_MM * 2 * np.pi * FREQ_HZ * V_REL
F_N = np.where(V_REL >= 0, 23.0 + 277.0 * np.abs(V_REL) ** 0.6, 23.0 - 273.0 * np.abs(V_REL) ** 0.6)
F_N = np.round(F_N, 1) + 0.0  # + 0.0: no negative zero


def num(value: float, decimals: int, comma: bool = False) -> str:
    text = f"{value:.{decimals}f}"
    if text.startswith("-") and float(text) == 0:
        text = text[1:]
    return text.replace(".", ",") if comma else text


def rows(*columns: list[str]) -> list[list[str]]:
    return [list(r) for r in zip(*columns, strict=True)]


def col(values: np.ndarray, decimals: int, comma: bool = False) -> list[str]:
    return [num(v, decimals, comma) for v in values]


def write(name: str, lines: list[str], encoding: str = "utf-8", newline: str = "\n") -> None:
    (HERE / name).write_bytes((newline.join(lines) + newline).encode(encoding))


def table(header: list[str], body: list[list[str]], sep: str = ",") -> list[str]:
    return [sep.join(header), *(sep.join(r) for r in body)]


def standard(comma: bool = False) -> list[list[str]]:
    return rows(col(T_S, 5, comma), col(X_MM, 4, comma), col(F_N, 1, comma))


def main() -> None:
    # 1. separators and decimal commas -------------------------------------------------------
    body = standard()
    write("comma.csv", table(["Time [s]", "Position [mm]", "Force [N]"], body))
    broken = [r[:] for r in body]
    broken[12][2] = "abc"  # line 14, column 3
    write("comma_broken.csv", table(["Time [s]", "Position [mm]", "Force [N]"], broken))

    body = standard(comma=True)
    write("semicolon_decimal_comma.csv", table(["Time [s]", "Position [mm]", "Force [N]"], body, ";"))
    broken = [r[:] for r in body]
    broken[30][1] = "12,345,6"  # line 32, column 2
    write("semicolon_decimal_comma_broken.csv", table(["Time [s]", "Position [mm]", "Force [N]"], broken, ";"))

    body = standard()
    header = ["Time (s)", "Displacement (mm)", "Load (N)"]
    (HERE / "tab.tsv").write_bytes(b"\xef\xbb\xbf" + ("\r\n".join(table(header, body, "\t")) + "\r\n").encode())
    broken = [r[:] for r in body]
    broken[40] = broken[40][:2]  # line 42: only 2 columns
    write("tab_broken.tsv", table(header, broken, "\t"))

    def aligned(r: list[str]) -> str:
        return "".join(c.rjust(12) for c in r)

    write("whitespace.txt", [aligned(["time_s", "disp_mm", "force_N"]), *(aligned(r) for r in standard())])
    broken = [r[:] for r in standard()]
    broken[7] = broken[7] + ["1.0"]  # line 9: a 4th column
    write("whitespace_broken.txt", [aligned(["time_s", "disp_mm", "force_N"]), *(aligned(r) for r in broken)])

    # 2. key/value preamble --------------------------------------------------------------------
    preamble = ["Test: CCDB rebound", "Operator;John", "Date,2024-05-01", "Frequency [Hz],1.6", "Amplitude [mm],13", ""]
    write("preamble.csv", preamble + table(["Time [s]", "Position [mm]", "Force [N]"], standard()))
    write("preamble_broken.csv", preamble + table(["Time [s]", "Force [N]"], standard()))  # line 7: 2 names

    # 3. units row, units in the header --------------------------------------------------------
    body = rows(col(T_S, 5), col(X_MM / 10, 5), col(F_N / 1000, 4))
    write("units_row.csv", ["Time;Position;Force", "s;cm;kN", *(";".join(r) for r in body)])
    write("units_row_broken.csv", ["Time;Position;Force", "s;furlong;kN", *(";".join(r) for r in body)])  # 2, 2

    x_in = 0.5 * np.sin(PHASE)  # 0.5 in = 12.7 mm amplitude
    body = rows(col(T_S * 1000, 3), col(x_in, 5), col(F_N / LBF_N, 3))
    write("units_header.csv", table(["Time_ms", "Disp_in", "Load (lbf)"], body))
    write("units_header_broken.csv", table(["Time_ms", "Disp_in", "Load [Pa]"], body))  # line 1, column 3

    # 4. trailing separators -------------------------------------------------------------------
    body = standard()
    write(
        "trailing_separator.csv", [line + ";" for line in table(["Time [s]", "Position [mm]", "Force [N]"], body, ";")]
    )
    lines = [line + ";" for line in table(["Time [s]", "Position [mm]", "Force [N]"], body, ";")]
    lines[21] = lines[21] + "7;"  # line 22: a value in the 4th column
    write("trailing_separator_broken.csv", lines)

    # 5. inline event and comment rows ---------------------------------------------------------
    lines = table(["Time [s]", "Position [mm]", "Force [N]"], standard(), ";")
    lines.insert(61, "# valve change")  # line 62
    lines.insert(122, "EVENT: start 0.8Hz")  # line 123
    lines.insert(153, ";;;Marker")  # line 154
    lines.insert(180, "")  # line 181 (blank)
    lines.append("Marker;;")  # line 206
    write("events.csv", lines)
    lines = table(["Time [s]", "Position [mm]", "Force [N]"], standard(), ";")
    lines.insert(61, "# valve change")
    lines.insert(100, "Marker 2;0.35;")  # line 101, column 1: text with a number is not an event
    write("events_broken.csv", lines)

    # 6. headerless tables ---------------------------------------------------------------------
    write("headerless.csv", [",".join(r) for r in standard()])
    write("headerless_2col.txt", [f"{x:>10} {f:>8}" for _, x, f in standard()])
    broken = [r[:] for r in standard()]
    broken[5][1] = "1.2.3"  # line 6, column 2
    write("headerless_broken.csv", [",".join(r) for r in broken])

    # 7. time formats --------------------------------------------------------------------------
    start = dt.datetime(2024, 5, 1, 10, 15, 2, 123456)
    stamps = [start + dt.timedelta(microseconds=6250 * k) for k in range(N)]
    body = rows([s.isoformat(sep=" ") for s in stamps], col(X_MM, 4), col(F_N, 1))
    write("time_datetime.csv", table(["Timestamp", "Position (mm)", "Force (N)"], body))
    body_iso = rows([s.isoformat() for s in stamps], col(X_MM, 4), col(F_N, 1))
    write("time_iso.tsv", table(["Time", "Position [mm]", "Force [N]"], body_iso, "\t"))
    broken = [r[:] for r in body]
    broken[50][0] = broken[50][0].replace(".", ".1x", 1)  # line 52, column 1
    write("time_datetime_broken.csv", table(["Timestamp", "Position (mm)", "Force (N)"], broken))

    # 8. raw-volt columns beside converted ones ------------------------------------------------
    header = ["Time [s]", "Position_V", "Position (mm)", "Force (V)", "Force (N)", "LoadCell_raw"]
    body = rows(
        col(T_S, 5),
        col(X_MM / AMPLITUDE_MM * 5, 4),
        col(X_MM, 4),
        col(F_N / 100, 4),
        col(F_N, 1),
        [str(round(f * 10 + 32768)) for f in F_N],
    )
    write("volts.csv", table(header, body))
    body = rows(col(T_S, 5), col(X_MM, 4), col(F_N / 100, 4))
    write("volts_broken.csv", table(["Time [s]", "Position (mm)", "Force (V)"], body))  # line 1, column 3

    # 9. absolute position ---------------------------------------------------------------------
    body = rows(col(T_S, 5), col(133.0 + X_MM, 4), col(F_N, 1))
    write("absolute_position.csv", table(["Time [s]", "Travel [mm]", "Force [N]"], body, ";"))
    broken = [r[:] for r in body]
    broken[33][1] = "OVL"  # line 35, column 2
    write("absolute_position_broken.csv", table(["Time [s]", "Travel [mm]", "Force [N]"], broken, ";"))

    # 10. XLSX ---------------------------------------------------------------------------------
    write_xlsx("dyno.xlsx", broken_row=None)
    write_xlsx("dyno_broken.xlsx", broken_row=20)  # sheet row 20, column C

    # 11. peak-velocity tables -----------------------------------------------------------------
    v_in = [0.5, 1, 2, 3, 4, 5, 6, 8, 10]
    comp = [20.0, 35.5, 55.2, 68.0, 78.9, 88.1, 100.0, 112.4, 124.0]
    reb = [18.0, 30.2, 47.1, 60.0, 70.3, 79.0, 87.5, 99.2, 110.0]
    body = [[f"{v:g}", f"{c:.1f}", f"{r:.1f}"] for v, c, r in zip(v_in, comp, reb, strict=True)]
    write("peak_velocity_imperial.csv", table(["Velocity (in/s)", "Comp (lbf)", "Reb (lbf)"], body))
    broken = [r[:] for r in body]
    broken[3][2] = ""  # line 5, column 3: missing rebound force
    write("peak_velocity_broken.csv", table(["Velocity (in/s)", "Comp (lbf)", "Reb (lbf)"], broken))
    v_si = [0.025, 0.05, 0.1, 0.13, 0.2, 0.3]
    comp_n = [95.0, 160.5, 255.0, 300.0, 352.4, 410.0]
    reb_n = [-80.0, -140.2, -215.0, -250.0, -301.7, -355.0]
    body = [[num(v, 3, True), num(c, 1, True), num(r, 1, True)] for v, c, r in zip(v_si, comp_n, reb_n, strict=True)]
    write("peak_velocity_si.csv", table(["v [m/s]", "F_bump [N]", "F_rebound [N]"], body, ";"))

    # velocity and temperature channels (Latin-1, as Windows dyno software writes a degree sign) -
    temp_c = 40.0 + 2.0 * T_S / T_S[-1]
    body = rows(col(T_S, 5), col(X_MM, 4), col(V_MM_S, 2), col(F_N, 1), col(temp_c, 2))
    header = ["Time [s]", "Position [mm]", "Velocity [mm/s]", "Force [N]", "Temperature [°C]"]
    write("velocity_temperature.csv", table(header, body, ";"), encoding="latin-1")
    broken = [r[:] for r in body]
    broken[80][2] = "nan"  # line 82, column 3
    write("velocity_temperature_broken.csv", table(header, broken, ";"), encoding="latin-1")

    # sign convention: the comma sample written compression-negative ---------------------------
    body = rows(col(T_S, 5), col(X_MM, 4), col(-F_N, 1))
    write("compression_negative.csv", table(["Time [s]", "Position [mm]", "Force [N]"], body))


def write_xlsx(name: str, broken_row: int | None) -> None:
    """Sheet 'Info' (text only: skipped), sheet 'Log': a preamble row, a blank row, the names row on
    row 3, data from row 4. Excel keeps date-times to the millisecond, so this sheet is sampled at
    200 Hz (5 ms steps, 251 rows, peaks between samples): date-times in the time column, positions
    as floats, forces as floats with every tenth one as text (as pasted from another program)."""
    import openpyxl

    t_s = np.arange(251) / 200.0
    x_mm = np.round(AMPLITUDE_MM * np.sin(2 * np.pi * FREQ_HZ * t_s), 4)
    v_rel = np.cos(2 * np.pi * FREQ_HZ * t_s)
    f_n = np.round(np.where(v_rel >= 0, 23.0 + 277.0 * np.abs(v_rel) ** 0.6, 23.0 - 273.0 * np.abs(v_rel) ** 0.6), 1)
    start = dt.datetime(2024, 5, 1, 10, 15, 2, 123000)
    book = openpyxl.Workbook()
    info = book.active
    info.title = "Info"
    info.append(["Test", "CCDB rebound"])
    info.append(["Operator", "John"])
    log = book.create_sheet("Log")
    log.append(["Damper", "CCDB"])
    log.append([])
    log.append(["Time", "Position [mm]", "Force [N]"])
    for k, (_t, x, f) in enumerate(zip(t_s, x_mm, f_n, strict=True)):
        force: object = f"{f:.1f}" if k % 10 == 0 else float(f)
        if broken_row is not None and k + 4 == broken_row:
            force = "abc"
        log.append([start + dt.timedelta(milliseconds=5 * k), float(x), force])
    fixed = dt.datetime(2024, 5, 1, 12, 0, 0)
    book.properties.created = book.properties.modified = fixed
    book.save(HERE / name)


if __name__ == "__main__":
    main()
