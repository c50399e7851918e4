"""A photo as a raster layer that pans and zooms without lag.

A large photo (24 MP) is shown through a small VRT in a cache folder that
carries external overviews (pyramids) built once with GDAL: the photo's own
folder is never written to.  The cache key is the photo's path, size and
modification time, so a replaced photo gets new overviews.
"""
import hashlib
import os

LARGE_PHOTO_PIXELS = 4_000_000
OVERVIEW_LEVELS = (2, 4, 8, 16, 32)


def default_cache_dir():
    from qgis.core import QgsApplication
    return os.path.join(QgsApplication.qgisSettingsDirPath(), "cache", "rockphoto_overviews")


def _key(path):
    st = os.stat(path)
    text = "%s|%d|%d" % (os.path.abspath(path), st.st_size, st.st_mtime_ns)
    return hashlib.sha1(text.encode("utf-8")).hexdigest()


def display_source(path, cache_dir=None, min_pixels=LARGE_PHOTO_PIXELS):
    """The GDAL source to show for a photo: the photo itself when it is small
    or when overviews cannot be made, else a cached VRT with overviews."""
    from osgeo import gdal
    ds = gdal.Open(path)
    if ds is None:
        return path
    w, h, bands = ds.RasterXSize, ds.RasterYSize, ds.RasterCount
    byte = bands and ds.GetRasterBand(1).DataType == gdal.GDT_Byte
    has_ovr = bands and ds.GetRasterBand(1).GetOverviewCount() > 3
    ds = None
    if w * h < min_pixels or not bands or (has_ovr and not path.lower().endswith(
            (".jpg", ".jpeg"))):
        return path
    cache_dir = cache_dir or default_cache_dir()
    try:
        os.makedirs(cache_dir, exist_ok=True)
        key = _key(path)
    except OSError:
        return path
    vrt = os.path.join(cache_dir, key + ".vrt")
    if os.path.isfile(vrt) and os.path.isfile(vrt + ".ovr"):
        return vrt
    tmp = os.path.join(cache_dir, key + ".part.vrt")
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
