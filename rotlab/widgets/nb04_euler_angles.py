"""Notebook 4, Euler angles: the gimbal, gimbal lock, and the lecture's camera (eqs. 7-10).

Explorers: ``euler_explorer``, ``camera_explorer``.

The shared machinery (the :class:`~rotlab.widgets.explorer.Explorer` box, controls, grabs,
formatting) is :mod:`rotlab.widgets.explorer`; the 3D view is described through the
panels of a :class:`rotlab.scene.Stage`, the same for both renderers.
"""

from __future__ import annotations

import html as _html
import warnings

import ipywidgets as W
import numpy as np

import rotlab
from rotlab import shapes, style

from .explorer import (
    DEFAULT_DPI,
    SEQUENCES,
    _LABEL_WIDTH,
    Explorer,
    _deg,
    _dropdown,
    _html_value,
    _quiet,
    _seq_label,
    _set_values,
    _slider,
    _stage,
    format_matrix,
    format_quaternion,
    format_vector,
)

__all__ = ["euler_explorer", "camera_explorer"]

def _euler_formula(seq):
    """``R = Rx(α) Ry(β) Rz(γ)`` for intrinsic XYZ, ``R = Rz(γ) Ry(β) Rx(α)`` for xyz."""
    names = ("α", "β", "γ")
    parts = [f"R{c.lower()}({n})" for c, n in zip(seq, names)]
    return "R = " + " ".join(parts if seq.isupper() else parts[::-1])


def _lock_state(seq, middle_deg, near=10.0, tol=0.5):
    """'on' within ``tol`` degrees of the lock value, 'near' within ``near``, else 'off'."""
    if seq[0].lower() == seq[2].lower():     # proper Euler: locks at 0 and 180
        dist = abs(np.degrees(np.arcsin(abs(np.sin(np.radians(middle_deg))))))
    else:                                    # Tait-Bryan: locks at +-90
        dist = abs(np.degrees(np.arcsin(abs(np.cos(np.radians(middle_deg))))))
    return "on" if dist <= tol else ("near" if dist <= near else "off")


_LOCK_HEIGHT = "54px"


def _lock_layout():
    """The lock box: 540 px where there is room, narrower (its text wraps) where not."""
    return W.Layout(width="540px")


def _lock_html(state, seq, name, value):
    lock = "0° or 180°" if seq[0].lower() == seq[2].lower() else "±90°"
    if state == "on":
        style_, text = ("background:#c0392b; color:white",
                        f"GIMBAL LOCK: {name} = {_deg(value)}. The outer and inner rings now "
                        "turn about the same axis; one degree of freedom is lost.")
    elif state == "near":
        style_, text = ("background:#f9e79f; color:#4d3b00",
                        f"close to gimbal lock ({name} = {_deg(value)}, locks at {lock})")
    else:
        style_, text = ("background:#eaecee; color:#555",
                        f"no gimbal lock ({name} locks at {lock})")
    return (f"<div style='{style_}; padding:3px 8px; border-radius:4px; font-size:13px; "
            f"margin:4px 0; box-sizing:border-box'>&#9679; "
            f"{_html.escape(text)}</div>")


def _recovered(fn, *args):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        out = fn(*args)
    locked = any(issubclass(c.category, rotlab.GimbalLockWarning) for c in caught)
    return out, locked


def _ring_rows(seq, colors, primes=True):
    names = ("α", "β", "γ")
    pr = ("", "′", "″") if (seq.isupper() and primes) else ("", "", "")
    order = [0, 1, 2] if seq.isupper() else [2, 1, 0]
    return [(f"{('outer', 'middle', 'inner')[i]} ring: {names[k]} about {seq[k]}{pr[k]}",
             colors[i]) for i, k in enumerate(order)]


def _ring_names(seq):
    """The angle each ring turns by, outer to inner (as :func:`_ring_rows` lists them)."""
    order = [0, 1, 2] if seq.isupper() else [2, 1, 0]
    return [("α", "β", "γ")[k] for k in order]


#: Where on its ring each ring's label sits (degrees from the ring's axle, in the ring's plane):
#: spread out, so that the labels stay apart when two rings lie in one plane (gimbal lock).
_LABEL_AT = (55.0, 90.0, 125.0)


def _ring_labels(P):
    """A text label on each ring: rings told apart by a word, not by colour alone (issue 28: under
    deuteranopia the red pitch ring and the green head ring are the same olive). Dark text: a
    ring's colour changes with the sequence, its label's word says which angle turns it."""
    return [P.text((0.0, 0.0, 0.0), "", size=0.13) for _ in range(3)]


def _place_ring_labels(labels, angles, seq, strings):
    rings = shapes.gimbal_rings(angles, seq)
    for i, (label, string) in enumerate(zip(labels, strings)):
        a = np.radians(_LABEL_AT[i])
        plane, radius = rings["planes"][i], rings["radii"][i]
        out = np.cos(a) * plane[:, 0] + np.sin(a) * plane[:, 1]
        label.update((radius + 0.1) * out, string, away=out)


def euler_explorer(seq="XYZ", angles=(30.0, 20.0, 10.0), *, renderer="three",
                   dpi=DEFAULT_DPI):
    """Euler angles with a three-ring gimbal: 12 sequences, intrinsic or extrinsic.

    Parameters
    ----------
    seq : str, optional
        Initial sequence (upper case intrinsic, lower case extrinsic), one of
        :data:`SEQUENCES`.
    angles : (float, float, float), optional
        Initial angles in degrees, in the order of ``seq``.
    renderer : {"three", "matplotlib"}, optional
    dpi : float, optional

    Returns
    -------
    Explorer
        ``controls``: ``"sequence"`` (Dropdown of the 24 sequences), ``"convention"``
        (ToggleButtons intrinsic/extrinsic, kept in step with the case of the sequence),
        ``"alpha"``, ``"beta"``, ``"gamma"`` (degrees).
        ``R`` = ``rotlab.euler_to_matrix(angles, seq, degrees=True)``; ``q`` =
        ``rotlab.Quaternion.from_matrix(R)``; ``seq``; ``angles``;
        ``gimbal_lock`` (bool) and ``lock_state`` ("off", "near", "on");
        ``recovered``: ``rotlab.matrix_to_euler(R, seq, degrees=True)``.
        ``displays``: ``"lock"`` (the gimbal-lock indicator), ``"matrix"``,
        ``"quaternion"``, ``"recovered"``. ``handles``: ``"gimbal"``, ``"airplane"``.
        ``grab_targets``: ``"airplane"``; grabbing it turns it; the angles are
        ``matrix_to_euler`` of the new pose.

    Examples
    --------
    >>> from rotlab.widgets import euler_explorer
    >>> w = euler_explorer("ZYX")
    >>> w.controls["beta"].value = 90
    >>> w.gimbal_lock, "GIMBAL LOCK" in w.displays["lock"].value
    (True, True)
    >>> w.controls["convention"].value = "extrinsic"
    >>> w.controls["sequence"].value
    'zyx'
    """
    if seq not in SEQUENCES:
        raise ValueError(f"seq: expected one of {', '.join(SEQUENCES)}, got {seq!r}")
    st = _stage(renderer, dpi=dpi, grab=True)
    P = st.panels[0]
    gimbal = P.gimbal(np.radians(angles), seq)
    ring_labels = _ring_labels(P)
    airplane = P.airplane(gimbal.frames[2], scale=0.52, grab=True)
    controls = {
        "sequence": _dropdown([(_seq_label(s), s) for s in SEQUENCES], seq, "sequence"),
        "convention": W.ToggleButtons(options=["intrinsic", "extrinsic"],
                                      value="intrinsic" if seq.isupper() else "extrinsic",
                                      description="axes",
                                      tooltips=["rotate about the turned axes (upper case)",
                                                "rotate about the fixed axes (lower case)"],
                                      style={"description_width": _LABEL_WIDTH,
                                             "button_width": "88px"}),
        "alpha": _slider("α", angles[0], -180, 180),
        "beta": _slider("β", angles[1], -180, 180),
        "gamma": _slider("γ", angles[2], -180, 180),
    }
    displays = {"lock": W.HTML(layout=_lock_layout()), "matrix": W.HTML(),
                "quaternion": W.HTML(),
                "recovered": W.HTML()}
    names = ("α", "β", "γ")

    def update(w):
        s = w.controls["sequence"].value
        ang = np.array([w.controls[k].value for k in ("alpha", "beta", "gamma")])
        R = rotlab.euler_to_matrix(ang, s, degrees=True)
        w.R, w.seq, w.angles = R, s, ang
        w.q = rotlab.Quaternion.from_matrix(R)
        gimbal.update(np.radians(ang), s)
        _place_ring_labels(ring_labels, np.radians(ang), s, _ring_names(s))
        airplane.update(R)
        primes = ("", "′", "″") if s.isupper() else ("", "", "")
        for i, key in enumerate(("alpha", "beta", "gamma")):
            c = s[i]
            w.controls[key].description = f"{names[i]} about {c}{primes[i]}"
            w.controls[key].style.handle_color = style.AXIS_COLORS[c.lower()]
        P.legend(_ring_rows(s, gimbal.colors))
        w.lock_state = _lock_state(s, ang[1])
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, s, "β", ang[1])
        w.matrix_display.value = _html_value(
            f"{_euler_formula(s)}, {'intrinsic' if s.isupper() else 'extrinsic'} {s}",
            format_matrix(R))
        w.quaternion_display.value = _html_value("q = Quaternion.from_matrix(R)",
                                                 format_quaternion(w.q))
        rec, locked = _recovered(rotlab.matrix_to_euler, R, s, True)
        w.recovered = rec
        note = "  (gimbal lock: γ set to 0)" if locked else ""
        w.displays["recovered"].value = _html_value(
            f"matrix_to_euler(R, '{s}') in degrees", format_vector(rec, 1) + note)

    def on_grab(w, dq, start):
        R = dq.to_matrix() @ start["R"]
        ang = _quiet(rotlab.matrix_to_euler, R, w.controls["sequence"].value, True)
        _set_values(w, dict(zip(("alpha", "beta", "gamma"), ang)))

    return Explorer(name="euler_explorer", title="Euler angles and gimbal lock",
                    hint="drag β to ±90° (Tait-Bryan) or 0° (proper Euler) and watch two rings "
                         "align" + ("; or grab the airplane" if st.scene is not None else ""),  # matplotlib: no grab
                    stage=st, controls=controls,
                    displays=displays, update=update, on_grab={"airplane": on_grab},
                    handles={"gimbal": gimbal, "airplane": airplane},
                    sync=_sync_case, fixed_height={"lock": _LOCK_HEIGHT},
                    control_rows=[[controls["sequence"]], [controls["convention"]],
                                  [controls["alpha"]], [controls["beta"]],
                                  [controls["gamma"]]])


def _sync_case(w, name, change):
    """Keep the case of the sequence and the intrinsic/extrinsic toggle in step."""
    seqw, conv = w.controls["sequence"], w.controls["convention"]
    if name == "sequence":
        want = "intrinsic" if change["new"].isupper() else "extrinsic"
        if conv.value != want:
            conv.value = want
    elif name == "convention":
        s = seqw.value
        want = s.upper() if change["new"] == "intrinsic" else s.lower()
        if s != want:
            seqw.value = want


# --------------------------------------------------------------------------- camera
def _lens_view(h, p, r, up="z", *, turn=35.0):
    """A home view point (elevation, azimuth) in degrees from which the camera's lens shows.

    The camera at ``camera_matrix(h, p, r)`` looks along ``d = -R[:, 2]``; the view point is
    ``turn`` degrees around the screen-up axis from ``d`` (the lens and the body's side in
    sight), its elevation half of ``d``'s, within -20..30 degrees (the rings and the
    frustum read, and the view stays near the course's usual one). For ``up="y"`` the
    angles are about y, as the scene's home view reads them.
    """
    d = -rotlab.camera_matrix(h, p, r, degrees=True)[:, 2]
    if up == "y":
        horiz, vert = (d[2], d[0]), d[1]           # azimuth measured from +z towards +x
    else:
        horiz, vert = (d[0], d[1]), d[2]           # azimuth measured from +x towards +y
    elev = float(np.clip(0.5 * np.degrees(np.arcsin(np.clip(vert, -1, 1))), -20.0, 30.0))
    if np.hypot(*horiz) < 1e-6:
        return (elev, shapes.DEFAULT_VIEW[1])
    azim = float(np.degrees(np.arctan2(horiz[1], horiz[0])) + turn)
    return (round(elev, 1), round((azim + 180.0) % 360.0 - 180.0, 1))


def camera_explorer(h=-50.0, p=20.0, r=0.0, *, up="z", renderer="three", dpi=DEFAULT_DPI):
    """The lecture's camera: head h about y, pitch p about x, roll r about z (eq. 7).

    ``E(h, p, r) = Rz(r) Rx(p) Ry(h)`` (extrinsic "yxz"); the camera looks along -z (its
    view frustum) with +y up. The gimbal shows where pitch = ±90° locks head and roll
    together, and the angles recovered by eqs. 8-10 (``rotlab.camera_angles``) are shown
    beside the matrix.

    Parameters
    ----------
    h, p, r : float, optional
        Degrees.
    up : {"z", "y"}, optional
        Which world axis is up on the screen: the course's z, or y as in the camera's
        own convention (three.js renderer).

    Returns
    -------
    Explorer
        ``controls``: ``"h"``, ``"p"``, ``"r"`` (degrees). ``R`` =
        ``rotlab.camera_matrix(h, p, r, degrees=True)``; ``recovered`` =
        ``rotlab.camera_angles(R, degrees=True)``; ``gimbal_lock``, ``lock_state``.
        ``handles``: ``"camera"``, ``"gimbal"``, ``"view"`` (the viewing direction arrow).
        ``grab_targets``: ``"camera"``; grabbing it turns it; h, p, r are ``camera_angles``
        of the new pose.

    Examples
    --------
    >>> import numpy as np, rotlab
    >>> from rotlab.widgets import camera_explorer
    >>> w = camera_explorer()
    >>> w.controls["p"].value = -90
    >>> w.gimbal_lock, np.allclose(w.R, rotlab.camera_matrix(-50, -90, 0, degrees=True))
    (True, True)
    """
    # the live scene's home view shows the lens side; the matplotlib fallback keeps the
    # course's usual view (its axes panes read poorly from below)
    view = _lens_view(h, p, r, up) if renderer == "three" else shapes.DEFAULT_VIEW
    st = _stage(renderer, dpi=dpi, grab=True, up=up, view=view)
    P = st.panels[0]
    gimbal = P.gimbal(np.radians([h, p, r]), "yxz")
    ring_labels = _ring_labels(P)
    cam = P.camera(scale=0.5, grab=True)
    view = P.arrow((0, 0, 0), (0, 0, -1), color=style.VIEW_COLOR, width=2.0, head=0.1)
    view_text = P.text((0, 0, -1.3), "view", color=style.VIEW_COLOR)
    controls = {
        "h": _slider("head h (y)", h, -180, 180, color=style.AXIS_COLORS["y"]),
        "p": _slider("pitch p (x)", p, -180, 180, color=style.AXIS_COLORS["x"]),
        "r": _slider("roll r (z)", r, -180, 180, color=style.AXIS_COLORS["z"]),
    }
    displays = {"lock": W.HTML(layout=_lock_layout()), "matrix": W.HTML(),
                "quaternion": W.HTML(),
                "recovered": W.HTML()}
    names = {"h": "head h about y", "p": "pitch p about x", "r": "roll r about z"}

    def update(w):
        hh, pp, rr = (w.controls[k].value for k in "hpr")
        R = rotlab.camera_matrix(hh, pp, rr, degrees=True)
        w.R = R
        w.q = rotlab.Quaternion.from_matrix(R)
        gimbal.update(np.radians([hh, pp, rr]), "yxz")
        _place_ring_labels(ring_labels, np.radians([hh, pp, rr]), "yxz", ["roll r", "pitch p", "head h"])
        cam.update(R)
        d = -R[:, 2]
        view.update(0.42 * d, 1.25 * d)
        view_text.update(1.38 * d, away=d)     # beside the arrow's tip, not over it
        P.legend([(f"{('outer', 'middle', 'inner')[i]} ring: {names[k]}", c)
                  for i, (k, c) in enumerate(zip("rph", gimbal.colors))])
        w.lock_state = _lock_state("yxz", pp)
        w.gimbal_lock = w.lock_state == "on"
        w.displays["lock"].value = _lock_html(w.lock_state, "yxz", "p", pp)
        w.matrix_display.value = _html_value("E(h, p, r) = Rz(r) Rx(p) Ry(h)", format_matrix(R))
        w.quaternion_display.value = _html_value("q = Quaternion.from_matrix(E)",
                                                 format_quaternion(w.q))
        rec, locked = _recovered(rotlab.camera_angles, R, True)
        w.recovered = rec
        note = "  (gimbal lock: r set to 0)" if locked else ""
        w.displays["recovered"].value = _html_value(
            "eqs. 8-10: (h, p, r) = camera_angles(E), degrees", format_vector(rec, 1) + note)

    def on_grab(w, dq, start):
        R = dq.to_matrix() @ start["R"]
        _set_values(w, dict(zip("hpr", _quiet(rotlab.camera_angles, R, True))))

    return Explorer(name="camera_explorer", title="Camera head / pitch / roll (eq. 7)",
                    hint="drag the pitch to ±90° and head and roll turn about the same axis",
                    stage=st, controls=controls, displays=displays, update=update,
                    on_grab={"camera": on_grab}, fixed_height={"lock": _LOCK_HEIGHT},
                    handles={"camera": cam, "gimbal": gimbal, "view": view})
