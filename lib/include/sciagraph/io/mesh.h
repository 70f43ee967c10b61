// io/mesh.h — mesh files through OpenMesh: OBJ, OFF, PLY, STL (by extension, case-insensitive).
//
// Input: a path. Output: a RawMesh in doubles with polygons of any size, in file order, and
// `closed` set when OpenMesh finds the mesh watertight (no boundary halfedge, every face added).
// OpenMesh keeps faces in file order (a face it cannot add to the connectivity is added on
// duplicated vertices); a light pre-scan of OBJ/OFF text gives line numbers for messages.
// Errors (missing file, unknown extension,
// unreadable or truncated file, index out of range, fewer than 3 vertices, NaN or infinite
// coordinate) throw InputError naming the file and the line or element. Nothing is exact here.
#pragma once

#include "sciagraph/core/scene.h"

#include <string>

namespace sciagraph::io {

/// Read a mesh file. \throws InputError.
RawMesh read_mesh(const std::string& path);

}  // namespace sciagraph::io
