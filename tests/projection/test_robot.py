"""The robot model and its duration model: PR2 figures from DESIGN.md, every figure sourced."""
from __future__ import annotations

from importlib import resources

import pytest
import yaml

from app.projection.robot import load_robot, profile_position, profile_time


def _entries(tree):
    for k, v in tree.items():
        if isinstance(v, dict) and "value" in v:
            yield k, v
        elif isinstance(v, dict):
            yield from _entries(v)


@pytest.mark.parametrize("name", ["durations.yaml", "robot.yaml"])
def test_every_figure_has_a_unit_and_a_source(name):
    data = yaml.safe_load(resources.files("app.projection").joinpath(name).read_text())
    entries = list(_entries(data))
    assert len(entries) >= 15
    for key, entry in entries:
        assert entry.get("unit") and len(entry.get("source", "")) > 10, key


def test_pr2_navigation_limits_and_footprint():
    r = load_robot()
    d = r.durations
    assert (d.forward_speed, d.sideways_speed, d.rotation_speed, d.acceleration, d.rotation_accel) == \
        (0.55, 0.1, 1.0, 2.5, 3.2)
    assert r.footprint == pytest.approx(0.668)
    assert r.payload == pytest.approx(1.8)
    assert r.needs_both_hands("Tray") and not r.needs_both_hands("DinnerPlate")
    assert r.is_stackable("DinnerPlate") and not r.is_stackable("DrinkingMug")


def test_trapezoidal_motion_profile():
    # 5.5 m at 0.55 m/s with 2.5 m/s^2: cruise 10 s plus one v/a = 0.22 s for speeding up and slowing down
    assert profile_time(5.5, 0.55, 2.5) == pytest.approx(10.22)
    # too short to reach top speed: a triangle, 2 * sqrt(d / a)
    assert profile_time(0.1, 0.55, 2.5) == pytest.approx(2 * (0.1 / 2.5) ** 0.5)
    total = profile_time(3.0, 0.55, 2.5)
    assert profile_position(total, 3.0, 0.55, 2.5) == pytest.approx(3.0)
    assert profile_position(total / 2, 3.0, 0.55, 2.5) == pytest.approx(1.5)


def test_reach_from_the_base_pose():
    r = load_robot()
    pose = (0.0, 0.0, 0.0)                       # facing +x
    assert r.can_reach(pose, "left", (0.6, 0.2, 0.9))
    assert not r.can_reach(pose, "left", (1.2, 0.0, 0.9))      # too far
    assert not r.can_reach(pose, "right", (-0.6, 0.0, 0.9))    # behind the robot
