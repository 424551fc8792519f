"""propload from Python: the runtime's load tables, vectorised over numpy arrays, and the BEM
model itself for direct evaluation.

Units as in the C runtime (propload/runtime.h): radians for pitch, alpha and beta; J = V/(nD);
freq = f/n. Coefficients in the thesis normalisation, last axis CFx CFy CFz CMx CMy CMz (README,
"Axes and signs"). Bad input raises propload.InputError (a ValueError) with the runtime's or the
case reader's message.
"""

from collections import namedtuple
import math

import numpy as np

from ._propload import FLAGGED_POINT, NO_TABLE, InputError, _Case, _Table, flag_text

__all__ = ["Axis", "Case", "InputError", "Table", "evaluate", "unsteady", "flag_text",
           "COMPONENTS", "FLAGGED_POINT", "NO_TABLE"]

COMPONENTS = ("CFx", "CFy", "CFz", "CMx", "CMy", "CMz")

Axis = namedtuple("Axis", "values units")

# The tables of a file (the C API's table numbers) and their axes, with their units, per table
# format version (schemas/table-v1.md, schemas/table-v2.md).
_TABLES = {"steady": 0, "d_alpha": 1, "d_beta": 2}
_AXIS_NAMES = {1: {"steady": ("J", "pitch", "alpha", "beta"),
                   "d_alpha": ("J", "pitch", "alpha", "freq"),
                   "d_beta": ("J", "pitch", "alpha", "freq")},
               2: {"steady": ("J_axial", "pitch", "J_cross"),
                   "d_alpha": ("J_axial", "pitch", "J_cross", "freq"),
                   "d_beta": ("J_axial", "pitch", "J_cross", "freq")}}
_UNITS = {"J": "1", "pitch": "rad", "alpha": "rad", "beta": "rad", "freq": "1",  # freq = f/n
          "J_axial": "1", "J_cross": "1"}
_WRT = {"alpha": 1, "beta": 2}
_NAN_BITS = sum(1 << (3 * axis + 2) for axis in range(4))


def _broadcast(where, **arguments):
    """The arguments as float64 arrays of one broadcast shape; InputError naming the culprit."""
    arrays = []
    for name, value in arguments.items():
        try:
            arrays.append(np.asarray(value, dtype=np.float64))
        except (TypeError, ValueError) as e:
            raise InputError(f"{where}: {name}: not a number or an array of numbers ({e})") from None
    try:
        return np.broadcast_arrays(*arrays)
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(arguments, arrays))
        raise InputError(f"{where}: the shapes {shapes} do not broadcast together") from None


def _flat(arrays):
    return [np.ascontiguousarray(a).ravel() for a in arrays]


def _raise_on_nan(where, flags, table, runtime_table):
    bad = np.flatnonzero(flags & _NAN_BITS)
    if bad.size:
        index = np.unravel_index(bad[0], flags.shape)
        raise InputError(f"{where}: input {tuple(int(i) for i in index)}: "
                         f"{runtime_table.flag_text(int(flags.flat[bad[0]]), table)} "
                         f"({bad.size} point(s) with NaN input)")


class Table:
    """A table made by `propload generate` (HDF5) or `propload export --format rt-binary`.

    extrapolate=False clamps inputs to the axes (the flags say so); True extrapolates linearly.
    """

    def __init__(self, path, extrapolate=False):
        self.path = str(path)
        self.extrapolate = bool(extrapolate)
        self._table = _Table(self.path, self.extrapolate)

    def steady(self, J, pitch, alpha, beta):
        """Steady coefficients: (coeff with shape broadcast + (6,), flags uint32 with the
        broadcast shape). NaN input raises InputError."""
        args = _broadcast("Table.steady", J=J, pitch=pitch, alpha=alpha, beta=beta)
        coeff, flags = self._table.steady(*_flat(args))
        flags = flags.reshape(args[0].shape)
        _raise_on_nan("Table.steady", flags, _TABLES["steady"], self._table)
        return coeff.reshape(args[0].shape + (6,)), flags

    def unsteady(self, wrt, J, pitch, alpha, freq):
        """Complex derivatives per radian of alpha or beta (wrt "alpha" or "beta") at beta = 0:
        (coeff complex128 with shape broadcast + (6,), flags uint32)."""
        if wrt not in _WRT:
            raise InputError(f"Table.unsteady: wrt must be 'alpha' or 'beta', not {wrt!r}")
        args = _broadcast("Table.unsteady", J=J, pitch=pitch, alpha=alpha, freq=freq)
        coeff, flags = self._table.unsteady(_WRT[wrt] - 1, *_flat(args))
        flags = flags.reshape(args[0].shape)
        if np.any(flags & NO_TABLE):
            raise InputError(f"Table.unsteady: {self.path} holds no d_{wrt} table")
        _raise_on_nan("Table.unsteady", flags, _WRT[wrt], self._table)
        return coeff.reshape(args[0].shape + (6,)), flags

    def steady_velocity(self, pitch, u, v, w, n, diameter):
        """Steady coefficients from the velocity through the air (u, v, w in m/s, axes x forward
        along the shaft, y right, z down), n (rev/s) and the diameter (m, a number), without
        trigonometry on a format 2 table: (coeff with shape broadcast + (6,), flags). The
        coefficients are in the thesis's propeller axes, as those of steady()."""
        args = _broadcast("Table.steady_velocity", pitch=pitch, u=u, v=v, w=w, n=n)
        coeff, flags = self._table.steady_velocity(*_flat(args), float(diameter))
        flags = flags.reshape(args[0].shape)
        _raise_on_nan("Table.steady_velocity", flags, _TABLES["steady"], self._table)
        return coeff.reshape(args[0].shape + (6,)), flags

    def derivatives(self, J, pitch, alpha, beta, freq):
        """Both unsteady derivatives per radian at any alpha and beta (format 2; a format 1
        table holds them at beta = 0 only): (d_alpha, d_beta complex128 with shape broadcast +
        (6,), flags uint32)."""
        args = _broadcast("Table.derivatives", J=J, pitch=pitch, alpha=alpha, beta=beta,
                          freq=freq)
        d_alpha, d_beta, flags = self._table.derivatives(*_flat(args))
        flags = flags.reshape(args[0].shape)
        if np.any(flags & NO_TABLE):
            raise InputError(f"Table.derivatives: {self.path} holds no derivatives at these "
                             "points (no unsteady tables, or a format 1 table and beta != 0)")
        _raise_on_nan("Table.derivatives", flags, _WRT["alpha"], self._table)
        shape = args[0].shape + (6,)
        return d_alpha.reshape(shape), d_beta.reshape(shape), flags

    @property
    def format_version(self):
        """The table's format version: 2 (every inflow direction) or 1 (alpha, beta grid)."""
        return self._table.format_version()

    @property
    def axes(self):
        """{table: {axis name: Axis(values, units)}} for the tables the file holds ("steady",
        "d_alpha", "d_beta"), named as in the file's format version."""
        found = {}
        for table, number in _TABLES.items():
            axes = {name: Axis(self._table.axis(number, i), _UNITS[name])
                    for i, name in enumerate(_AXIS_NAMES[self.format_version][table])}
            if all(a.values.size for a in axes.values()):
                found[table] = axes
        return found


class Case:
    """A propeller case file (schemas/propeller.xsd), read once for direct evaluation."""

    def __init__(self, path):
        self._case = _Case(str(path))
        self.path = self._case.path
        self.name = self._case.name
        self.blade_count = self._case.blade_count
        self.tip_radius_m = self._case.tip_radius_m
        self.hub_radius_m = self._case.hub_radius_m

    def pitch_for_beta75(self, beta75):
        """The blade pitch (rad) that gives the blade angle beta75 (rad) at r = 0.75 R."""
        return self._case.pitch_for_beta75(float(beta75))


def _case(case):
    return case if isinstance(case, Case) else Case(case)


def _check_finite(where, args, names):
    for name, a in zip(names, args):
        if not np.all(np.isfinite(a)):
            raise InputError(f"{where}: {name} holds a value that is not a finite number")


def _check_tolerance(where, tolerance):
    if not 0.0 < tolerance < 0.1:
        raise InputError(f"{where}: tolerance must lie in (0, 0.1), not {tolerance}")


def evaluate(case, J, pitch, alpha, beta, tolerance=1e-5, phase_lag=False):
    """The BEM model directly (as `propload eval`): case a Case or a case-file path; J, pitch,
    alpha, beta broadcast (radians). Returns (coeff with shape broadcast + (6,), converged bool
    with the broadcast shape)."""
    case = _case(case)
    names = ("J", "pitch", "alpha", "beta")
    args = _broadcast("evaluate", J=J, pitch=pitch, alpha=alpha, beta=beta)
    _check_finite("evaluate", args, names)
    _check_tolerance("evaluate", tolerance)
    coeff = np.empty(args[0].shape + (6,))
    converged = np.empty(args[0].shape, dtype=bool)
    for index in np.ndindex(args[0].shape):
        values = [float(a[index]) for a in args]
        c, ok = case._case.steady(*values, tolerance, bool(phase_lag))
        coeff[index] = c
        converged[index] = ok
    return coeff, converged


def unsteady(case, wrt, J, pitch, alpha, beta, freq, tolerance=1e-5):
    """The unsteady model directly (as `propload unsteady`): complex derivatives per radian of
    alpha or beta; J, pitch, alpha, beta broadcast and freq (f/n, >= 0) a 1-D sequence. Returns
    (coeff complex128 with shape broadcast + (len(freq), 6), converged bool with the broadcast
    shape). The frequencies of a point share one set of adaptive integration nodes (as with
    `propload unsteady --freq START:STOP:STEP`), so a value depends on its companions within
    the integration tolerance."""
    case = _case(case)
    if wrt not in _WRT:
        raise InputError(f"unsteady: wrt must be 'alpha' or 'beta', not {wrt!r}")
    names = ("J", "pitch", "alpha", "beta")
    args = _broadcast("unsteady", J=J, pitch=pitch, alpha=alpha, beta=beta)
    frequencies = np.atleast_1d(np.asarray(freq, dtype=np.float64))
    if frequencies.ndim != 1:
        raise InputError(f"unsteady: freq must be a 1-D sequence, not of shape {frequencies.shape}")
    _check_finite("unsteady", list(args) + [frequencies], names + ("freq",))
    if np.any(frequencies < 0.0):
        raise InputError("unsteady: freq must not be negative")
    _check_tolerance("unsteady", tolerance)
    coeff = np.empty(args[0].shape + (frequencies.size, 6), dtype=np.complex128)
    converged = np.empty(args[0].shape, dtype=bool)
    for index in np.ndindex(args[0].shape):
        values = [float(a[index]) for a in args]
        c, ok = case._case.unsteady(wrt, *values, frequencies.tolist(), tolerance)
        coeff[index] = c
        converged[index] = ok
    return coeff, converged
