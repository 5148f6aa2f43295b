// The gmsh API is one global model behind a process-wide state: a session initialises it
// (quiet, no configuration files read), holds a lock so that two VTK readers or writers on
// different threads cannot interleave their calls, and finalises it when it ends.
#ifndef GmshSession_h
#define GmshSession_h

#include <mutex>
#include <string>

namespace ElasticQuadGmsh
{
class Session
{
public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

private:
  std::unique_lock<std::mutex> Lock;
};

/// What a failed gmsh call said (gmsh throws with AbortOnError = 2): its last error message,
/// or `fallback` when it left none.
std::string LastError(const std::string& fallback);

/// True when the .msh file at `path` is binary (its $MeshFormat line's file-type is 1).
bool IsBinaryMsh(const std::string& path);
} // namespace ElasticQuadGmsh

#endif
