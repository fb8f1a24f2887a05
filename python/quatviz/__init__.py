"""quatviz: see how orientations are interpolated.

The C++ library behind the quatviz window and CLI, from Python: rotations written as ROT text
("axis-angle:0,0,1,90", "euler:ZYX:10,20,30", "scipy:xyz:10,20,30", ...) or as quaternion arrays,
every interpolation method sampled into numpy arrays, metrics, projections of S^3, rotation means,
distances and random rotations, angular velocity, scenes, and the lecture's figures (PNG, SVG,
PDF, shown inline in a notebook).

Quaternion arrays have one rotation per row. ``order="wxyz"`` (the default, the scalar first) or
``order="xyzw"`` (scipy's) says how the four components are laid out, in and out.

Errors in the input raise ``quatviz.InvalidInput`` (a ``ValueError``) with the same one-line message
as the CLI.
"""

import collections
import json
import os
import sys
import tempfile

try:
    import numpy as np
except ImportError:  # pragma: no cover - depends on the interpreter
    # The module is built for Debian's Python, whose numpy and scipy come from apt. Another CPython
    # of the same version first on PATH (pyenv's, say) can use those too.
    _debian = "/usr/lib/python3/dist-packages"
    if not os.path.isdir(_debian):
        raise
    sys.path.append(_debian)
    import numpy as np

from . import _core
from ._core import InvalidInput, __version__, convert, easings, formats, methods

__all__ = [
    "InvalidInput", "Samples", "Scene", "Figure",
    "rotation", "convert", "formats", "methods", "sample", "sample_keys", "sample_at",
    "multiply", "conjugate", "inverse", "normalize", "exp", "log", "rotate",
    "as_matrix", "from_matrix", "as_euler", "from_euler", "scipy_sequence", "from_scipy_sequence",
    "from_scipy", "to_scipy", "metrics", "project", "unproject", "arc_length", "reparameterize",
    "ease", "easings", "incremental", "geodesic_distance", "chordal_distance", "quaternion_distance",
    "chordal_mean", "geodesic_mean", "random_rotations", "angular_velocity", "angular_acceleration",
    "slerp_angular_velocity", "sign_continuous", "unwrap_euler", "load_scene", "parse_scene",
    "lesson", "lessons", "render", "figure", "animate",
]

Samples = collections.namedtuple("Samples", ["t", "q"])
Samples.__doc__ = "Samples of a path: times t (N,) and unit quaternions q (N, 4) in the order asked for."

_ORDERS = ("wxyz", "xyzw")


def _check_order(order):
    if order not in _ORDERS:
        raise InvalidInput(f"order {order!r}: expected 'wxyz' or 'xyzw'")


def _in(q, order, name="q"):
    """A quaternion array in the library's (w, x, y, z) layout."""
    _check_order(order)
    a = np.asarray(q, dtype=float)
    if a.ndim not in (1, 2) or a.shape[-1] != 4:
        raise InvalidInput(f"{name} must be an array of shape (N, 4) or (4,), got shape {a.shape}")
    return a if order == "wxyz" else np.roll(a, 1, axis=-1)


def _out(q, order):
    _check_order(order)
    return q if order == "wxyz" else np.roll(q, -1, axis=-1)


def _key(k, order):
    return k if isinstance(k, str) else _in(k, order, "key")


def _same_shape(result, given):
    return result[0] if np.ndim(given) == 1 else result


# -- Rotations -------------------------------------------------------------------------------


def rotation(rot, order="wxyz"):
    """The unit quaternion of a ROT text, e.g. rotation("axis-angle:0,0,1,90")."""
    return _out(_core.rotation(rot), order)


def multiply(a, b, order="wxyz"):
    """The Hamilton product a b, row by row (a single row broadcasts)."""
    r = _core.multiply(_in(a, order, "a"), _in(b, order, "b"))
    return _out(r[0] if np.ndim(a) == 1 and np.ndim(b) == 1 else r, order)


def _each(function, q, order):
    return _out(_same_shape(function(_in(q, order)), q), order)


def conjugate(q, order="wxyz"):
    return _each(_core.conjugate, q, order)


def inverse(q, order="wxyz"):
    return _each(_core.inverse, q, order)


def normalize(q, order="wxyz"):
    return _each(_core.normalize, q, order)


def exp(q, order="wxyz"):
    return _each(_core.exp, q, order)


def log(q, order="wxyz"):
    return _each(_core.log, q, order)


def rotate(q, v, order="wxyz"):
    """q v q^-1: the vectors v (N, 3) turned by the rotations q."""
    r = _core.rotate(_in(q, order), np.asarray(v, dtype=float))
    return r[0] if np.ndim(q) == 1 and np.ndim(v) == 1 else r


def as_matrix(q, order="wxyz"):
    """Rotation matrices (N, 3, 3) of the quaternions."""
    return _same_shape(_core.matrix(_in(q, order)), q)


def from_matrix(matrices, order="wxyz"):
    """Unit quaternions (w >= 0) of rotation matrices; a matrix more than 1e-6 from a rotation is refused."""
    m = np.asarray(matrices, dtype=float)
    r = _core.from_matrix(m.reshape(1, 3, 3) if m.ndim == 2 else m)
    return _out(r[0] if m.ndim == 2 else r, order)


def _convention(convention):
    """euler:ORDER or fixed:ORDER, from either quatviz's name or scipy's sequence ("XYZ", "xyz")."""
    if ":" in convention:
        return convention
    return _core.from_scipy_sequence(convention)


def as_euler(q, convention, degrees=False, order="wxyz"):
    """Angles (N, 3) of the rotations in a convention: "euler:ZYX", "fixed:XYZ", or scipy's "ZYX" / "xyz"."""
    a = _core.euler_angles(_in(q, order), _convention(convention))
    return _same_shape(np.degrees(a) if degrees else a, q)


def from_euler(angles, convention, degrees=False, order="wxyz"):
    """Rotations of angle triads in a convention ("euler:ZYX", "fixed:XYZ", scipy's "ZYX" / "xyz")."""
    a = np.asarray(angles, dtype=float)
    r = _core.from_euler_angles(np.radians(a) if degrees else a, _convention(convention))
    return _out(_same_shape(r, a), order)


def scipy_sequence(convention):
    """scipy's name of a convention: "euler:XYZ" (intrinsic) -> "XYZ", "fixed:XYZ" (extrinsic) -> "xyz"."""
    return _core.scipy_sequence(convention)


def from_scipy_sequence(seq):
    """quatviz's name of a scipy sequence: "XYZ" -> "euler:XYZ", "xyz" -> "fixed:XYZ"."""
    return _core.from_scipy_sequence(seq)


def from_scipy(rotation, order="wxyz"):
    """The quaternions of a scipy.spatial.transform.Rotation (one or many)."""
    return _out(np.roll(np.asarray(rotation.as_quat(), dtype=float), 1, axis=-1), order)


def to_scipy(q, order="wxyz"):
    """A scipy.spatial.transform.Rotation of the quaternions (needs scipy)."""
    from scipy.spatial.transform import Rotation

    return Rotation.from_quat(np.roll(_in(q, order), -1, axis=-1))


# -- Methods ---------------------------------------------------------------------------------


def sample(method, q0, q1, steps, long_path=False, order="wxyz"):
    """steps + 1 samples of a two-key method at t = i / steps, e.g.
    sample("slerp", "quat:1,0,0,0", "axis-angle:0,0,1,90", 4). Keys are ROT texts or quaternions."""
    t, q = _core.sample(method, _key(q0, order), _key(q1, order), int(steps), long_path)
    return Samples(t, _out(q, order))


def sample_keys(method, keys, steps, times=None, long_path=False, order="wxyz"):
    """steps + 1 samples over K keys (two-key methods segment by segment, curves through all keys);
    times default to evenly spread over [0, 1]."""
    t, q = _core.sample_keys(method, [_key(k, order) for k in keys], int(steps), None if times is None else list(times), long_path)
    return Samples(t, _out(q, order))


def sample_at(method, keys, t, times=None, long_path=False, order="wxyz"):
    """The method through the keys at the times t (clamped to the key range)."""
    ts, q = _core.sample_keys_at(method, [_key(k, order) for k in keys], np.asarray(t, dtype=float), None if times is None else list(times), long_path)
    return Samples(ts, _out(q, order))


def metrics(q, t=None, order="wxyz"):
    """Step angles, angular speed, spacing ratio, coefficient of variation and norm error of sampled paths."""
    return _core.measure_path(_in(q, order), None if t is None else np.asarray(t, dtype=float))


def project(q, projection="stereographic", pole=None, axis=None, order="wxyz"):
    """Points (N, 3) of S^3 in 3D and flags (1: clamped near the pole, 2: a new piece starts):
    "stereographic", "log-ball", "hemisphere" or "hopf"."""
    return _core.project(_in(q, order), projection, None if pole is None else _key(pole, order),
                         None if axis is None else np.asarray(axis, dtype=float))


def unproject(points, projection="stereographic", pole=None, order="wxyz"):
    """The quaternions the points of a projection show (not for the Hopf map, which forgets a fibre)."""
    return _out(_core.unproject(np.asarray(points, dtype=float).reshape(-1, 3), projection, None if pole is None else _key(pole, order)), order)


def arc_length(points, method="gauss", tolerance=1e-12, samples=1000):
    """(length, evaluations) of a cubic Bezier curve (3n + 1 control points)."""
    return _core.arc_length(np.asarray(points, dtype=float), method, tolerance, samples)


def reparameterize(points, steps, ease="linear", k1=0.25, k2=0.75):
    """steps + 1 points equally spaced in (eased) arc length: a dict of t, u, s and points."""
    return _core.reparameterize(np.asarray(points, dtype=float), int(steps), ease, k1, k2)


def ease(name, t, k1=0.25, k2=0.75):
    """Distance along the path at times t for an easing: linear, smoothstep, smootherstep, sine, parabolic."""
    return _core.ease(name, np.asarray(t, dtype=float).reshape(-1), k1, k2)


def incremental(axis=(0, 0, 1), degrees_per_frame=1.0, frames=3600, precision="float"):
    """The drift of the three incremental-rotation strategies, per frame."""
    return _core.incremental(np.asarray(axis, dtype=float), degrees_per_frame, int(frames), precision)


# -- Sets and sequences ----------------------------------------------------------------------


def geodesic_distance(a, b, order="wxyz"):
    """The angle (radians) of the rotation from a to b, row by row."""
    return _same_shape(_core.geodesic_distance(np.atleast_2d(_in(a, order)), np.atleast_2d(_in(b, order))), a)


def chordal_distance(a, b, order="wxyz"):
    """||R(a) - R(b)||_F = 2 sqrt(2) sin(angle / 2), row by row."""
    return _same_shape(_core.chordal_distance(np.atleast_2d(_in(a, order)), np.atleast_2d(_in(b, order))), a)


def quaternion_distance(a, b, order="wxyz"):
    """min(|a - b|, |a + b|), row by row."""
    return _same_shape(_core.quaternion_distance(np.atleast_2d(_in(a, order)), np.atleast_2d(_in(b, order))), a)


def chordal_mean(q, weights=None, order="wxyz"):
    """The chordal L2 mean (minimizes the sum of ||R - R_i||_F^2; what scipy's Rotation.mean gives)."""
    return _out(_core.chordal_mean(np.atleast_2d(_in(q, order)), None if weights is None else np.asarray(weights, dtype=float)), order)


def geodesic_mean(q, weights=None, tolerance=1e-14, max_iterations=200, order="wxyz"):
    """The geodesic (Karcher) mean (minimizes the sum of squared rotation angles to the R_i)."""
    mean, _ = _core.geodesic_mean(np.atleast_2d(_in(q, order)), None if weights is None else np.asarray(weights, dtype=float), tolerance, max_iterations)
    return _out(mean, order)


def random_rotations(count, seed, order="wxyz"):
    """count rotations uniform on SO(3), the same for the same seed on every machine."""
    return _out(_core.random_rotations(int(count), int(seed)), order)


def angular_velocity(q, t, frame="world", order="wxyz"):
    """Angular velocity (N, 3), rad per unit t, at each sample: "world" (spatial) or "body" frame."""
    return _core.angular_velocity(_in(q, order), np.asarray(t, dtype=float), frame)


def angular_acceleration(q, t, frame="world", order="wxyz"):
    """Angular acceleration (N, 3) at each sample, the derivative of angular_velocity."""
    return _core.angular_acceleration(_in(q, order), np.asarray(t, dtype=float), frame)


def slerp_angular_velocity(q0, q1, frame="world", long_path=False, order="wxyz"):
    """Slerp's constant angular velocity from q0 to q1 over a unit of time, in closed form."""
    return _core.slerp_angular_velocity(_key(q0, order), _key(q1, order), frame, long_path)


def sign_continuous(q, order="wxyz"):
    """The same rotations with q_i negated wherever it jumps to the other side of S^3 from q_{i-1}."""
    fixed, _ = _core.sign_continuous(_in(q, order))
    return _out(fixed, order)


def unwrap_euler(angles, convention, degrees=False):
    """Euler or fixed triads made continuous (Blender's discontinuity filter): whole turns and the
    other solution of each rotation, whichever is nearest the triad before."""
    a = np.asarray(angles, dtype=float)
    r = _core.unwrap_euler(np.radians(a) if degrees else a, _convention(convention))
    return np.degrees(r) if degrees else r


# -- Scenes ----------------------------------------------------------------------------------


class Scene:
    """A scene file (the CLI's and the window's format), read and checked; save() writes it back."""

    def __init__(self, core_scene):
        self._scene = core_scene

    @classmethod
    def load(cls, path):
        return cls(_core._load_scene(os.fspath(path)))

    @classmethod
    def from_json(cls, text, source="scene"):
        return cls(_core._parse_scene(text, source))

    @classmethod
    def from_dict(cls, d, source="scene"):
        return cls.from_json(json.dumps(d), source)

    name = property(lambda self: self._scene.name)
    caption = property(lambda self: self._scene.caption)
    steps = property(lambda self: self._scene.steps)
    keys = property(lambda self: self._scene.keys, doc="(ROT text, time) of each key")
    methods = property(lambda self: self._scene.methods)
    views = property(lambda self: self._scene.views)
    warnings = property(lambda self: self._scene.warnings)
    source = property(lambda self: self._scene.source)

    def to_json(self):
        return self._scene.text

    def to_dict(self):
        return json.loads(self._scene.text)

    def save(self, path):
        """Writes the scene's JSON atomically (an existing file is replaced only by a complete one)."""
        self._scene.save(os.fspath(path))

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


def _lesson_dir():
    for d in _core._scene_dirs:
        if os.path.isdir(d):
            return d
    raise InvalidInput("the lessons are not installed (looked in " + " and ".join(_core._scene_dirs) + ")")


def lessons():
    """The lessons' names in the lecture's order."""
    with open(os.path.join(_lesson_dir(), "lessons.txt"), encoding="utf-8") as f:
        return [line.strip() for line in f if line.strip() and not line.startswith("#")]


def lesson(name):
    """The lesson scene called name, e.g. lesson("lerp-vs-slerp")."""
    if name not in lessons():
        raise InvalidInput(f"no lesson {name!r} (lessons: {', '.join(lessons())})")
    return Scene.load(os.path.join(_lesson_dir(), name + ".json"))


# -- Figures ---------------------------------------------------------------------------------


def _scene_of(scene):
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return Scene.from_dict(scene)
    return Scene.load(scene)


def _require_figures():
    if not _core._has_figures:
        raise InvalidInput("this quatviz was built without its views (QUATVIZ_BUILD_VIZ=OFF): no figures")


def render(scene, path, view=None, size=(1200, 900), scale=1.0, theme=None, time=None, highlight=""):
    """Draws a view of a scene offscreen to PNG, SVG or PDF (from the extension) and returns the path.
    SVG and PDF need no display; PNG needs an X display (under xvfb-run -a when there is none)."""
    _require_figures()
    s = _scene_of(scene)
    width, height = size
    return _core._render(s._scene, os.fspath(path), view or s.views[0], int(width), int(height), float(scale), theme, time, highlight)


def animate(scene, path, view=None, frames=60, size=(800, 600), theme=None):
    """frames images of a view over the keys' time: PNG files FRAME-0000.png ... into the folder
    path, or an Ogg Theora video when path ends in .ogv. Needs an X display, as PNG does."""
    _require_figures()
    s = _scene_of(scene)
    width, height = size
    return _core._animate(s._scene, os.fspath(path), view or s.views[0], int(frames), int(width), int(height), theme)


class Figure:
    """A view of a scene that a notebook cell shows inline (SVG always; PNG with a display)."""

    def __init__(self, scene, view=None, size=(800, 600), **options):
        self.scene = _scene_of(scene)
        self.view = view or self.scene.views[0]
        self.size = size
        self.options = options

    def _drawn(self, extension):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "figure." + extension)
            render(self.scene, path, self.view, self.size, **self.options)
            with open(path, "rb") as f:
                return f.read()

    def svg(self):
        return self._drawn("svg").decode("utf-8")

    def png(self):
        return self._drawn("png")

    def pdf(self):
        return self._drawn("pdf")

    def save(self, path):
        return render(self.scene, path, self.view, self.size, **self.options)

    def _repr_svg_(self):
        return self.svg()

    def _repr_png_(self):
        # Without a display there is no PNG; the notebook shows the SVG.
        return self.png() if os.environ.get("DISPLAY") else None

    def __repr__(self):
        return f"Figure({self.scene.name!r}, view={self.view!r}, size={self.size})"


def figure(scene, view=None, size=(800, 600), **options):
    """A Figure of a scene (a Scene, a path or a dict) to show in a notebook or save."""
    return Figure(scene, view, size, **options)
