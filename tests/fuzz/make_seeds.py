#!/usr/bin/env python3
"""Writes the small seed corpus of each fuzz target (tests/fuzz/corpus/NAME/).

Run from anywhere; the files are committed, so this is only needed to change
them. Inputs that once crashed a reader are added by hand as crash-*.
"""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    folder = os.path.join(HERE, "corpus", target)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# A 3x2 organized cloud with colour and one NaN pixel.
PTS = [(0.0, 0.0, 1.0), (0.01, 0.0, 1.0), (0.02, 0.0, 1.01),
       (0.0, 0.01, 1.0), (float("nan"),) * 3, (0.02, 0.01, 0.99)]
RGB = [0xff0000, 0x00ff00, 0x0000ff, 0x808080, 0, 0xffffff]


def pcd_header(data, fields="x y z rgb", size="4 4 4 4", typ="F F F U", count="1 1 1 1", w=3, h=2):
    return ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS %s\nSIZE %s\nTYPE %s\nCOUNT %s\n"
            "WIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA %s\n" % (fields, size, typ, count, w, h, w * h, data))


def lzf_literals(raw):
    """liblzf's format with literal runs only: valid, if not small."""
    out = bytearray()
    for i in range(0, len(raw), 32):
        chunk = raw[i:i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


ascii_body = "".join("%r %r %r %d\n" % (p[0], p[1], p[2], c) for p, c in zip(PTS, RGB)).replace("nan", "nan")
put("pcd", "ascii.pcd", pcd_header("ascii") + ascii_body)
put("pcd", "ascii-noncolour.pcd", pcd_header("ascii", "x y z", "4 4 4", "F F F", "1 1 1", 6, 1) +
    "".join("%r %r %r\n" % p for p in PTS))
binary = b"".join(struct.pack("<fffI", *p, c) for p, c in zip(PTS, RGB))
put("pcd", "binary.pcd", pcd_header("binary").encode() + binary)
put("pcd", "binary-double-int.pcd",
    pcd_header("binary", "x y z intensity", "8 8 8 2", "F F F I", "1 1 1 1", 6, 1).encode() +
    b"".join(struct.pack("<dddh", *p, 7) for p in PTS))
soa = b"".join(struct.pack("<%df" % len(PTS), *[p[k] for p in PTS]) for k in range(3)) + \
    struct.pack("<%dI" % len(RGB), *RGB)
packed = lzf_literals(soa)
put("pcd", "binary_compressed.pcd",
    pcd_header("binary_compressed").encode() + struct.pack("<II", len(packed), len(soa)) + packed)
# A back reference: 8 bytes of zeros as a literal of 1 and a reference of 7.
raw = bytes(8 * 3 * 4)  # 8 points of x y z, all zero
lz = bytes([0, 0, 0xE0, len(raw) - 1 - 9, 0])  # a literal zero, then 95 bytes back 1
put("pcd", "binary_compressed-backref.pcd",
    pcd_header("binary_compressed", "x y z", "4 4 4", "F F F", "1 1 1", 8, 1).encode() +
    struct.pack("<II", len(lz), len(raw)) + lz)

ply_head = ("ply\nformat %s 1.0\ncomment seamline seed\nelement vertex 6\nproperty float x\nproperty float y\n"
            "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
            "element face 0\nproperty list uchar int vertex_indices\nend_header\n")
put("ply", "ascii.ply", ply_head % "ascii" +
    "".join("%r %r %r %d %d %d\n" % (*p, c >> 16, (c >> 8) & 255, c & 255) for p, c in zip(PTS, RGB)))
put("ply", "binary.ply", (ply_head % "binary_little_endian").encode() +
    b"".join(struct.pack("<fffBBB", *p, c >> 16, (c >> 8) & 255, c & 255) for p, c in zip(PTS, RGB)))
put("ply", "double.ply", ("ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty double x\n"
                          "property double y\nproperty double z\nend_header\n").encode() +
    struct.pack("<dddddd", 0, 0, 1, 0.1, 0.2, 0.3))

put("xyz", "plain.xyz", "# x y z\n0 0 1\n0.01 0 1\n0.02 0.01 1.01\n")
put("xyz", "colour.xyz", "0 0 1 255 0 0\n0.01 0 1 0 255 0\n0.02 0.01 1.01 0 0 255\n")
put("xyz", "csv.xyz", "0,0,1\n0.5,0.25,1.5\n")

put("lines", "full.txt",
    "# seamline lines v1\n# frame: sensor\n# columns: x0 y0 z0 x1 y1 z1 id n0x n0y n0z n1x n1y n1z concave length\n"
    "0.1 0.0 0.8 0.3 0.0 0.8 0 0 0 -1 0 -1 0 1 0.2\n"
    "0.1 0.0 0.8 0.1 0.2 0.8 1 0 0 -1 -1 0 0 0 0.2\n")
put("lines", "plain.txt", "# seamline lines v1\n# frame: robot\n0 0 0 1 0 0\n0 0 0 0 1 0\n")

put("path", "path.txt", "# seamline path v1\n# frame: sensor\n"
    "0 0 0.5 1 0 0 0 0 -1\n0.01 0 0.5 1 0 0 0 0 -1\n0.02 0.001 0.5 1 0 0 0 0 -1\n")
put("paths", "paths.txt", "# seamline paths v1\n# frame: sensor\n"
    "0 0 0 0.5 1 0 0 0 0 -1\n0 0.01 0 0.5 1 0 0 0 0 -1\n1 0 0.1 0.5 0 1 0 0 0 -1\n1 0 0.11 0.5 0 1 0 0 0 -1\n")
put("poses", "poses.poses", "# seamline poses v1\n# frame: robot\n"
    "0 0 0 0.55 1 0 0 0 approach\n0 0 0 0.5 1 0 0 0 weld\n0 0.01 0 0.5 0.7071068 0 0.7071068 0 weld\n"
    "0 0.01 0 0.55 1 0 0 0 retreat\n")

put("pairs", "pairs.csv", "xs,ys,zs,xr,yr,zr\n# four control points\n0,0,1,0.5,0,0.2\n0.1,0,1,0.6,0,0.2\n"
    "0,0.1,1,0.5,0.1,0.2\n0.1,0.1,1.1,0.6,0.1,0.3\n")
put("pairs", "weights.csv", "0,0,0,1,1,1,1\n1,0,0,2,1,1,2\n0,1,0,1,2,1,1\n0,0,1,1,1,2,0.5\n")

# A merged cloud: each point's sensor position as fields vp_x vp_y vp_z (issue 25).
put("pcd", "ascii-viewpoints.pcd", pcd_header("ascii", "x y z vp_x vp_y vp_z", "4 4 4 4 4 4", "F F F F F F",
                                              "1 1 1 1 1 1", 3, 1).replace("# .PCD v0.7 - Point Cloud Data file format\n", "") +
    "0 0 1 0 0 0\n0.1 0 1 0 0 0\n0 0.1 1 1 2 3\n")

put("calibration", "calib.yaml",
    "# seamline calibration\nrotation:\n  - [1, 0, 0]\n  - [0, 0, -1]\n  - [0, 1, 0]\nquaternion: [0.7071068, 0.7071068, 0, 0]\n"
    "translation: [0.5, -0.2, 0.3]\nscale: 1\nrms: 0.0004\n")

# The hand-eye readers (fuzz_handeye tries every one on each input).
put("handeye", "flange.csv", "fx,fy,fz,fqw,fqx,fqy,fqz\n0.5,0.1,0.4,1,0,0,0\n# a comment\n0.6,0.1,0.4,0.7071068,0.7071068,0,0\n")
put("handeye", "non-unit.csv", "0,0,0,1.2,0,0,0,0,0,1,1,0,0,0\n")
put("handeye", "recording-intrinsics.yaml", "color: {width: 640, height: 480, fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n")
put("handeye", "intrinsics.yaml", "width: 640\nheight: 480\nfx: 525\nfy: 525\ncx: 319.5\ncy: 239.5\n"
    "distortion: [0.1, -0.2, 0, 0, 0.05]\n")
# pairs.csv (six simulated pose pairs) and handeye.yaml were written by seamline-cli and are kept as they are.

put("config", "partial.yaml", "planes:\n  voxel_size: 0.004\n  hypotheses: 200\npassthrough:\n  x: [-0.5, 0.5]\n"
    "adjacency:\n  method: both\nseam:\n  hue: [30, 50]\n  colour_space: hsv\nsim:\n  sensor: d435\n")
put("config", "unknown.yaml", "planes:\n  voxels: 3\nlines:\n  min_length: 0.03\n")

put("session", "session.seamline",
    '{"version": 1, "clouds": [{"path": "cloud.pcd", "bytes": 270, "sha256": "00ff"}],'
    ' "config": {"planes": {"voxel_size": 0.005, "hypotheses": 300}, "adjacency": {"method": "both"}},'
    ' "detected": true, "lines": [{"id": 1, "p0": [0, 0, 1], "p1": [0.1, 0, 1], "planes": [0, 1],'
    ' "normals": [[0, 0, -1], [0, -1, 0]], "angle_deg": 90, "concave": true, "length": 0.1, "kept": false,'
    ' "source": "hand", "name": "root"}], "paths": [],'
    ' "calibration": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation": [0.5, 0, 0], "scale": 1,'
    ' "rms": 0.001}, "calibration_path": "calib.yaml",'
    ' "camera": {"position": [0, 0, -1], "focal_point": [0, 0, 1], "view_up": [0, -1, 0], "view_angle": 30}}\n')
put("session", "minimal.seamline", '{"version": 1, "clouds": [], "lines": []}')

intr = ("# seamline recording v1 (TUM RGB-D style)\ndepth: {width: 4, height: 3, fx: 5, fy: 5, cx: 2, cy: 1.5}\n"
        "color: {width: 4, height: 3, fx: 5, fy: 5, cx: 2, cy: 1.5}\ndepth_scale: 0.001  # m per unit\n"
        "depth_to_color:  # 4x4, rows\n  - [1, 0, 0, 0]\n  - [0, 1, 0, 0]\n  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n")
put("recording", "one-frame", intr + "\n----\n# timestamp rgb depth\n0.000000 rgb/000000.png depth/000000.png\n")
put("recording", "depth-only", intr + "\n----\n0.0 - depth/000000.png\n0.033 - depth/000000.png\n")
put("recording", "wrong-size", intr + "\n----\n0.0 rgb/000001.png depth/000001.png\n")

# A refused input in each corpus that had only valid seeds: the replay checks that
# every corpus gets both a value and a message (seamline::Error) from its reader.
put("path", "refused-short-row.txt", "# seamline path v1\n0.1 0.2 0.3\n")
put("paths", "refused-no-id.txt", "# seamline paths v1\nseam 0 0 1 1 0 0 0 0 1\n")
put("poses", "refused-kind.poses", "# seamline poses v1\n0 0 0 0.5 1 0 0 0 sideways\n")
put("pairs", "refused-two-columns.csv", "1,2\n3,4\n")
put("calibration", "refused-rotation.yaml", "rotation: 5\ntranslation: [0, 0, 0]\n")
put("config", "refused-section-as-value.yaml", "planes: 3\n")
