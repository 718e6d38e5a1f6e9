"""Notebook 7, slerp: slerp between two keys, and three ways to interpolate (eqs. 39-40).

Explorers: ``slerp_explorer``, ``interpolation_explorer``.

The shared machinery (the :class:`~rotlab.widgets.explorer.Explorer` box, controls, grabs,
formatting) is :mod:`rotlab.widgets.explorer`; the 3D view is described through the
panels of a :class:`rotlab.scene.Stage`, the same for both renderers.
"""

from __future__ import annotations

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import style

from .explorer import (
    DEFAULT_DPI,
    SEQUENCES,
    _METHODS,
    Explorer,
    _deg,
    _dropdown,
    _html_value,
    _key_grabs,
    _quiet,
    _seq_label,
    _stage,
    _sync_t,
    _t_controls,
    format_matrix,
    format_number,
    format_quaternion,
    format_vector,
)

__all__ = ["slerp_explorer", "interpolation_explorer"]

#: Opacity of a keyframe's faint ghost airplane.
_GHOST_ALPHA = 0.16

def _default_keys():
    q1 = rotlab.Quaternion.from_euler([-20.0, 10.0, 0.0], "ZYX", degrees=True)
    # 250 degrees about a tilted axis: stored with w < 0, so q1 . q2 < 0 and the
    # "shortest" switch makes a visible difference (110 degrees one way, 250 the other).
    q2 = q1 * rotlab.Quaternion.from_axis_angle([0.3, -0.4, 1.0], 250.0, degrees=True)
    return q1, q2


def _as_unit_quaternion(q, name):
    arr = q.array if isinstance(q, rotlab.Quaternion) else np.asarray(q, dtype=float)
    if arr.shape != (4,):
        raise ValueError(f"{name}: expected one quaternion (w, x, y, z), got shape {arr.shape}")
    return rotlab.Quaternion(arr).normalized()


#: The slerp explorer's key names "q1", "q2": their colour, and how far out along the ghost's
#: nose (x') they sit (the ghost's nose tip is at 0.5).
_KEY_COLOR = "#566573"
_KEY_LABEL = 0.64


def slerp_explorer(q1=None, q2=None, t=0.35, *, shortest=True, renderer="three",
                   dpi=DEFAULT_DPI):
    """Slerp between two orientations (eq. 40), with the paths of the axes on the sphere.

    Parameters
    ----------
    q1, q2 : rotlab.Quaternion, optional
        Keyframes; by default two orientations 250° (or, the short way, 110°) apart.
    t : float, optional
        Initial interpolation parameter in [0, 1].
    shortest : bool, optional
        Initial state of the "shortest path" checkbox (``slerp(..., shortest=...)``).

    Returns
    -------
    Explorer
        ``controls``: ``"t"`` (FloatSlider), ``"play"`` (ipywidgets.Play, linked to t:
        ``t = play / 100``), ``"shortest"`` (Checkbox). ``q`` = ``rotlab.slerp(q1, q2, t,
        shortest)``, ``R`` = ``q.to_matrix()``, ``q1``, ``q2`` (the keys, as grabbed).
        ``displays``: ``"quaternion"``, ``"keys"`` (q1, q2, q1·q2), ``"matrix"``,
        ``"angle"``.
        ``handles``: ``"airplane"``, ``"frame"``, ``"ghost1"``, ``"ghost2"`` (the keys),
        ``"key names"`` (the labels q1, q2 at the ghosts' noses), ``"paths"`` (x, y, z
        tips for all t), ``"dots"`` (the tips now), ``"axis"``.
        ``grab_targets``: ``"ghost1"``, ``"ghost2"``: dragging a faint keyframe airplane
        turns that key, ``q1`` becomes ``dq * q1`` (world frame, ``dq`` the drag since it
        began), and the paths, the axis, the airplane at t and the numbers follow.

    Examples
    --------
    >>> import rotlab
    >>> from rotlab.widgets import slerp_explorer
    >>> w = slerp_explorer()
    >>> w.controls["play"].value = 50          # the Play control drives t
    >>> w.controls["t"].value
    0.5
    >>> w.q.same_rotation(rotlab.slerp(w.q1, w.q2, 0.5))
    True
    >>> dq = rotlab.Quaternion.from_axis_angle([0, 0, 1], 30, degrees=True)
    >>> q2 = w.q2
    >>> w.grab(dq, target="ghost2")            # what dragging the second ghost does
    >>> w.q2.same_rotation(dq * q2), w.q.same_rotation(rotlab.slerp(w.q1, dq * q2, 0.5))
    (True, True)
    """
    if q1 is None or q2 is None:
        d1, d2 = _default_keys()
        q1 = d1 if q1 is None else q1
        q2 = d2 if q2 is None else q2
    keys = {"q1": _as_unit_quaternion(q1, "q1"), "q2": _as_unit_quaternion(q2, "q2")}
    q1, q2 = keys["q1"], keys["q2"]
    st = _stage(renderer, 2, dpi=dpi, grab="a faint keyframe",
                titles=["orientation at t", "tips of x′, y′, z′ on the unit sphere"])
    P, S = st.panels
    world = P.frame(world=True, length=1.1)
    # the two keyframes as small, faint ghosts, so that the current airplane reads clearly
    ghost1 = P.airplane(q1.to_matrix(), scale=0.5, alpha=_GHOST_ALPHA, grab=True,
                        name="keyframe 1 (faint airplane)")
    ghost2 = P.airplane(q2.to_matrix(), scale=0.5, alpha=_GHOST_ALPHA, grab=True,
                        name="keyframe 2 (faint airplane)")
    # their names just past their noses: where to grab them, in the faint crowd
    names = [P.text(_KEY_LABEL * q.to_matrix()[:, 0], k, color=_KEY_COLOR, size=0.14)
             for k, q in keys.items()]
    airplane = P.airplane(scale=0.7, name="airplane at t")
    frame = P.frame(labels=("x'", "y'", "z'"), length=0.95)
    S.unit_sphere()
    S.frame(world=True, length=1.0)
    paths = [S.path(np.zeros((2, 3)), color=style.AXIS_COLORS[c], width=2.0, alpha=0.75)
             for c in "xyz"]
    dots = [S.points(np.zeros((1, 3)), color=style.AXIS_COLORS[c], size=0.055) for c in "xyz"]
    axis_line = S.path(np.zeros((2, 3)), color=style.AXIS_COLOR, width=1.8, dashed=True)
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "shortest": W.Checkbox(value=shortest, description="shortest path "
                                       "(use −q2 if q1·q2 < 0)", indent=False)}
    displays = {"quaternion": W.HTML(), "keys": W.HTML(), "matrix": W.HTML(),
                "angle": W.HTML()}
    ts = np.linspace(0.0, 1.0, 61)
    state = {}

    def update(w):
        tt = w.controls["t"].value
        sh = w.controls["shortest"].value
        q1, q2 = keys["q1"], keys["q2"]
        key = (sh, *q1.array, *q2.array)
        if state.get("key") != key:        # the paths change only with the keys or the switch
            for ghost, name, q in zip((ghost1, ghost2), names, (q1, q2)):
                Rk = q.to_matrix()
                ghost.update(Rk)
                name.update(_KEY_LABEL * Rk[:, 0])
            Rs = rotlab.slerp(q1, q2, ts, shortest=sh).to_matrix()
            for i in range(3):
                paths[i].update(Rs[:, :, i])
            end = -q2 if (sh and q1.dot(q2) < 0) else q2
            rel = (q1.conj() * end).array
            vnorm = np.linalg.norm(rel[1:])
            theta = 2.0 * np.arctan2(vnorm, rel[0])        # in [0, 2 pi]: may be the long way
            axis_w = q1.rotate(rel[1:] / vnorm) if vnorm > 1e-12 else np.array([0.0, 0, 1])
            axis_line.update(np.stack([-1.2 * axis_w, 1.2 * axis_w]))
            state.update(key=key, theta=theta)
        q = rotlab.slerp(q1, q2, tt, shortest=sh)
        R = q.to_matrix()
        w.q, w.R, w.q1, w.q2 = q, R, q1, q2
        airplane.update(R)
        frame.update(R)
        for i in range(3):
            dots[i].update(R[:, i][None])
        theta = state["theta"]
        w.quaternion_display.value = _html_value(
            "q(t) = slerp(q1, q2, t) = q1 (q1⁻¹ q2)ᵗ",
            f"{format_quaternion(q)}\n|q(t)| = {format_number(q.norm())}")
        w.displays["keys"].value = _html_value(
            "keyframes, (w, x, y, z)" + (": grab a faint airplane to turn it"
                                         if st.scene is not None else ""),
            f"q1 = {format_vector(q1.array)}\nq2 = {format_vector(q2.array)}\n"
            f"q1·q2 = {format_number(q1.dot(q2))}")
        w.matrix_display.value = _html_value("R(t)", format_matrix(R))
        w.displays["angle"].value = _html_value(
            "turned so far / total (constant speed)",
            f"{_deg(np.degrees(tt * theta))} / {_deg(np.degrees(theta))}")

    return Explorer(name="slerp_explorer", title="Slerp: constant speed along the great circle",
                    hint="press play; untick 'shortest' to go the long way round"
                         + ("; grab a faint keyframe airplane to turn it"
                            if st.scene is not None else ""),
                    stage=st, controls=controls, displays=displays, update=update,
                    sync=_sync_t, control_rows=[[play, tslider], [controls["shortest"]]],
                    on_grab=_key_grabs(keys, {"ghost1": "q1", "ghost2": "q2"}),
                    handles={"airplane": airplane, "frame": frame, "ghost1": ghost1,
                             "ghost2": ghost2, "key names": names, "paths": paths,
                             "dots": dots, "axis": axis_line, "world": world})


# --------------------------------------------------------------------------- comparison
_PRESETS = {
    "quarter turn about z": (np.eye(3), "z90"),
    "large turn": (np.eye(3), "large"),
    "half turn about z": (np.eye(3), "z180"),
    "tumble": ("tumble1", "tumble2"),
}


def _preset_matrices(name):
    if name not in _PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(_PRESETS)}, got {name!r}")
    out = []
    for spec in _PRESETS[name]:
        if isinstance(spec, np.ndarray):
            out.append(spec)
        elif spec == "z90":
            out.append(rotlab.rz(90, degrees=True))
        elif spec == "z180":
            out.append(rotlab.rz(180, degrees=True))
        elif spec == "large":
            out.append(rotlab.axis_angle_to_matrix([1.0, 1.0, 0.3], 150, degrees=True))
        elif spec == "tumble1":
            out.append(rotlab.euler_to_matrix([30, 0, 20], "ZYX", degrees=True))
        else:
            out.append(rotlab.euler_to_matrix([150, -50, 140], "ZYX", degrees=True))
    return out


#: The interpolation explorer's "keyframes" choice once a key was grabbed (the keys as turned).
_GRABBED = "grabbed keys"

def interpolation_explorer(preset="large turn", t=0.5, *, seq="XYZ", renderer="three",
                           dpi=DEFAULT_DPI):
    """Matrix lerp, slerp and Euler-angle lerp between the same two keyframes, side by side.

    The matrix lerp ``(1-t) R1 + t R2`` (eq. 39) shrinks and shears the airplane; the
    Euler lerp stays a rotation but takes a detour; slerp turns about one axis at constant
    speed. Each panel draws the path of the nose tip for all t. Panels and colours follow
    :data:`rotlab.style.METHOD_ORDER` and :data:`rotlab.style.METHOD_COLORS`.

    Parameters
    ----------
    preset : {"quarter turn about z", "large turn", "half turn about z", "tumble"}
        The two keyframes.
    t : float, optional
    seq : str, optional
        Euler sequence used for the Euler-angle interpolation (one of :data:`SEQUENCES`).

    Returns
    -------
    Explorer
        ``controls``: ``"t"``, ``"play"`` (linked to t), ``"preset"`` (the presets, and
        ``"grabbed keys"``, which it shows once a key was grabbed), ``"seq"``.
        ``matrices``: dict ``"matrix lerp"``, ``"slerp"``, ``"euler lerp"`` -> 3x3 at t
        (``rotlab.matrix_lerp``, ``rotlab.slerp``, ``rotlab.euler_lerp``); ``R1``, ``R2``
        (the keys). ``displays``: one per method with the matrix, its determinant and
        ``|MᵀM - I|``; ``matrix_display`` is the slerp one. ``handles``: per method
        ``"<method>"`` (airplane), ``"<method> path"`` and ``"<method> dot"``; ``"ghost1"``,
        ``"ghost2"`` (the two keys, one faint airplane per panel).
        ``grab_targets``: ``"ghost1"``, ``"ghost2"``: dragging a key's faint airplane in
        any panel turns that key, ``R1`` becomes ``dq.to_matrix() @ R1`` (world frame),
        in all three panels, with their paths and numbers; choosing a preset again
        brings its keys back.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import interpolation_explorer
    >>> w = interpolation_explorer("half turn about z")
    >>> w.controls["t"].value = 0.5
    >>> np.allclose(w.matrices["matrix lerp"], np.diag([0, 0, 1]))   # collapsed
    True
    >>> dq = rotlab.Quaternion.from_axis_angle([1, 0, 0], 40, degrees=True)
    >>> w.grab(dq, target="ghost1")            # what dragging the first key's ghost does
    >>> np.allclose(w.R1, rotlab.rx(40, degrees=True)), w.controls["preset"].value
    (True, 'grabbed keys')
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    if preset not in _PRESETS:
        raise ValueError(f"preset: expected one of {', '.join(map(repr, _PRESETS))}, "
                         f"got {preset!r}")
    methods = sorted(_METHODS, key=lambda m: style.METHOD_ORDER.index(_METHODS[m]))
    colors = {m: style.METHOD_COLORS[_METHODS[m]] for m in methods}
    titles = {"matrix lerp": "matrix lerp (eq. 39)", "slerp": "slerp (eq. 40)",
              "euler lerp": "Euler lerp"}
    st = _stage(renderer, 3, dpi=dpi, figsize=(10.5, 3.9), titles=[titles[m] for m in methods],
                grab="a faint keyframe")
    handles, ghosts = {}, {}
    panel = dict(zip(methods, st.panels))
    for m in methods:
        P = panel[m]
        P.title(titles[m], colors[m])          # the colour of the method's path
        P.unit_sphere(meridians=8, parallels=5)
        ghosts[m] = (P.airplane(scale=0.7, alpha=_GHOST_ALPHA, grab=True,
                                name="keyframe 1 (faint airplane)"),
                     P.airplane(scale=0.7, alpha=_GHOST_ALPHA, grab=True,
                                name="keyframe 2 (faint airplane)"))
        handles[m] = P.airplane(scale=0.7, name="airplane at t")
        handles[m + " path"] = P.path(np.zeros((2, 3)), color=colors[m], width=2.2)
        handles[m + " dot"] = P.points(np.zeros((1, 3)), color=colors[m], size=0.05)
    handles["ghost1"] = [ghosts[m][0] for m in methods]
    handles["ghost2"] = [ghosts[m][1] for m in methods]
    tslider, play = _t_controls(t)
    controls = {"t": tslider, "play": play,
                "preset": _dropdown(list(_PRESETS) + [_GRABBED], preset, "keyframes"),
                "seq": _dropdown([(_seq_label(s), s) for s in SEQUENCES], seq, "Euler seq.")}
    displays = {m: W.HTML() for m in methods}
    displays["matrix"] = displays["slerp"]
    ts = np.linspace(0.0, 1.0, 41)
    state = {}
    keys = {}          # "R1", "R2" and the preset they came from

    def interpolate(R1, R2, s, tt):
        q1 = rotlab.Quaternion.from_matrix(R1)
        q2 = rotlab.Quaternion.from_matrix(R2)
        a1 = _quiet(rotlab.matrix_to_euler, R1, s)
        a2 = _quiet(rotlab.matrix_to_euler, R2, s)
        return {"slerp": rotlab.slerp(q1, q2, tt).to_matrix(),
                "matrix lerp": rotlab.matrix_lerp(R1, R2, tt),
                "euler lerp": rotlab.euler_lerp(a1, a2, tt, s)}

    def update(w):
        name, s, tt = w.controls["preset"].value, w.controls["seq"].value, w.controls["t"].value
        if name != _GRABBED and keys.get("preset") != name:
            keys["R1"], keys["R2"] = _preset_matrices(name)
            keys["preset"] = name
        R1, R2 = keys["R1"], keys["R2"]
        w.R1, w.R2 = R1, R2
        key = (s, R1.tobytes(), R2.tobytes())
        if state.get("key") != key:
            full = interpolate(R1, R2, s, ts)
            for m in methods:
                ghosts[m][0].update(R1)
                ghosts[m][1].update(R2)
                handles[m + " path"].update(full[m][:, :, 0])
            panel["euler lerp"].title(f"Euler lerp ({s})", colors["euler lerp"])
            state["key"] = key
        now = interpolate(R1, R2, s, tt)
        w.matrices = now
        w.R = now["slerp"]
        for m in methods:
            M = now[m]
            handles[m].update(M)
            handles[m + " dot"].update(M[:, 0][None])
            err = np.linalg.norm(M.T @ M - np.eye(3))
            label = {"slerp": "slerp", "matrix lerp": "matrix lerp (1-t) R1 + t R2",
                     "euler lerp": f"Euler lerp ({s})"}[m]
            w.displays[m].value = _html_value(
                f"<span style='color:{colors[m]}'>&#9632;</span> {label}",
                f"{format_matrix(M)}\ndet = {format_number(np.linalg.det(M))}"
                f"\n|MᵀM − I| = {format_number(err)}")

    def grabbed(w):
        keys["preset"] = None                       # choosing any preset brings its keys
        w.controls["preset"].value = _GRABBED       # inside the grab's hold: one redraw

    return Explorer(name="interpolation_explorer", title="Three ways to interpolate",
                    hint="drag t: only slerp keeps the airplane rigid and on the shortest path "
                         "(faint: the keyframes" + (", grab to turn" if st.scene is not None
                                                    else "") + "; line: the nose tip's path)",
                    stage=st, controls=controls, displays=displays, update=update,
                    sync=_sync_t, handles=handles,
                    on_grab=_key_grabs(keys, {"ghost1": "R1", "ghost2": "R2"}, then=grabbed),
                    control_rows=[[play, tslider], [controls["preset"]], [controls["seq"]]])
