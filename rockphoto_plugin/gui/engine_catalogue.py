"""The catalogue of the engine's messages (see :mod:`.engine_messages`).

Each entry is a function of ``translate`` that returns one message's
template.  Called with Qt's ``QCoreApplication.translate`` it gives the
template in the user's language; called with the identity it gives the
English, which is also the pattern that recognises the engine's message:
its literal text must match exactly and every ``{name}`` matches any text
(the variable parts: names, numbers).  ``{{`` and ``}}`` are literal braces.

A part whose name starts with ``msg`` is a message of its own (an
exception's text, a clause) and is translated in turn; one starting with
``msgs`` is a list of messages joined by ``"; "``, ``msgl`` by ``", "``.
``{msg_more}`` (" and 3 more") and ``{msg_hint}`` match only their clause.

To add a message: add its template here, run ``make i18n-update``,
translate the new ``EngineMessages`` entries of ``i18n/rockphoto_ja.ts``
with the terms of ``i18n/glossary_ja.csv`` (every ``{name}`` kept), and
``make translations``.

The literal ``translate("EngineMessages", "...")`` form is what pylupdate5
extracts into ``i18n/rockphoto_ja.ts`` (``make i18n-update``).  The
entries follow the engine's sources (file by file, as the comments say);
``tests/qgis/test_engine_message_coverage.py`` checks that every message
the engine builds for the user is here, and that every entry here is
still built somewhere.  :data:`CLAUSES` are the parts built apart (a
reason, a list item) that a message carries in a ``{msg...}`` part; they
are recognised only there.
"""

MESSAGES = [
    # core/adjustment.py
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}' has only {n} target(s) (at least {n2} needed) and was left out"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' is seen in one photo only and was left out"),
    lambda translate: translate("EngineMessages", "unknown datum '{datum}' (use {known})"),
    lambda translate: translate(
        "EngineMessages",
        "the control datum needs control points (--control)"),
    lambda translate: translate(
        "EngineMessages",
        "control points only place the free network; they do not constrain it with datum "
        "'{datum}'"),
    lambda translate: translate(
        "EngineMessages",
        "control point '{target}' is not intersected by the photos alone (fewer than two rays); "
        "it cannot be checked"),
    lambda translate: translate(
        "EngineMessages",
        "no usable observation is left (every photo has fewer than {k} targets or every target "
        "fewer than two rays)"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}': its rays do not intersect (nearly parallel); it was left out"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' could not be intersected and was left out"),
    lambda translate: translate(
        "EngineMessages",
        "the adjustment did not converge in {n} iterations"),
    lambda translate: translate(
        "EngineMessages",
        "sigma0 is {x}: the residuals are that many times the image sigma; either that sigma "
        "is too optimistic or the adjustment has not found the solution (start values far "
        "from it, a lens far from its nominal values, blunders): check the residuals before "
        "using the coordinates"),
    lambda translate: translate(
        "EngineMessages",
        "camera '{camera}': parameters {a} and {b} are correlated ({x})"),
    lambda translate: translate(
        "EngineMessages",
        "scale bar {bar} was left out: its target {target} has no usable ray"),
    lambda translate: translate(
        "EngineMessages",
        "the scale bars {s} contradict each other (scale bar {bar}: adjusted {x} m, residual "
        "{x2} m, w = {x3}) and the data cannot tell which is wrong: check their lengths and end "
        "targets"),
    lambda translate: translate(
        "EngineMessages",
        "scale bar {bar} disagrees with the network: adjusted {x} m, residual {x2} m (w = {x3}); "
        "it was rejected"),
    lambda translate: translate(
        "EngineMessages",
        "the scale rests on one scale bar, {bar}: nothing checks its length (a second bar would)"),
    lambda translate: translate(
        "EngineMessages",
        "scale bar {bar} fails its test: adjusted {x} m, residual {x2} m (w = {x3})"),
    lambda translate: translate(
        "EngineMessages",
        "{n} target(s) are far less precise than the others (3D sigma more than {k} x the median "
        "{m}) and are left out of the datum and of the summary's sigma: {names}{msg_more}"),
    lambda translate: translate(
        "EngineMessages",
        "{n} target(s) are seen under an intersection angle below {x}° (weak geometry): "
        "{names}{msg_more}"),
    # core/approximations.py
    lambda translate: translate("EngineMessages", "photo '{photo}' could not be resected"),
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}' sees too few oriented targets and was left out"),
    lambda translate: translate(
        "EngineMessages",
        "no two photos share 8 or more targets: the network cannot be oriented from scratch"),
    lambda translate: translate(
        "EngineMessages",
        "relative orientation failed for every photo pair"),
    lambda translate: translate(
        "EngineMessages",
        "the best photo pair ('{photo}', '{photo2}') has a small parallax ({x}°); the "
        "approximate values may be poor"),
    # core/camera_model.py
    lambda translate: translate(
        "EngineMessages",
        "unknown interior parameter '{parameter}' (known: {known})"),
    lambda translate: translate("EngineMessages", "sigma of '{parameter}' must be positive"),
    # core/control.py
    lambda translate: translate(
        "EngineMessages",
        "{n} control point(s) ({s}) cannot fix the datum: three or more not on one line are "
        "needed (or use --datum inner-points with scale bars)"),
    lambda translate: translate(
        "EngineMessages",
        "the control points {names} lie on one line ({line} m from a line over {x} m): they do "
        "not fix the rotation about it; add a control point away from that line, or use --datum "
        "inner-points with scale bars"),
    lambda translate: translate(
        "EngineMessages",
        "control point '{target}' disagrees with the photogrammetric network and the other "
        "control points by {d} (test {x} > {x2}); it was used as a tie point only"),
    lambda translate: translate(
        "EngineMessages",
        "the control points do not fit the photogrammetric network (residuals {x} × their sigma; "
        "worst: {worst}): {msg_why} — check their coordinates and names"),
    lambda translate: translate(
        "EngineMessages",
        "the control points fit the photogrammetric network {x} × worse than their sigma and the "
        "free network's precision predict (worst: {worst}); check the control or give it "
        "realistic sigmas"),
    lambda translate: translate(
        "EngineMessages",
        "the control fixes the network weakly: its geometry alone gives the targets a sigma of "
        "up to {x} m against an internal precision of {x2} m; {msg_why} — add control points "
        "that surround the targets"),
    # core/crs.py
    lambda translate: translate(
        "EngineMessages",
        "not a coordinate reference system: '{s}' ({s2})"),
    lambda translate: translate(
        "EngineMessages",
        "{s} ({s2}) is not a projected CRS: give a projected one in metres, e.g. "
        "EPSG:6669-6687 (JGD2011 / Japan Plane Rectangular CS I-XIX)"),
    lambda translate: translate("EngineMessages", "{s} ({s2}) does not have its axes in metres"),
    lambda translate: translate("EngineMessages", "{s} has no authority code (EPSG:NNNN)"),
    # core/dlt.py
    lambda translate: translate(
        "EngineMessages",
        "the 3D DLT needs at least 6 known points, got {v}"),
    lambda translate: translate(
        "EngineMessages",
        "the known points are coplanar or collinear: use the planar DLT"),
    lambda translate: translate(
        "EngineMessages",
        "the planar DLT needs at least 4 known points, got {v}"),
    lambda translate: translate(
        "EngineMessages",
        "planar resection failed: the points are behind the camera"),
    # core/faceframe.py
    lambda translate: translate(
        "EngineMessages",
        "the face frame needs at least 3 targets, got {v}"),
    lambda translate: translate("EngineMessages", "the targets lie on one line: no face plane"),
    # core/georef.py
    lambda translate: translate(
        "EngineMessages",
        "the georeferencing targets {targets} lie (nearly) on one line: the rotation "
        "about it is not determined; give a target off that line"),
    lambda translate: translate(
        "EngineMessages",
        "the georeferencing transformation is similarity or rigid, not '{v}'"),
    lambda translate: translate(
        "EngineMessages",
        "georeferencing needs at least 3 targets with total-station coordinates that "
        "the photogrammetry also has; found {found} ({names})"),
    lambda translate: translate(
        "EngineMessages",
        "georeferencing target {target} does not fit the others: its residual "
        "predicted from them is {x} mm (test {x2} > {x3})"),
    lambda translate: translate(
        "EngineMessages",
        "the 3 georeferencing targets do not fit one {s} transformation (RMS {x} mm "
        "against an expected {x2} mm; residuals {residuals}), and with 3 targets the "
        "wrong one cannot be identified: check the coordinates, or give a fourth target"),
    lambda translate: translate(
        "EngineMessages",
        "the georeferencing targets fit {x} times worse than their stated sigmas (RMS "
        "{x2} mm; residuals {residuals})"),
    # core/jobs.py
    lambda translate: translate("EngineMessages", "must be a positive number"),
    # core/outputs.py
    lambda translate: translate("EngineMessages", "is a file, not a folder"),
    lambda translate: translate("EngineMessages", "is a folder, not a file"),
    lambda translate: translate(
        "EngineMessages",
        "'{s}' is a file, so no folder can be made under it"),
    lambda translate: translate("EngineMessages", "cannot write in the folder '{s}' ({s2})"),
    lambda translate: translate(
        "EngineMessages",
        "the result would overwrite this input file: give another output"),
    lambda translate: translate("EngineMessages", "cannot write: {s}"),
    # core/photos.py
    lambda translate: translate("EngineMessages", "unknown colour channel '{channel}' ({s})"),
    lambda translate: translate("EngineMessages", "photo not found"),
    lambda translate: translate("EngineMessages", "cannot read the photo: {s}"),
    lambda translate: translate(
        "EngineMessages",
        "truncated or corrupt JPEG (the data end before the end-of-image marker)"),
    lambda translate: translate("EngineMessages", "truncated PNG (no IEND chunk)"),
    lambda translate: translate(
        "EngineMessages",
        "cannot read the photo (not a JPEG/TIFF/PNG image, or corrupt)"),
    lambda translate: translate(
        "EngineMessages",
        "the photo is {n}×{n2} px: too small to hold a target (at least {n3} px a side)"),
    # core/pipeline.py
    lambda translate: translate("EngineMessages", "{msg} (photo '{photo}' skipped)"),
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}' is {n}×{n2} px but camera '{camera}' is {n3}×{n4} px"),
    lambda translate: translate(
        "EngineMessages",
        "none of the {n} photos could be read (first: {s})"),
    lambda translate: translate("EngineMessages", "no target was detected in any photo"),
    lambda translate: translate("EngineMessages", "no bar listed"),
    lambda translate: translate(
        "EngineMessages",
        "scale bar(s) {s} of the library not seen in two photos"),
    lambda translate: translate(
        "EngineMessages",
        "bundle adjustment of the matched observations failed: {msg}"),
    # core/preanalysis.py
    lambda translate: translate("EngineMessages", "file not found"),
    lambda translate: translate("EngineMessages", "not UTF-8 text ({s})"),
    lambda translate: translate("EngineMessages", "not valid JSON: {s}"),
    lambda translate: translate("EngineMessages", "cannot read: {s}"),
    lambda translate: translate("EngineMessages", "the design must be a JSON object"),
    lambda translate: translate("EngineMessages", "missing key"),
    lambda translate: translate("EngineMessages", "missing in {s}"),
    lambda translate: translate("EngineMessages", "'{s}' is not a number ({s2})"),
    lambda translate: translate("EngineMessages", "'{s}' is not a finite number ({s2})"),
    lambda translate: translate("EngineMessages", "must be positive ({s})"),
    lambda translate: translate("EngineMessages", "'{s}' is not a whole number ({s2})"),
    lambda translate: translate("EngineMessages", "must be an object {{...}}"),
    lambda translate: translate("EngineMessages", "must be a non-empty list [...]"),
    lambda translate: translate("EngineMessages", "{s}[{n}] must be an object {{...}}"),
    lambda translate: translate("EngineMessages", "must be [X, Y, Z] ({s})"),
    lambda translate: translate("EngineMessages", "must be finite numbers ({s})"),
    lambda translate: translate("EngineMessages", "must be a file name"),
    lambda translate: translate("EngineMessages", "target '{target}' listed twice (first at {s})"),
    lambda translate: translate("EngineMessages", "at least 6 targets are needed, found {found}"),
    lambda translate: translate(
        "EngineMessages",
        "{s} aims at its own position (no viewing direction)"),
    lambda translate: translate("EngineMessages", "must be a non-empty list of angles ({s})"),
    lambda translate: translate(
        "EngineMessages",
        "{s} looks straight along the Y axis: the angles omega, phi, kappa are undefined there "
        "(phi = ±90°); aim it slightly off the vertical"),
    lambda translate: translate(
        "EngineMessages",
        "only {n} target(s) fall inside two photos or more (at least 6 are needed): check the "
        "stations' positions and aims against the targets"),
    lambda translate: translate("EngineMessages", "must be a list [...]"),
    lambda translate: translate("EngineMessages", "{s} must be an object {{...}}"),
    lambda translate: translate(
        "EngineMessages",
        "{s}: unknown target, or one not seen in two photos"),
    lambda translate: translate("EngineMessages", "{s}: a scale bar needs two different targets"),
    lambda translate: translate("EngineMessages", "must be a text such as \"c,xp,yp,k1,k2\""),
    lambda translate: translate(
        "EngineMessages",
        "unknown datum '{datum}' (inner-points or inner-all)"),
    lambda translate: translate("EngineMessages", "pre-analysis supports the inner datums only"),
    # core/project_files.py
    lambda translate: translate(
        "EngineMessages",
        "missing column(s) {cols} in the header (found: {found}){msg_hint}"),
    lambda translate: translate("EngineMessages", "the file is empty (no header row)"),
    lambda translate: translate("EngineMessages", "value missing"),
    lambda translate: translate("EngineMessages", "'{s}' is not a number"),
    lambda translate: translate("EngineMessages", "'{s}' is not a finite number"),
    lambda translate: translate("EngineMessages", "must be positive, got {v}"),
    lambda translate: translate(
        "EngineMessages",
        "camera '{camera}' listed twice (first on line {line})"),
    lambda translate: translate("EngineMessages", "no camera listed"),
    lambda translate: translate(
        "EngineMessages",
        "image '{photo}' listed twice (first on line {line})"),
    lambda translate: translate("EngineMessages", "camera '{camera}' is not in the cameras file"),
    lambda translate: translate("EngineMessages", "'{s}' is not an ISO 8601 date/time"),
    lambda translate: translate("EngineMessages", "no image listed"),
    lambda translate: translate("EngineMessages", "image '{photo}' is not in the images file"),
    lambda translate: translate(
        "EngineMessages",
        "column {column} is outside photo '{photo}' (0 … {n})"),
    lambda translate: translate("EngineMessages", "row {row} is outside photo '{photo}' (0 … {n})"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' measured twice in photo '{photo}' (first on line {line})"),
    lambda translate: translate("EngineMessages", "no observation listed"),
    lambda translate: translate("EngineMessages", "target '{target}' has no image observation"),
    lambda translate: translate("EngineMessages", "a scale bar needs two different targets"),
    lambda translate: translate(
        "EngineMessages",
        "the scale bar {bar}-{bar2} of {x} m is listed twice (first on line {line})"),
    lambda translate: translate("EngineMessages", "no scale bar listed"),
    lambda translate: translate(
        "EngineMessages",
        "control target '{target}' listed twice (first on line {line})"),
    lambda translate: translate("EngineMessages", "a sigma cannot be negative"),
    lambda translate: translate(
        "EngineMessages",
        "{path}, line {line}: control point '{target}' is in no photo; it was left out"),
    lambda translate: translate("EngineMessages", "no control point listed"),
    lambda translate: translate("EngineMessages", "none of the control points is in a photo"),
    # core/simulate.py
    lambda translate: translate("EngineMessages", "target {target} is not in photo {photo}"),
    # core/solver.py
    lambda translate: translate(
        "EngineMessages",
        "the normal equations are singular (the network does not determine every unknown); "
        "weakest: {msgl_weakest}. Check the datum (control points or scale bars), fix camera "
        "parameters the photos cannot determine, or add photos"),
    lambda translate: translate("EngineMessages", "cancelled by the user"),
    lambda translate: translate(
        "EngineMessages",
        "{n} observation(s) lie behind their photo, e.g. target '{target}' in photo '{photo}'"),
    # core/deformation/alignment.py
    lambda translate: translate("EngineMessages", "transform must be auto, rigid or similarity"),
    lambda translate: translate(
        "EngineMessages",
        "reference points are collinear or coincident: the {n}-parameter alignment is not "
        "determined"),
    lambda translate: translate("EngineMessages", "reference point(s) {s} not in both epochs"),
    lambda translate: translate(
        "EngineMessages",
        "too few common points to align: {n} (need at least {n2}; reference {s}, epoch {epoch})"),
    lambda translate: translate(
        "EngineMessages",
        "no congruent set of at least {n} reference points found; the alignment uses the last "
        "{n2} points and is unreliable"),
    lambda translate: translate(
        "EngineMessages",
        "congruency test failed on the named reference points: at least one of them moved (use "
        "--stable auto to identify it)"),
    # core/deformation/analysis.py
    lambda translate: translate("EngineMessages", "familywise must be one of {s} (got '{v}')"),
    lambda translate: translate(
        "EngineMessages",
        "give at least one --epoch to compare with the reference"),
    lambda translate: translate("EngineMessages", "line {line}-{line2}: target not in both epochs"),
    lambda translate: translate(
        "EngineMessages",
        "epoch dates missing: time-window rules and velocities not evaluated"),
    lambda translate: translate(
        "EngineMessages",
        "rule '{rule}': the survey cannot support this alarm for some targets (minimal "
        "detectable displacement at the family-wise level larger than the threshold)"),
    # core/deformation/epochs.py
    lambda translate: translate("EngineMessages", "expected an ISO 8601 date string, got '{v}'"),
    lambda translate: translate("EngineMessages", "not an ISO 8601 date/time: '{s}'"),
    lambda translate: translate("EngineMessages", "file missing"),
    lambda translate: translate(
        "EngineMessages",
        "duplicate target '{target}' (first on line {line})"),
    lambda translate: translate("EngineMessages", "no targets"),
    lambda translate: translate(
        "EngineMessages",
        "not a folder (expected an adjust output folder)"),
    lambda translate: translate(
        "EngineMessages",
        "covariance file points_cov.csv missing: the deformation tests need each target's 3x3 "
        "covariance"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' of points.csv has no covariance row"),
    lambda translate: translate("EngineMessages", "covariance of '{s}' is not positive definite"),
    lambda translate: translate("EngineMessages", "invalid JSON: {msg}"),
    lambda translate: translate(
        "EngineMessages",
        "not the summary of an adjust output (a JSON object)"),
    lambda translate: translate("EngineMessages", "sigma0 must be a positive number, got '{v}'"),
    lambda translate: translate("EngineMessages", "redundancy must be a non-negative integer"),
    lambda translate: translate(
        "EngineMessages",
        "epoch dates out of order: {s} is not after {s2} ({s3}); give the reference first and "
        "the epochs in time order"),
    # core/deformation/forecast.py
    lambda translate: translate(
        "EngineMessages",
        "time and displacement must be equal-length lists"),
    lambda translate: translate("EngineMessages", "times must increase strictly (row {row})"),
    lambda translate: translate("EngineMessages", "smooth must be >= 1"),
    # core/deformation/rules.py
    lambda translate: translate(
        "EngineMessages",
        "rule file must be an object with a 'rules' list"),
    lambda translate: translate("EngineMessages", "'levels' must be a list of objects"),
    lambda translate: translate("EngineMessages", "'levels' must list I, II, III, IV in order"),
    lambda translate: translate("EngineMessages", "a rule must be an object {{...}}"),
    lambda translate: translate("EngineMessages", "level must be one of I, II, III, IV"),
    lambda translate: translate("EngineMessages", "'all' must be a non-empty list of conditions"),
    lambda translate: translate("EngineMessages", "a condition must be an object {{...}}"),
    lambda translate: translate(
        "EngineMessages",
        "quantity must be displacement, velocity or inverse_velocity"),
    lambda translate: translate("EngineMessages", "threshold must be a positive number ({s})"),
    lambda translate: translate("EngineMessages", "window_days must be a positive number"),
    lambda translate: translate("EngineMessages", "persist_epochs must be a whole number >= 1"),
    lambda translate: translate("EngineMessages", "rule file missing"),
    # core/deformation/strain.py
    lambda translate: translate(
        "EngineMessages",
        "strain needs at least 3 common targets, got {v}"),
    # core/deformation/tscheck.py
    lambda translate: translate(
        "EngineMessages",
        "fewer than 2 targets common to the photogrammetric points and the total-station "
        "coordinates"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' of the pair {pair}-{pair2} is not in the photogrammetric points"),
    lambda translate: translate(
        "EngineMessages",
        "pair {pair}-{pair2} has no total-station distance and no TS coordinates for both targets"),
    lambda translate: translate(
        "EngineMessages",
        "targets {target} and {target2} have the same photogrammetric coordinates"),
    lambda translate: translate(
        "EngineMessages",
        "a 3D similarity to the total-station frame needs at least 3 common targets, found "
        "{found}"),
    # core/deformation/tsfile.py
    lambda translate: translate(
        "EngineMessages",
        "the X,Y order is auto, ne (X north) or en (X east), not '{v}'"),
    lambda translate: translate(
        "EngineMessages",
        "no target column (one of {s}) in the header (found: {found})"),
    lambda translate: translate(
        "EngineMessages",
        "no height column (H, Z or height) in the header (found: {found})"),
    lambda translate: translate(
        "EngineMessages",
        "no coordinate columns: give E,N,H, N,E,H or X,Y,H (found: {found})"),
    # core/targets/aruco.py
    lambda translate: translate("EngineMessages", "unknown ArUco dictionary '{dictionary}'"),
    lambda translate: translate(
        "EngineMessages",
        "this OpenCV has no aruco module (install opencv contrib)"),
    # core/targets/coded_check.py
    lambda translate: translate(
        "EngineMessages",
        "coded target {target} is a misread of {s} in {n} photo(s) ({msg_why}): {s3} dropped, "
        "its observations given to {s4}"),
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}': the target read as {s} is {x} px from that target's other rays "
        "(tolerance {x2} px): {msg_now}"),
    # core/targets/detection.py
    lambda translate: translate(
        "EngineMessages",
        "an image must be 2-D (grey) or 3-D (colour), got shape {shape}"),
    lambda translate: translate(
        "EngineMessages",
        "polarity must be bright, dark or auto, not '{v}'"),
    # core/targets/matching.py
    lambda translate: translate(
        "EngineMessages",
        "only {n} coded target(s) found in the photos: at least 6 (8 shared by two photos) are "
        "needed to orient them"),
    lambda translate: translate(
        "EngineMessages",
        "orientation from the coded targets did not converge (RMS {x} px)"),
    lambda translate: translate(
        "EngineMessages",
        "the photos cannot be oriented from the coded targets: {msg}"),
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}' could not be oriented from the coded targets; its uncoded targets are "
        "not matched"),
    lambda translate: translate(
        "EngineMessages",
        "more than {k} candidate matches: the orientation is too poor or the tolerance ({x} px) "
        "too wide"),
    # core/targets/photo_targets.py
    lambda translate: translate("EngineMessages", "no path for image '{photo}'"),
    lambda translate: translate("EngineMessages", "unknown code family '{family}' ({s})"),
    lambda translate: translate(
        "EngineMessages",
        "{family} and {family2} have the same {n}-sector ring and cannot be read together: use "
        "one"),
    lambda translate: translate("EngineMessages", "must be larger than --min-diameter-px ({x})"),
    lambda translate: translate(
        "EngineMessages",
        "unknown code family '{family}' ({s}, aruco[:DICT_4X4_50])"),
    lambda translate: translate(
        "EngineMessages",
        "the surface around the targets is bright and uneven (its brightness changes by {d} % of "
        "the targets' contrast across a target's radius, median of {n} photos): this biases each "
        "target's centre the same way in every photo, which the adjustment cannot see, so the "
        "predicted sigmas may be optimistic (by 1.2-1.4x on rendered surveys of this kind); "
        "flash-lit retro-reflective targets or targets on a dark mask avoid it"),
    # core/targets/ringcodes.py
    lambda translate: translate("EngineMessages", "unknown ring code family '{family}' ({s})"),
    lambda translate: translate("EngineMessages", "{s} ids run from 1 to {n}, not {v}"),
    lambda translate: translate(
        "EngineMessages",
        "{n} targets of {x} mm do not fit on one {x2}x{x3} mm page (max {n2})"),
    lambda translate: translate(
        "EngineMessages",
        "families with the same ring ({ring}) cannot be read together: their tables share codes"),
    # core/targets/scalebars.py
    lambda translate: translate("EngineMessages", "a bar needs two different targets"),
    # core/targets/sheet_identification.py
    lambda translate: translate("EngineMessages", "controls {controls} not found"),
    lambda translate: translate(
        "EngineMessages",
        "no combination of the control candidates fits the sheet"),
    lambda translate: translate(
        "EngineMessages",
        "ambiguous: {n} and {b} dots labelled by two control choices"),
    # core/adjustment.py (data snooping)
    lambda translate: translate(
        "EngineMessages",
        "data snooping stopped after {n} rounds with observations still above its level "
        "|w| > {w} (the round limit)"),
    # core/parallel.py, core/targets/ringcodes.py
    lambda translate: translate("EngineMessages", "the number of workers cannot be negative"),
    lambda translate: translate("EngineMessages", "mode must be one of {modes}, not {mode}"),
    lambda translate: translate("EngineMessages", "at most 15 terms"),
    # app/monitoring_job.py
    lambda translate: translate(
        "EngineMessages", "choose the map CRS of the total-station file"),
    # app/compare_job.py
    lambda translate: translate(
        "EngineMessages",
        "epoch '{epoch}' has no adjustment run yet: adjust it first"),
    lambda translate: translate("EngineMessages", "the run of epoch '{epoch}' holds no target"),
    lambda translate: translate(
        "EngineMessages",
        "choose at least one epoch to compare with the reference"),
    lambda translate: translate(
        "EngineMessages",
        "the reference epoch '{epoch}' is also among the compared ones"),
    lambda translate: translate(
        "EngineMessages",
        "the uncoded targets of epoch '{epoch}' are not named after those of '{reference}': "
        "{n} target(s) of the same name lie more than {x} m apart after the alignment on the "
        "coded targets ({targets}); name them after the reference first (Name targets after "
        "the reference)"),
    lambda translate: translate(
        "EngineMessages",
        "epochs '{reference}' and '{epoch}' have fewer than 3 coded targets in common: "
        "whether their uncoded targets carry the same names could not be checked"),
    # app/detect_job.py
    lambda translate: translate(
        "EngineMessages",
        "unknown polarity '{polarity}' (bright, dark, auto)"),
    lambda translate: translate("EngineMessages", "unknown centre '{centre}' (ellipse, centroid)"),
    lambda translate: translate("EngineMessages", "must be positive, not {v}"),
    lambda translate: translate(
        "EngineMessages",
        "--min-contrast is a fraction of the full scale, 0 to 1, not {v}"),
    lambda translate: translate("EngineMessages", "image '{photo}' listed twice"),
    lambda translate: translate("EngineMessages", "none of the {n} photos could be read"),
    # app/export_job.py
    lambda translate: translate(
        "EngineMessages",
        "not a folder (expected a compare output folder)"),
    lambda translate: translate("EngineMessages", "file missing (not a compare output folder?)"),
    lambda translate: translate("EngineMessages", "not the alignment of a compare output ({s})"),
    lambda translate: translate("EngineMessages", "give at least one epoch folder"),
    lambda translate: translate("EngineMessages", "similarity or rigid, not '{v}'"),
    lambda translate: translate(
        "EngineMessages",
        "give the CRS of the total-station coordinates (e.g. EPSG:6677)"),
    lambda translate: translate("EngineMessages", "choose at least one epoch"),
    lambda translate: translate(
        "EngineMessages",
        "the site has no CRS: choose one (e.g. EPSG:6677)"),
    # app/forecast_job.py
    lambda translate: translate("EngineMessages", "must be a whole number of {n} or more, not {v}"),
    lambda translate: translate("EngineMessages", "must lie between 0 and 1 (exclusive), not {v}"),
    lambda translate: translate("EngineMessages", "mixed time formats (ISO and days)"),
    lambda translate: translate("EngineMessages", "times out of order or repeated"),
    lambda translate: translate("EngineMessages", "no data rows"),
    lambda translate: translate(
        "EngineMessages",
        "{n} epoch(s): a forecast needs at least {n2} (--min-points {n4} velocities, each over "
        "--smooth {n3} intervals)"),
    # app/gpkg_layers.py
    lambda translate: translate(
        "EngineMessages",
        "exists and is not a GeoPackage: give a new file or a GeoPackage (a site)"),
    lambda translate: translate("EngineMessages", "cannot write the GeoPackage: {s}"),
    # app/map_layers.py
    lambda translate: translate(
        "EngineMessages",
        "georeferencing needs at least 3 targets that are both in this file and in the "
        "reference epoch {epoch}; found {found} ({names}){msg_unknown}"),
    lambda translate: translate(
        "EngineMessages",
        "the georeferencing residuals are large (RMS {x} mm) but with east and north "
        "exchanged they would be {x2} mm: the columns were read as {columns}; the file "
        "seems to have {msg_other}"),
    lambda translate: translate(
        "EngineMessages",
        "{path}: with 3 targets east and north read the wrong way round would fit as "
        "well (a triangle and its mirror image are congruent): check that the columns "
        "are {columns}, or give a fourth target"),
    lambda translate: translate(
        "EngineMessages",
        "give at least one epoch (an adjust output folder)"),
    lambda translate: translate(
        "EngineMessages",
        "the reference epoch of the comparison, {epoch}, is not among the epochs given "
        "({s})"),
    lambda translate: translate(
        "EngineMessages",
        "no georeferencing (total-station coordinates of >= 3 targets): only the "
        "face-view layers are written"),
    lambda translate: translate(
        "EngineMessages",
        "the georeferencing targets fix the transformation weakly: its own uncertainty "
        "reaches {x} mm at target {target} (targets nearly on one line or far from the "
        "others?)"),
    lambda translate: translate(
        "EngineMessages",
        "georeferencing ({s}, {n} targets): residual RMS {x} mm (E {x2}, N {x3}, H "
        "{x4}){msg_left}"),
    lambda translate: translate(
        "EngineMessages",
        "  {target} rE {x}  rN {x2}  rH {x3}  r {x4} mm  (predicted from the others: "
        "{x5} mm){msg_used}"),
    lambda translate: translate(
        "EngineMessages",
        "heights are taken as given in {path} (no geoid conversion)"),
    lambda translate: translate("EngineMessages", "the exaggeration must be positive, not {v}"),
    lambda translate: translate(
        "EngineMessages",
        "the check points are the georeferencing targets ({path}): the check is not "
        "independent"),
    lambda translate: translate(
        "EngineMessages",
        "{path}:{line}: check point '{target}' is not among the photogrammetric targets"),
    lambda translate: translate(
        "EngineMessages",
        "total-station check: {n} points, RMS {x} mm, {n2} outlier(s)"),
    # app/photo_edits.py
    lambda translate: translate(
        "EngineMessages",
        "photo '{photo}' has no observation of '{target}'"),
    lambda translate: translate("EngineMessages", "photo '{photo}' has '{target}' already"),
    lambda translate: translate("EngineMessages", "a target id cannot be empty"),
    lambda translate: translate("EngineMessages", "the new id is the old one"),
    # app/run_report.py
    lambda translate: translate("EngineMessages", "epoch '{epoch}' has no adjustment run yet"),
    lambda translate: translate("EngineMessages", "epoch '{epoch}' has no run {run}"),
    # app/site_store.py
    lambda translate: translate(
        "EngineMessages",
        "the file exists already; open it or choose another name"),
    lambda translate: translate("EngineMessages", "the folder does not exist"),
    lambda translate: translate("EngineMessages", "cannot create the site file: {msg}"),
    lambda translate: translate("EngineMessages", "no such site file"),
    lambda translate: translate("EngineMessages", "not a GeoPackage ({msg})"),
    lambda translate: translate("EngineMessages", "not a GeoPackage"),
    lambda translate: translate(
        "EngineMessages",
        "a GeoPackage, but not a rockphoto site (no rockphoto_site table)"),
    lambda translate: translate(
        "EngineMessages",
        "made by a newer rockphoto (site schema {n}, this one reads up to {n2})"),
    lambda translate: translate(
        "EngineMessages",
        "camera '{camera}' is used by {d} photo(s); give them another camera first"),
    lambda translate: translate("EngineMessages", "no epoch '{epoch}' in this site"),
    lambda translate: translate("EngineMessages", "camera '{camera}' is not in this site"),
    lambda translate: translate("EngineMessages", "no photo '{photo}' in epoch '{epoch}'"),
    lambda translate: translate("EngineMessages", "unknown source '{source}' (use {known})"),
    lambda translate: translate("EngineMessages", "pixel coordinates must be finite numbers"),
    lambda translate: translate("EngineMessages", "sigma_px must be positive"),
    lambda translate: translate("EngineMessages", "a scale bar needs a positive length and sigma"),
    lambda translate: translate(
        "EngineMessages",
        "control point '{target}': coordinates must be finite and sigmas >= 0"),
    lambda translate: translate("EngineMessages", "epoch '{epoch}' has no photo"),
    lambda translate: translate("EngineMessages", "epoch '{epoch}' has no observation"),
    lambda translate: translate(
        "EngineMessages",
        "scale bar {bar}-{bar2}: a target is in no photo of epoch '{epoch}'; it was left out"),
    lambda translate: translate(
        "EngineMessages",
        "control point '{target}' is in no photo of epoch '{epoch}'; it was left out"),
    lambda translate: translate(
        "EngineMessages",
        "two targets of epoch '{epoch}' would get the same name"),
    lambda translate: translate("EngineMessages", "run {run} is not a run of epoch '{epoch}'"),
    lambda translate: translate(
        "EngineMessages",
        "epoch '{epoch}' already holds target(s) {targets}, which are not renamed"),
    # app/site_workflow.py
    lambda translate: translate(
        "EngineMessages",
        "{path}: epoch '{epoch}' has a photo named '{photo}' already; it was left out"),
    lambda translate: translate(
        "EngineMessages",
        "{path}: no camera for this photo ({msgs_missing}); add one in the camera table and "
        "choose it"),
    lambda translate: translate(
        "EngineMessages",
        "uncoded targets not matched across the photos ({msg}); they keep their provisional ids"),
    lambda translate: translate("EngineMessages", "polarity must be bright or dark"),
    lambda translate: translate("EngineMessages", "no photo {photo} in epoch '{epoch}'"),
    lambda translate: translate("EngineMessages", "photo '{photo}': {msg}"),
    # app/target_names.py
    lambda translate: translate(
        "EngineMessages",
        "epochs '{reference}' and '{epoch}' have {n} coded (or hand-named) target(s) in "
        "common; at least 3, not on one line, are needed to align them: give the epochs coded "
        "targets in common"),
    lambda translate: translate(
        "EngineMessages",
        "the coded targets common to epochs '{reference}' and '{epoch}' ({targets}) lie "
        "(nearly) on one line: they cannot align the epochs"),
    lambda translate: translate(
        "EngineMessages",
        "no other epoch of the site has an adjustment run to name the targets of '{epoch}' "
        "after"),
    lambda translate: translate(
        "EngineMessages",
        "the ratio of the second nearest target must be at least 1"),
    lambda translate: translate("EngineMessages", "the tolerance must be a positive distance (m)"),
    lambda translate: translate("EngineMessages", "epoch '{epoch}' cannot be named after itself"),
    lambda translate: translate("EngineMessages", "aligning"),
    lambda translate: translate(
        "EngineMessages",
        "coded target '{target}' does not fit the others after the alignment ({x} mm): it was "
        "left out of the alignment"),
    lambda translate: translate(
        "EngineMessages",
        "{n} target(s) of epoch '{epoch}' are near more than one target of '{reference}', or "
        "not each other's nearest ({targets}): they got names no other target uses"),
    lambda translate: translate(
        "EngineMessages",
        "{n} target(s) of epoch '{epoch}' have no target of '{reference}' within {x} m "
        "({targets}): they got names no other target uses"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' was renamed in epoch '{epoch}', but the site's scale bars or "
        "control points name it too: they were left as they are"),
    lambda translate: translate("EngineMessages", "renaming"),
    lambda translate: translate(
        "EngineMessages",
        "named the targets of {epoch} after {reference}: {n} matched, {n2} new name(s), {n3} "
        "ambiguous; alignment RMS {x} mm on {n4} coded target(s)"),
    # app/tscheck_job.py
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' listed twice (first on line {line})"),
    lambda translate: translate("EngineMessages", "no target listed"),
    lambda translate: translate(
        "EngineMessages",
        "target '{target}' is not in the photogrammetric points"),
    lambda translate: translate("EngineMessages", "a pair needs two different targets"),
    lambda translate: translate(
        "EngineMessages",
        "no distance, and no total-station coordinates (--ts) of both targets"),
    lambda translate: translate("EngineMessages", "no pair listed"),
    lambda translate: translate(
        "EngineMessages",
        "give --ts coordinates and/or --pairs with measured distances"),
    lambda translate: translate("EngineMessages", "must be 0 or more, not {v}"),
    lambda translate: translate(
        "EngineMessages",
        "only {n} of its targets are in the photogrammetric points {names} (at least 2 are "
        "needed)"),
    # progress texts, the pipeline's log lines and the jobs' one-line messages
    lambda translate: translate("EngineMessages", "approximate values"),
    lambda translate: translate("EngineMessages", "precision"),
    lambda translate: translate("EngineMessages", "done"),
    lambda translate: translate("EngineMessages", "iteration {n}"),
    lambda translate: translate("EngineMessages", "comparing"),
    lambda translate: translate("EngineMessages", "forecast history"),
    lambda translate: translate("EngineMessages", "matching"),
    lambda translate: translate("EngineMessages", "writing"),
    lambda translate: translate("EngineMessages", "reading {s}"),
    lambda translate: translate("EngineMessages", "writing {s}"),
    lambda translate: translate("EngineMessages", "georeferencing"),
    lambda translate: translate("EngineMessages", "total-station points"),
    lambda translate: translate("EngineMessages", "layers ready"),
    lambda translate: translate("EngineMessages", "{photo}: {n} targets ({k} coded)"),
    lambda translate: translate(
        "EngineMessages",
        "{photo}: {n} targets ({k} coded), {m} below the {size} px size rule left out"),
    lambda translate: translate(
        "EngineMessages",
        "oriented {n} of {m} photos from {k} coded targets (RMS {rms} px, calib {calib})"),
    lambda translate: translate(
        "EngineMessages",
        "matched {n} uncoded targets ({k} detections); {p} ambiguous point(s) and {r} "
        "ambiguous ray(s) left out"),
    lambda translate: translate(
        "EngineMessages",
        "perspective eccentricity: {n} observations of {k} targets corrected, RMS {rms} px, "
        "max {max} px"),
    lambda translate: translate(
        "EngineMessages",
        "compare: {epoch} against {reference}: {n} target(s) moved significantly; "
        "management level {level}"),
    lambda translate: translate(
        "EngineMessages", "forecast: failure {when} ({p}% interval {lower} .. {upper})"),
    lambda translate: translate(
        "EngineMessages", "tscheck: {n} pairs, RMS {rms} mm, {k} outlier(s)"),
    lambda translate: translate(
        "EngineMessages",
        "tscheck: {n} pairs, RMS {rms} mm, {k} outlier(s); similarity RMS {srms} mm"),
    # the client report (issue 18; made as core.messages.Message, listed here until the
    # desktop translates messages by their template)
    lambda translate: translate("EngineMessages",
                                "the site has no adjusted epoch: adjust one first"),
    lambda translate: translate("EngineMessages",
                                "the site has no epoch '{epoch}' (it has: {names})"),
    lambda translate: translate(
        "EngineMessages", "this epoch folder is not one of the comparison's epochs ({epochs})"),
    lambda translate: translate(
        "EngineMessages",
        "the first epoch folder must be the comparison's reference epoch '{reference}'"),
    lambda translate: translate("EngineMessages",
                                "give the compare output folder of these epochs"),
    lambda translate: translate("EngineMessages",
                                "cannot read the report template: {reason}"),
    lambda translate: translate("EngineMessages", "not a QGIS print layout template (.qpt)"),
    lambda translate: translate("EngineMessages",
                                "the report template has no item with the id {ids}"),
    lambda translate: translate("EngineMessages",
                                "the PDF could not be written (QGIS export error {code})"),
]

#: clauses and list parts that the messages above embed in a ``{msg...}`` part
CLAUSES = [
    lambda translate: translate("EngineMessages", " and {n} more"),
    lambda translate: translate("EngineMessages", "; the columns must be separated by commas"),
    lambda translate: translate(
        "EngineMessages",
        "the wrong point cannot be identified with {n} control points"),
    lambda translate: translate("EngineMessages", "{names} fit equally badly"),
    lambda translate: translate(
        "EngineMessages",
        "they lie nearly on one line ({x} m from it over {x2} m)"),
    lambda translate: translate("EngineMessages", "their spread is small against the network's"),
    lambda translate: translate("EngineMessages", "its rays meet that target's in one point"),
    lambda translate: translate("EngineMessages", "its point lies {x} mm from it"),
    lambda translate: translate("EngineMessages", "given to {target}"),
    lambda translate: translate("EngineMessages", "left to the uncoded targets"),
    lambda translate: translate("EngineMessages", "camera '{camera}' parameter {p}"),
    lambda translate: translate("EngineMessages", "photo '{photo}' {p}"),
    lambda translate: translate("EngineMessages", "target '{target}' {p}"),
    lambda translate: translate("EngineMessages", "unknown"),
    lambda translate: translate(
        "EngineMessages",
        "pixel size unknown: no focal-plane resolution in the EXIF and camera {msg_camera} is not "
        "in the camera table ({table})"),
    lambda translate: translate("EngineMessages", "(no Make/Model)"),
    lambda translate: translate(
        "EngineMessages",
        "focal length unknown: no FocalLength in the EXIF; enter c_mm (the lens's focal length) "
        "by hand"),
    lambda translate: translate("EngineMessages", "; not in the photogrammetry: {names}"),
    lambda translate: translate("EngineMessages", "X = east, Y = north (--ts-xy en)"),
    lambda translate: translate("EngineMessages", "X = north, Y = east (--ts-xy ne)"),
    lambda translate: translate("EngineMessages", "with the east and north columns exchanged"),
    lambda translate: translate("EngineMessages", "; left out: {names}"),
    lambda translate: translate("EngineMessages", "  NOT USED"),
]
