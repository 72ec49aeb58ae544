"""proxemics.social: values bit for bit as the C++ library's, and the refusals."""

import math

import numpy as np
import pytest

import proxemics
from proxemics import fuzzy, social

from conftest import assert_bits_equal, floats, reference

# (x, y, facing, gender, r, vx, vy, sigma_si override or nan)
PEOPLE = [(2.0, 2.2, math.pi, 1, 0.4, 0.0, 0.0, math.nan),
          (3.2, 3.4, -math.pi / 2, 0, 0.8, 0.3, -0.2, math.nan),
          (0.7, 4.1, 0.3, 1, 0.05, 0.0, 0.0, 0.35)]
ROBOT = (0.5, 0.5)
PARAMETERS = (1.3, 0.45, 0.8, 0)  # A, sigma_f0, gamma_f, combination (0: sum)


def people():
    out = []
    for k, (x, y, facing, g, r, vx, vy, s) in enumerate(PEOPLE):
        out.append(social.Person((x, y), facing=facing,
                                 gender=social.Gender.female if g else social.Gender.male,
                                 relationship=r, velocity=(vx, vy), id=f"p{k}",
                                 sigma_si=None if math.isnan(s) else s))
    return out


def field():
    a, s0, gf, _ = PARAMETERS
    return social.SocialField(people(), social.FieldParameters(a, s0, gf), robot=ROBOT)


def field_numbers():
    numbers = [len(PEOPLE)]
    for person in PEOPLE:
        numbers += person
    return numbers + list(ROBOT) + list(PARAMETERS)


def test_field_equals_cpp_bit_for_bit():
    rng = np.random.default_rng(7)
    points = rng.uniform(-1.0, 6.0, size=(500, 2))
    grid = social.Grid((-0.3, 0.1), 0.07, 37, 53)
    numbers = field_numbers() + [len(points)] + list(points.ravel()) + [-0.3, 0.1, 0.07, 37, 53]
    out = floats(reference("field", numbers))
    f = field()
    n, m, v = len(points), len(PEOPLE), 72
    expected_cost, out = out[:n], out[n:]
    expected_gradient, out = out[:2 * n], out[2 * n:]
    expected_spreads, out = out[:3 * m], out[3 * m:]
    expected_bp, out = out[:2 * v], out[2 * v:]
    expected_bi, out = out[:2 * v], out[2 * v:]
    assert_bits_equal(f.cost(points), expected_cost)
    assert_bits_equal(f.gradient(points), expected_gradient)
    assert_bits_equal(f.spreads, expected_spreads)
    assert_bits_equal(f.private_area_boundary(0), expected_bp)
    assert_bits_equal(f.interaction_boundary(0), expected_bi)
    raster = f.rasterize(grid)
    assert raster.shape == (37, 53) and raster.dtype == np.float64
    assert raster.flags["C_CONTIGUOUS"]
    assert_bits_equal(raster, out)
    # One point gives a float, the same value.
    assert f.cost(points[3]) == f.cost(points)[3]
    assert isinstance(f.cost(points[3]), float)


def test_rasterize_layout_is_map_server_s():
    f = field()
    grid = social.Grid((-0.3, 0.1), 0.07, 37, 53)
    raster = f.rasterize(grid)
    row, col = 30, 4  # row 0 is the lowest y
    centre = (grid.origin[0] + (col + 0.5) * 0.07, grid.origin[1] + (row + 0.5) * 0.07)
    assert raster[row, col] == pytest.approx(f.cost(centre), rel=1e-12, abs=1e-300)
    assert np.array_equal(grid.xs, -0.3 + (np.arange(53) + 0.5) * 0.07)
    assert grid.extent == (-0.3, -0.3 + 53 * 0.07, 0.1, 0.1 + 37 * 0.07)


def test_rasterize_options_change_or_keep_the_result():
    f = field()
    grid = social.Grid.covering((0, 0), (5, 5), 0.05)
    full = f.rasterize(grid)
    assert_bits_equal(f.rasterize(grid, threads=2), full)
    cut = f.rasterize(grid, cutoff_epsilon=1e-3)
    assert not np.array_equal(cut, full)
    assert np.max(np.abs(cut - full)) < 3 * 1e-3
    with pytest.raises(proxemics.InputError, match="cutoff_epsilon"):
        f.rasterize(grid, cutoff_epsilon=-1.0)


def test_points_of_other_layouts_and_dtypes():
    f = field()
    rng = np.random.default_rng(3)
    points = rng.uniform(0, 5, size=(64, 2))
    expected = f.cost(points)
    wide = np.zeros((64, 3))
    wide[:, :2] = points
    assert_bits_equal(f.cost(wide[:, :2]), expected)  # strided, read in place
    assert_bits_equal(f.cost(np.asfortranarray(points)), expected)
    assert_bits_equal(f.cost(points.tolist()), expected)
    as_float32 = points.astype(np.float32)
    assert_bits_equal(f.cost(as_float32), f.cost(as_float32.astype(np.float64)))
    integers = np.array([[1, 2], [3, 4]], dtype=np.int32)
    assert_bits_equal(f.cost(integers), f.cost(integers.astype(np.float64)))
    assert f.cost(np.empty((0, 2))).shape == (0,)


@pytest.mark.parametrize("bad", [np.zeros((4, 3)), np.zeros((2, 2, 2)), np.zeros(3), np.zeros(())])
def test_wrong_shapes_are_refused(bad):
    with pytest.raises(proxemics.InputError, match=r"shape \(N, 2\)"):
        field().cost(bad)


@pytest.mark.parametrize("bad", [np.zeros((4, 2), dtype=complex), np.zeros((4, 2), dtype=bool),
                                 np.array([["a", "b"]]), np.array([[None, 1]], dtype=object)])
def test_wrong_dtypes_are_refused(bad):
    with pytest.raises(TypeError, match="real numbers"):
        field().cost(bad)


@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf])
def test_non_finite_points_are_refused(value):
    points = np.ones((5, 2))
    points[3, 1] = value
    with pytest.raises(proxemics.InputError, match="row 3 is not finite"):
        field().cost(points)
    with pytest.raises(ValueError):
        field().gradient(points)


def test_bad_people_and_parameters_carry_the_cpp_message():
    with pytest.raises(proxemics.InputError, match=r"person 0 \('x'\): 'position' must be finite"):
        social.SocialField([social.Person((math.nan, 1.0), id="x")])
    with pytest.raises(ValueError, match=r"'relationship' must lie in \[0, 1\]"):
        social.SocialField([social.Person((0, 0), relationship=1.5)])
    with pytest.raises(proxemics.Error, match="amplitude"):
        social.SocialField([], social.FieldParameters(amplitude=-1.0))
    with pytest.raises(proxemics.InputError, match="gender"):
        social.Person((0, 0), gender="robot")
    with pytest.raises(proxemics.NotFoundError):
        field().person_cost(7, (0.0, 0.0))
    with pytest.raises(proxemics.InputError, match="frontal_law"):
        social.SocialField(people(), frontal_law="shrinking")
    with pytest.raises(proxemics.InputError, match="resolution"):
        social.Grid((0, 0), 0.0, 3, 3)


def test_lateral_spread_sources_change_the_spreads():
    base = social.SocialField(people()[:2], robot=ROBOT)
    fixed = social.SocialField(people()[:2], robot=ROBOT, lateral_spread=0.7)
    assert np.all(fixed.spreads[:, 2] == 0.7)
    called = social.SocialField(people()[:2], robot=ROBOT,
                                lateral_spread=lambda p, robot: 0.1 + p.relationship)
    assert called.spreads[1, 2] == 0.1 + 0.8
    model = fuzzy.RelationshipModel(means=(0.2, 0.5, 0.8))
    learned = social.SocialField(people()[:2], robot=ROBOT, lateral_spread=model)
    assert not np.array_equal(learned.spreads[:, 2], base.spreads[:, 2])
    growing = social.SocialField(people()[:2], robot=ROBOT, frontal_law="growing")
    assert growing.spreads[1, 0] > base.spreads[1, 0]  # person 1 walks


def test_approach_pose_lies_on_the_private_boundary():
    f = field()
    position, heading = f.approach_pose(0, social.Side.front_left)
    assert f.person_cost(0, position) == pytest.approx(social.PRIVATE_AREA_LEVEL, rel=1e-9)
    to_person = np.asarray(PEOPLE[0][:2]) - position
    assert heading == pytest.approx(math.atan2(to_person[1], to_person[0]))
    distance = f.level_set_distance(0, math.pi / 4, social.PRIVATE_AREA_LEVEL)
    assert np.hypot(*to_person) == pytest.approx(distance)


def test_sizes_are_capped_before_allocating():
    f = field()
    with pytest.raises(proxemics.InputError, match="cells, more than"):
        f.rasterize(social.Grid((0, 0), 0.01, 1 << 20, 1 << 20))
    with pytest.raises(proxemics.InputError, match="'vertices' must be at most"):
        f.private_area_boundary(0, vertices=1 << 40)
    with pytest.raises(proxemics.InputError, match="at least 3"):
        f.private_area_boundary(0, vertices=2)


def test_combination_max_never_exceeds_the_amplitude():
    crowd = [social.Person((1.0, 1.0)), social.Person((1.1, 1.0))]
    summed = social.SocialField(crowd).cost((1.05, 1.0))
    largest = social.SocialField(crowd, social.FieldParameters(
        combination=social.Combination.max)).cost((1.05, 1.0))
    assert summed > 1.0 >= largest > 0.9


def test_write_ros_map(tmp_path):
    f = field()
    grid = social.Grid((-0.3, 0.1), 0.07, 37, 53)
    values = f.rasterize(grid)
    social.write_ros_map(str(tmp_path / "map"), values, grid)
    yaml = (tmp_path / "map.yaml").read_text()
    assert "resolution: 0.07\n" in yaml and "origin: [-0.3, 0.1, 0.0]" in yaml
    pgm = (tmp_path / "map.pgm").read_bytes()
    assert pgm.startswith(b"P5\n53 37\n255\n") and len(pgm) == len(b"P5\n53 37\n255\n") + 37 * 53
    assert min(pgm[13:]) == 255 - 254  # the map maximum is lethal
    social.write_ros_map(str(tmp_path / "half"), values, grid, lethal_value=2 * values.max())
    assert min((tmp_path / "half.pgm").read_bytes()[13:]) == 255 - 127
    with pytest.raises(proxemics.InputError, match="shape"):
        social.write_ros_map(str(tmp_path / "bad"), values[:, 1:], grid)
    with pytest.raises(proxemics.InputError, match="lethal_value"):
        social.write_ros_map(str(tmp_path / "bad"), values, grid, lethal_value=-1.0)
    with pytest.raises(proxemics.FileError, match="no_such_dir"):
        social.write_ros_map(str(tmp_path / "no_such_dir" / "map"), values, grid)
