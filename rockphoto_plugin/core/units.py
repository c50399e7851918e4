"""Lengths and numbers written the way a surveyor reads them, one rule for
the whole program (the engine's warnings, the printed summary, the results
panel): three significant digits, mm for lengths, µm below 0.1 mm, m from
1 m; "—" for a missing value."""
import math


def _finite(x):
    try:
        x = float(x)
    except (TypeError, ValueError):
        return None
    return x if math.isfinite(x) else None


def format_number(x, digits=3):
    """``x`` with ``digits`` significant digits, no exponent for ordinary
    magnitudes; "—" for none."""
    x = _finite(x)
    if x is None:
        return "—"
    if x == 0:
        return "0"
    mag = math.floor(math.log10(abs(x)))
    if mag >= 6 or mag < -4:
        return "%.*e" % (digits - 1, x)
    decimals = max(0, digits - 1 - mag)
    text = "%.*f" % (decimals, x)
    # rounding may add a digit (0.0999 -> 0.100): keep the significant count
    if len(text.replace("-", "").replace(".", "").lstrip("0")) > digits and decimals > 0:
        text = "%.*f" % (decimals - 1, x)
    return text


def format_length(metres, digits=3):
    """A length (or a sigma) given in metres: mm with 3 significant digits,
    µm below 0.1 mm, m from 1 m; "—" for none."""
    m = _finite(metres)
    if m is None:
        return "—"
    if abs(m) >= 1.0:
        return "%s m" % format_number(m, digits)
    mm = m * 1000.0
    if abs(mm) < 0.1:
        um = format_number(mm * 1000.0, digits)
        if abs(float(um)) < 100:           # 99.96 µm rounds to 0.100 mm
            return "%s µm" % um
    return "%s mm" % format_number(mm, digits)
