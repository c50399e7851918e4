"""The README and the guides name only what exists (issue 17, "a guide a newcomer can
follow"): every ``rockphoto <command>`` and ``--option`` in their code is in the CLI's
argparse, every ``make <target>`` in the Makefile, every link and image resolves to a
file, and every name quoted in *italics* in a guide (menu entries, buttons, tabs,
dialogs; ``*A › B*`` is a path, each part checked) is a ``tr("…")`` text of
rockphoto_plugin/ (for guide_ja: a Japanese translation in i18n/rockphoto_ja.ts).
Convention of the guides: italics for rockphoto's own names, **bold** (English) or
「」 (Japanese) for QGIS's own menus. docs/cli.md is generated from argparse
(tools/cli_reference.py) and must be current."""
import argparse
import pathlib
import re
import sys
import xml.etree.ElementTree as ET

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
GUIDE_EN = ROOT / "docs" / "guide_en.md"
GUIDE_JA = ROOT / "docs" / "guide_ja.md"
CLI_MD = ROOT / "docs" / "cli.md"
CHECKED = [README, GUIDE_EN, GUIDE_JA, CLI_MD]


# ---- what exists -------------------------------------------------------------------

def cli_options():
    """{command: set of its --options} from the argparse of rockphoto_plugin.cli."""
    from rockphoto_plugin.cli import COMMAND_MODULES, build_parser
    parser = build_parser(COMMAND_MODULES)
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {name: {o for a in p._actions for o in a.option_strings}
            for name, p in sub.choices.items()}


def make_targets():
    text = (ROOT / "Makefile").read_text(encoding="utf-8")
    return set(re.findall(r"^([A-Za-z0-9_.-]+)\s*:(?!=)", text, re.M))


_TR = re.compile(r'\btr\(\s*"((?:[^"\\]|\\.)*)"')


def _plain(text):
    """A UI text without its accelerator (&K, (&K)) and surrounding space."""
    text = re.sub(r"\(&\w\)", "", text)
    return text.replace("&", "").strip()


def tr_texts():
    """Every tr("…") literal (its first string) in rockphoto_plugin/, accelerators removed."""
    out = set()
    for path in (ROOT / "rockphoto_plugin").rglob("*.py"):
        for m in _TR.finditer(path.read_text(encoding="utf-8")):
            out.add(_plain(m.group(1).encode().decode("unicode_escape")
                           if "\\" in m.group(1) else m.group(1)))
    return out


def ja_translations():
    tree = ET.parse(ROOT / "i18n" / "rockphoto_ja.ts")
    return {_plain(t.text) for t in tree.iter("translation") if t.text}


# ---- what the documents name -------------------------------------------------------

def code_segments(text):
    """The fenced blocks (line by line) and the inline `code` of a Markdown text."""
    segments = []
    for block in re.findall(r"^```[^\n]*\n(.*?)^```", text, re.M | re.S):
        segments.extend(block.splitlines())
    prose = re.sub(r"^```[^\n]*\n.*?^```", "", text, flags=re.M | re.S)
    segments.extend(re.findall(r"`([^`\n]+)`", prose))
    return segments


_CLI_NAME = re.compile(r"\brockphoto(?:_plugin\.cli)?\s+([a-z][a-z-]*)"
                       r"|(?<![\w-])(--[a-z][a-z0-9-]*)")


def unknown_cli_names(text, options):
    """'rockphoto X' with X no command, '--opt' no option of the command it follows
    (or, alone in its code, of any command)."""
    bad = []
    every = set().union(*options.values())
    for seg in code_segments(text):
        command = None
        for m in _CLI_NAME.finditer(seg):
            if m.group(1):
                command = m.group(1)
                if command not in options:
                    bad.append("rockphoto %s" % command)
                    command = None
            elif command is not None:
                if m.group(2) not in options[command] | {"--help"}:
                    bad.append("rockphoto %s %s" % (command, m.group(2)))
            elif m.group(2) not in every | {"--help"}:
                bad.append(m.group(2))
    return bad


def unknown_make_targets(text, targets):
    return ["make " + t for seg in code_segments(text)
            for t in re.findall(r"\bmake\s+([a-z][a-z0-9-]*)", seg) if t not in targets]


def broken_links(path):
    text = path.read_text(encoding="utf-8")
    text = re.sub(r"^```[^\n]*\n.*?^```", "", text, flags=re.M | re.S)
    refs = re.findall(r"\]\(([^)\s]+)\)", text) + re.findall(r'<img[^>]*\bsrc="([^"]+)"', text)
    bad = []
    for ref in refs:
        if re.match(r"[a-z]+:", ref) or ref.startswith("#"):
            continue
        if not (path.parent / ref.split("#")[0]).is_file():
            bad.append(ref)
    return bad


def italic_names(text):
    """The names quoted in *italics* (outside code), a '›' path split into its parts."""
    prose = re.sub(r"^```[^\n]*\n.*?^```", "", text, flags=re.M | re.S)
    prose = re.sub(r"`[^`\n]*`", "", prose)
    prose = re.sub(r"\*\*[^*\n]+\*\*", "", prose)
    names = []
    for m in re.finditer(r"(?<![*\w])\*([^*\n]+?(?:\n[^*\n]+?)?)\*(?![*\w])", prose):
        names.extend(" ".join(part.split()) for part in m.group(1).split("›"))
    return names


def unknown_italics(text, known):
    return [n for n in italic_names(text) if _plain(n) not in known]


# ---- the tests ---------------------------------------------------------------------

@pytest.fixture(scope="module")
def options():
    return cli_options()


@pytest.mark.parametrize("path", CHECKED, ids=lambda p: p.name)
def test_commands_and_options_exist(path, options):
    assert unknown_cli_names(path.read_text(encoding="utf-8"), options) == []


@pytest.mark.parametrize("path", CHECKED, ids=lambda p: p.name)
def test_make_targets_exist(path):
    assert unknown_make_targets(path.read_text(encoding="utf-8"), make_targets()) == []


@pytest.mark.parametrize("path", [README, GUIDE_EN, GUIDE_JA, CLI_MD,
                                  ROOT / "docs" / "formats.md", ROOT / "docs" / "engine.md"],
                         ids=lambda p: p.name)
def test_links_and_images_resolve(path):
    assert broken_links(path) == []


@pytest.mark.parametrize("path", [README, GUIDE_EN], ids=lambda p: p.name)
def test_english_ui_names_exist(path):
    names = italic_names(path.read_text(encoding="utf-8"))
    assert len(names) >= (5 if path == README else 20)      # the guide does quote them
    assert unknown_italics(path.read_text(encoding="utf-8"), tr_texts()) == []


def test_japanese_ui_names_exist():
    text = GUIDE_JA.read_text(encoding="utf-8")
    assert len(italic_names(text)) >= 20
    assert unknown_italics(text, ja_translations()) == []


def test_cli_reference_is_current():
    sys.path.insert(0, str(ROOT / "tools"))
    try:
        import cli_reference
    finally:
        sys.path.pop(0)
    assert CLI_MD.read_text(encoding="utf-8") == cli_reference.reference(), \
        "docs/cli.md is stale: run python tools/cli_reference.py"


def test_the_checks_find_wrong_names(options, tmp_path):
    """Each check can fail: a misspelt command, option, target, link and menu name."""
    assert unknown_cli_names("`rockphoto adjst --out d`", options) == ["rockphoto adjst"]
    assert unknown_cli_names("```\nrockphoto adjust --cameras c --outt d\n```", options) \
        == ["rockphoto adjust --outt"]
    assert unknown_cli_names("`--no-such-option`", options) == ["--no-such-option"]
    assert unknown_cli_names("`rockphoto adjust --datum control --out d`", options) == []
    assert unknown_make_targets("`make demoo`", make_targets()) == ["make demoo"]
    doc = tmp_path / "x.md"
    doc.write_text("[a](missing.md) ![b](img/none.png) [c](x.md) [d](https://e.org)",
                   encoding="utf-8")
    assert broken_links(doc) == ["missing.md", "img/none.png"]
    assert unknown_italics("*RockPhoto › Site dok* then *Adjust*", tr_texts()) == ["Site dok"]
    assert unknown_italics("*RockPhoto › 現場ドック*", ja_translations()) == []
    assert unknown_italics("*現場ドツク*", ja_translations()) == ["現場ドツク"]
    assert italic_names("*Import bar\n  library…* and *Adjust*") == \
        ["Import bar library…", "Adjust"]


@pytest.mark.parametrize("name", ["formats.md", "engine.md"])
def test_reference_pages_name_real_commands(name, options):
    """formats.md and engine.md also quote other tools' options (pip, validate_gpkg, the
    benches): there only what follows a `rockphoto <command>` is checked."""
    text = (ROOT / "docs" / name).read_text(encoding="utf-8")
    assert [n for n in unknown_cli_names(text, options) if n.startswith("rockphoto")] == []
    assert unknown_make_targets(text, make_targets()) == []
