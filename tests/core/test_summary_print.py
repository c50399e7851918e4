"""The printed summary gives σ with three significant digits, in µm below
0.1 mm (issue 8: a panel's 0.004 mm was printed 'sX 0.00')."""
import io

from rockphoto_plugin.commands.adjust import print_summary


def _summary(sigma):
    return {"datum": "inner-points", "observations": 10, "unknowns": 5, "constraints": 7,
            "redundancy": 12, "sigma0": 1.0, "sigma0_px": 0.02, "rms_px": 0.02,
            "iterations": 3, "converged": True, "sigma_X": sigma, "sigma_Y": sigma / 2,
            "sigma_Z": sigma * 2, "sigma_XYZ": sigma, "scale_defined": True,
            "rejected": [], "warnings": [], "seconds": 0.1}


def _printed(sigma, scale_defined=True):
    out = io.StringIO()
    print_summary(dict(_summary(sigma), scale_defined=scale_defined), out)
    return [line for line in out.getvalue().splitlines() if "precision" in line][0]


def test_micrometres_below_a_tenth_of_a_millimetre():
    assert _printed(4.2e-6) == "internal precision  sX 4.20  sY 2.10  sZ 8.40  sXYZ 4.20 µm"


def test_millimetres_otherwise():
    assert _printed(5.7e-4) == "internal precision  sX 0.570  sY 0.285  sZ 1.14  sXYZ 0.570 mm"


def test_no_unit_without_scale():
    """A free network without scale bar or control: the network's own units,
    no mm or µm (issue 17.3)."""
    assert _printed(5.7e-4, False) == ("internal precision  sX 0.000570  sY 0.000285  "
                                       "sZ 0.00114  sXYZ 0.000570 (scale arbitrary: no scale "
                                       "bar or control)")
