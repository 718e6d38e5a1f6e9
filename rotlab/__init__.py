r"""rotlab: 3D rotations for computer graphics, the maths behind the course.

Conventions (everywhere in rotlab)
----------------------------------
* Right-handed frames; vectors are **column vectors**; rotations are
  **active**: :math:`v' = R v` turns the vector, not the frame.
* Composition ``R2 @ R1`` applies R1 first.
* Angles are in **radians** unless a function is called with ``degrees=True``.
* Quaternions are **scalar first, (w, x, y, z)**, as the lecture writes
  :math:`(q_s, \mathbf q_v)`. (scipy's default is (x, y, z, w).)
* Euler sequences are 3-letter strings over x/y/z: **upper case is
  intrinsic** (rotating axes), **lower case extrinsic** (fixed axes), as in
  scipy; mixed case is an error. Intrinsic "XYZ" means
  :math:`R = R_x(a) R_y(b) R_z(c)`; extrinsic "xyz" means
  :math:`R = R_z(c) R_y(b) R_x(a)`.
* Every function takes one value or arrays with leading batch dimensions and
  returns arrays of shape (..., 3, 3), (..., 3) or (..., 4). Bad input raises
  ``ValueError`` or ``TypeError`` naming the argument; inputs are never
  modified.

Importing rotlab loads numpy only; ``rotlab.plot`` (matplotlib) and
``rotlab.widgets`` (ipywidgets) are imported when used.

Examples
--------
>>> import numpy as np, rotlab
>>> R = rotlab.rz(90, degrees=True)
>>> np.round(R @ [1, 0, 0], 12)
array([0., 1., 0.])
>>> q = rotlab.Quaternion.from_matrix(R)
>>> q
Quaternion(w=0.7071, x=0, y=0, z=0.7071)
"""

from .axis_angle import (
    axis_angle_to_matrix,
    axis_angle_to_matrix_via_basis,
    complete_basis,
    cross_matrix,
    matrix_to_axis_angle,
)
from .basic import rx, ry, rz
from .euler import (
    CLASSIC_SEQUENCES,
    TAIT_BRYAN_SEQUENCES,
    GimbalLockWarning,
    camera_angles,
    camera_matrix,
    euler_to_matrix,
    matrix_to_euler,
)
from .groups import is_orthogonal, is_rotation, nearest_rotation, random_rotation
from .interpolation import QuaternionSpline, euler_lerp, lerp, matrix_lerp, nlerp, slerp
from .quaternion import Quaternion

__version__ = "0.1.0"

__all__ = [
    "GimbalLockWarning",
    "Quaternion",
    "QuaternionSpline",
    "CLASSIC_SEQUENCES",
    "TAIT_BRYAN_SEQUENCES",
    "axis_angle_to_matrix",
    "axis_angle_to_matrix_via_basis",
    "camera_angles",
    "camera_matrix",
    "complete_basis",
    "cross_matrix",
    "euler_lerp",
    "euler_to_matrix",
    "is_orthogonal",
    "is_rotation",
    "lerp",
    "matrix_lerp",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "nearest_rotation",
    "nlerp",
    "random_rotation",
    "rx",
    "ry",
    "rz",
    "slerp",
]


def __getattr__(name):
    # `rotlab.plot`, `rotlab.widgets` and `rotlab.exercises` load on first use.
    if name in ("plot", "widgets", "exercises"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'rotlab' has no attribute {name!r}")
