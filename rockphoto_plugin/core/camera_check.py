"""Plausibility of a camera's starting values before anything is computed.

A pixel size typed in micrometres or a principal distance typed in metres
(a factor of 1000) makes the collinearity equations (2.3.6) describe a
field of view no frame camera has; the approximations then fail photo by
photo and target by target.  An absurd value (c = 1e300, a pixel of
1e-300 mm, a width of 10¹⁵ px) makes the normal equations singular or the
arrays unallocatable.  Both are refused here in one line that names the
camera and the value, and when one value times 1000 (or over 1000) gives a
plausible camera, says so."""
import math

from .errors import InputError
from .messages import QT_TRANSLATE_NOOP, Message

#: the ranges a frame camera's values lie in (generous: phones to large formats)
MAX_SIDE_PX = 100_000
PIXEL_MM = (3e-4, 1.0)
C_MM = (0.5, 10_000.0)
#: half-width of the sensor over c: a field of view of 0.06° to 170° across
TAN_HALF_FOV = (5e-4, math.tan(math.radians(85.0)))

#: (field, factor, the message saying so) of a value typed in the wrong unit
_FIXES = (("pixel_size_mm", 1e-3, lambda camera, value, fixed: Message(QT_TRANSLATE_NOOP(
    "EngineMessages", "camera '{camera}': {value:g} mm looks 1000× too large (typed in "
    "micrometres? that is {fixed:g} mm)"), camera=camera, value=value, fixed=fixed)),
          ("c_mm", 1e3, lambda camera, value, fixed: Message(QT_TRANSLATE_NOOP(
              "EngineMessages", "camera '{camera}': {value:g} mm looks 1000× too small (typed "
              "in metres? that is {fixed:g} mm)"), camera=camera, value=value, fixed=fixed)))


def _problem(width_px, height_px, pixel_mm, c_mm):
    """(field or None, what is implausible about these values as a
    :class:`Message`), or None."""
    for name, value in (("width_px", width_px), ("height_px", height_px)):
        if not 1 <= value <= MAX_SIDE_PX:
            return name, Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{value:g} px is not a plausible photo side (1 to {most} px)"),
                value=value, most=MAX_SIDE_PX)
    for name, value, (low, high), unit in (("pixel_size_mm", pixel_mm, PIXEL_MM, "mm"),
                                           ("c_mm", c_mm, C_MM, "mm")):
        if not low <= value <= high:
            return name, Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "{value:g} {unit} is not plausible ({low:g} to {high:g} {unit})"),
                value=value, unit=unit, low=low, high=high)
    tan_half = 0.5 * max(width_px, height_px) * pixel_mm / c_mm
    if not TAN_HALF_FOV[0] <= tan_half <= TAN_HALF_FOV[1]:
        return None, Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "a sensor {sensor:.4g} mm wide behind c = {c:g} mm sees "
            "{fov:.3g}°, which no frame camera does: check pixel_size_mm and c_mm"),
            sensor=max(width_px, height_px) * pixel_mm, c=c_mm,
            fov=2 * math.degrees(math.atan(tan_half)))
    return None


def check_camera(camera, path=None, line=None):
    """InputError naming the camera (and ``path:line`` of its row) when its
    size, pixel size or principal distance is not a frame camera's; a value
    wrong by a factor of 1000 is named with the value it probably means."""
    values = {"width_px": float(camera.width_px), "height_px": float(camera.height_px),
              "pixel_size_mm": float(camera.pixel_size_mm), "c_mm": float(camera.c)}
    problem = _problem(**_arguments(values))
    if problem is None:
        return
    for name, factor, message in _FIXES:
        fixed = dict(values, **{name: values[name] * factor})
        if _problem(**_arguments(fixed)) is None:
            raise InputError(message(camera=camera.name, value=values[name], fixed=fixed[name]),
                             path=path, line=line, field=name)
    field, text = problem
    raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "camera '{camera}': {problem}"),
                             camera=camera.name, problem=text), path=path, line=line, field=field)


def _arguments(values):
    return dict(width_px=values["width_px"], height_px=values["height_px"],
                pixel_mm=values["pixel_size_mm"], c_mm=values["c_mm"])
