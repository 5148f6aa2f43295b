#include "GmshSession.h"

#include <gmsh.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>

#include <sys/stat.h>

namespace ElasticQuadGmsh
{
namespace
{
std::mutex& GmshMutex()
{
  static std::mutex mutex;
  return mutex;
}

// Initialised while it lives; its lock is taken first and released last.
class Session
{
public:
  Session()
    : Lock(GmshMutex())
  {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1); // errors only, into gmsh's logger
  }
  ~Session()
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
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

private:
  std::unique_lock<std::mutex> Lock;
};

// gmsh's last error message, or "" (only valid while a session is open).
std::string LastError()
{
  std::string error;
  try
  {
    gmsh::logger::getLastError(error);
  }
  catch (...)
  {
  }
  return error;
}
} // namespace

std::string RunInSession(const std::function<void()>& calls, const std::string& fallback)
{
  try
  {
    Session session;
    try
    {
      calls();
      return {};
    }
    catch (const std::string& message) // what gmsh throws
    {
      return "gmsh: " + (message.empty() ? fallback : message);
    }
    catch (const std::exception& exception)
    {
      return exception.what();
    }
    catch (...)
    {
      const std::string error = LastError();
      return error.empty() ? fallback : "gmsh: " + error;
    }
  }
  catch (const std::string& message) // from initialize
  {
    return "gmsh: " + (message.empty() ? fallback : message);
  }
  catch (const std::exception& exception)
  {
    return exception.what();
  }
  catch (...)
  {
    return fallback;
  }
}

std::string WhyUnreadable(const std::string& path)
{
  struct stat status;
  if (::stat(path.c_str(), &status) != 0)
  {
    return std::strerror(errno);
  }
  if (S_ISDIR(status.st_mode))
  {
    return "it is a folder";
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
  {
    return std::strerror(errno);
  }
  std::fclose(file);
  return {};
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
