#include "GmshSession.h"

#include <gmsh.h>

#include <fstream>
#include <sstream>

namespace ElasticQuadGmsh
{
namespace
{
std::mutex& GmshMutex()
{
  static std::mutex mutex;
  return mutex;
}
} // namespace

Session::Session()
  : Lock(GmshMutex())
{
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 1); // errors only, into gmsh's logger
}

Session::~Session()
{
  try
  {
    gmsh::finalize();
  }
  catch (...)
  {
    // finalize does not fail in practice; a destructor must not throw.
  }
}

std::string LastError(const std::string& fallback)
{
  std::string error;
  try
  {
    gmsh::logger::getLastError(error);
  }
  catch (...)
  {
  }
  return error.empty() ? fallback : error;
}

bool IsBinaryMsh(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string line;
  while (std::getline(file, line))
  {
    if (line.rfind("$MeshFormat", 0) == 0)
    {
      std::string version;
      int fileType = 0;
      std::getline(file, line);
      std::istringstream(line) >> version >> fileType;
      return fileType == 1;
    }
  }
  return false;
}
} // namespace ElasticQuadGmsh
