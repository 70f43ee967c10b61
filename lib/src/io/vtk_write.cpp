#include "io/vtk_write.h"

#include "sciagraph/core/error.h"

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>

namespace sciagraph::detail {

void write_vtp(const std::string& path, vtkPolyData* pd) {
  {
    std::ofstream probe(path, std::ios::binary | std::ios::trunc);
    if (!probe) throw InputError(path, "", "cannot write");
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(pd);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::detail
