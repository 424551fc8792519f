"""propload.Table on a table of format version 2 (tests/data/cross_flow_small.grid.xml): axes
named as in the file (h5py), the stored reference-frame values at the nodes, the velocity entry
against the angles entry, and both derivatives against the direct model at beta != 0."""
import math

import h5py
import numpy as np
import pytest

import propload


@pytest.fixture(scope="module")
def table(table_v2_path):
    return propload.Table(table_v2_path)


def test_axes_are_those_of_the_file(table, table_v2_path):
    assert table.format_version == 2
    with h5py.File(table_v2_path, "r") as f:
        for name in ("J_axial", "pitch", "J_cross"):
            np.testing.assert_array_equal(table.axes["steady"][name].values, f["steady"][name][:])
            assert table.axes["steady"][name].units == f["steady"][name].attrs["units"]
        np.testing.assert_array_equal(table.axes["d_alpha"]["freq"].values, f["unsteady/freq"][:])


def test_nodes_in_the_reference_direction_are_the_stored_values(table, table_v2_path):
    with h5py.File(table_v2_path, "r") as f:
        ja, pitch, jc = (f["steady"][n][:] for n in ("J_axial", "pitch", "J_cross"))
        stored = f["steady/coefficients"][:]
    i, k, m = 2, 1, 3
    # alpha = theta, beta = 0 is the reference frame: the stored value comes back.
    coeff, flags = table.steady(math.hypot(ja[i], jc[m]), pitch[k], math.atan2(jc[m], ja[i]), 0.0)
    assert flags == 0
    np.testing.assert_allclose(coeff, stored[i, k, m], rtol=0, atol=1e-15)


def test_velocity_entry_is_the_angles_entry(table):
    rng = np.random.default_rng(3)
    J = rng.uniform(0.1, 1.2, 50)
    alpha = rng.uniform(-0.8, 0.8, 50)
    beta = rng.uniform(-0.5, 0.5, 50)
    pitch = rng.uniform(20, 30, 50) * math.pi / 180
    n, D = 30.0, 1.8
    V = J * n * D
    u, v, w = V * np.cos(alpha) * np.cos(beta), V * np.sin(beta), V * np.sin(alpha) * np.cos(beta)
    by_velocity, f1 = table.steady_velocity(pitch, u, v, w, n, D)
    by_angles, f2 = table.steady(J, pitch, alpha, beta)
    np.testing.assert_allclose(by_velocity, by_angles, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(f1, f2)


@pytest.mark.parametrize("psi", [0.9, 2.4, -0.7])
def test_derivatives_at_sideslip_match_the_direct_model(table, case_path, psi):
    case = propload.Case(case_path)
    # A node of the unsteady axes (J_axial 0.8, J_cross 0.8), the cross-flow turned by psi.
    ja, jc, pitch = 0.8, 0.8, 20 * math.pi / 180
    J = math.hypot(ja, jc)
    alpha, beta = math.atan2(jc * math.sin(psi), ja), math.asin(jc * math.cos(psi) / J)
    assert abs(beta) > 0.1
    d_alpha, d_beta, flags = table.derivatives(J, pitch, alpha, beta, 1.0)
    assert flags == 0
    for wrt, got in (("alpha", d_alpha), ("beta", d_beta)):
        direct, converged = propload.unsteady(case, wrt, J, pitch, alpha, beta, [1.0],
                                              tolerance=1e-3)
        direct = np.asarray(direct).reshape(6)
        assert np.max(np.abs(got - direct)) < 1e-2 * np.max(np.abs(direct))
