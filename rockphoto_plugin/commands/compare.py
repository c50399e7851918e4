"""``compare``: deformation between adjust output folders (issue 4)."""
import math

from rockphoto_plugin.commands.options import finite, non_negative, positive, probability
from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def add_parser(subparsers):
    p = subparsers.add_parser(
        "compare", help="displacements, strain and management levels between epochs",
        description="Align epochs on stable points (seed 5.3), test displacements, "
                    "compute strain (seed 5.2) and management levels (Tables 5.1.1/5.1.2).")
    p.add_argument("--reference", required=True, metavar="DIR", help="reference epoch folder")
    p.add_argument("--epoch", required=True, action="append", metavar="DIR",
                   help="later epoch folder (repeat, in time order)")
    p.add_argument("--stable", default="auto", metavar="auto|T1,T2,...",
                   help="reference points; auto = all common points, unstable ones removed")
    p.add_argument("--rules", metavar="FILE", help="rule JSON (default: seed Table 5.1.2)")
    p.add_argument("--write-default-rules", metavar="FILE",
                   help="write the default rule file for editing, then continue")
    p.add_argument("--alpha", type=probability, default=0.05, help="significance level")
    p.add_argument("--power", type=probability, default=0.80, help="power for the MDD")
    p.add_argument("--test", choices=["F", "chi2"], default="F",
                   help="a-posteriori F (default) or a-priori chi^2")
    p.add_argument("--familywise", choices=["holm", "bonferroni", "none"], default="holm",
                   help="multiple-testing control over the targets of one epoch: holm "
                        "(default) or bonferroni keep the chance of any false alarm on a "
                        "stable slope <= alpha; none tests each target at alpha")
    p.add_argument("--transform", choices=["auto", "rigid", "similarity"], default="auto",
                   help="alignment on the stable points: auto = similarity (takes out each "
                        "epoch's scale error, common to all targets); rigid keeps the "
                        "epochs' scale and suits only a scale known far better than the "
                        "targets' sigma")
    p.add_argument("--north-azimuth", type=finite, default=0.0,
                   help="true azimuth of -Z (into the face), deg; trends become compass "
                        "azimuths")
    p.add_argument("--min-angle", type=non_negative, default=15.0,
                   help="strain: exclude triangles with a smaller angle (deg)")
    p.add_argument("--max-edge", type=positive, default=None,
                   help="strain: exclude triangles with a longer edge (m)")
    p.add_argument("--lines", metavar="T1-T2,T3-T4", help="line strain between pairs")
    p.add_argument("--joints", metavar="FILE",
                   help="joint sets CSV name,dip,dip_direction for kinematic hints")
    p.add_argument("--friction", type=non_negative, default=30.0, help="friction angle (deg)")
    p.add_argument("--slope", metavar="DIP,DIPDIR",
                   help="face orientation (default: fitted plane of the targets)")
    p.add_argument("--out", required=True, metavar="DIR")
    p.set_defaults(func=run, out_kind="folder")
    return p


def _read_joints(path):
    """{joint set: (dip, dip direction)} in degrees."""
    from rockphoto_plugin.core.project_files import _name, _number, read_table
    out, first = {}, {}
    for line, rec in read_table(path, ["name", "dip", "dip_direction"]):
        name = _name(rec, "name", path, line)
        if name in out:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "joint set '{name}' listed twice (first on line {first})"),
                                     name=name, first=int(first[name])),
                             path=path, line=line, field="name")
        dip = _number(rec, "dip", path, line)
        if not 0 <= dip <= 90:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "dip must be 0..90, got {dip:g}"),
                                     dip=dip), path=path, line=line, field="dip")
        out[name], first[name] = (dip, _number(rec, "dip_direction", path, line) % 360.0), line
    if not out:
        raise InputError(Message(QT_TRANSLATE_NOOP("EngineMessages", "no joint set listed")),
                         path=path)
    return out


def run(args):
    from rockphoto_plugin.core.deformation import analysis, rules
    from rockphoto_plugin.core.deformation.epochs import read_epoch
    from rockphoto_plugin.core.outputs import check_output
    if args.min_angle > 60:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the smallest angle of a triangle is at most 60°, so "
                                 "{min_angle:g} leaves no triangle"),
                                 min_angle=args.min_angle), field="--min-angle")
    if args.friction >= 90:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "a friction angle is below 90°")), field="--friction")
    if args.write_default_rules:
        check_output(args.write_default_rules, "file", "--write-default-rules")
        analysis.write_json(args.write_default_rules, rules.default_rules())
    ruleset = rules.load_rules(args.rules)
    ref = read_epoch(args.reference)
    eps = [read_epoch(p) for p in args.epoch]
    stable = "auto" if args.stable.strip() == "auto" else \
        [t.strip() for t in args.stable.split(",") if t.strip()]
    lines = None
    if args.lines:
        lines = []
        for item in args.lines.split(","):
            parts = item.strip().split("-")
            if len(parts) != 2 or not all(parts):
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "line pairs are given as A-B,C-D (got {item!r})"),
                                         item=item),
                                 field="lines")
            if parts[0] == parts[1]:
                raise InputError(Message(QT_TRANSLATE_NOOP(
                                         "EngineMessages",
                                         "line {line} needs two different targets"),
                                         line=item.strip()),
                                 field="lines")
            lines.append(tuple(parts))
    slope = None
    if args.slope:
        try:
            slope = tuple(float(v) for v in args.slope.split(","))
        except ValueError:
            slope = ()
        if len(slope) != 2 or not all(map(math.isfinite, slope)) or not 0 <= slope[0] <= 90:
            raise InputError(Message(QT_TRANSLATE_NOOP(
                                     "EngineMessages",
                                     "--slope is DIP,DIPDIR in degrees, dip 0..90 (got {slope!r})"),
                                     slope=args.slope),
                             field="slope")
    joints = _read_joints(args.joints) if args.joints else None
    res = analysis.compare(ref, eps, stable, ruleset, args.alpha, args.test, args.power,
                           args.transform, args.north_azimuth, args.min_angle,
                           args.max_edge, lines, joints, args.friction, slope,
                           familywise=args.familywise)
    analysis.write_outputs(args.out, res)
    al = res["alerts"]
    n_sig = sum(1 for r in res["displacements"] if r["significant"]
                and r["epoch"] == al["epoch"])
    print("compare: %d epoch(s); latest %s: %d significant target(s) (%s); overall level "
          "%s (%s); written to %s" % (len(eps), al["epoch"], n_sig, args.familywise,
                                      al["overall"]["level"],
                                      al["overall"].get("state_en", ""), args.out))
    for w in al["warnings"]:
        print("warning: " + w)
    return 0
