"""Scale bars defined by two coded targets and a calibrated length (seed
eq. 3.4.1).  Library file: ``bar,from_id,to_id,length_m,sigma_m``."""
from ..errors import InputError
from ..project_files import _name, _number, read_table
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def read_bar_library(path):
    rows = read_table(path, ["bar", "from_id", "to_id", "length_m", "sigma_m"])
    bars = []
    for line, rec in rows:
        a, b = _name(rec, "from_id", path, line), _name(rec, "to_id", path, line)
        if a == b:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "a bar needs two different targets")), path=path, line=line,
                             field="to_id")
        bars.append(dict(bar=_name(rec, "bar", path, line), from_id=a, to_id=b,
                         length_m=_number(rec, "length_m", path, line, positive=True),
                         sigma_m=_number(rec, "sigma_m", path, line, positive=True)))
    return bars


def find_bars(bars, observations, min_images=2):
    """Bars whose two targets are each observed in at least ``min_images``
    photos; ``observations`` is an iterable of (image, target)."""
    seen = {}
    for img, tgt in observations:
        seen.setdefault(tgt, set()).add(img)
    return [b for b in bars if len(seen.get(b["from_id"], ())) >= min_images
            and len(seen.get(b["to_id"], ())) >= min_images]


def write_scalebars(path, bars):
    """The engine's scalebars.csv (from,to,length_m,sigma_m)."""
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("from,to,length_m,sigma_m\n")
        for b in bars:
            fh.write("%s,%s,%.6f,%.6f\n" % (b["from_id"], b["to_id"], b["length_m"], b["sigma_m"]))
