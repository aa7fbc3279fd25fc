#!/usr/bin/env python3
"""Writes bunny_uv.inc: bunny_smooth.inc with uv_vectors added (a cylindrical projection about
the bunny's vertical axis: u = angle / 360 degrees, v = height from 0 to 1), so scene 28 can
texture the bunny in uv space. Run from this folder: python3 make_bunny_uv.py"""
import math, re

text = open("bunny_smooth.inc").read()
block = text[text.index("vertex_vectors"):text.index("normal_vectors")]
verts = [tuple(map(float, m)) for m in re.findall(r"<([-\d.e]+),([-\d.e]+),([-\d.e]+)>", block)]
xs, ys, zs = zip(*verts)
cx, cz = (min(xs) + max(xs)) / 2, (min(zs) + max(zs)) / 2
y0, y1 = min(ys), max(ys)
uvs = []
for x, y, z in verts:
    u = (math.atan2(z - cz, x - cx) / (2 * math.pi)) % 1.0
    v = (y - y0) / (y1 - y0)
    uvs.append(f"    <{u:.6f},{v:.6f}>")
uv_block = "  uv_vectors { %d,\n%s\n  }\n" % (len(uvs), ",\n".join(uvs))
at = text.index("  face_indices")
out = text[:at] + uv_block + text[at:]
out = out.replace("smooth normals", "smooth normals, cylindrical uv (make_bunny_uv.py)", 1)
open("bunny_uv.inc", "w").write(out)
print(f"bunny_uv.inc: {len(verts)} vertices with uv")
