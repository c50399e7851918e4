"""DBAT reference data (Börlin & Grussenmeyer, release 0.9.2.0) for tests and the bench.

The data live outside the repository, in ``<repo>/../shared/datasets/dbat/data``
(see ``shared/datasets/README.md``); :func:`data_root` returns ``None`` when
they are absent, so that tests can skip cleanly.  Nothing here is copied into
the repository: the project files are written into a folder the caller gives
(a pytest ``tmp_path``).

Conventions (DBAT ``res_euler_brown_3`` / ``eulerpinhole``):

* DBAT's image measurements ``x, y`` are pixels, x to the right, y downwards —
  they are written unchanged as our ``col_px, row_px``.  DBAT converts them
  to mm by multiplying by the pixel size and subtracting the principal point
  ``(px, py)`` (in mm from the origin of that pixel frame, y down).  DBAT's
  default principal point is the sensor centre ``(W/2, H/2)·pixel``, i.e. its
  pixel frame has (0, 0) on the corner of the top-left pixel, whereas ours
  has (0, 0) on the centre of that pixel.  Feeding DBAT's numbers unchanged
  therefore shifts the *physical* principal point by half a pixel but not its
  position in the measurement frame: compare ``px/pixel_width`` with our
  ``xp/pixel + (W−1)/2`` and ``py/pixel_height`` with our
  ``(H−1)/2 − yp/pixel`` (:func:`dbat_pp_in_our_mm` does this).
* Found on the data (camcal run with DBAT's own parameter set): c, xp, yp
  (through :func:`dbat_pp_in_our_mm`), K1 K2 K3 and P1 P2 agree with DBAT's in
  value *and sign* — no sign flip is needed for the tangential terms.
* DBAT's prior EO (ROMA ``prior/initial_eo.txt``, x-y-z Euler angles in a
  moving frame, degrees) converts to ours as ``M = (R1(ω) R2(φ) R3(κ))ᵀ``
  (:func:`roma_prior_eo`; checked on the data, see there).
* DBAT's aspect parameter scales x *before* the lens correction (its pixel
  width is ``pixel_height·(1 + as)``); our affinity b1 scales the corrected x,
  so b1 ≈ as and K1…P2 differ from DBAT's by O(as) ≈ 4e-4 relative.
"""
import math
import os
import re

import numpy as np

CAMCAL_PUBLISHED = {"sigma0_px": 0.16148, "c": 7.4570, "redundancy": 3725}
ROMA_PUBLISHED = {"sigma0_px": 0.582769, "c": 24.5425, "redundancy": 101801}

CAMCAL_SIZE = (2272, 1704)
CAMCAL_SENSOR_H = 5.43764
CAMCAL_C0 = 7.5
ROMA_SIZE = (5616, 3744)
ROMA_SENSOR_H = 24.0
ROMA_C0 = 24.3581          # DBAT's loaded value (cameras/EOS5DMarkII.xml)
ROMA_K0 = (2.174e-4, -1.518e-7)


def repo_root():
    """The repository: the parent of ``tests/``."""
    return os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def data_root():
    """``<repo>/../shared/datasets/dbat/data`` or None when absent."""
    path = os.path.join(os.path.dirname(repo_root()), "shared", "datasets", "dbat", "data")
    if os.path.isfile(os.path.join(path, "script", "camcaldemo", "measurements", "markpts.txt")):
        return path
    return None


def _script(*parts):
    root = data_root()
    if root is None:
        raise FileNotFoundError("DBAT data not found next to the repository")
    return os.path.join(root, "script", *parts)


def _table(path):
    """Comma-separated rows of a DBAT text file (``#`` comments), as strings."""
    rows = []
    with open(path, encoding="utf-8") as fh:
        for line in fh:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            rows.append([c.strip() for c in line.split(",")])
    return rows


def _image_names(path):
    names = {}
    for row in _table(path):
        names[int(row[0])] = os.path.splitext(os.path.basename(row[1]))[0]
    return names


def _write_csv(path, header, rows):
    with open(path, "w", encoding="utf-8", newline="") as fh:
        fh.write(",".join(header) + "\n")
        for r in rows:
            fh.write(",".join(str(v) for v in r) + "\n")


def _write_project(folder, cam_name, size, pixel, c0, k, names, marks, sigma, control=None):
    os.makedirs(folder, exist_ok=True)
    files = {}
    files["cameras"] = os.path.join(folder, "cameras.csv")
    _write_csv(files["cameras"], ["camera", "width_px", "height_px", "pixel_size_mm", "c_mm",
                                  "xp_mm", "yp_mm", "k1", "k2"],
               [[cam_name, size[0], size[1], repr(pixel), repr(c0), 0.0, 0.0,
                 repr(k[0]), repr(k[1])]])
    files["images"] = os.path.join(folder, "images.csv")
    _write_csv(files["images"], ["image", "camera"], [[names[i], cam_name] for i in sorted(names)])
    files["observations"] = os.path.join(folder, "observations.csv")
    rows = []
    for im, pt, x, y, s in marks:
        rows.append([names[im], pt, x, y, s if s is not None else sigma])
    _write_csv(files["observations"], ["image", "target", "col_px", "row_px", "sigma_px"], rows)
    if control:
        files["control"] = os.path.join(folder, "control.csv")
        _write_csv(files["control"], ["target", "X", "Y", "Z", "sX", "sY", "sZ"],
                   [[t, x, y, z, 0, 0, 0] for t, x, y, z in control])
    return files


def write_camcal(folder):
    """camcal (Olympus C4040Z calibration sheet): cameras.csv, images.csv,
    observations.csv (sigma 0.1 px from markpts) and control.csv (1001–1004
    fixed).  Returns {"cameras": path, …}."""
    names = _image_names(_script("camcaldemo", "images", "images.txt"))
    marks = [(int(r[0]), r[1], r[2], r[3], r[4])
             for r in _table(_script("camcaldemo", "measurements", "markpts.txt"))]
    ctrl = [(r[0], r[2], r[3], r[4])
            for r in _table(_script("camcaldemo", "reference", "camcal-fixed.txt"))]
    pixel = CAMCAL_SENSOR_H / CAMCAL_SIZE[1]
    return _write_project(folder, "C4040Z", CAMCAL_SIZE, pixel, CAMCAL_C0, (0.0, 0.0), names,
                          marks, 0.1, ctrl)


def write_roma(folder, prior_lens=True):
    """ROMA (Canon EOS 5D Mark II, 60 photos, 26,321 points): cameras.csv
    (DBAT's loaded c and K1 K2 — or K1 = K2 = 0 without ``prior_lens`` —,
    principal point at the centre), images.csv, observations.csv (sigma
    1 px).  Returns {"cameras": path, …}."""
    names = _image_names(_script("romabundledemo", "images", "images.txt"))
    marks = [(int(r[0]), r[1], r[2], r[3], None)
             for r in _table(_script("romabundledemo", "measurements", "markpts.txt"))]
    pixel = ROMA_SENSOR_H / ROMA_SIZE[1]
    k0 = ROMA_K0 if prior_lens else tuple(0.0 for _ in ROMA_K0)
    return _write_project(folder, "EOS5DMarkII", ROMA_SIZE, pixel, ROMA_C0, k0, names,
                          marks, 1.0)


# ----------------------------------------------------------------------
def published(project):
    """DBAT's published values parsed from ``result/report.txt``:
    sigma0_px, c, px, py (mm, DBAT frame), k1, k2, k3, p1, p2, aspect,
    pixel_w, pixel_h (mm), redundancy."""
    sub = {"camcal": "camcaldemo", "roma": "romabundledemo"}[project]
    with open(_script(sub, "result", "report.txt"), encoding="utf-8") as fh:
        text = fh.read()

    def value(label):
        m = re.search(re.escape(label) + r"[^\n]*\n\s*Value:\s*([-+0-9.eE]+)", text)
        return float(m.group(1)) if m else float("nan")

    out = {
        "sigma0_px": float(re.search(r"Sigma0 \(pixels\):\s*([-+0-9.eE]+)", text).group(1)),
        "redundancy": int(re.search(r"Redundancy\s+(\d+)", text).group(1)),
        "c": value("Camera Constant:"),
        "px": value("px - principal point x:"),
        "py": value("py - principal point y:"),
        "k1": value("K1 - radial distortion 1:"),
        "k2": value("K2 - radial distortion 2:"),
        "k3": value("K3 - radial distortion 3:"),
        "p1": value("P1 - decentering distortion 1:"),
        "p2": value("P2 - decentering distortion 2:"),
        "aspect": value("as - off-unit aspect parameter:"),
        "pixel_w": value("Pixel width:"),
        "pixel_h": value("Pixel height:"),
    }
    return out


def dbat_pp_in_our_mm(pub, width_px, height_px, pixel_mm):
    """DBAT's principal point expressed as our (xp, yp) in mm, at the same
    place in the measurement frame (see the module docstring)."""
    col = pub["px"] / pub["pixel_w"]
    row = pub["py"] / pub["pixel_h"]
    return (col - (width_px - 1) / 2.0) * pixel_mm, ((height_px - 1) / 2.0 - row) * pixel_mm


# ----------------------------------------------------------------------
# Starting values without the lead's approximations module (fallback only)
def _rot_dbat(om, ph, ka):
    c, s = math.cos, math.sin
    r1 = np.array([[1, 0, 0], [0, c(om), -s(om)], [0, s(om), c(om)]])
    r2 = np.array([[c(ph), 0, s(ph)], [0, 1, 0], [-s(ph), 0, c(ph)]])
    r3 = np.array([[c(ka), -s(ka), 0], [s(ka), c(ka), 0], [0, 0, 1]])
    return r1 @ r2 @ r3


def roma_prior_eo(image_names):
    """DBAT's own starting EO (prior/initial_eo.txt, degrees) in our
    convention: (X0, Y0, Z0, ω, φ, κ) per image, rows in ``image_names``
    order."""
    from rockphoto_plugin.core.rotation import angles_from_matrix
    names = _image_names(_script("romabundledemo", "images", "images.txt"))
    by_name = {}
    for r in _table(_script("romabundledemo", "prior", "initial_eo.txt")):
        vals = [float(v) for v in r[1:7]]
        # found on the data: M_ours = (R1(ω) R2(φ) R3(κ))ᵀ puts every point in
        # front of its photo with a median misclosure of ~10 px (the prior's
        # positions carry 0.1 m noise); the other sign/transpose choices do not
        m = _rot_dbat(*np.radians(vals[3:6])).T
        by_name[names[int(r[0])]] = np.array([*vals[:3], *angles_from_matrix(m)])
    return np.array([by_name[n] for n in image_names])


def intersect(net, eo, interior):
    """Linear forward intersection of every target (least squares on the
    rays, corrected image coordinates).  Returns (n_targets, 3)."""
    from rockphoto_plugin.core.camera_model import correct
    from rockphoto_plugin.core.rotation import rotation_matrix
    xy, _ = net.obs_image_mm()
    cam = net.obs_camera()
    xc = np.empty(net.n_obs)
    yc = np.empty(net.n_obs)
    for k in range(len(net.cameras)):
        sel = cam == k
        xc[sel], yc[sel] = correct(xy[sel, 0], xy[sel, 1], interior[k])
    c = interior[cam, 0]
    m = rotation_matrix(eo[:, 3], eo[:, 4], eo[:, 5])[net.obs_image]
    d = np.einsum("nji,nj->ni", m, np.stack([xc, yc, -c], axis=1))   # Mᵀ ray
    d /= np.linalg.norm(d, axis=1)[:, None]
    p = np.eye(3)[None] - d[:, :, None] * d[:, None, :]
    x0 = eo[net.obs_image, :3]
    a = np.zeros((net.n_targets, 3, 3))
    b = np.zeros((net.n_targets, 3))
    np.add.at(a, net.obs_target, p)
    np.add.at(b, net.obs_target, np.einsum("nij,nj->ni", p, x0))
    return np.linalg.solve(a + 1e-12 * np.eye(3)[None], b[:, :, None])[:, :, 0]


def camcal_resection_eo(net, interior):
    """Planar resection of every photo from the four control points
    (OpenCV IPPE on the corrected coordinates), in our convention."""
    import cv2
    from rockphoto_plugin.core.camera_model import correct
    from rockphoto_plugin.core.rotation import angles_from_matrix
    xy, _ = net.obs_image_mm()
    ctrl = {t: x for t, x in zip(net.control_target, net.control_xyz)}
    eo = np.zeros((net.n_images, 6))
    c = interior[0, 0]
    for j in range(net.n_images):
        sel = np.flatnonzero((net.obs_image == j) & np.isin(net.obs_target, list(ctrl)))
        obj = np.array([ctrl[t] for t in net.obs_target[sel]], float)
        xc, yc = correct(xy[sel, 0], xy[sel, 1], interior[0])
        # normalised camera coordinates in OpenCV's frame (x right, y down, z forward)
        img = np.stack([xc / c, -yc / c], axis=1)
        ok, rvec, tvec = cv2.solvePnP(obj, img, np.eye(3), None, flags=cv2.SOLVEPNP_IPPE)
        if not ok:
            raise RuntimeError("resection failed for photo %s" % net.image_names[j])
        r_cv = cv2.Rodrigues(rvec)[0]
        m = np.diag([1.0, -1.0, -1.0]) @ r_cv
        centre = -r_cv.T @ tvec.ravel()
        eo[j] = [*centre, *angles_from_matrix(m)]
    return eo
