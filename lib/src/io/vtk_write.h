// io/vtk_write.h (private) — write a vtkPolyData with VTK's XML writer, or throw InputError.
#pragma once

#include <string>

class vtkPolyData;

namespace sciagraph::detail {

/// Probe the path first, so that an unwritable path is one clear error and not VTK's console
/// noise; then vtkXMLPolyDataWriter (appended, raw). \throws InputError(path, "", "cannot write").
void write_vtp(const std::string& path, vtkPolyData* pd);

}  // namespace sciagraph::detail
