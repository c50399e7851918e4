"""ArUco / AprilTag markers through cv2.aruco, with the API of OpenCV 4.6
(``cv2.aruco.detectMarkers``) and of OpenCV ≥ 4.7 (``cv2.aruco.ArucoDetector``).
The marker's point is the intersection of its diagonals (the projective
centre of the square), from sub-pixel refined corners."""
import cv2
import numpy as np
from rockphoto_plugin.core.messages import Message, QT_TRANSLATE_NOOP


def _dictionary(name):
    aru = cv2.aruco
    key = name if name.startswith("DICT_") else "DICT_" + name.upper()
    if not hasattr(aru, key):
        raise ValueError(Message(QT_TRANSLATE_NOOP(
                                 "EngineMessages",
                                 "unknown ArUco dictionary {name!r}"),
                                 name=name))
    did = getattr(aru, key)
    if hasattr(aru, "getPredefinedDictionary"):
        return aru.getPredefinedDictionary(did)
    return aru.Dictionary_get(did)


def detect_markers(gray, dictionary="DICT_4X4_50"):
    """[(id, col, row, corners(4,2))] of the markers in an 8-bit grey image."""
    if not hasattr(cv2, "aruco"):
        raise RuntimeError(Message(QT_TRANSLATE_NOOP(
                                   "EngineMessages",
                                   "this OpenCV has no aruco module (install opencv contrib)")))
    img = gray if gray.dtype == np.uint8 else cv2.normalize(
        gray.astype(np.float32), None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)
    d = _dictionary(dictionary)
    aru = cv2.aruco
    if hasattr(aru, "ArucoDetector"):
        params = aru.DetectorParameters()
        params.cornerRefinementMethod = aru.CORNER_REFINE_SUBPIX
        corners, ids, _ = aru.ArucoDetector(d, params).detectMarkers(img)
    else:
        params = aru.DetectorParameters_create()
        params.cornerRefinementMethod = aru.CORNER_REFINE_SUBPIX
        corners, ids, _ = aru.detectMarkers(img, d, parameters=params)
    out = []
    if ids is None:
        return out
    for c, i in zip(corners, ids.ravel()):
        p = c.reshape(4, 2).astype(float)
        # intersection of the diagonals p0–p2 and p1–p3
        d1, d2 = p[2] - p[0], p[3] - p[1]
        a = np.array([d1, -d2]).T
        t = np.linalg.solve(a, p[1] - p[0])[0]
        cen = p[0] + t * d1
        out.append((int(i), float(cen[0]), float(cen[1]), p))
    return out


def marker_image(ident, side_px=200, dictionary="DICT_4X4_50"):
    """An 8-bit image of a marker (for sheets and tests)."""
    d = _dictionary(dictionary)
    aru = cv2.aruco
    if hasattr(aru, "generateImageMarker"):
        return aru.generateImageMarker(d, ident, side_px)
    return aru.drawMarker(d, ident, side_px)
