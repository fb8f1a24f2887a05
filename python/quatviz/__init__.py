"""quatviz: see how orientations are interpolated.

The C++ library behind the quatviz window and CLI, from Python: rotations written as ROT text
("axis-angle:0,0,1,90", "euler:ZYX:10,20,30", "scipy:xyz:10,20,30", ...) or as quaternion arrays,
every interpolation method sampled into numpy arrays, metrics, projections of S^3, rotation means,
distances and random rotations, angular velocity, scenes, and the lecture's figures (PNG, SVG,
PDF, shown inline in a notebook).

Quaternion arrays have one rotation per row. ``order="wxyz"`` (the default, the scalar first) or
``order="xyzw"`` (scipy's) says how the four components are laid out, in and out.

Errors:

``quatviz.InvalidInput`` (a ``ValueError``)
    The input cannot give a correct answer. The one-line message is the CLI's, the field named as
    the keyword argument it came from ("steps: must be in [1, 1000000], got 0"); ``field``,
    ``problem`` and ``source`` hold its parts (``source`` is the file a scene was read from).
``quatviz.IoError`` (an ``OSError``)
    A read or write started but could not finish (a full disk, a device error).
``quatviz.Unavailable`` (a ``RuntimeError``)
    The machine lacks what the call needs: an X display to draw a PNG with (run under
    ``xvfb-run -a``, or draw SVG or PDF, which need none).

The checks are core's, the same as the CLI's: this package converts arguments and results only.
"""

# The standard modules under private names: the package's namespace is its API.
import collections as _collections
import functools as _functools
import inspect as _inspect
import json as _json
import os as _os
import tempfile as _tempfile
import warnings as _warnings

try:
    import numpy as _np
except ImportError as _missing:  # pragma: no cover - depends on the interpreter
    raise ImportError("quatviz needs numpy: it is built for Debian's python3 (/usr/bin/python3), whose numpy comes from "
                      "apt (python3-numpy); run it with that interpreter, or install numpy for this one") from _missing

from . import _core
from ._core import InvalidInput, IoError, Unavailable, __version__, easings, formats, methods

__all__ = [
    "InvalidInput", "IoError", "Unavailable", "QuatvizWarning", "LIMITS", "Samples", "Scene", "Figure",
    "rotation", "convert", "formats", "methods", "sample", "sample_keys", "sample_at",
    "multiply", "conjugate", "inverse", "normalize", "exp", "log", "rotate",
    "as_matrix", "from_matrix", "as_rotvec", "from_rotvec", "magnitude", "identity", "as_euler", "from_euler", "scipy_sequence", "from_scipy_sequence",
    "from_scipy", "to_scipy", "metrics", "project", "unproject", "arc_length", "reparameterize",
    "ease", "easings", "track", "incremental", "geodesic_distance", "chordal_distance", "quaternion_distance",
    "chordal_mean", "geodesic_mean", "random_rotations", "angular_velocity", "angular_acceleration",
    "slerp_angular_velocity", "sign_continuous", "unwrap_euler", "load_scene", "parse_scene",
    "lesson", "lessons", "render", "figure", "animate",
]

Samples = _collections.namedtuple("Samples", ["t", "q"])
Samples.__doc__ = "Samples of a path: times t (N,) and unit quaternions q (N, 4) in the order asked for."

_ORDERS = ("wxyz", "xyzw")


class QuatvizWarning(UserWarning):
    """What the CLI says as a warning: a ROT normalized, a gimbal lock met (``_warnings.warn``)."""


def _keyword_options(function):
    """The options after a function's data are keyword-only. Given by position (scipy's habit,
    ``from_euler(angles, "xyz", "xyzw")``) they are a TypeError naming the keyword meant, never
    silently taken for another option."""
    parameters = _inspect.signature(function).parameters.values()
    positional = [p.name for p in parameters if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    options = [p.name for p in parameters if p.kind == p.KEYWORD_ONLY]

    def meant(value, index):
        if "order" in options and isinstance(value, str) and value in _ORDERS:
            return "order"
        if "degrees" in options and isinstance(value, (bool, _np.bool_)):
            return "degrees"
        return options[index] if index < len(options) else "?"

    @_functools.wraps(function)
    def checked(*args, **kwargs):
        if len(args) > len(positional):
            extra = args[len(positional):]
            named = ", ".join(f"{meant(v, i)}={v!r}" for i, v in enumerate(extra))
            raise TypeError(f"{function.__name__}() takes {len(positional)} positional arguments ({', '.join(positional)}); "
                            f"its options are keyword-only: {function.__name__}(..., {named})")
        return function(*args, **kwargs)

    return checked


def _flag(value, name):
    """A bool option (degrees=, long_path=): anything else is a TypeError, not a truth value."""
    if not isinstance(value, (bool, _np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def _check_order(order):
    if order not in _ORDERS:
        raise InvalidInput(f"order {order!r}: expected 'wxyz' or 'xyzw'")


def _rot(text, name="rot"):
    """The unit quaternion (w, x, y, z) of a ROT text; the CLI's warnings (a quaternion normalized)
    as QuatvizWarning."""
    # A lone ROT is reported in the CLI's words; one of a list by its place in it.
    try:
        q = _core.rotation(text)
    except InvalidInput as e:
        if name == "rot":
            raise
        raise InvalidInput(f"{name}: {e}") from None
    for message in _core.rotation_warnings(text):
        _warnings.warn((message if name == "rot" else f"{name}: {message.removeprefix('warning: ')}"), QuatvizWarning, stacklevel=3)
    return q


def _is_rotation_object(q):
    return hasattr(q, "as_quat") and hasattr(q, "as_matrix")


def _in(q, order, name="q"):
    """A quaternion array in the library's (w, x, y, z) layout: quaternions in `order`, ROT text
    (one, or a list of them), or a scipy Rotation (taken as it is)."""
    _check_order(order)
    if _is_rotation_object(q):
        return _np.roll(_np.asarray(q.as_quat(), dtype=float), 1, axis=-1)
    if isinstance(q, str):
        return _rot(q, name)
    if isinstance(q, (list, tuple)) and len(q) > 0 and all(isinstance(r, str) for r in q):
        return _np.array([_rot(r, f"{name}[{i}]") for i, r in enumerate(q)])
    try:
        a = _np.asarray(q, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be quaternions: an array of shape (N, 4) or (4,), or a scipy Rotation") from None
    if a.ndim not in (1, 2) or a.shape[-1] != 4:
        raise InvalidInput(f"{name} must be an array of shape (N, 4) or (4,), got shape {a.shape}")
    return a if order == "wxyz" else _np.roll(a, 1, axis=-1)


def _vectors(v, name, width=3):
    """An array of rows of `width` numbers, or InvalidInput naming it."""
    try:
        a = _np.asarray(v, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput(f"{name} must be an array of shape (N, {width}) or ({width},)") from None
    if a.ndim not in (1, 2) or a.shape[-1] != width:
        raise InvalidInput(f"{name} must be an array of shape (N, {width}) or ({width},), got shape {a.shape}")
    return a


#: Core's limits (steps, keys, key times, scene file size, ...): the CLI's, exactly.
LIMITS = dict(_core.limits)


def _integer(n, name):
    if isinstance(n, bool) or not isinstance(n, (int, _np.integer)) and not (isinstance(n, float) and n.is_integer()):
        raise InvalidInput(f"{name}: must be a whole number, got {n!r}")
    return int(n)


def _whole(n, name, bits=64):
    """A whole number as core takes it (core checks its range), or InvalidInput naming it. Past a
    signed `bits`-bit integer it is the largest one, which core refuses as it would the number."""
    largest = 2 ** (bits - 1) - 1
    return max(-largest, min(largest, _integer(n, name)))


def _count(n, name, largest, smallest=0):
    """A whole number in [smallest, largest], for the counts that only this package bounds."""
    n = _integer(n, name)
    if not smallest <= n <= largest:
        raise InvalidInput(f"{name}: must be in [{smallest}, {largest}], got {n}")
    return n


def _out(q, order):
    _check_order(order)
    return q if order == "wxyz" else _np.roll(q, -1, axis=-1)


def _key(k, order, name="key"):
    return k if isinstance(k, str) else _in(k, order, name)


def _same_shape(result, given):
    """One row in, one row out: a 1-D input gives a 1-D result (or a number)."""
    return result[0] if _np.ndim(given) == 1 else result


def _pair(a, b, order):
    """Two quaternion arrays of the same number of rows, a single row broadcast to the other's, and
    whether both were single quaternions (then a result is one row)."""
    x0, y0 = _in(a, order, "a"), _in(b, order, "b")
    x, y = _np.atleast_2d(x0), _np.atleast_2d(y0)
    if len(x) != len(y) and 1 not in (len(x), len(y)):
        raise InvalidInput(f"a and b must have the same number of rows, or one row: {len(x)} and {len(y)}")
    n = max(len(x), len(y))
    return _np.ascontiguousarray(_np.broadcast_to(x, (n, 4))), _np.ascontiguousarray(_np.broadcast_to(y, (n, 4))), x0.ndim == 1 and y0.ndim == 1


def _one(result, single):
    return result[0] if single else result


# -- Rotations -------------------------------------------------------------------------------


@_keyword_options
def rotation(rot, *, order="wxyz"):
    """The unit quaternion of a ROT text, e.g. rotation("axis-angle:0,0,1,90"). A quaternion that
    is not of unit length is normalized with a QuatvizWarning, as the CLI warns."""
    if not isinstance(rot, str):
        raise InvalidInput(f"a ROT is text such as 'axis-angle:0,0,1,90', got {type(rot).__name__}")
    return _out(_rot(rot), order)


@_keyword_options
def convert(rot, to, *, order="wxyz"):
    """The ROT text of a rotation (a ROT or a quaternion) in another format: quat, matrix,
    axis-angle, euler:ORDER, fixed:ORDER, scipy:SEQ."""
    return _core.convert(_key(rot, order, "rot"), to)


@_keyword_options
def identity(count=None, *, order="wxyz"):
    """The identity rotation (4,), or count of them (count, 4)."""
    q = _np.array([1.0, 0, 0, 0]) if count is None else _np.tile([1.0, 0, 0, 0], (_count(count, "count", 10**9), 1))
    return _out(q, order)


@_keyword_options
def multiply(a, b, *, order="wxyz"):
    """The Hamilton product a b, row by row (a single row broadcasts)."""
    x, y, single = _pair(a, b, order)
    return _out(_one(_core.multiply(x, y), single), order)


def _each(function, q, order):
    a = _in(q, order)
    return _out(_same_shape(function(a), a), order)


@_keyword_options
def conjugate(q, *, order="wxyz"):
    """[w, -v] for each row: the inverse rotation of a unit quaternion."""
    return _each(_core.conjugate, q, order)


@_keyword_options
def inverse(q, *, order="wxyz"):
    """q^-1 = conj(q) / |q|^2 for each row; a zero quaternion is refused."""
    return _each(_core.inverse, q, order)


@_keyword_options
def normalize(q, *, order="wxyz"):
    """q / |q| for each row; a zero quaternion is refused."""
    return _each(_core.normalize, q, order)


@_keyword_options
def exp(q, *, order="wxyz"):
    """The quaternion exponential e^w [cos|v|, v/|v| sin|v|] of each row."""
    return _each(_core.exp, q, order)


@_keyword_options
def log(q, *, order="wxyz"):
    """The quaternion logarithm [ln|q|, v/|v| atan2(|v|, w)] of each row, of the quaternion as
    given: for w < 0 (the long way round to the rotation) it is longer than half the rotation
    vector. as_rotvec gives the rotation's own, the short way."""
    return _each(_core.log, q, order)


@_keyword_options
def as_rotvec(q, *, degrees=False, order="wxyz"):
    """Rotation vectors (axis times angle, in radians or with degrees=True in degrees; the angle in
    [0, pi]) of the rotations, as scipy's as_rotvec."""
    degrees = _flag(degrees, "degrees")
    a = _in(q, order)
    unit = _np.atleast_2d(_core.normalize(a))
    unit = unit * _np.where(unit[:, :1] < 0, -1.0, 1.0)
    v = _same_shape(2 * _np.atleast_2d(_core.log(unit))[:, 1:], a)
    return _np.degrees(v) if degrees else v


@_keyword_options
def from_rotvec(v, *, degrees=False, order="wxyz"):
    """Unit quaternions of rotation vectors (axis times angle, in radians or with degrees=True in
    degrees)."""
    a = _vectors(v, "v")
    if not _np.all(_np.isfinite(a)):
        raise InvalidInput(f"v: row {int(_np.argmax(~_np.all(_np.isfinite(_np.atleast_2d(a)), axis=1)))} is not finite")
    if _flag(degrees, "degrees"):
        a = _np.radians(a)
    r = _core.exp(_np.column_stack([_np.zeros(len(_np.atleast_2d(a))), _np.atleast_2d(a) / 2]))
    return _out(_same_shape(r, a), order)


@_keyword_options
def magnitude(q, *, order="wxyz"):
    """The rotation angle in [0, pi] of each rotation (scipy's magnitude)."""
    a = _in(q, order)
    return geodesic_distance(a, identity())


@_keyword_options
def rotate(q, v, *, order="wxyz"):
    """q v q^-1: the vectors v (N, 3) turned by the rotations q."""
    a, vectors = _in(q, order), _vectors(v, "v")
    r = _core.rotate(a, vectors)
    return r[0] if a.ndim == 1 and vectors.ndim == 1 else r


@_keyword_options
def as_matrix(q, *, order="wxyz"):
    """Rotation matrices (N, 3, 3) of the quaternions."""
    a = _in(q, order)
    return _same_shape(_core.matrix(a), a)


@_keyword_options
def from_matrix(matrices, *, order="wxyz", orthonormalize=False):
    """Unit quaternions (w >= 0) of rotation matrices (3, 3) or (N, 3, 3). A matrix more than 1e-6
    from a rotation is refused, as the CLI refuses it, unless orthonormalize=True, which takes the
    nearest rotation (by SVD) of any matrix with a positive determinant, as scipy does."""
    try:
        m = _np.asarray(matrices, dtype=float)
    except (TypeError, ValueError):
        raise InvalidInput("matrices must be an array of shape (3, 3) or (N, 3, 3)") from None
    if m.shape[-2:] != (3, 3) or m.ndim not in (2, 3):
        raise InvalidInput(f"matrices must be an array of shape (3, 3) or (N, 3, 3), got shape {m.shape}")
    stack = m.reshape(-1, 3, 3)
    if orthonormalize:
        if not _np.all(_np.isfinite(stack)):
            raise InvalidInput("matrices must be finite")
        u, _, vt = _np.linalg.svd(stack)
        if _np.any(_np.linalg.det(stack) <= 0):
            bad = int(_np.argmax(_np.linalg.det(stack) <= 0))
            raise InvalidInput(f"matrix {bad} has a determinant <= 0: no rotation is near it")
        stack = u @ vt
    r = _core.from_matrix(_np.ascontiguousarray(stack))
    return _out(r[0] if m.ndim == 2 else r, order)


def _convention(convention):
    """euler:ORDER or fixed:ORDER, from either quatviz's name or scipy's sequence ("XYZ", "xyz")."""
    if not isinstance(convention, str):
        raise InvalidInput(f"a convention is text such as 'euler:ZYX', 'fixed:XYZ', 'ZYX' or 'xyz', got {type(convention).__name__}")
    if ":" in convention:
        _core.scipy_sequence(convention)  # checks it
        kind, _, order = convention.partition(":")
        return kind + ":" + order.upper()
    if len(convention) != 3:
        raise InvalidInput(f"convention {convention!r}: three axes are needed (single- and two-axis sequences are not supported)")
    return _core.from_scipy_sequence(convention)


def _scipy_argument_order(first, second, function, data):
    """scipy's from_euler(seq, angles) / as_euler(seq) habit, caught before it becomes a
    confusing error."""
    if isinstance(first, str) and ":" not in first and not isinstance(second, str):
        raise TypeError(f"quatviz takes ({data}, convention), scipy takes (seq, ...): {function}({data}, {first!r})")


def _warn_gimbal_lock(angles, convention):
    """scipy's warning, where the middle angle of a triad is at its lock (the first and third
    angles then turn about one axis and only their sum is determined)."""
    axes = convention.partition(":")[2]
    middle = _np.atleast_2d(angles)[:, 1]
    near = _np.abs(_np.sin(middle)) if axes[0] == axes[2] else _np.abs(_np.cos(middle))
    locked = _np.flatnonzero(near < 1e-7)
    if len(locked):
        _warnings.warn(f"gimbal lock at row {int(locked[0])}" + (f" and {len(locked) - 1} more" if len(locked) > 1 else "") +
                      f": the {convention} middle angle is at its lock; the first and third angles are split as the CLI splits them",
                      QuatvizWarning, stacklevel=3)


@_keyword_options
def as_euler(q, convention, *, degrees=False, order="wxyz"):
    """Angles (N, 3) of the rotations in a convention: "euler:ZYX", "fixed:XYZ", or scipy's "ZYX" / "xyz".
    A QuatvizWarning says where a triad is at its gimbal lock, as scipy warns."""
    _scipy_argument_order(q, convention, "as_euler", "q")
    degrees = _flag(degrees, "degrees")
    given = _in(q, order)
    name = _convention(convention)
    a = _core.euler_angles(given, name)
    _warn_gimbal_lock(a, name)
    return _same_shape(_np.degrees(a) if degrees else a, given)


@_keyword_options
def from_euler(angles, convention, *, degrees=False, order="wxyz"):
    """Rotations of angle triads in a convention ("euler:ZYX", "fixed:XYZ", scipy's "ZYX" / "xyz")."""
    _scipy_argument_order(angles, convention, "from_euler", "angles")
    degrees = _flag(degrees, "degrees")
    a = _vectors(angles, "angles")
    r = _core.from_euler_angles(_np.radians(a) if degrees else a, _convention(convention))
    return _out(_same_shape(r, a), order)


def scipy_sequence(convention):
    """scipy's name of a convention: "euler:XYZ" (intrinsic) -> "XYZ", "fixed:XYZ" (extrinsic) -> "xyz";
    a scipy sequence is returned as it is, once checked."""
    return _core.scipy_sequence(_convention(convention))


def from_scipy_sequence(seq):
    """quatviz's name of a scipy sequence: "XYZ" -> "euler:XYZ", "xyz" -> "fixed:XYZ"; a quatviz
    name is returned as it is, once checked."""
    return _convention(seq)


@_keyword_options
def from_scipy(rotation, *, order="wxyz"):
    """The quaternions of a scipy.spatial.transform.Rotation (one or many)."""
    if not _is_rotation_object(rotation):
        raise InvalidInput(f"rotation must be a scipy Rotation, got {type(rotation).__name__} (quaternion arrays are taken as they are, "
                           "with order='xyzw' for scipy's layout)")
    return _out(_np.roll(_np.asarray(rotation.as_quat(), dtype=float), 1, axis=-1), order)


@_keyword_options
def to_scipy(q, *, order="wxyz"):
    """A scipy.spatial.transform.Rotation of the quaternions (needs scipy)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(_np.roll(_in(q, order), -1, axis=-1))


# -- Methods ---------------------------------------------------------------------------------


@_keyword_options
def sample(method, q0, q1, steps, *, long_path=False, order="wxyz"):
    """steps + 1 samples of a two-key method at t = i / steps, e.g.
    sample("slerp", "quat:1,0,0,0", "axis-angle:0,0,1,90", 4). Keys are ROT texts or quaternions."""
    t, q = _core.sample(method, _key(q0, order, "q0"), _key(q1, order, "q1"), _whole(steps, "steps"), _flag(long_path, "long_path"))
    return Samples(t, _out(q, order))


def _keys(keys, order):
    if isinstance(keys, str) or not hasattr(keys, "__len__"):
        raise InvalidInput("keys must be a list of ROTs or quaternions (or an (N, 4) array)")
    return [_key(k, order, f"keys[{i}]") for i, k in enumerate(keys)]


@_keyword_options
def sample_keys(method, keys, steps, times=None, *, long_path=False, order="wxyz"):
    """steps + 1 samples over K keys (two-key methods segment by segment, curves through all keys);
    times default to evenly spread over [0, 1]."""
    t, q = _core.sample_keys(method, _keys(keys, order), _whole(steps, "steps"), None if times is None else list(times), long_path)
    return Samples(t, _out(q, order))


@_keyword_options
def sample_at(method, keys, t, times=None, *, long_path=False, order="wxyz"):
    """The method through the keys at the times t (clamped to the key range). A scalar t gives
    one sample: t a number and q of shape (4,), as scipy's Slerp does."""
    ts, q = _core.sample_keys_at(method, _keys(keys, order), _np.atleast_1d(_np.asarray(t, dtype=float)), None if times is None else list(times),
                                 _flag(long_path, "long_path"))
    if _np.ndim(t) == 0:
        return Samples(float(ts[0]), _out(q[0], order))
    return Samples(ts, _out(q, order))


@_keyword_options
def metrics(q, t=None, *, order="wxyz"):
    """Step angles, angular speed, spacing ratio, coefficient of variation and norm error of sampled paths."""
    return _core.measure_path(_in(q, order), None if t is None else _np.asarray(t, dtype=float))


@_keyword_options
def project(q, *, projection="stereographic", pole=None, axis=None, order="wxyz"):
    """Points (N, 3) of S^3 in 3D and flags (1: clamped near the pole, 2: a new piece starts):
    "stereographic", "log-ball", "hemisphere" or "hopf"."""
    a = _in(q, order)
    points, flags = _core.project(a, projection, None if pole is None else _key(pole, order, "pole"), None if axis is None else _vectors(axis, "axis"))
    return (points[0], flags[0]) if a.ndim == 1 else (points, flags)


@_keyword_options
def unproject(points, *, projection="stereographic", pole=None, order="wxyz"):
    """The quaternions the points of a projection show (not for the Hopf map, which forgets a fibre)."""
    p = _vectors(points, "points")
    return _out(_same_shape(_core.unproject(_np.atleast_2d(p), projection, None if pole is None else _key(pole, order, "pole")), p), order)


def arc_length(points, method="gauss", tolerance=None, samples=None):
    """(length, evaluations) of a cubic Bezier curve (3n + 1 control points): "gauss", adaptive
    Gauss-Legendre to the relative tolerance (default 1e-12), or "table", the forward-differencing
    table of samples chords (default 1000)."""
    return _core.arc_length(_vectors(points, "points"), method, tolerance, None if samples is None else _whole(samples, "samples"))


def reparameterize(points, steps, ease="linear", k1=0.25, k2=0.75):
    """steps + 1 points equally spaced in (eased) arc length: a dict of t, u, s and points."""
    return _core.reparameterize(_vectors(points, "points"), _whole(steps, "steps"), ease, k1, k2)


def ease(name, t, k1=0.25, k2=0.75):
    """Distance along the path at times t for an easing: linear, smoothstep, smootherstep, sine, parabolic."""
    a = _np.asarray(t, dtype=float)
    s = _core.ease(name, a.reshape(-1), k1, k2)
    return float(s[0]) if a.ndim == 0 else s.reshape(a.shape)


def track(times, values, t, interpolation="linear", ease="linear", kind="values"):
    """A keyframed track at the times t: values (K,) or (K, D) at the key times, held ("step"),
    "linear" or "cubic" (Catmull-Rom) from key to key, each segment eased. kind "zoom" (positive,
    in log space), "intensity" (never below 0), "colour-linear-rgb" or "colour-oklab" (sRGB keys
    in [0, 1], mixed in that space) as the scenes' tracks are; "values" for any numbers."""
    v = _np.asarray(values, dtype=float)
    out = _core.track(_np.asarray(times, dtype=float), v, _np.atleast_1d(_np.asarray(t, dtype=float)), interpolation, ease, kind)
    out = out[:, 0] if v.ndim == 1 else out
    return out[0] if _np.ndim(t) == 0 else out


def incremental(axis=(0, 0, 1), degrees_per_frame=1.0, frames=3600, precision="float"):
    """The drift of the three incremental-rotation strategies, per frame."""
    return _core.incremental(_vectors(axis, "axis"), degrees_per_frame, _whole(frames, "frames"), precision)


# -- Sets and sequences ----------------------------------------------------------------------


@_keyword_options
def geodesic_distance(a, b, *, order="wxyz"):
    """The angle (radians) of the rotation from a to b, row by row (a single row broadcasts)."""
    x, y, single = _pair(a, b, order)
    return _one(_core.geodesic_distance(x, y), single)


@_keyword_options
def chordal_distance(a, b, *, order="wxyz"):
    """||R(a) - R(b)||_F = 2 sqrt(2) sin(angle / 2), row by row (a single row broadcasts)."""
    x, y, single = _pair(a, b, order)
    return _one(_core.chordal_distance(x, y), single)


@_keyword_options
def quaternion_distance(a, b, *, order="wxyz"):
    """min(|a - b|, |a + b|) of the normalized quaternions, row by row (a single row broadcasts)."""
    x, y, single = _pair(a, b, order)
    return _one(_core.quaternion_distance(x, y), single)


@_keyword_options
def chordal_mean(q, weights=None, *, order="wxyz"):
    """The chordal L2 mean (minimizes the sum of ||R - R_i||_F^2; what scipy's Rotation.mean gives)."""
    return _out(_core.chordal_mean(_np.atleast_2d(_in(q, order)), None if weights is None else _np.asarray(weights, dtype=float)), order)


@_keyword_options
def geodesic_mean(q, weights=None, *, tolerance=1e-14, max_iterations=200, order="wxyz"):
    """The geodesic (Karcher) mean (minimizes the sum of squared rotation angles to the R_i)."""
    mean, _ = _core.geodesic_mean(_np.atleast_2d(_in(q, order)), None if weights is None else _np.asarray(weights, dtype=float), tolerance, _whole(max_iterations, "max_iterations"))
    return _out(mean, order)


@_keyword_options
def random_rotations(count, seed=None, *, order="wxyz"):
    """count rotations uniform on SO(3). seed: a whole number (the same rotations for the same
    seed on every machine), a numpy Generator (drawn from, as scipy's random does), or None (fresh
    ones each call)."""
    if seed is None:
        seed = _np.random.default_rng()
    if isinstance(seed, _np.random.Generator):
        seed = int(seed.integers(0, 2**63, dtype=_np.int64))
    seed = _count(seed, "seed", 2**64 - 1)
    return _out(_core.random_rotations(_count(count, "count", 100_000_000), seed), order)


@_keyword_options
def _sample_times(t, count):
    """The samples' times: given one by one (N,), or as the step dt between evenly spaced ones."""
    a = _np.asarray(t, dtype=float)
    return _np.arange(count) * float(a) if a.ndim == 0 else a


def angular_velocity(q, t, *, frame="world", order="wxyz"):
    """Angular velocity (N, 3), rad per unit t, at each sample: "world" (spatial) or "body" frame.
    t: the samples' times (N,), or a number, the step between evenly spaced samples."""
    a = _in(q, order)
    return _core.angular_velocity(a, _sample_times(t, len(_np.atleast_2d(a))), frame)


@_keyword_options
def angular_acceleration(q, t, *, frame="world", order="wxyz"):
    """Angular acceleration (N, 3) at each sample, the derivative of angular_velocity; t as there."""
    a = _in(q, order)
    return _core.angular_acceleration(a, _sample_times(t, len(_np.atleast_2d(a))), frame)


@_keyword_options
def slerp_angular_velocity(q0, q1, *, frame="world", long_path=False, order="wxyz"):
    """Slerp's constant angular velocity from q0 to q1 over a unit of time, in closed form."""
    return _core.slerp_angular_velocity(_key(q0, order), _key(q1, order), frame, long_path)


@_keyword_options
def sign_continuous(q, *, order="wxyz"):
    """The same rotations with q_i negated wherever it jumps to the other side of S^3 from q_{i-1}."""
    a = _in(q, order)
    fixed, _ = _core.sign_continuous(a)
    return _out(_same_shape(fixed, a), order)


@_keyword_options
def unwrap_euler(angles, convention, *, degrees=False):
    """Euler or fixed triads made continuous (Blender's discontinuity filter): whole turns and the
    other solution of each rotation, whichever is nearest the triad before."""
    degrees = _flag(degrees, "degrees")
    a = _vectors(angles, "angles")
    r = _same_shape(_core.unwrap_euler(_np.radians(a) if degrees else a, _convention(convention)), a)
    return _np.degrees(r) if degrees else r


# -- Scenes ----------------------------------------------------------------------------------


class Scene:
    """A scene file (the CLI's and the window's format), read and checked; save() writes it back."""

    def __init__(self, core_scene):
        self._scene = core_scene

    @classmethod
    def load(cls, path):
        return cls(_core._load_scene(_os.fspath(path)))

    @classmethod
    def from_json(cls, text, source="scene"):
        return cls(_core._parse_scene(text, source))

    @classmethod
    def from_dict(cls, d, source="scene"):
        """A scene from a dict as the scene file holds it; numpy numbers and arrays are taken as
        the numbers and lists they hold."""
        return cls.from_json(_json.dumps(d, default=_plain), source)

    name = property(lambda self: self._scene.name)
    captions = property(lambda self: self._scene.captions,
                        doc="{view name: caption} for each of the scene's views, numbers computed as the figures print them")
    caption = property(lambda self: next(iter(self._scene.captions.values()), ""),
                       doc="the caption of the scene's first view (its main figure)")
    steps = property(lambda self: self._scene.steps)
    keys = property(lambda self: self._scene.keys, doc="(ROT text, time) of each key")
    methods = property(lambda self: self._scene.methods)
    views = property(lambda self: self._scene.views)
    warnings = property(lambda self: self._scene.warnings)
    source = property(lambda self: self._scene.source)

    def to_json(self):
        return self._scene.text

    def to_dict(self):
        return _json.loads(self._scene.text)

    def save(self, path):
        """Writes the scene's JSON atomically (an existing file is replaced only by a complete one)."""
        self._scene.save(_os.fspath(path))

    def sample(self, order="wxyz"):
        """Every method's samples: {method name: Samples}."""
        return {name: Samples(t, _out(q, order)) for name, (t, q) in self._scene.sample().items()}

    def figure(self, view=None, size=(800, 600), **options):
        return Figure(self, view, size, **options)

    def render(self, path, view=None, size=(1200, 900), **options):
        return render(self, path, view, size, **options)

    def __repr__(self):
        return f"Scene({self.name!r}, {len(self.keys)} keys, methods {self.methods})"


def load_scene(path):
    """A scene file, checked as the CLI checks it ("default" is the embedded default scene)."""
    return Scene.load(path)


def parse_scene(text, source="scene"):
    """A scene from JSON text; `source` names it in messages."""
    return Scene.from_json(text, source)


def lessons():
    """The lessons' names in the lecture's order."""
    return [name for name, _, _, in_lecture in _core._lessons() if in_lecture]


def lesson(name):
    """The lesson scene called name, e.g. lesson("lerp-vs-slerp")."""
    return Scene.load(_core._lesson_file(name))


def _plain(value):
    """numpy's numbers and arrays as JSON's (_json.dumps' default=)."""
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, (_np.integer, _np.floating, _np.bool_)):
        return value.item()
    raise TypeError(f"{type(value).__name__} is not a number, text or list")


# -- Figures ---------------------------------------------------------------------------------


def _scene_of(scene):
    """A Scene, a dict as a scene file holds it, a lesson's name ("lerp-vs-slerp") or a path."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return Scene.from_dict(scene)
    if isinstance(scene, str) and scene in lessons():
        return lesson(scene)
    if not isinstance(scene, (str, _os.PathLike)):
        raise InvalidInput(f"scene must be a Scene, a dict, a lesson's name or a scene file, got {type(scene).__name__}")
    return Scene.load(scene)


def _keys_scene(keys, methods, times, steps, order):
    """A scene of one's own keys: the scene file's dict, built from ROTs or quaternions."""
    if keys is None:
        raise InvalidInput("keys: a figure needs a scene or keys=")
    texts = [k if isinstance(k, str) else _core.convert(_in(k, order, f"keys[{i}]"), "quat") for i, k in enumerate(_keys(keys, order))]
    d = {"name": "keys", "keys": [{"rotation": t} for t in texts], "methods": list(methods or ["slerp"]), "steps": steps}
    if times is not None:
        for key, t in zip(d["keys"], _np.asarray(times, dtype=float).tolist()):
            key["time"] = t
    return Scene.from_dict(d)


def _require_figures():
    if not _core._has_figures:
        raise InvalidInput("this quatviz was built without its views (QUATVIZ_BUILD_VIZ=OFF): no figures")


def render(scene, path, view=None, size=(1200, 900), scale=1.0, theme=None, time=None, highlight=""):
    """Draws a view of a scene offscreen to PNG, SVG or PDF (from the extension) and returns the path.
    SVG and PDF need no display; PNG needs an X display (under xvfb-run -a when there is none)."""
    _require_figures()
    s = _scene_of(scene)
    width, height = _size(size)
    return _core._render(s._scene, _os.fspath(path), view or s.views[0], width, height, _number(scale, "scale"),
                         theme, None if time is None else _number(time, "time"), highlight)


def _number(x, name):
    if isinstance(x, bool) or not isinstance(x, (int, float, _np.integer, _np.floating)):
        raise InvalidInput(f"{name}: must be a number, got {x!r}")
    return float(x)


def _size(size):
    """(width, height) as two whole numbers; core checks their range."""
    try:
        width, height = size
    except (TypeError, ValueError):
        raise InvalidInput(f"size: must be (width, height), got {size!r}") from None
    return _whole(width, "size", 32), _whole(height, "size", 32)


def animate(scene, path, view=None, frames=60, size=(800, 600), theme=None):
    """frames images of a view over the keys' time: PNG files frame-0000.png ... into the folder
    path (made if missing, in a folder that exists), or an Ogg Theora video when path ends in .ogv.
    Needs an X display, as PNG does. Another extension (.mp4, .gif) is refused: those are not
    written."""
    _require_figures()
    s = _scene_of(scene)
    width, height = _size(size)
    extension = _os.path.splitext(_os.fspath(path))[1].lower()
    if extension not in ("", ".ogv"):
        raise InvalidInput(f"path: {_os.fspath(path)!r}: an animation is written as PNG frames into a folder (a path without an "
                           f"extension) or as an Ogg Theora video (.ogv), not as {extension}")
    parent = _os.path.dirname(_os.path.abspath(_os.fspath(path)))
    if not _os.path.isdir(parent):
        raise InvalidInput(f"{_os.fspath(path)}: no directory {parent}")
    return _core._animate(s._scene, _os.fspath(path), view or s.views[0], _whole(frames, "frames", 32), width, height, theme)


class Figure:
    """A view of a scene that a notebook cell shows inline, in one format: SVG (the default, and
    drawn without a display) or PNG (format="png", which needs an X display). The view, size and
    options are checked when the figure is made, as render checks them."""

    def __init__(self, scene, view=None, size=(800, 600), format="svg", **options):
        self.scene = _scene_of(scene)
        self.view = view or self.scene.views[0]
        self.size = size
        if format not in ("svg", "png"):
            raise InvalidInput(f"format: {format!r}: a figure shows inline as 'svg' or 'png'")
        self.format = format
        self.options = options
        _require_figures()
        width, height = _size(size)
        unknown = set(options) - {"scale", "theme", "time", "highlight"}
        if unknown:
            raise TypeError(f"figure() got unexpected options {sorted(unknown)}: scale, theme, time, highlight")
        time = options.get("time")
        _core._check_figure(self.scene._scene, self.view, width, height, _number(options.get("scale", 1.0), "scale"), options.get("theme"),
                            None if time is None else _number(time, "time"), options.get("highlight", ""))

    def _drawn(self, extension):
        with _tempfile.TemporaryDirectory() as d:
            path = _os.path.join(d, "figure." + extension)
            render(self.scene, path, self.view, self.size, **self.options)
            with open(path, "rb") as f:
                return f.read()

    def svg(self):
        """The figure as SVG text."""
        return self._drawn("svg").decode("utf-8")

    def png(self):
        """The figure as PNG bytes (needs an X display)."""
        return self._drawn("png")

    def pdf(self):
        """The figure as PDF bytes."""
        return self._drawn("pdf")

    def save(self, path):
        """Writes the figure to path (PNG, SVG or PDF from the extension) and returns the path."""
        return render(self.scene, path, self.view, self.size, **self.options)

    def _repr_svg_(self):
        return self.svg() if self.format == "svg" else None

    def _repr_png_(self):
        return self.png() if self.format == "png" else None

    def __repr__(self):
        return f"Figure({self.scene.name!r}, view={self.view!r}, size={self.size})"


def figure(scene=None, view=None, size=(800, 600), *, keys=None, methods=None, times=None, steps=64, format="svg", order="wxyz", **options):
    """A Figure to show in a notebook or save: of a scene (a Scene, a dict, a lesson's name or a
    scene file), or of one's own keys (keys= ROTs or quaternions, methods=, times=, steps=).
    view="all" gives a list, one Figure per view of the scene."""
    if scene is None:
        scene = _keys_scene(keys, methods, times, steps, order)
    elif keys is not None:
        raise TypeError("figure() takes a scene or keys=, not both")
    s = _scene_of(scene)
    if view == "all":
        return [Figure(s, v, size, format, **options) for v in s.views]
    return Figure(s, view, size, format, **options)
