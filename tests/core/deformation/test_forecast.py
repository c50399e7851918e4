import numpy as np
import pytest

from rockphoto_plugin.core.deformation import forecast as fc
from rockphoto_plugin.core.errors import InputError


def series(rng, tf=100.0, A=100.0, t_on=40.0, sig=3e-4, step=3.0, tend=90.0):
    t = np.arange(0, tend + 1e-9, step)
    v_on = 1 / (A * (tf - t_on))
    d = np.where(t < t_on, v_on * t,
                 v_on * t_on + (np.log(tf - t_on) - np.log(tf - t)) / A)
    return t, d + rng.normal(0, sig, t.size)


def coverage(draws=120, level=0.9):
    rng = np.random.default_rng(11)
    hit = n = 0
    for i in range(draws):
        t, d = series(rng)
        r = fc.forecast(t, d, level=level, n_boot=200, seed=i)
        if r["accelerating"]:
            n += 1
            hit += r["lower"] <= 100.0 <= r["upper"]
    return hit / n, n / draws


def test_prediction_interval_coverage():
    cov, acc = coverage()
    assert acc > 0.9
    assert 0.82 <= cov <= 0.99


def test_refuses_linear_series_and_short_series():
    rng = np.random.default_rng(0)
    t = np.arange(0, 60, 3.0)
    r = fc.forecast(t, 1e-4 * t + rng.normal(0, 3e-4, t.size))
    assert not r["accelerating"] and "not accelerating" in r["reason"]
    r = fc.forecast(t[:4], t[:4] * 1e-3)
    assert not r["accelerating"] and "too few" in r["reason"]
    with pytest.raises(InputError):
        fc.forecast([0, 2, 1, 3, 4, 5, 6], np.zeros(7))


def test_history_refits_each_epoch():
    t, d = series(np.random.default_rng(2))
    h = fc.forecast_history(t, d, n_boot=50)
    assert len(h) == len(t) - 5 and h[-1][1]["accelerating"]
