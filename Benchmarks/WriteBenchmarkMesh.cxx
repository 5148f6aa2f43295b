// Writes one benchmark mesh as a .vtp file (points, quads, point array "size"), so that the
// command-line tool and ParaView can run on exactly the mesh the benchmarks time.
// Usage: ElasticQuadWriteMesh SIZE OUT.vtp, SIZE one of 1e4, 1e5, 1e6, 4e6.
#include "BenchmarkCases.h"

#include <vtkNew.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstring>
#include <iostream>

using namespace ElasticQuadBenchmark;

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: " << argv[0] << " SIZE OUT.vtp  (SIZE: 1e4, 1e5, 1e6 or 4e6)\n";
    return 2;
  }
  for (const SizeName& size : BenchmarkSizes())
  {
    if (std::strcmp(size.Name, argv[1]) == 0)
    {
      vtkNew<vtkXMLPolyDataWriter> writer;
      writer->SetInputData(GetBenchmarkCase(size).PolyData);
      writer->SetFileName(argv[2]);
      writer->SetDataModeToAppended();
      writer->EncodeAppendedDataOff();
      if (writer->Write() != 1)
      {
        std::cerr << "cannot write " << argv[2] << "\n";
        return 1;
      }
      return 0;
    }
  }
  std::cerr << "unknown size " << argv[1] << " (1e4, 1e5, 1e6 or 4e6)\n";
  return 2;
}
