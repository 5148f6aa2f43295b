// The gmsh API is one global model behind a process-wide state: a session initialises it
// (quiet, no configuration files read), holds a lock so that two VTK readers or writers on
// different threads cannot interleave their calls, and finalises it when it ends. What went
// wrong inside is read before the session ends: gmsh's last error is gone after finalize.
#ifndef GmshSession_h
#define GmshSession_h

#include <functional>
#include <string>

namespace ElasticQuadGmsh
{
/// Runs `calls` (gmsh API calls, and checks that throw std::exception) in a session. Returns
/// "" on success, else what failed, prefixed "gmsh: " when gmsh said it: the message gmsh
/// throws (a std::string: the API sets General.AbortOnError to 2), the what() of a
/// std::exception, or gmsh's last error, read while the session is still open; `fallback`
/// when there is none.
std::string RunInSession(const std::function<void()>& calls, const std::string& fallback);

/// "" when the file at `path` can be opened for reading, else why not ("No such file or
/// directory", "it is a folder"): gmsh itself only warns about a file it cannot open.
std::string WhyUnreadable(const std::string& path);

/// True when the .msh file at `path` is binary (its $MeshFormat line's file-type is 1).
bool IsBinaryMsh(const std::string& path);
} // namespace ElasticQuadGmsh

#endif
