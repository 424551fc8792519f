"""propload.evaluate and propload.unsteady (the BEM model) against `propload eval` and
`propload unsteady`, bit for bit; bad input against the case reader's messages."""
import math

import numpy as np
import pytest

import propload

DEG = math.pi / 180.0  # the CLI's factor (generator/model/angle.hpp)


@pytest.fixture(scope="module")
def case(case_path):
    return propload.Case(case_path)


def test_case_properties(case):
    assert case.blade_count == 4 and case.tip_radius_m == 1.625 and case.hub_radius_m == 0.316


def test_evaluate_matches_cli_eval_bit_for_bit(case, case_path, cli):
    J = np.array([0.6, 1.1])
    alpha_deg = np.array([[0.0], [7.0]])
    coeff, converged = propload.evaluate(case, J, 25 * DEG, alpha_deg * DEG, 2 * DEG)
    assert coeff.shape == (2, 2, 6) and converged.shape == (2, 2)
    for i, j in np.ndindex(2, 2):
        ref = cli("eval", "--case", case_path, "--J", J[j], "--pitch-deg", 25, "--alpha-deg",
                  alpha_deg[i, 0], "--beta-deg", 2)
        assert [float(c) for c in coeff[i, j]] == [ref[n] for n in propload.COMPONENTS]
        assert bool(converged[i, j]) == ref["converged"]


@pytest.mark.parametrize("wrt", ["alpha", "beta"])
def test_unsteady_matches_cli_bit_for_bit(case, case_path, cli, wrt):
    for freq in [0.0, 1.5]:
        coeff, converged = propload.unsteady(case_path, wrt, 0.8, 22 * DEG, 4 * DEG, 0.0, [freq])
        assert coeff.shape == (1, 6) and converged
        ref = cli("unsteady", "--case", case_path, "--J", 0.8, "--pitch-deg", 22, "--alpha-deg",
                  4, "--freq", freq, "--wrt", wrt)
        assert [complex(c) for c in coeff[0]] == [complex(*ref[n]) for n in propload.COMPONENTS]
        assert bool(converged) == ref["converged"]


def test_pitch_for_beta75_matches_the_table_provenance(case, table_path):
    import h5py
    with h5py.File(table_path, "r") as f:
        twist075 = f.attrs["blade_angle_075R_at_zero_pitch"]
    assert case.pitch_for_beta75(0.3) == pytest.approx(0.3 - twist075, abs=1e-12)


def test_missing_case_raises_the_reader_message(tmp_path):
    with pytest.raises(propload.InputError, match="nothere.xml: cannot open case file"):
        propload.Case(tmp_path / "nothere.xml")


def test_malformed_case_raises_the_reader_message(source_dir):
    bad = f"{source_dir}/tests/data/bad/missing_attribute.xml"
    with pytest.raises(propload.InputError, match="missing attribute 'tipRadius'"):
        propload.evaluate(bad, 0.5, 0.3, 0.0, 0.0)


def test_nan_and_bad_arguments_raise(case):
    with pytest.raises(propload.InputError, match="evaluate: alpha holds a value that is not"):
        propload.evaluate(case, 0.5, 0.3, math.nan, 0.0)
    with pytest.raises(propload.InputError, match="do not broadcast"):
        propload.evaluate(case, [0.5, 0.6], [0.3, 0.4, 0.5], 0.0, 0.0)
    with pytest.raises(propload.InputError, match="freq must not be negative"):
        propload.unsteady(case, "alpha", 0.5, 0.3, 0.0, 0.0, [-1.0])
    with pytest.raises(propload.InputError, match="tolerance must lie in"):
        propload.evaluate(case, 0.5, 0.3, 0.0, 0.0, tolerance=0.5)
