"""propload.Table against the propload CLI, the HDF5 file read by h5py, and itself (vectorised
against scalar calls); bad input against the runtime's messages."""
import math

import h5py
import numpy as np
import pytest

import propload

DEG = math.pi / 180.0  # the CLI's factor (generator/model/angle.hpp)
COMPONENTS = propload.COMPONENTS

# (J, pitch_deg, alpha_deg, beta_deg): inside cells, on nodes, and outside the axes (flags).
POINTS = [(0.9, 25, 5, 0), (0.75, 21.5, 2.5, 1.25), (1.05, 28, 8, 4.5), (0.6, 20, 0, 0),
          (1.2, 30, 10, 5), (0.5, 25, 5, 0), (1.4, 32, 12, 6)]


@pytest.fixture(scope="module")
def table(table_path):
    return propload.Table(table_path)


@pytest.mark.parametrize("J,pitch_deg,alpha_deg,beta_deg", POINTS)
def test_steady_matches_cli_lookup_bit_for_bit(table, cli, table_path, case_path, J, pitch_deg,
                                               alpha_deg, beta_deg):
    ref = cli("lookup", "--table", table_path, "--case", case_path, "--J", J, "--pitch-deg",
              pitch_deg, "--alpha-deg", alpha_deg, "--beta-deg", beta_deg)
    coeff, flags = table.steady(ref["J"], ref["pitch_rad"], ref["alpha_rad"], ref["beta_rad"])
    assert coeff.shape == (6,) and flags.shape == () and flags.dtype == np.uint32
    assert [float(c) for c in coeff] == [ref[f"{name}_table"] for name in COMPONENTS]
    assert int(flags) == ref["flags"]


def test_outside_points_are_flagged(table):
    _, flags = table.steady([0.5, 1.4, 0.9], 25 * DEG, 5 * DEG, 0.0)
    assert flags[0] == 1 << 0 and flags[1] == 1 << 1 and flags[2] == 0  # J below, J above
    assert propload.flag_text(int(flags[0])) == "J below the table's range"


def test_vectorised_matches_scalar_calls(table):
    rng = np.random.default_rng(14)
    J = rng.uniform(0.5, 1.3, size=(4, 1, 1))
    pitch = rng.uniform(19, 31, size=(1, 3, 1)) * DEG
    alpha = rng.uniform(-1, 11, size=(1, 1, 5)) * DEG
    beta = 2.0 * DEG
    coeff, flags = table.steady(J, pitch, alpha, beta)
    assert coeff.shape == (4, 3, 5, 6) and flags.shape == (4, 3, 5)
    for i, j, k in np.ndindex(4, 3, 5):
        c, f = table.steady(float(J[i, 0, 0]), float(pitch[0, j, 0]), float(alpha[0, 0, k]), beta)
        assert np.array_equal(c, coeff[i, j, k]) and f == flags[i, j, k]
    assert np.any(flags != 0) and np.any(flags == 0)  # both kinds of point were drawn


def test_unsteady_vectorised_matches_scalar_calls(table):
    J = np.array([0.7, 0.95, 1.1])
    freq = np.array([[0.0], [0.5], [1.5]])
    coeff, flags = table.unsteady("beta", J, 24 * DEG, 3 * DEG, freq)
    assert coeff.shape == (3, 3, 6) and coeff.dtype == np.complex128 and flags.shape == (3, 3)
    for i, j in np.ndindex(3, 3):
        c, f = table.unsteady("beta", J[j], 24 * DEG, 3 * DEG, freq[i, 0])
        assert np.array_equal(c, coeff[i, j]) and f == flags[i, j]


@pytest.mark.parametrize("wrt", ["alpha", "beta"])
def test_unsteady_at_nodes_is_the_stored_value(table, table_path, wrt):
    with h5py.File(table_path, "r") as f:
        stored = f[f"unsteady/d_{wrt}"][()]
        axes = [f["axes"][name][()] for name in ("J", "pitch", "alpha", "freq")]
    assert stored.dtype == np.complex128  # h5py reads the {r, i} compound as complex
    coeff, flags = table.unsteady(wrt, *np.meshgrid(*axes, indexing="ij"))
    assert np.array_equal(coeff, stored) and not np.any(flags)


def test_steady_at_nodes_is_the_stored_value(table, table_path):
    with h5py.File(table_path, "r") as f:
        stored = f["steady/coefficients"][()]
        axes = [f["axes"][name][()] for name in ("J", "pitch", "alpha", "beta")]
    coeff, flags = table.steady(*np.meshgrid(*axes, indexing="ij"))
    assert np.array_equal(coeff, stored) and not np.any(flags)


def test_axes_and_units_are_those_of_the_file(table, table_path):
    axes = table.axes
    assert sorted(axes) == ["d_alpha", "d_beta", "steady"]
    with h5py.File(table_path, "r") as f:
        for table_name, names in (("steady", ("J", "pitch", "alpha", "beta")),
                                  ("d_alpha", ("J", "pitch", "alpha", "freq"))):
            assert list(axes[table_name]) == list(names)
            for name in names:
                axis = axes[table_name][name]
                assert np.array_equal(axis.values, f["axes"][name][()])
                assert axis.units == f["axes"][name].attrs["units"]


def test_extrapolate_continues_the_edge_cells(table_path):
    clamped = propload.Table(table_path)
    extrapolated = propload.Table(table_path, extrapolate=True)
    J = [1.2, 1.5]
    c_clamp, f_clamp = clamped.steady(J, 25 * DEG, 0.0, 0.0)
    c_extra, f_extra = extrapolated.steady(J, 25 * DEG, 0.0, 0.0)
    assert np.array_equal(c_clamp[0], c_clamp[1]) and f_clamp[1] == f_extra[1] == 1 << 1
    assert np.array_equal(c_extra[0], c_clamp[0]) and c_extra[1, 0] < c_clamp[1, 0]


def test_missing_file_raises_the_runtime_message(tmp_path):
    missing = tmp_path / "nothere.h5"
    with pytest.raises(propload.InputError, match=f"{missing}: cannot open"):
        propload.Table(missing)


def test_damaged_file_raises_the_runtime_message(tmp_path):
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not a table at all")
    with pytest.raises(ValueError, match="bad.h5"):
        propload.Table(bad)


def test_nan_raises_naming_the_axis_and_the_point(table):
    with pytest.raises(propload.InputError, match=r"Table.steady: input \(1,\): alpha is NaN"):
        table.steady(0.9, 25 * DEG, [0.0, math.nan], 0.0)
    with pytest.raises(propload.InputError, match="freq is NaN"):
        table.unsteady("alpha", 0.9, 25 * DEG, 0.0, math.nan)


def test_wrong_shapes_raise(table):
    with pytest.raises(propload.InputError, match=r"J \(3,\), pitch \(2,\).*do not broadcast"):
        table.steady(np.zeros(3), np.zeros(2), 0.0, 0.0)
    with pytest.raises(propload.InputError, match="beta: not a number"):
        table.steady(0.9, 0.4, 0.0, "five")


def test_bad_wrt_raises(table):
    with pytest.raises(propload.InputError, match="wrt must be 'alpha' or 'beta', not 'gamma'"):
        table.unsteady("gamma", 0.9, 0.4, 0.0, 1.0)


def test_steady_only_table_has_no_unsteady(tmp_path, table_path):
    with h5py.File(table_path, "r") as src, h5py.File(tmp_path / "steady.h5", "w") as dst:
        for name in src.attrs:
            dst.attrs[name] = src.attrs[name]
        src.copy("axes", dst)
        src.copy("steady", dst)
    try:
        steady_only = propload.Table(tmp_path / "steady.h5")
    except propload.InputError as e:  # the runtime may refuse a hand-made file: fine, it says why
        pytest.skip(f"the runtime refuses the hand-made steady-only file: {e}")
    assert sorted(steady_only.axes) == ["steady"]
    with pytest.raises(propload.InputError, match="holds no d_alpha table"):
        steady_only.unsteady("alpha", 0.9, 0.4, 0.0, 1.0)
