"""``sheet``: printable true-size pages of ring-coded targets."""
import re

import pytest

from rockphoto_plugin import cli
from rockphoto_plugin.core.targets import ringcodes


def test_pages_are_true_size_and_carry_every_id(tmp_path):
    out = tmp_path / "targets.svg"
    assert cli.main(["sheet", "--kind", "ring12", "--ids", "1-20,25", "--dot-mm", "12",
                     "--out", str(out)]) == 0
    per_page = ringcodes.sheet_capacity(12.0)
    pages = sorted(tmp_path.glob("targets*.svg"))
    assert len(pages) == -(-21 // per_page)
    labels, dots = [], []
    for p in pages:
        text = p.read_text(encoding="utf-8")
        assert 'width="210mm" height="297mm" viewBox="0 0 210 297"' in text
        labels += [int(m) for m in re.findall(r">ring12 (\d+)</text>", text)]
        dots += [float(r) for r in re.findall(r'<circle [^>]*r="([0-9.]+)" fill="#fff"', text)]
    assert labels == list(range(1, 21)) + [25]
    assert dots == pytest.approx([6.0] * 21)            # 12 mm dots, printed at 100 %


def test_bad_ids_and_sizes_are_refused(tmp_path, capsys):
    out = str(tmp_path / "t.svg")
    assert cli.main(["sheet", "--ids", "5-2", "--out", out]) == 2
    assert "--ids" in capsys.readouterr().err
    n = len(ringcodes.code_table(12))
    assert cli.main(["sheet", "--ids", "%d" % (n + 1), "--out", out]) == 2
    assert "out of range" in capsys.readouterr().err
    assert cli.main(["sheet", "--ids", "1", "--dot-mm", "80", "--out", out]) == 2
    assert "does not fit" in capsys.readouterr().err
