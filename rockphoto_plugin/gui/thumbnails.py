"""Photo thumbnails read in the background (issue 9).

Reading even a scaled JPEG takes tens of milliseconds, so the dock's photo
table asks :func:`thumbnail_job` (run as a task) for the ones it has not
cached yet.  ``QImage`` may be made outside the UI thread (``QPixmap`` may
not): the job returns images, the dock turns them into pixmaps."""
import os
from dataclasses import dataclass, field

from qgis.PyQt.QtCore import QSize, Qt
from qgis.PyQt.QtGui import QImageReader

from rockphoto_plugin.app.jobs import Cancelled


@dataclass
class ThumbnailRequest:
    paths: list = field(default_factory=list)
    size: QSize = None


def read_thumbnail(path, size):
    """The photo scaled to fit ``size`` (aspect kept), or a null QImage when
    it cannot be read."""
    reader = QImageReader(path)
    reader.setAutoTransform(True)           # EXIF orientation
    full = reader.size()
    if full.isValid() and size is not None:
        reader.setScaledSize(full.scaled(size, Qt.KeepAspectRatio))
    return reader.read()


def thumbnail_job(request, feedback):
    """``{path: QImage}`` for the request's paths (null images for the ones
    that cannot be read); cancellable between photos."""
    out = {}
    n = max(len(request.paths), 1)
    for k, path in enumerate(request.paths):
        if feedback.is_canceled():
            raise Cancelled()
        feedback.progress(k / n, os.path.basename(path))
        out[path] = read_thumbnail(path, request.size)
    feedback.progress(1.0)
    return out
