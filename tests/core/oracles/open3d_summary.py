#!/usr/bin/python3
# Outside oracle for the PCD / PTS / XYZ readers: Open3D's read_point_cloud on each file given,
# one line per file: path, count of points with finite x y z (the others removed here),
# bounds min xyz, max xyz, first point, last point. Exit code 3 when Open3D is not importable so
# the calling test can skip instead of fail.
import sys

try:
    import numpy as np
    import open3d as o3d
except ImportError:
    sys.exit(3)

o3d.utility.set_verbosity_level(o3d.utility.VerbosityLevel.Error)
for path in sys.argv[1:]:
    pc = o3d.io.read_point_cloud(path)
    p = np.asarray(pc.points)
    p = p[np.isfinite(p).all(axis=1)]  # Open3D 0.16 keeps NaN points of organised PCDs
    if len(p) == 0:
        print(path, 0)
        continue
    vals = list(p.min(0)) + list(p.max(0)) + list(p[0]) + list(p[-1])
    print(path, len(p), " ".join(repr(float(v)) for v in vals))
