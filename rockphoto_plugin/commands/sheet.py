"""``sheet``: printable true-size sheets of ring-coded targets (SVG, one
file per page), the ids printed beside each target."""
import contextlib
import os

from rockphoto_plugin.commands.options import positive
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.outputs import atomic_path
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def add_parser(sub):
    p = sub.add_parser("sheet", help="printable sheets of ring-coded targets (SVG)",
                       description="Writes true-size SVG pages of ring-coded targets (print at "
                                   "100 %%, no scaling); the id is printed beside each target.")
    p.add_argument("--kind", default="ring12",
                   help="ring12, ring14 (our numbering) or mmvii14 (MicMac MMVII's 14-bit "
                        "targets: their numbering and black square; default ring12)")
    p.add_argument("--ids", required=True, help="ids, e.g. 1-24 or 1,2,5-9")
    p.add_argument("--dot-mm", type=positive, default=10.0,
                   help="diameter of the centre dot in mm (default 10)")
    p.add_argument("--page", default="A4", help="A4, A3 or WIDTHxHEIGHT in mm (default A4)")
    p.add_argument("--out", required=True, help="output SVG; several pages get _p2, _p3 …")
    p.set_defaults(func=run, out_kind="file")


PAGES = {"A4": (210.0, 297.0), "A3": (297.0, 420.0)}


def parse_ids(text):
    """'1-4,7' → [1, 2, 3, 4, 7]."""
    out = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        a, sep, b = part.partition("-")
        try:
            lo, hi = int(a), int(b) if sep else int(a)
        except ValueError:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "'{part}' is not an id or a range a-b"),
                                     part=part), field="--ids") from None
        if hi < lo:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "range '{part}' runs backwards"),
                                     part=part), field="--ids")
        if lo < 1:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "'{part}': ids start at 1"),
                                     part=part), field="--ids")
        if hi - lo >= 10000:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "'{part}': more than 10000 ids"),
                                     part=part), field="--ids")
        out.extend(range(lo, hi + 1))
    if not out:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no id given")), field="--ids")
    return out


def parse_page(text):
    key = text.strip().upper()
    if key in PAGES:
        return PAGES[key]
    w, sep, h = key.partition("X")
    try:
        size = float(w), float(h)
    except ValueError:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{text}' is not A4, A3 or WIDTHxHEIGHT"),
                                 text=text), field="--page") from None
    if not all(0 < v < 1e5 for v in size):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "'{text}': the page sides must be positive millimetres"),
                                 text=text),
                         field="--page")
    return size


def run(args):
    from rockphoto_plugin.core.targets import ringcodes
    ids = parse_ids(args.ids)
    if args.kind not in ringcodes.KINDS:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown kind '{kind}' ({value})"),
                                 kind=args.kind, value=", ".join(ringcodes.KINDS)),
                         field="--kind")
    available = len(ringcodes.code_table(args.kind))
    bad = [i for i in ids if not 1 <= i <= available]
    if bad:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "{kind} has ids 1 … {available}; {bad} is out of range"),
                                 kind=args.kind, available=int(available), bad=bad[0]),
                         field="--ids")
    page = parse_page(args.page)
    per_page = ringcodes.sheet_capacity(args.dot_mm, page, kind=args.kind)
    if per_page == 0:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "a {dot_mm:.1f} mm target does not fit on the page"),
                                 dot_mm=args.dot_mm),
                         field="--dot-mm")
    root, ext = os.path.splitext(args.out)
    chunks = [ids[k:k + per_page] for k in range(0, len(ids), per_page)]
    paths = [args.out] + ["%s_p%d%s" % (root, k + 1, ext or ".svg") for k in range(1, len(chunks))]
    with contextlib.ExitStack() as stack:          # all pages or none
        for path, chunk in zip(paths, chunks):
            ringcodes.sheet_svg(stack.enter_context(atomic_path(path)), args.kind, chunk,
                                dot_diameter_mm=args.dot_mm, page_mm=page)
    for path, chunk in zip(paths, chunks):
        print("%s: %d targets (%s %d … %d)" % (path, len(chunk), args.kind, chunk[0], chunk[-1]))
    return 0
