"""``camera``: a cameras.csv proposal (starting values) from the photos' EXIF
and the editable camera table ``resources/camera_table.csv``."""
import os
import sys

from rockphoto_plugin.core.outputs import check_output, write_file
from rockphoto_plugin.core.photos import CAMERA_TABLE
from rockphoto_plugin.core.results_files import _csv_text

#: cameras.csv of ``camera``: the engine's columns plus where the values come from
COLUMNS = ["camera", "width_px", "height_px", "pixel_size_mm", "c_mm", "source", "photo"]


def add_parser(sub):
    p = sub.add_parser("camera", help="propose cameras.csv from the photos' EXIF",
                       description="Writes a cameras.csv of starting values: c = the focal "
                                   "length, the pixel size from the focal-plane resolution, the "
                                   "camera table (by Make/Model or UniqueCameraModel) or the "
                                   "35 mm equivalent focal length.  Values that cannot be "
                                   "proposed are left empty for you to fill in (exit status 1, "
                                   "the photos named).")
    p.add_argument("--images", required=True,
                   help="images.csv (image,path and optionally camera; paths relative to its "
                        "folder) or one photo file")
    p.add_argument("--table", default=CAMERA_TABLE,
                   help="camera table CSV make,model,sensor_width_mm,sensor_height_mm "
                        "(default: the plugin's resources/camera_table.csv)")
    p.add_argument("--images-out", metavar="FILE",
                   help="also write image,camera,path: the camera of each photo (without a "
                        "camera column in --images, photos are grouped by body -- its serial "
                        "number, else its photo series or folder -- and focal length)")
    p.add_argument("--focal-mm", type=float, metavar="MM",
                   help="the lens's focal length for photos whose EXIF has none (e.g. only "
                        "UniqueCameraModel)")
    p.add_argument("--out", required=True, help="cameras CSV to write")
    p.set_defaults(func=run, out_kind="file")


def _camera_names(images):
    """{image: camera name} of an images CSV's optional camera column."""
    from rockphoto_plugin.core.photos import IMAGE_EXTENSIONS
    from rockphoto_plugin.core.project_files import read_table
    if images.lower().endswith(IMAGE_EXTENSIONS):
        return {}
    return {r["image"]: r.get("camera") for _, r in read_table(images, ["image"], ["camera"])}


def _value(v, fmt, unknown=""):
    return unknown if v is None else fmt % v


def run(args):
    from rockphoto_plugin.core.errors import InputError
    from rockphoto_plugin.core.messages import QT_TRANSLATE_NOOP, Message
    from rockphoto_plugin.core.photos import (load_camera_table, propose_camera,
                                              propose_cameras, proposed_camera_name,
                                              read_photo)
    from rockphoto_plugin.core.targets.photo_targets import image_list
    if args.focal_mm is not None and not 0 < args.focal_mm < 10000:
        raise InputError(Message(QT_TRANSLATE_NOOP(
            "EngineMessages", "the focal length must be a positive number of millimetres")),
            field="--focal-mm")
    table = load_camera_table(args.table)
    photos = image_list(args.images)
    named = _camera_names(args.images)
    if args.images_out:
        check_output(args.images_out, "file", "--images-out")
    props = [(name, path, propose_camera(read_photo(path), table)) for name, path in photos]
    # one camera per body (serial number, else series) and focal length
    plan = propose_cameras([e for e in props if not named.get(e[0])], args.focal_mm)
    for note in plan["notes"]:
        print("rockphoto: %s: %s" % ("note" if note.values.get("series") else "warning", note),
              file=sys.stderr)
    cameras, first, incomplete, of_photo = {}, {}, 1 if plan["no_focal"] else 0, []
    for name, path, prop in props:
        cam = named.get(name) or plan["camera_of"].get(name) or proposed_camera_name(prop)
        of_photo.append([name, cam, path])
        if cam not in cameras:
            cameras[cam], first[cam] = prop, name
            for why in prop["missing"]:
                if why.startswith("focal length") and name in plan["no_focal"]:
                    continue                        # (said once for the body)
                print("rockphoto: warning: photo '%s' (camera '%s'): %s" % (name, cam, why),
                      file=sys.stderr)
                incomplete += 1
            continue
        ref = cameras[cam]
        for key, unit in (("width_px", "px"), ("height_px", "px"), ("c_mm", "mm")):
            if prop[key] != ref[key]:
                print("rockphoto: warning: photo '%s' has %s %s %s but photo '%s' of the same "
                      "camera '%s' has %s %s (a zoom or crop changed?): give it a camera of its "
                      "own" % (name, key, prop[key], unit, first[cam], cam, ref[key], unit),
                      file=sys.stderr)
                incomplete += 1
    rows = [[cam, p["width_px"], p["height_px"], _value(p["pixel_size_mm"], "%.7g"),
             _value(p["c_mm"], "%.6g"), p["source"] or "unknown", first[cam]]
            for cam, p in cameras.items()]
    write_file(args.out, _csv_text(COLUMNS, rows))
    if args.images_out:
        base = os.path.dirname(os.path.abspath(args.images_out))
        write_file(args.images_out, _csv_text(["image", "camera", "path"], [
            [n, c, os.path.relpath(os.path.abspath(p), base)] for n, c, p in of_photo]))
    for cam, p in cameras.items():
        print("%s: %d×%d px, pixel size %s (%s), c %s" % (
            cam, p["width_px"], p["height_px"], _value(p["pixel_size_mm"], "%.5g mm", "unknown"),
            p["source"] or "no source", _value(p["c_mm"], "%.4g mm", "unknown")))
    print("written to %s%s" % (args.out, "; fill in the empty values" if incomplete else ""))
    return 1 if incomplete else 0
