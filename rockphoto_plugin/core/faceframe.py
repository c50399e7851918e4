"""The face view: a local engineering frame on the rock face, as slope
engineers look at it.

Origin at the centroid of the reference targets; Z = the normal of their
least-squares plane (SVD), pointing out of the face toward the cameras;
X = horizontal along the face, Y = up the face's dip:

    X = normalise(up x Z),   Y = Z x X

``up`` is the vertical of the frame the targets are given in: the height
axis (0, 0, 1) in a map CRS, the engine's Y (0, 1, 0) without
georeferencing (the seed's object frame, X right, Y up, Z toward the
viewer: then the face frame is that frame moved to the centroid and turned
onto the fitted plane).  For a horizontal face (normal along ``up``) X is
the frame's first axis projected into the plane.  Coordinates, displacement
vectors and covariances are rotated: x_face = F^T (x - origin),
C_face = F^T C F with F = [X Y Z] (columns).
"""
from dataclasses import dataclass

import numpy as np

from rockphoto_plugin.core.errors import InputError
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


@dataclass
class FaceFrame:
    origin: np.ndarray        # (3,) in the source frame
    axes: np.ndarray          # (3,3) columns X, Y, Z in the source frame

    def to_face(self, xyz):
        return (np.asarray(xyz, float) - self.origin) @ self.axes

    def vector_to_face(self, d):
        return np.asarray(d, float) @ self.axes

    def cov_to_face(self, cov):
        return np.einsum("ji,...jk,kl->...il", self.axes, np.asarray(cov, float), self.axes)

    def dip_deg(self, up):
        """Dip of the face plane from horizontal (degrees)."""
        return float(np.degrees(np.arccos(np.clip(abs(self.axes[:, 2] @ up), 0, 1))))

    def to_dict(self):
        return {"origin": self.origin.tolist(), "X_along": self.axes[:, 0].tolist(),
                "Y_up_dip": self.axes[:, 1].tolist(), "Z_out": self.axes[:, 2].tolist(),
                "equation": "face = axes^T (x - origin)"}


def face_frame(xyz, up=(0.0, 0.0, 1.0), toward=None):
    """Face frame of the targets ``xyz`` (n,3), n >= 3 not on one line.

    ``toward``: a direction (or the mean camera position minus the centroid)
    on the viewer's side: the normal is turned to it.  Default: the normal
    with a positive component along the frame's Z (the engine's +Z is the
    viewer's side; in a map frame that is upward)."""
    xyz = np.asarray(xyz, float)
    up = np.asarray(up, float) / np.linalg.norm(up)
    if len(xyz) < 3:
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the face frame needs at least 3 targets, got {n}"),
                                 n=len(xyz)))
    c = xyz.mean(axis=0)
    _u, sv, Vt = np.linalg.svd(xyz - c)
    if sv[1] < 1e-6 * max(sv[0], 1e-12):
        raise InputError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "the targets lie on one line: no face plane")))
    n = Vt[2]
    ref = np.array([0.0, 0.0, 1.0]) if toward is None else np.asarray(toward, float)
    if n @ ref < 0:
        n = -n
    X = np.cross(up, n)
    if np.linalg.norm(X) < 1e-6:
        e = np.eye(3)[0]
        X = e - n * (e @ n)
    X /= np.linalg.norm(X)
    Y = np.cross(n, X)
    return FaceFrame(c, np.column_stack([X, Y, n]))
