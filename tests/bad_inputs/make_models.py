#!/usr/bin/env python3
"""Writes the mesh files of the bad-input table (models/): a tetrahedron (4 vertices, 4 triangles) as an
OBJ, and as a glTF whose one mesh is placed by three nodes, so the scene holds it three times (12
vertices, 12 triangles). Equal vertex and triangle counts make every mesh-limit message name triangles,
the count checked first. Run once; the outputs are committed."""
import base64, json, os, struct

here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "models")
os.makedirs(here, exist_ok=True)
positions = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
triangles = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]

with open(os.path.join(here, "tetra.obj"), "w") as f:
    f.write("# A tetrahedron: 4 vertices, 4 triangles.\n")
    f.writelines("v %g %g %g\n" % p for p in positions)
    f.writelines("f %d %d %d\n" % tuple(i + 1 for i in t) for t in triangles)

vertex_bytes = b"".join(struct.pack("<3f", *p) for p in positions)
index_bytes = b"".join(struct.pack("<3H", *t) for t in triangles)
data = vertex_bytes + index_bytes
gltf = {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1, 2]}],
    "nodes": [{"mesh": 0, "translation": [2.0 * i, 0, 0]} for i in range(3)],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
    "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 1]},
        {"bufferView": 1, "componentType": 5123, "count": 12, "type": "SCALAR"},
    ],
    "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": len(vertex_bytes)},
        {"buffer": 0, "byteOffset": len(vertex_bytes), "byteLength": len(index_bytes)},
    ],
    "buffers": [{"byteLength": len(data),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
}
with open(os.path.join(here, "tetra3.gltf"), "w") as f:
    json.dump(gltf, f, indent=1)
