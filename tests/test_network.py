"""The lossy broadcast network: eq. 6 (p_success), eq. 13 (p_estimated), delivery draws."""

import math

import numpy as np
import pytest

from msgutil.sim.network import delivered, p_estimated, p_success
from msgutil.sim.streams import stream

PARAMS = [(0.4, 15.0), (1.0, 10.0), (0.1, 30.0)]


@pytest.mark.parametrize("eta, r", PARAMS)
def test_half_at_radius(eta, r):
    assert p_success(r, eta, r) == 0.5


@pytest.mark.parametrize("eta, r", PARAMS)
def test_closed_form_and_monotone(eta, r):
    d = np.linspace(0, 5 * r, 501)
    p = p_success(d, eta, r)
    assert np.allclose(p, 1 / (1 + np.exp(eta * (d - r))), rtol=1e-14, atol=0)
    assert (np.diff(p) < 0).all()
    assert ((p > 0) & (p < 1)).all()
    # symmetric about r: p(r + x) = 1 - p(r - x)
    x = np.linspace(0, r, 50)
    assert np.allclose(p_success(r + x, eta, r), 1 - p_success(r - x, eta, r), rtol=0, atol=1e-15)


@pytest.mark.parametrize("eta, r", PARAMS)
def test_limits(eta, r):
    assert p_success(1e6, eta, r) == pytest.approx(0.0, abs=1e-300)
    assert p_success(-1e6, eta, r) == pytest.approx(1.0, abs=1e-15)
    assert p_success(0.0, eta, r) == pytest.approx(1 / (1 + math.exp(-eta * r)), rel=1e-14)
    # no overflow warnings at extreme distances
    with np.errstate(all="raise"):
        p_success(np.array([0.0, 1e4, 1e8]), eta, r)


@pytest.mark.parametrize("eta, r", PARAMS)
def test_p_estimated(eta, r):
    for d in np.linspace(0, r, 20):
        assert p_estimated(d, eta, r) == pytest.approx(float(p_success(d, eta, r)), rel=1e-15)
    for d in [r + 1e-9, r + 1, 2 * r, 1e5]:
        assert p_estimated(d, eta, r) == p_success(r, eta, r) == 0.5
    assert isinstance(p_estimated(3.0, eta, r), float)


@pytest.mark.parametrize("distance", [0.0, 5.0, 12.0, 15.0, 18.0, 25.0, 40.0])
def test_delivery_frequency_matches_p_success(distance):
    eta, r, trials = 0.4, 15.0, 20000
    draws = [stream(7, "comms", t, 0, 1).random() for t in range(trials)]
    hits = sum(delivered(u, distance, eta, r) for u in draws)
    p = float(p_success(distance, eta, r))
    sigma = math.sqrt(trials * p * (1 - p))
    assert abs(hits - trials * p) <= 4 * sigma


def test_delivered_is_threshold_of_the_draw():
    p = float(p_success(12.0, 0.4, 15.0))
    assert delivered(0.0, 12.0, 0.4, 15.0)
    assert delivered(np.nextafter(p, 0), 12.0, 0.4, 15.0)
    assert not delivered(p, 12.0, 0.4, 15.0)
    assert not delivered(np.nextafter(1.0, 0), 12.0, 0.4, 15.0)
