"""proxemics.planning: seeded plans bit for bit as C++, settings, outcomes, path costs."""

import math

import numpy as np
import pytest

import proxemics
from proxemics import planning

from conftest import assert_bits_equal, reference
from test_social import field, field_numbers

BOX = ((0.0, 0.0), (5.0, 5.0))
START, GOAL = (0.5, 0.5), (4.5, 4.5)


def parse_plan(lines):
    status, count = lines[0][0], int(lines[0][1])
    path = np.array([[float.fromhex(x), float.fromhex(y)] for x, y in lines[1:1 + count]])
    costs = np.array([float.fromhex(line[0]) for line in lines[1 + count:]])
    return status, path.reshape(-1, 2), costs


def costs_of(c):
    return np.array([c.length, c.mechanical_work, c.integral_cost, c.max_cost])


@pytest.mark.parametrize("seed", [0, 3, 12345])
def test_seeded_plan_on_a_field_equals_cpp(seed):
    numbers = field_numbers() + [*BOX[0], *BOX[1], seed, 20000, *START, *GOAL]
    status, path, costs = parse_plan(reference("plan", numbers))
    f = field()
    planner = planning.Trrt(f, bounds=BOX, settings=planning.TrrtSettings(seed=seed,
                                                                          max_iterations=20000))
    result = planner.solve(START, GOAL)
    assert result.status.name == status == "solved"
    assert result.path.shape == path.shape and result.path.dtype == np.float64
    assert_bits_equal(result.path, path)
    assert_bits_equal(costs_of(planning.evaluate_path(f, result.path)), costs)
    # seed= overrides the settings' seed, with the same generator.
    other = planning.Trrt(f, bounds=BOX, settings=planning.TrrtSettings(max_iterations=20000))
    assert_bits_equal(other.solve(START, GOAL, seed=seed).path, path)


def test_seeded_plan_on_a_grid_with_obstacles_equals_cpp():
    rows, cols, res, origin = 30, 40, 0.25, (-1.0, 0.5)
    yy, xx = np.mgrid[0:rows, 0:cols]
    values = np.exp(-((xx - 20) ** 2 + (yy - 15) ** 2) / 40.0)
    values[5:25, 12] = np.nan  # a wall: NaN cells are obstacles
    start, goal = (-0.5, 1.0), (8.5, 7.5)
    numbers = [rows, cols, res, *origin] + list(values.ravel()) + [9, 50000, *start, *goal]
    status, path, costs = parse_plan(reference("plan_grid", numbers))
    grid = planning.GridCostField(values, res, origin)
    result = planning.Trrt(grid, settings=planning.TrrtSettings(seed=9, max_iterations=50000)) \
        .solve(start, goal)
    assert result.status.name == status == "solved"
    assert_bits_equal(result.path, path)
    assert_bits_equal(costs_of(planning.evaluate_path(grid, result.path)), costs)
    assert np.all(np.isfinite(grid.cost(planning.resample_path(result.path, 0.02))))


def test_outcomes_are_statuses_not_exceptions():
    f = field()
    short = planning.Trrt(f, bounds=BOX, settings=planning.TrrtSettings(max_iterations=1))
    result = short.solve(START, GOAL)
    assert result.status == planning.PlanStatus.no_solution and not result
    assert result.path.shape == (0, 2) and "iteration" in result.reason
    outside = planning.Trrt(f, bounds=BOX).solve((-3.0, 0.5), GOAL)
    assert outside.status == planning.PlanStatus.start_invalid


def test_settings_are_checked_and_used():
    with pytest.raises(proxemics.InputError, match="step must be finite and > 0, got -1"):
        planning.TrrtSettings(step=-1.0)
    with pytest.raises(proxemics.InputError, match="unknown setting 'stepp'"):
        planning.TrrtSettings(stepp=0.3)
    planner = planning.Trrt(field(), bounds=BOX)
    with pytest.raises(proxemics.InputError, match="goal_bias"):
        planner.settings = _bad_goal_bias()
    fine = planner.solve(START, GOAL).path
    planner.settings = planning.TrrtSettings(step=0.2)
    assert planner.settings.step == 0.2
    assert not np.array_equal(planner.solve(START, GOAL).path, fine)


def _bad_goal_bias():
    s = planning.TrrtSettings()
    s.goal_bias = 2.0  # attributes are not checked until the planner takes them
    return s


def test_bad_inputs():
    f = field()
    with pytest.raises(proxemics.InputError, match="needs bounds"):
        planning.Trrt(f)
    with pytest.raises(proxemics.InputError, match="upper > lower"):
        planning.Trrt(f, bounds=((0, 0), (0, 5)))
    with pytest.raises(TypeError):
        planning.Trrt("not a field", bounds=BOX)
    with pytest.raises(proxemics.InputError, match="2-D"):
        planning.GridCostField(np.zeros(5), 0.1)
    with pytest.raises(proxemics.InputError, match="resolution"):
        planning.GridCostField(np.zeros((2, 2)), -0.1)
    with pytest.raises(proxemics.InputError, match="row 1 is not finite"):
        planning.evaluate_path(f, [[0, 0], [math.nan, 1]])
    with pytest.raises(proxemics.InputError, match="spacing"):
        planning.evaluate_path(f, [[0, 0], [1, 1]], spacing=0.0)
    grid = planning.GridCostField(np.arange(6.0).reshape(2, 3), 0.5)
    assert grid.values.shape == (2, 3) and not grid.values.flags["WRITEABLE"]
    assert grid.cost((0.25, 0.25)) == 0.0 and grid.cost((1.25, 0.75)) == 5.0


def test_path_cost_settings_change_the_costs():
    f = field()
    path = [[0.5, 0.5], [2.5, 2.0], [4.5, 4.5]]
    base = planning.evaluate_path(f, path)
    assert planning.evaluate_path(f, path, spacing=0.5).integral_cost != base.integral_cost
    assert planning.evaluate_path(f, path, length_weight=0.1).mechanical_work != \
        base.mechanical_work
    assert base.length == pytest.approx(math.hypot(2.0, 1.5) + math.hypot(2.0, 2.5))
    assert planning.resample_path(path, 0.5).shape == (1 + 5 + 7, 2)  # ceil(2.5 / 0.5), ceil(3.2 / 0.5)
