"""Helpers shared by the QGIS tests (a module, not conftest, so it can be imported)."""
import csv
import math
from pathlib import Path

import numpy as np

REPO_ROOT = Path(__file__).resolve().parents[2]
PLUGIN_DIR = REPO_ROOT / "rockphoto_plugin"
I18N_DIR = REPO_ROOT / "i18n"


def link_plugin_folder(dest):
    """``dest`` made to look like the installed plugin (as ``make
    dev-install`` does): links to the code, metadata.txt, resources/,
    LICENSE and the compiled translations."""
    dest = Path(dest)
    (dest / "i18n").mkdir(parents=True)
    for item in PLUGIN_DIR.iterdir():
        if item.name != "__pycache__":
            (dest / item.name).symlink_to(item)
    for name in ("metadata.txt", "resources", "LICENSE"):
        (dest / name).symlink_to(REPO_ROOT / name)
    for qm in I18N_DIR.glob("*.qm"):
        (dest / "i18n" / qm.name).symlink_to(qm)
    return dest


def process_deferred_deletes():
    """Deliver pending deleteLater() calls (no event loop runs in tests)."""
    from qgis.PyQt.QtCore import QCoreApplication, QEvent

    QCoreApplication.sendPostedEvents(None, QEvent.DeferredDelete)
    QCoreApplication.processEvents()


def _rotation(omega, phi, kappa):
    """M = Mκ·Mφ·Mω of the seed (ω about Y, φ about X, κ about Z), q = M (X − X0)."""
    co, so = math.cos(omega), math.sin(omega)
    cp, sp = math.cos(phi), math.sin(phi)
    ck, sk = math.cos(kappa), math.sin(kappa)
    m_omega = np.array([[co, 0, -so], [0, 1, 0], [so, 0, co]])
    m_phi = np.array([[1, 0, 0], [0, cp, -sp], [0, sp, cp]])
    m_kappa = np.array([[ck, sk, 0], [-sk, ck, 0], [0, 0, 1]])
    return m_kappa @ m_phi @ m_omega


def write_synthetic_network(folder, noise_px=0.05, seed=7):
    """A small convergent network of a rock face (metres) written as rockphoto CSVs.

    Object system: X right, Y up, Z toward the viewer; cameras stand at Z = 15 m and
    look at the face around Z = 0.  Returns (paths dict, true points dict).
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rng = np.random.default_rng(seed)
    width, height, pixel, c_mm = 6000, 4000, 0.004, 24.0

    points = {}
    for i in range(24):
        points["T%02d" % (i + 1)] = np.array([
            rng.uniform(-3.5, 3.5), rng.uniform(-2.5, 2.5), rng.uniform(-1.0, 1.0)])

    stations = []
    distance = 15.0
    for j, (x0, y0) in enumerate([(-4, -1.5), (0, -1.5), (4, -1.5),
                                  (-4, 1.5), (0, 1.5), (4, 1.5)]):
        omega = math.atan2(x0, distance)
        phi = math.atan2(y0, math.hypot(x0, distance))
        kappa = math.pi / 2 if j in (1, 4) else 0.0
        stations.append(("IMG%02d" % (j + 1), np.array([x0, y0, distance]),
                         _rotation(omega, phi, kappa)))

    observations = []
    for name, centre, m in stations:
        q0 = m @ (np.zeros(3) - centre)
        # the face centre must appear near the principal point (convention check)
        assert abs(-c_mm * q0[0] / q0[2]) < 1.0 and abs(-c_mm * q0[1] / q0[2]) < 1.0
        for target, xyz in points.items():
            q = m @ (xyz - centre)
            assert q[2] < 0  # in front of the camera
            x, y = -c_mm * q[0] / q[2], -c_mm * q[1] / q[2]
            col = x / pixel + (width - 1) / 2.0 + rng.normal(0, noise_px)
            row = (height - 1) / 2.0 - y / pixel + rng.normal(0, noise_px)
            assert 0 <= col < width and 0 <= row < height
            observations.append((name, target, "%.4f" % col, "%.4f" % row))

    paths = {key: folder / (key + ".csv")
             for key in ("cameras", "images", "observations", "scalebars")}
    _write(paths["cameras"], ["camera", "width_px", "height_px", "pixel_size_mm", "c_mm"],
           [("CAM1", width, height, pixel, c_mm)])
    _write(paths["images"], ["image", "camera"], [(s[0], "CAM1") for s in stations])
    _write(paths["observations"], ["image", "target", "col_px", "row_px"], observations)
    bars = [("T01", "T02"), ("T03", "T04")]
    _write(paths["scalebars"], ["from", "to", "length_m", "sigma_m"],
           [(a, b, "%.6f" % np.linalg.norm(points[a] - points[b]), 0.0001) for a, b in bars])
    return {k: str(v) for k, v in paths.items()}, points


def _write(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow(header)
        writer.writerows(rows)


def read_points_csv(path):
    with open(path, newline="", encoding="utf-8") as handle:
        return {row["target"]: np.array([float(row["X"]), float(row["Y"]), float(row["Z"])])
                for row in csv.DictReader(handle)}


def max_distance_error(adjusted, truth):
    """Largest error over all point-to-point distances (datum-free check), metres."""
    names = sorted(set(adjusted) & set(truth))
    worst = 0.0
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            d_adj = np.linalg.norm(adjusted[a] - adjusted[b])
            d_true = np.linalg.norm(truth[a] - truth[b])
            worst = max(worst, abs(d_adj - d_true))
    return worst


def run_algorithm(algorithm_id, parameters, context=None):
    """processing.run with a context on the current project and a feedback."""
    import processing
    from qgis.core import QgsProcessingContext, QgsProcessingFeedback, QgsProject

    if context is None:
        context = QgsProcessingContext()
        context.setProject(QgsProject.instance())
    return processing.run(algorithm_id, parameters, context=context,
                          feedback=QgsProcessingFeedback())
