"""viznav.Rewards: the reward term plugins on their own, over a Python world's signals."""
import pytest

import viznav

SIGNALS = ["collided", "min_depth", "out_of_bounds", "remaining_distance", "prev_remaining_distance"]


def signals(collided=0.0, min_depth=50.0, out_of_bounds=0.0, remaining=60.0, before=61.0):
    return {"collided": collided, "min_depth": min_depth, "out_of_bounds": out_of_bounds,
            "remaining_distance": remaining, "prev_remaining_distance": before}


def test_the_collision_and_progress_terms_compute_their_equations():
    rewards = viznav.Rewards(SIGNALS, [
        {"plugin": "collision", "params": {"lambda": 1, "rho": -100, "zeta": 2, "out_of_bounds": True}},
        {"plugin": "progress", "weight": 2, "params": {"k": 1, "gamma": 1}},
    ])
    assert rewards.names == ["collision", "progress"]
    # Eq. (8): rho on a collision; progress: k metres closer, weighted 2 (Eq. 12).
    r, terms = rewards.compute(signals(collided=1.0, remaining=58.5, before=61.0), signals())
    assert terms["collision"] == -100
    assert terms["progress"] == pytest.approx(2.5)
    assert r == pytest.approx(-100 + 2 * 2.5)
    # Eq. (8) without a collision: lambda while the nearest depth is beyond zeta.
    r, terms = rewards.compute(signals(min_depth=10.0), signals())
    assert terms["collision"] == 1
    # ... and -1 / min(depth) nearer than zeta.
    r, terms = rewards.compute(signals(min_depth=1.25), signals())
    assert terms["collision"] == pytest.approx(-0.8)


def test_signals_by_position_or_name_and_bad_ones_named():
    rewards = viznav.Rewards(SIGNALS, [{"plugin": "progress", "params": {"gamma": 1}}])
    by_name = rewards.compute(signals(remaining=50.0, before=52.0), signals())
    by_position = rewards.compute([0, 50, 0, 50.0, 52.0], [0, 50, 0, 60, 61])
    assert by_name == by_position
    with pytest.raises(viznav.Error, match=r"signals must be 5 numbers"):
        rewards.compute([1.0], [1.0])
    with pytest.raises(viznav.Error, match=r"the signals have no \['prev_remaining_distance'\]"):
        rewards.compute({"remaining_distance": 1.0, "collided": 0, "min_depth": 1, "out_of_bounds": 0}, signals())
    with pytest.raises(viznav.Error, match=r"needs the signal 'remaining_distance', which the signals given does not publish"):
        viznav.Rewards(["x"], [{"plugin": "distance"}])
    with pytest.raises(viznav.Error, match=r"no reward plugin named 'colision'.*did you mean 'collision'"):
        viznav.Rewards(SIGNALS, [{"plugin": "colision"}])
