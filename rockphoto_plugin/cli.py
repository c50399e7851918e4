"""Command line of rockphoto: ``python -m rockphoto_plugin.cli <command> ...``.

Each sub-command lives in ``rockphoto_plugin/commands/<name>.py`` and exposes
``add_parser(subparsers)`` (which registers the sub-parser and sets
``func=run``) and ``run(args) -> int``.  The commands hold no logic of their
own: they parse files and call the engine in ``rockphoto_plugin.core``.
"""
import argparse
import importlib
import sys

from rockphoto_plugin.core.errors import InputError

#: sub-command modules, in the order ``--help`` lists them
COMMAND_MODULES = [
    "adjust",
    "plan",
    "compare",
    "forecast",
    "tscheck",
    "detect",
    "sheet",
    "pipeline",
]


def build_parser():
    parser = argparse.ArgumentParser(
        prog="python -m rockphoto_plugin.cli",
        description="rockphoto: close-range photogrammetry for rock-slope monitoring",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module("rockphoto_plugin.commands." + name).add_parser(sub)
    return parser


def main(argv=None):
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except InputError as exc:
        print("rockphoto: error: %s" % exc, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
