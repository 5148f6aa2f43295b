#include "FigureRunner.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

#ifndef QUADSMOOTH_FIGURE_SCRIPT_DIR
#define QUADSMOOTH_FIGURE_SCRIPT_DIR ""
#endif
#ifndef QUADSMOOTH_PVPYTHON
#define QUADSMOOTH_PVPYTHON ""
#endif

namespace quadsmooth
{
namespace
{

constexpr const char* ScriptName = "compare_figures.py";
constexpr const char* LogName = "figures.log";

bool IsExecutableFile(const std::string& path)
{
  struct stat info;
  return !path.empty() && ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
    ::access(path.c_str(), X_OK) == 0;
}

bool IsFile(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// The first executable `name` in PATH, or "".
std::string FindInPath(const std::string& name)
{
  const char* path = std::getenv("PATH");
  std::string list = path ? path : "";
  std::size_t start = 0;
  while (start <= list.size())
  {
    const std::size_t colon = list.find(':', start);
    std::string dir = list.substr(start, colon == std::string::npos ? colon : colon - start);
    const std::string candidate = (dir.empty() ? std::string(".") : dir) + "/" + name;
    if (IsExecutableFile(candidate))
    {
      return candidate;
    }
    if (colon == std::string::npos)
    {
      break;
    }
    start = colon + 1;
  }
  return {};
}

std::string ExecutableDir()
{
  std::vector<char> buffer(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0)
  {
    return {};
  }
  std::string exe(buffer.data(), static_cast<std::size_t>(n));
  const std::size_t slash = exe.find_last_of('/');
  return slash == std::string::npos ? std::string() : exe.substr(0, slash);
}

// share/quadsmooth beside the executable's bin/ (build tree and installation alike), then the
// folder configured at build time.
std::string FindScript()
{
  std::vector<std::string> folders;
  const std::string exeDir = ExecutableDir();
  if (!exeDir.empty())
  {
    folders.push_back(exeDir + "/../share/quadsmooth");
  }
  folders.emplace_back(QUADSMOOTH_FIGURE_SCRIPT_DIR);
  for (const auto& folder : folders)
  {
    if (!folder.empty() && IsFile(folder + "/" + ScriptName))
    {
      return folder + "/" + ScriptName;
    }
  }
  return {};
}

std::string FindPvpython(std::string& error)
{
  if (const char* own = std::getenv("QUADSMOOTH_PVPYTHON"))
  {
    if (IsExecutableFile(own))
    {
      return own;
    }
    error = std::string("QUADSMOOTH_PVPYTHON='") + own +
      "' is not an executable file (unset it, or pass --no-figures)";
    return {};
  }
  if (IsExecutableFile(QUADSMOOTH_PVPYTHON))
  {
    return QUADSMOOTH_PVPYTHON;
  }
  std::string found = FindInPath("pvpython");
  if (found.empty())
  {
    error = "pvpython not found, needed for the figures (apt-get install paraview "
            "python3-paraview, set QUADSMOOTH_PVPYTHON, or pass --no-figures)";
  }
  return found;
}

std::string LastLine(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::string last;
  while (std::getline(in, line))
  {
    if (line.find_first_not_of(" \t\r") != std::string::npos)
    {
      last = line;
    }
  }
  return last;
}

// True when the file holds `text` (the renderer's log is a few kilobytes).
bool FileContains(const std::string& path, const std::string& text)
{
  std::ifstream in(path);
  const std::string contents(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return contents.find(text) != std::string::npos;
}

// Runs argv with stdout and stderr appended to logPath; returns the exit status or -1.
int Run(const std::vector<std::string>& argv, const std::string& logPath, std::string& error)
{
  const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0)
  {
    error = "cannot write '" + logPath + "': " + std::strerror(errno);
    return -1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, log, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const auto& a : argv)
  {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(log);
  if (spawned != 0)
  {
    error = "cannot start '" + argv[0] + "': " + std::strerror(spawned);
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
  {
    if (errno != EINTR)
    {
      error = "lost the figure process: " + std::string(std::strerror(errno));
      return -1;
    }
  }
  if (WIFSIGNALED(status))
  {
    return 128 + WTERMSIG(status);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

bool RenderCompareFigures(const std::string& folder, std::string& error)
{
  const std::string script = FindScript();
  if (script.empty())
  {
    error = std::string("the figure script ") + ScriptName +
      " is not in share/quadsmooth next to this quadsmooth (pass --no-figures to skip figures)";
    return false;
  }
  const std::string pvpython = FindPvpython(error);
  if (pvpython.empty())
  {
    return false;
  }
  const char* display = std::getenv("DISPLAY");
  const bool ownDisplay = !display || !*display;
  std::string xvfb;
  if (ownDisplay)
  {
    xvfb = FindInPath("xvfb-run");
    if (xvfb.empty())
    {
      error = "no DISPLAY and xvfb-run not found, needed for the figures (apt-get install xvfb "
              "xauth, or pass --no-figures)";
      return false;
    }
  }
  const std::string logPath = folder + "/" + LogName;
  // -a picks the first free display from -n on, but two xvfb-runs started together can pick
  // the same one, and the loser's pvpython aborts with "bad X server connection" (seen under
  // ctest -j2 even with a search start of each process's own): that failure, and only that,
  // is tried again from another display, twice at most.
  constexpr int DisplayAttempts = 3;
  int code = 0;
  for (int attempt = 0; attempt < DisplayAttempts; ++attempt)
  {
    std::vector<std::string> argv;
    if (ownDisplay)
    {
      // 24-bit colour: xvfb-run's default screen is 8 bits deep.
      argv = { xvfb, "-a", "-n", std::to_string(100 + (::getpid() + 269 * attempt) % 800), "-s",
        "-screen 0 1280x1024x24" };
    }
    argv.insert(argv.end(), { pvpython, script, folder });
    code = Run(argv, logPath, error);
    if (code < 0)
    {
      return false;
    }
    if (code == 0 || !ownDisplay || !FileContains(logPath, "bad X server connection"))
    {
      break;
    }
  }
  if (code != 0)
  {
    error = "rendering the figures failed (exit " + std::to_string(code) + ", log in " +
      logPath + "): " + LastLine(logPath);
    return false;
  }
  return true;
}

} // namespace quadsmooth
