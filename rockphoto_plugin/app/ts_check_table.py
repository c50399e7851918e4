"""The total-station check as a table (issue 17.9), like the seed's Table
5.2.2: per check point the differences total station − photogrammetry ΔE ΔN
ΔH and their 3D length in mm, the RMS of each column, the outliers.  Read
from the comparison's report (``ts_check.points.rows`` of
:func:`rockphoto_plugin.app.map_layers.build_layers`); no Qt."""
import math
from dataclasses import dataclass
from typing import List, Optional

#: decimals of the table's millimetres (total-station checks are good to ~0.1 mm)
MM_DECIMALS = 1


@dataclass
class TsCheckRow:
    target: str
    d_e: float            # mm, total station − photogrammetry, east
    d_n: float            # mm, north
    d_h: float            # mm, height
    d_3d: float           # mm, length of (ΔE, ΔN, ΔH)
    sigma: Optional[float]   # mm, the expected size of the difference (both sides)
    outlier: bool


@dataclass
class TsCheckTable:
    rows: List[TsCheckRow]
    rms: dict             # {"E", "N", "H", "3D": mm}

    @property
    def outliers(self):
        return [r.target for r in self.rows if r.outlier]

    def cells(self, row):
        """The row's texts: target, ΔE, ΔN, ΔH, 3D, σ (mm, MM_DECIMALS)."""
        return [row.target] + [format_mm(v) for v in (row.d_e, row.d_n, row.d_h, row.d_3d,
                                                       row.sigma)]

    def rms_cells(self):
        return [format_mm(self.rms[k]) for k in ("E", "N", "H", "3D")]


def format_mm(x, decimals=MM_DECIMALS):
    """Millimetres with fixed decimals (a column lines up); "—" for none."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        return "—"
    if not math.isfinite(x):
        return "—"
    text = "%.*f" % (decimals, x)
    return "0.0" if text in ("-0.0", "-0") else text


def ts_check_table(report):
    """The check of a comparison's report (``ExportLayersResult.report``), or
    None when the comparison had no total-station check points."""
    points = ((report or {}).get("ts_check") or {}).get("points") or {}
    raw = points.get("rows") or []
    if not raw:
        return None
    rows = [TsCheckRow(str(r["target"]), float(r["dE_mm"]), float(r["dN_mm"]),
                       float(r["dH_mm"]), float(r["d_mm"]),
                       float(r["sigma_mm"]) if r.get("sigma_mm") is not None else None,
                       bool(r.get("outlier"))) for r in raw]

    def rms(values):
        return math.sqrt(sum(v * v for v in values) / len(values))
    table = TsCheckTable(rows, {"E": rms([r.d_e for r in rows]), "N": rms([r.d_n for r in rows]),
                                "H": rms([r.d_h for r in rows]),
                                "3D": rms([r.d_3d for r in rows])})
    return table
