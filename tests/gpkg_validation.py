"""GDAL's own GeoPackage validator (``validate_gpkg``, python3-gdal) for the
tests: every GeoPackage rockphoto writes must pass it, extra checks
included, without warnings."""
import pytest


def gpkg_problems(path):
    """(errors, warnings) of ``validate_gpkg -k --extra`` on ``path``: errors
    as "Req N: text", warnings as text (the test skips without python3-gdal)."""
    vg = pytest.importorskip("osgeo_utils.samples.validate_gpkg")
    checker = vg.GPKGChecker(str(path), abort_at_first_error=False, extra_checks=True,
                             log_msg=False, warning_msg=False)
    checker.check()
    return (["Req %s: %s" % (req, msg) if req else str(msg) for req, msg in checker.errors],
            list(checker.warnings))


def assert_valid_gpkg(path):
    errors, warnings = gpkg_problems(path)
    assert errors == [] and warnings == [], "%s: %s" % (path, "; ".join(errors + warnings))
