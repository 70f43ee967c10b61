// io/mesh.h — mesh files: OBJ, OFF, PLY, STL (by extension, case-insensitive); format in
// docs/formats.md.
//
// Input: a path. Output: a RawMesh in doubles (the file's coordinates exactly) with polygons of any
// size, one face per face record in file order (nothing dropped or merged, but STL corners with
// equal coordinates, which become one vertex), and for text formats each face's source line.
// `closed` is left false: add_mesh decides closedness for every mesh source (core/scene.h).
// OBJ also gives texture coordinates (`vt` -> RawMesh::face_uv, as written) and materials
// (`mtllib` libraries relative to the OBJ file, `usemtl` -> RawMesh::materials in order of first
// use and RawMesh::face_material; the .mtl mapping is in docs/formats.md); a missing library, an
// unknown material name or a bad .mtl statement is an InputError naming the OBJ (or .mtl) line.
// The parsing is ours, not OpenMesh's (which rounds coordinates to float and drops faces; see
// io/mesh.cpp). Errors (missing file, unknown extension, unreadable, empty or truncated file,
// index out of range, fewer than 3 vertices, NaN or infinite coordinate, no faces) throw
// InputError naming the file and the line or element. Nothing is exact here.
#pragma once

#include "sciagraph/core/scene.h"

#include <string>

namespace sciagraph::io {

/// Read a mesh file. \throws InputError.
RawMesh read_mesh(const std::string& path);

}  // namespace sciagraph::io
