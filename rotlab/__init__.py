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

Importing rotlab loads numpy only. The course modules are imported by name
when needed: ``from rotlab import plot`` (matplotlib), ``from rotlab import
widgets`` (ipywidgets), ``import rotlab.exercises``.

Layers (each module imports only modules of the layers below it, never
inside a function; ``tests/test_structure.py`` checks this):

1. ``_validation``: input checks and the exact norm.
2. Array kernels (no checks; the equations are in their docstrings), in
   this order: ``basic`` (the kernel ``axis_rotation``, with rx, ry, rz),
   ``_axis_angle_kernels``, ``_quaternion_kernels``, ``_euler_kernels``.
3. Checked conversions: ``axis_angle``, ``euler``, ``groups``.
4. The :class:`Quaternion` value class (``quaternion``), then
   ``interpolation`` (slerp, the spline).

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

