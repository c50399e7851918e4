"""Time to open and redraw a 24 MP (6000 × 4000) JPEG in the photo view.

    QT_QPA_PLATFORM=offscreen .venv/bin/python bench/bench_photo_view.py [--no-overviews]

Writes a rendered photo of a target panel (with rock-like texture) and a site
in a temporary folder, opens the view twice (cold: the photo is shown as it
is at once while its overviews are built in a background task, then swapped
in; warm: they come from the cache), and times redraws at the whole photo, 1:4,
1:1 and panning at 1:1.  Times are wall-clock seconds of
``refresh()`` + ``waitWhileRendering()`` in an 1100 × 800 view.
"""
import os
import sys
import tempfile
import time

import cv2
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))


def make_site(folder):
    from rockphoto_plugin.app.site_store import Epoch, Observation, Photo, create_site
    from rockphoto_plugin.core import render as R
    from rockphoto_plugin.core.camera_model import Camera

    cam = Camera("d7500", 6000, 4000, 0.0039, [18.0, 0, 0, 0, 0, 0, 0, 0, 0, 0])
    scene = R.flat_panel_scene(16, 11, 0.25, 0.02)
    scene.surface.texture = 0.3
    img, truth = R.render_photo(scene, cam, R.look_at((0.3, 0.2, 5.5), (0, 0, 0)), seed=1)
    rng = np.random.default_rng(0)
    rock = cv2.resize(rng.normal(0, 18, (400, 600)).astype(np.float32), (6000, 4000))
    colour = np.clip(img[..., None].astype(np.float32) * (0.9, 1.0, 1.05) + rock[..., None]
                     + 40, 0, 255).astype(np.uint8)
    path = os.path.join(folder, "photo.jpg")
    cv2.imwrite(path, colour, [cv2.IMWRITE_JPEG_QUALITY, 92])
    with create_site(os.path.join(folder, "site.gpkg"), "bench") as s:
        s.put_camera(cam)
        s.add_epoch(Epoch("e", "2026-10-01"))
        s.add_photo(Photo("e", "photo", "d7500", path))
        for t in truth:
            s.set_observation(Observation("e", "photo", t["name"], t["col_area_px"],
                                          t["row_area_px"], source="detected"))
        return s.path, len(truth), os.path.getsize(path)


def timed(canvas, fn=None):
    t0 = time.perf_counter()
    if fn:
        fn()
    canvas.refresh()
    canvas.waitWhileRendering()
    return time.perf_counter() - t0


def main():
    from qgis.core import QgsApplication, QgsPointXY
    app = QgsApplication([], False)
    app.initQgis()
    from rockphoto_plugin.gui.photo_view import PhotoView
    no_overviews = "--no-overviews" in sys.argv
    with tempfile.TemporaryDirectory() as folder:
        site, n, size = make_site(folder)
        print("photo 6000 x 4000 JPEG, %.1f MB, %d targets" % (size / 1e6, n))
        for label in ("cold (overviews in the background)", "warm (overviews cached)"):
            t0 = time.perf_counter()
            view = PhotoView(site, "e", cache_dir=os.path.join(folder, "cache"))
            if no_overviews:
                view.overview_min_pixels = 10 ** 12
                view.show_photo("photo")
            view.resize(1100, 800)
            view.show()
            app.processEvents()
            view.zoom_full()
            view.canvas.waitWhileRendering()
            print("open, %s: %.3f s (raster layer %.3f s)" % (label, time.perf_counter() - t0,
                                                                view.open_seconds))
            if view._overview_tasks:
                swapped = []
                view.overviewsSwapped.connect(swapped.append)
                while not swapped:
                    app.processEvents()
                    time.sleep(0.01)
                view.canvas.waitWhileRendering()
                print("  overviews ready (background): %.3f s after opening"
                      % (time.perf_counter() - t0))
            c = view.canvas
            print("  redraw whole photo: %.3f s" % timed(c))
            print("  zoom to 1:4:        %.3f s" % timed(c, lambda: c.zoomScale(
                c.scale() * c.mapUnitsPerPixel() / 4)))
            print("  zoom to 1:1:        %.3f s" % timed(c, view.zoom_native))
            times = [timed(c, lambda k=k: c.setCenter(QgsPointXY(1500 + 400 * k, -2000)))
                     for k in range(5)]
            print("  pan at 1:1:         %.3f s (median of 5)" % sorted(times)[2])
            print("  back to whole:      %.3f s" % timed(c, view.zoom_full))
            view.close_store()
            view.deleteLater()
            app.processEvents()
    app.exitQgis()


if __name__ == "__main__":
    main()
