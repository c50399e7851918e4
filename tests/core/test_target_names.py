"""Uncoded targets named after a reference epoch (app.target_names): two
adjusted epochs of a simulated slope with 10 coded and 30 uncoded targets;
epoch 2's uncoded names are shuffled, a block of 4 uncoded targets moved by
27 mm, one target is gone and one is new."""
import shutil

import numpy as np
import pytest

from rockphoto_plugin.app.compare_job import CompareEpochsRequest, compare_epochs
from rockphoto_plugin.app.jobs import Cancelled
from rockphoto_plugin.app.site_store import (SiteError,
                                             open_site)
from rockphoto_plugin.app.target_names import (NameTargetsRequest, is_auto_name,
                                               name_targets_after)
from rockphoto_plugin.core.errors import InputError
from tests.site_fixtures import SHIFT, site_with_renumbered_targets

N_CODED = 10


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    path = str(tmp_path_factory.mktemp("names") / "site.gpkg")
    truth, moved, gone = site_with_renumbered_targets(path)
    return path, truth, moved, gone


@pytest.fixture
def site_path(built, tmp_path):
    path = str(tmp_path / "site.gpkg")
    shutil.copy(built[0], path)
    return (path,) + built[1:]


def _state(path, epoch):
    with open_site(path) as site:
        run = site.runs(epoch)[-1]
        return ([(o.photo, o.target, o.col_px, o.source, dict(o.extra))
                 for o in site.observations(epoch)],
                {t: tuple(p[0]) for t, p in site.result_points(run["id"]).items()},
                sorted((r["photo"], r["target"]) for r in site.residuals(run["id"])), run)


def test_compare_refuses_targets_not_named_after_the_reference(site_path):
    path = site_path[0]
    with pytest.raises(SiteError, match="not named after those of '2026-09'"):
        compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-10"]))


def test_the_targets_carry_the_reference_names(site_path):
    path, truth, moved, gone = site_path
    before = _state(path, "2026-10")
    res = name_targets_after(NameTargetsRequest(path, "2026-10"))
    assert res.reference == "2026-09"
    n_auto = sum(is_auto_name(t) for t in truth)
    assert res.matched == n_auto - 1                  # all but the new one
    assert res.ambiguous == []
    assert len(res.new_names) == 1
    # the new target: a name no target of the site had
    new_old = next(t for t, r in truth.items() if r is None)
    assert res.mapping[new_old] == res.new_names[0]
    with open_site(path) as site:
        ref_names = set(site.result_points(site.runs("2026-09")[-1]["id"]))
    assert res.new_names[0] not in ref_names and res.new_names[0] not in truth
    assert res.new_names[0] == "U%04d" % (max(int(t[1:]) for t in truth if is_auto_name(t)) + 1)
    for old, ref in truth.items():
        if is_auto_name(old) and ref is not None:
            assert res.mapping[old] == ref, old
    assert len(res.anchors) == N_CODED
    assert res.alignment_rms_mm < 5.0
    # the store: observations and the latest run renamed, nothing else changed
    obs, pts, resid, run = _state(path, "2026-10")
    expect = {t: res.mapping.get(t, t) for t in truth}
    assert sorted((p, expect[t], c, s) for p, t, c, s, _ in before[0]) == \
        sorted((p, t, c, s) for p, t, c, s, _ in obs)
    assert {expect[t]: x for t, x in before[1].items()} == pts
    assert sorted((p, expect[t]) for p, t in before[2]) == resid
    noted = [(e["renamed_from"], t) for _, t, _, _, e in obs if "renamed_from" in e]
    assert len(noted) == sum(expect[t] != t for _, t, *_ in before[0])
    assert all(expect[o] == t != o for o, t in noted)
    assert run["summary"]["target_names"]["reference"] == "2026-09"
    # the comparison now pairs the right targets: exactly the moved block
    cmp = compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-10"]))
    assert set(cmp.significant) == set(moved)
    d = {r["target"]: r["d_m"] for r in cmp.displacements}
    assert gone not in d and res.new_names[0] not in d
    for t in moved:
        assert abs(d[t] - np.linalg.norm(SHIFT)) < 0.005
    # named again: nothing changes
    again = name_targets_after(NameTargetsRequest(path, "2026-10", "2026-09"))
    assert again.renamed == {} and again.matched == res.matched
    print("alignment RMS %.2f mm, matched %d, new %s" % (res.alignment_rms_mm, res.matched,
                                                         res.new_names))


def test_a_swap_is_undone(site_path):
    path = site_path[0]
    name_targets_after(NameTargetsRequest(path, "2026-10"))
    obs0, pts0, _, _ = _state(path, "2026-10")
    with open_site(path) as site:
        site.rename_targets("2026-10", {"U0003": "U0007", "U0007": "U0003"})
    obs1, pts1, _, _ = _state(path, "2026-10")
    assert pts1["U0003"] == pts0["U0007"] and pts1["U0007"] == pts0["U0003"]
    res = name_targets_after(NameTargetsRequest(path, "2026-10"))
    assert res.renamed == {"U0003": "U0007", "U0007": "U0003"}
    assert _state(path, "2026-10")[1] == pts0


def test_rename_refuses_a_name_the_epoch_holds(site_path):
    path = site_path[0]
    with open_site(path) as site:
        with pytest.raises(SiteError, match="already holds"):
            site.rename_targets("2026-10", {"U0003": "U0007"})
        with pytest.raises(SiteError, match="same name"):
            site.rename_targets("2026-10", {"U0003": "X", "U0007": "X"})


def test_a_cancel_writes_nothing(site_path):
    path = site_path[0]
    before = _state(path, "2026-10")

    class CancelWhileRenaming:
        renaming = False

        def progress(self, fraction, text=None):
            self.renaming = self.renaming or text == "renaming"

        def is_canceled(self):
            return self.renaming

    with pytest.raises(Cancelled):
        name_targets_after(NameTargetsRequest(path, "2026-10"), CancelWhileRenaming())
    assert _state(path, "2026-10") == before


def test_too_few_coded_targets(tmp_path):
    path = str(tmp_path / "few.gpkg")
    site_with_renumbered_targets(path, n_coded=2)
    with pytest.raises(InputError, match="2026-09' and '2026-10' have 2 coded"):
        name_targets_after(NameTargetsRequest(path, "2026-10"))
    with pytest.raises(SiteError, match="named after itself"):
        name_targets_after(NameTargetsRequest(path, "2026-10", "2026-10"))
    # the comparison cannot check the names then: it says so
    res = compare_epochs(CompareEpochsRequest(path, "2026-09", ["2026-10"]))
    assert any("could not be checked" in w for w in res.warnings)
