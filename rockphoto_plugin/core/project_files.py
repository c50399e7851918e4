"""Readers of the engine's CSV input files (UTF-8 or Shift_JIS, decoded by
:func:`textfile.read_text`; one header row, extra
columns ignored).  Every problem raises :class:`InputError` naming the file,
the line and the field."""
import csv
import itertools
import math
import operator

import numpy as np

from .camera_check import check_camera
from .camera_model import PARAM_COLUMNS, Camera
from .csv_cells import unescape
from .errors import InputError
from .gc_pause import gc_paused
from .network import Network, ScaleBar
from . import textfile
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP, message_of


def read_text(path):
    """The text of an input file, decoded by :func:`textfile.read_text`
    (the one place where files are decoded: UTF-8 with or without a BOM,
    or Shift_JIS)."""
    return textfile.read_text(path).text


def _header(row, lineno, path, required):
    """The column names of the header row (lower case, without surrounding
    blanks), checked for the ``required`` columns."""
    header = [h.strip().lower() for h in row]
    missing = [c for c in required if c not in header]
    if missing:
        found = ", ".join(h for h in header if h)
        found = "".join(ch if ch.isprintable() else "?" for ch in found)[:200]
        hint = ""
        if len(header) == 1 and any(sep in row[0] for sep in ";\t|"):
            hint = Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "; the columns must be separated by commas"))
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "missing column(s) {value} in the header (found: "
                                 "{found}){hint}"),
                                 value=", ".join(missing), found=found, hint=hint),
                         path=path, line=lineno, field=missing[0])
    return header


def _records(text, path, required):
    """(header, line numbers, rows) of a CSV text: the header row checked
    for the ``required`` columns, then the data rows as lists of fields
    (blank and ``#`` comment lines skipped)."""
    if '"' in text or _has_overlong_line(text):
        reader = _csv_rows(csv.reader(text.splitlines()), path)
    else:                                 # what csv reads in a text without quotes, faster
        reader = [line.split(",") if line else [] for line in text.splitlines()]
    header = None
    lines, rows = [], []
    for lineno, row in enumerate(reader, start=1):
        lead = row[0][:1] if row else ""
        if header is not None and lead and lead != "#" and not lead.isspace():
            lines.append(lineno)                  # (the common case, checked first)
            rows.append(row)
            continue
        if not row:
            continue
        first = row[0].lstrip()
        if first.startswith("#") or (not first and all(not c.strip() for c in row)):
            continue
        if header is None:
            header = _header(row, lineno, path, required)
            continue
        lines.append(lineno)
        rows.append(row)
    if header is None:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the file is empty (no header row)")), path=path)
    return header, lines, rows


def _has_overlong_line(text):
    """Whether a line is longer than the csv module's field limit (such a
    file goes through csv, which names the line)."""
    limit = csv.field_size_limit()
    return len(text) > limit and max(map(len, text.splitlines()), default=0) > limit


def _uniform_lines(text):
    """The lines of ``text`` when it is a plain table — no quote, no blank or
    comment line, no line starting with a blank or an empty field, at least
    one row after the header and every row of the same number of fields —
    else None (such a text is read field by field by :func:`_records`)."""
    if '"' in text or _has_overlong_line(text):
        return None
    lines = text.splitlines()
    if len(lines) < 2:
        return None
    leads = {line[:1] for line in lines}
    if leads & {"", "#", ","} or any(c.isspace() for c in leads):
        return None
    if len(set(map(str.count, lines[1:], itertools.repeat(",")))) != 1:
        return None
    return lines


def _positions(header, required, optional):
    """{column name: its index in the header} of the columns present."""
    return {name: header.index(name) for name in list(required) + list(optional)
            if name in header}


def read_table(path, required, optional=()):
    """Rows of a CSV file as dicts, with the line number of each row.

    Column names are matched without case and surrounding blanks."""
    with gc_paused():
        header, lines, rows = _records(read_text(path), path, required)
        where = _positions(header, required, optional).items()
        return [(lineno, {name: unescape(row[i].strip()) if i < len(row) else ""
                          for name, i in where})
                for lineno, row in zip(lines, rows)]


def _unescaped(column):
    """A column's texts with the spreadsheet escape of names removed (see
    :mod:`.csv_cells`); the column itself when no cell carries one."""
    if any(t[:1] == "'" for t in column):
        return list(map(unescape, column))
    return column


def read_columns(path, required, optional=()):
    """The table of :func:`read_table` by column: (line numbers, {column
    name: its stripped texts, one per row}) — for files of many rows."""
    text = read_text(path)
    unescaped = _unescaped if "'" in text else (lambda column: column)  # no escape anywhere
    lines = _uniform_lines(text)
    if lines is not None:                  # the rows are cut out of one list of fields
        header = _header(lines[0].split(","), 1, path, required)
        width = lines[1].count(",") + 1
        fields = ",".join(lines[1:]).split(",")
        n = len(lines) - 1
        return list(range(2, n + 2)), {
            name: unescaped(list(map(str.strip, fields[i::width]))) if i < width else [""] * n
            for name, i in _positions(header, required, optional).items()}
    with gc_paused():
        header, lines, rows = _records(text, path, required)
    shortest = min(map(len, rows), default=0)
    columns = {}
    for name, i in _positions(header, required, optional).items():
        if i < shortest:
            columns[name] = unescaped(list(map(str.strip, map(operator.itemgetter(i), rows))))
        else:
            columns[name] = unescaped([row[i].strip() if i < len(row) else "" for row in rows])
    return lines, columns


def _csv_rows(reader, path):
    """The rows of ``reader``; a line the csv module refuses (a field longer
    than its limit, a stray NUL) is an InputError naming the line."""
    while True:
        try:
            row = next(reader)
        except StopIteration:
            return
        except csv.Error as exc:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                "EngineMessages", "cannot be read as CSV ({reason}): not a rockphoto table?"),
                reason=message_of(exc)), path=path, line=reader.line_num) from None
        yield row


def _number(rec, name, path, line, default=None, positive=False, integer=False):
    text = rec.get(name, "")
    if text == "":
        if default is not None:
            return default
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "value missing")), path=path,
                         line=line, field=name)
    try:
        value = int(text) if integer else float(text)
    except ValueError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{text}' is not a number"),
                                 text=text), path=path, line=line,
                         field=name) from None
    if not math.isfinite(value):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{text}' is not a finite number"),
                                 text=text), path=path, line=line, field=name)
    if positive and value <= 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "must be positive, got {text}"),
                                 text=text), path=path, line=line, field=name)
    return value


def _name(rec, name, path, line):
    text = rec.get(name, "")
    if not text:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "value missing")), path=path,
                         line=line, field=name)
    return text


def read_cameras(path):
    rows = read_table(path, ["camera", "width_px", "height_px", "pixel_size_mm", "c_mm"],
                      PARAM_COLUMNS[1:])
    cams, seen = [], {}
    for line, rec in rows:
        name = _name(rec, "camera", path, line)
        if name in seen:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "camera '{name}' listed twice (first on line {seen})"),
                                     name=name, seen=int(seen[name])),
                             path=path, line=line, field="camera")
        seen[name] = line
        params = np.zeros(len(PARAM_COLUMNS))
        params[0] = _number(rec, "c_mm", path, line, positive=True)
        for k, col in enumerate(PARAM_COLUMNS[1:], start=1):
            params[k] = _number(rec, col, path, line, default=0.0)
        cams.append(Camera(name,
                           _number(rec, "width_px", path, line, positive=True, integer=True),
                           _number(rec, "height_px", path, line, positive=True, integer=True),
                           _number(rec, "pixel_size_mm", path, line, positive=True),
                           params))
        check_camera(cams[-1], path, line)
    if not cams:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no camera listed")),
                         path=path)
    return cams


def read_images(path, cameras):
    rows = read_table(path, ["image", "camera"], ["path", "epoch"])
    by_name = {c.name: k for k, c in enumerate(cameras)}
    names, cam_idx, epochs, paths, seen = [], [], [], [], {}
    for line, rec in rows:
        name = _name(rec, "image", path, line)
        if name in seen:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "image '{name}' listed twice (first on line {seen})"),
                                     name=name, seen=int(seen[name])),
                             path=path, line=line, field="image")
        seen[name] = line
        cam = _name(rec, "camera", path, line)
        if cam not in by_name:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "camera '{cam}' is not in the cameras file"),
                                     cam=cam),
                             path=path, line=line, field="camera")
        epoch = rec.get("epoch") or None
        if epoch:
            from datetime import datetime
            try:
                datetime.fromisoformat(epoch.replace("Z", "+00:00"))
            except ValueError:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "'{epoch}' is not an ISO 8601 date/time"),
                                         epoch=epoch),
                                 path=path, line=line, field="epoch") from None
        names.append(name)
        cam_idx.append(by_name[cam])
        epochs.append(epoch)
        paths.append(rec.get("path") or None)
    if not names:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no image listed")), path=path)
    return names, np.array(cam_idx, int), epochs, paths


#: columns of the observations file
OBSERVATION_COLUMNS = ["image", "target", "col_px", "row_px"]


def read_observations(path, image_names, cameras, image_camera, default_sigma_px):
    """(target names, image index, target index, (n, 2) col/row pixels,
    sigma_px) of the observations file, every row checked: a known photo, a
    target name, finite numbers inside the photo, a positive sigma (or the
    default), no target twice in a photo."""
    lines, columns = read_columns(path, OBSERVATION_COLUMNS, ["sigma_px"])
    found = _observations_at_once(columns, image_names, cameras, image_camera,
                                  default_sigma_px)
    if found is not None:
        return found
    # something is wrong (or the file has no row): find and name it row by row
    names = list(columns)
    rows = [(line, dict(zip(names, values))) for line, values in zip(lines, zip(*columns.values()))]
    return _observations_row_by_row(path, rows, image_names, cameras, image_camera,
                                    default_sigma_px)


def _floats(texts):
    """The numbers of ``texts`` as an array, or None when one is not a
    finite number (float's own reading, as in :func:`_number`)."""
    try:
        values = np.fromiter(map(float, texts), float, len(texts))
    except ValueError:
        return None
    return values if np.isfinite(values).all() else None


def _observations_at_once(columns, image_names, cameras, image_camera, default_sigma_px):
    """:func:`read_observations` on whole columns; None as soon as any value
    would be refused (the row-by-row reading then names it)."""
    images, names = columns["image"], columns["target"]
    n = len(images)
    if n == 0:
        return None
    img_index = {name: k for k, name in enumerate(image_names)}
    oi = np.fromiter(map(img_index.get, images, itertools.repeat(-1)), int, n)
    if (oi < 0).any():
        return None
    targets = list(dict.fromkeys(names))              # in the order first seen
    if "" in targets:
        return None
    t_index = {t: k for k, t in enumerate(targets)}
    ot = np.fromiter(map(t_index.__getitem__, names), int, n)
    col, row = _floats(columns["col_px"]), _floats(columns["row_px"])
    if col is None or row is None:
        return None
    cam = np.asarray(image_camera, int)[oi]
    width = np.array([c.width_px for c in cameras], float)[cam]
    height = np.array([c.height_px for c in cameras], float)[cam]
    if not ((col >= -0.5) & (col <= width - 0.5) & (row >= -0.5) & (row <= height - 0.5)).all():
        return None
    texts = columns.get("sigma_px", [""] * n)
    given = np.fromiter(map(bool, texts), bool, n)
    if given.all():
        sigma = _floats(texts)
    elif default_sigma_px is None:
        return None
    else:
        sigma = np.full(n, default_sigma_px, float)
        if given.any():
            values = _floats([t for t in texts if t])
            sigma[given] = np.nan if values is None else values
    if sigma is None or not (sigma[given] > 0).all():
        return None
    if np.unique(oi * len(targets) + ot).size != n:
        return None
    return targets, oi, ot, np.stack([col, row], axis=1), sigma


def _observations_row_by_row(path, rows, image_names, cameras, image_camera, default_sigma_px):
    """:func:`read_observations` one row at a time: the first bad value met
    raises its InputError (file, line, field)."""
    img_index = {n: k for k, n in enumerate(image_names)}
    targets, t_index = [], {}
    oi, ot, px, sg = [], [], [], []
    seen = {}
    for line, rec in rows:
        img = _name(rec, "image", path, line)
        if img not in img_index:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "image '{img}' is not in the images file"),
                                     img=img),
                             path=path, line=line, field="image")
        tgt = _name(rec, "target", path, line)
        col = _number(rec, "col_px", path, line)
        row = _number(rec, "row_px", path, line)
        sig = _number(rec, "sigma_px", path, line, default=default_sigma_px, positive=True)
        j = img_index[img]
        cam = cameras[image_camera[j]]
        if not (-0.5 <= col <= cam.width_px - 0.5):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "column {col:.2f} is outside photo '{img}' (0 … {n})"),
                                     col=col, img=img, n=int(cam.width_px - 1)), path=path,
                             line=line,
                             field="col_px")
        if not (-0.5 <= row <= cam.height_px - 0.5):
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "row {row:.2f} is outside photo '{img}' (0 … {n})"),
                                     row=row, img=img, n=int(cam.height_px - 1)), path=path,
                             line=line,
                             field="row_px")
        if tgt not in t_index:
            t_index[tgt] = len(targets)
            targets.append(tgt)
        key = (j, t_index[tgt])
        if key in seen:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "target '{tgt}' measured twice in photo '{img}' (first on "
                                     "line {seen})"),
                                     tgt=tgt, img=img, seen=int(seen[key])), path=path, line=line,
                             field="target")
        seen[key] = line
        oi.append(j)
        ot.append(t_index[tgt])
        px.append((col, row))
        sg.append(sig)
    if not oi:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no observation listed")),
                         path=path)
    return (targets, np.array(oi, int), np.array(ot, int),
            np.array(px, float).reshape(-1, 2), np.array(sg, float))


def read_scalebars(path, targets):
    bars, seen = [], {}
    known = set(targets)
    for line, rec in read_table(path, ["from", "to", "length_m", "sigma_m"]):
        a = _name(rec, "from", path, line)
        b = _name(rec, "to", path, line)
        for fld, t in (("from", a), ("to", b)):
            if t not in known:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "target '{t}' has no image observation"),
                                         t=t),
                                 path=path, line=line, field=fld)
        if a == b:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "a scale bar needs two different targets")), path=path,
                             line=line, field="to")
        length = _number(rec, "length_m", path, line, positive=True)
        key = (frozenset((a, b)), length)
        if key in seen:
            # the same bar twice would count twice (two different lengths between
            # the same targets are kept: the adjustment tests them against each other)
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "the scale bar {a}-{b} of {length:g} m is listed twice "
                                     "(first on line {seen})"),
                                     a=a, b=b, length=length, seen=int(seen[key])), path=path,
                             line=line, field="to")
        seen[key] = line
        bars.append(ScaleBar(targets.index(a), targets.index(b), length,
                             _number(rec, "sigma_m", path, line, positive=True)))
    if not bars:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no scale bar listed")),
                         path=path)
    return bars


def read_control(path, targets, warnings=None):
    """Control points; one that no photo sees is left out with a warning
    (appended to ``warnings``)."""
    warnings = [] if warnings is None else warnings
    idx, xyz, sig = [], [], []
    known = set(targets)
    seen = {}
    for line, rec in read_table(path, ["target", "x", "y", "z"], ["sx", "sy", "sz"]):
        t = _name(rec, "target", path, line)
        if t in seen:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "control target '{t}' listed twice (first on line {seen})"),
                                     t=t, seen=int(seen[t])), path=path, line=line, field="target")
        seen[t] = line
        x = [_number(rec, c, path, line) for c in ("x", "y", "z")]
        s = []
        for c in ("sx", "sy", "sz"):
            v = _number(rec, c, path, line, default=0.0)
            if v < 0:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "a sigma cannot be negative")), path=path, line=line,
                                 field=c)
            s.append(v)
        if t not in known:
            warnings.append(Message(QT_TRANSLATE_NOOP(
                                    "EngineMessages",
                                    "{path}, line {line}: control point '{t}' is in no photo; it "
                                    "was left out"),
                                    path=path, line=int(line), t=t))
            continue
        xyz.append(x)
        sig.append(s)
        idx.append(targets.index(t))
    if not seen:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no control point listed")),
                         path=path)
    if not idx:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "none of the control points is in a photo")), path=path)
    return np.array(idx, int), np.array(xyz, float), np.array(sig, float)


def read_network(cameras, images, observations, scalebars=None, control=None, sigma_px=0.1):
    """Read every input file into a :class:`Network`."""
    cams = read_cameras(cameras)
    names, cam_idx, epochs, paths = read_images(images, cams)
    targets, oi, ot, px, sg = read_observations(observations, names, cams, cam_idx, sigma_px)
    net = Network(cams, names, cam_idx, targets, oi, ot, px, sg, epochs, paths)
    if scalebars:
        net.scalebars = read_scalebars(scalebars, targets)
    if control:
        net.control_target, net.control_xyz, net.control_sigma = read_control(
            control, targets, net.read_warnings)
    return net
