"""A photo as a raster layer that pans and zooms without lag.

A large photo (24 MP) is shown through a small VRT in a cache folder that
carries external overviews (pyramids) built once with GDAL: the photo's own
folder is never written to.  The cache key is the photo's path, size and
modification time, so a replaced photo gets new overviews.

Building the overviews of a 24 MP JPEG takes seconds, so the photo view asks
:func:`cached_source` first (instant: the VRT when it exists, the photo when
it needs none, ``None`` when it must be built) and builds the rest with
:func:`build_overviews` in a background task (:func:`overview_job`).
:func:`prune_cache` keeps the cache folder within a size.
"""
import hashlib
import os
from dataclasses import dataclass

LARGE_PHOTO_PIXELS = 4_000_000
OVERVIEW_LEVELS = (2, 4, 8, 16, 32)
#: the overview cache is pruned (oldest first) to this size
CACHE_LIMIT_BYTES = 2 * 1024 ** 3


def default_cache_dir():
    from qgis.core import QgsApplication
    return os.path.join(QgsApplication.qgisSettingsDirPath(), "cache", "rockphoto_overviews")


def _key(path):
    st = os.stat(path)
    text = "%s|%d|%d" % (os.path.abspath(path), st.st_size, st.st_mtime_ns)
    return hashlib.sha1(text.encode("utf-8")).hexdigest()


def _needs_overviews(path, min_pixels):
    """(needs, width, height, byte) for a photo GDAL can read, else None."""
    from osgeo import gdal
    ds = gdal.Open(path)
    if ds is None:
        return None
    w, h, bands = ds.RasterXSize, ds.RasterYSize, ds.RasterCount
    byte = bool(bands) and ds.GetRasterBand(1).DataType == gdal.GDT_Byte
    has_ovr = bool(bands) and ds.GetRasterBand(1).GetOverviewCount() > 3
    ds = None
    needs = not (w * h < min_pixels or not bands
                 or (has_ovr and not path.lower().endswith((".jpg", ".jpeg"))))
    return needs, w, h, byte


def _vrt_path(path, cache_dir):
    return os.path.join(cache_dir or default_cache_dir(), _key(path) + ".vrt")


def _lookup(path, cache_dir, min_pixels):
    """(source to show now or None, the photo's (width, height, byte) when
    its overviews are to be built)."""
    try:
        info = _needs_overviews(path, min_pixels)
    except (OSError, RuntimeError):
        return path, None
    if info is None or not info[0]:
        return path, None
    try:
        vrt = _vrt_path(path, cache_dir)
    except OSError:
        return path, None
    if os.path.isfile(vrt) and os.path.isfile(vrt + ".ovr"):
        return vrt, None
    return None, info[1:]


def cached_source(path, cache_dir=None, min_pixels=LARGE_PHOTO_PIXELS):
    """What to show now, without building anything: the cached VRT when it
    exists, the photo itself when it needs no overviews (small, or carrying
    its own) or cannot be read, ``None`` when overviews should be built."""
    return _lookup(path, cache_dir, min_pixels)[0]


def build_overviews(path, cache_dir=None, min_pixels=LARGE_PHOTO_PIXELS):
    """Build the cached VRT with overviews of a photo (slow); returns the
    source to show (the VRT, or the photo when overviews cannot be made).
    Written under a temporary name and renamed, so a half-built cache entry
    is never used."""
    from osgeo import gdal
    src, info = _lookup(path, cache_dir, min_pixels)
    if src is not None:
        return src
    w, h, byte = info
    cache_dir = cache_dir or default_cache_dir()
    try:
        os.makedirs(cache_dir, exist_ok=True)
        vrt = _vrt_path(path, cache_dir)
    except OSError:
        return path
    tmp = "%s.part%d.vrt" % (vrt[:-4], os.getpid())
    old = gdal.GetConfigOption("COMPRESS_OVERVIEW")
    gdal.SetConfigOption("COMPRESS_OVERVIEW", "JPEG" if byte else "DEFLATE")
    try:
        out = gdal.Translate(tmp, path, format="VRT")
        if out is None:
            return path
        out = None
        out = gdal.Open(tmp)
        ok = out is not None and out.BuildOverviews(
            "AVERAGE", [k for k in OVERVIEW_LEVELS if max(w, h) // k >= 256]) == 0
        out = None
        if not ok:
            return path
        os.replace(tmp + ".ovr", vrt + ".ovr")
        os.replace(tmp, vrt)
        return vrt
    except (OSError, RuntimeError):
        return path
    finally:
        gdal.SetConfigOption("COMPRESS_OVERVIEW", old)
        for f in (tmp, tmp + ".ovr"):
            if os.path.exists(f):
                os.remove(f)


def display_source(path, cache_dir=None, min_pixels=LARGE_PHOTO_PIXELS):
    """The GDAL source to show for a photo, building its overviews now when
    they are missing (use :func:`cached_source` + a task on the UI thread)."""
    src = cached_source(path, cache_dir, min_pixels)
    return src if src is not None else build_overviews(path, cache_dir, min_pixels)


def prune_cache(cache_dir=None, limit_bytes=CACHE_LIMIT_BYTES, keep=()):
    """Delete the least recently used cache entries (VRT + .ovr) until the
    folder holds at most ``limit_bytes``; entries in ``keep`` stay.  Returns
    the number of entries deleted."""
    cache_dir = cache_dir or default_cache_dir()
    try:
        names = os.listdir(cache_dir)
    except OSError:
        return 0
    entries = []
    for name in names:
        if not name.endswith(".vrt") or ".part" in name:
            continue
        vrt = os.path.join(cache_dir, name)
        files = [f for f in (vrt, vrt + ".ovr") if os.path.isfile(f)]
        try:
            size = sum(os.path.getsize(f) for f in files)
            used = max(os.path.getatime(f) for f in files)
        except OSError:
            continue
        entries.append((used, size, vrt, files))
    total = sum(e[1] for e in entries)
    keep = {os.path.abspath(k) for k in keep}
    deleted = 0
    for used, size, vrt, files in sorted(entries):
        if total <= limit_bytes:
            break
        if os.path.abspath(vrt) in keep:
            continue
        for f in files:
            try:
                os.remove(f)
            except OSError:
                pass
        total -= size
        deleted += 1
    return deleted


@dataclass
class OverviewRequest:
    path: str
    cache_dir: str = None
    min_pixels: int = LARGE_PHOTO_PIXELS


def overview_job(request, feedback):
    """Build one photo's overviews (a job for :func:`gui.tasks.run_job`);
    returns ``(photo path, source to show)``."""
    feedback.progress(0.0, os.path.basename(request.path))
    src = build_overviews(request.path, request.cache_dir, request.min_pixels)
    prune_cache(request.cache_dir, keep=[src])
    feedback.progress(1.0)
    return request.path, src
