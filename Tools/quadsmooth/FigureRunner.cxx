#include "FigureRunner.h"

#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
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

using vtksys::SystemTools;

constexpr const char* RunnerName = "compare_figures.sh"; // runs ScriptName under pvpython
constexpr const char* ScriptName = "compare_figures.py";
constexpr const char* LogName = "figures.log";
// The runner's status when pvpython or xvfb-run is missing; its log's last line says which.
constexpr int MissingToolStatus = 127;

// share/quadsmooth beside the executable's bin/ (build tree and installation alike), then the
// folder configured at build time.
std::string FindRunner()
{
  std::vector<std::string> folders;
  const std::string exe = SystemTools::GetRealPath("/proc/self/exe");
  if (!exe.empty())
  {
    folders.push_back(SystemTools::GetFilenamePath(exe) + "/../share/quadsmooth");
  }
  folders.emplace_back(QUADSMOOTH_FIGURE_SCRIPT_DIR);
  for (const auto& folder : folders)
  {
    if (!folder.empty() && SystemTools::FileExists(folder + "/" + RunnerName, true) &&
      SystemTools::FileExists(folder + "/" + ScriptName, true))
    {
      return folder + "/" + RunnerName;
    }
  }
  return {};
}

// The runner's environment: ours, plus QUADSMOOTH_PVPYTHON set to the pvpython found at
// build time when the user set none (the runner falls back to PATH when it is not given).
std::vector<std::string> RunnerEnvironment()
{
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e)
  {
    env.emplace_back(*e);
  }
  if (!std::getenv("QUADSMOOTH_PVPYTHON") && *QUADSMOOTH_PVPYTHON &&
    SystemTools::FileIsExecutable(QUADSMOOTH_PVPYTHON))
  {
    env.emplace_back(std::string("QUADSMOOTH_PVPYTHON=") + QUADSMOOTH_PVPYTHON);
  }
  return env;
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

// Runs argv with env, stdout and stderr in logPath; returns the exit status or -1.
int Run(const std::vector<std::string>& argv, const std::vector<std::string>& env,
  const std::string& logPath, std::string& error)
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
  auto pointers = [](const std::vector<std::string>& strings) {
    std::vector<char*> out;
    for (const auto& s : strings)
    {
      out.push_back(const_cast<char*>(s.c_str()));
    }
    out.push_back(nullptr);
    return out;
  };
  std::vector<char*> args = pointers(argv);
  std::vector<char*> envp = pointers(env);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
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
  const std::string runner = FindRunner();
  if (runner.empty())
  {
    error = std::string("the figure scripts ") + RunnerName + " and " + ScriptName +
      " are not in share/quadsmooth next to this quadsmooth (pass --no-figures to skip figures)";
    return false;
  }
  // The runner picks pvpython and the display (xvfb-run, with its retries); see there.
  const std::string logPath = folder + "/" + LogName;
  const int code = Run({ "/bin/sh", runner, folder }, RunnerEnvironment(), logPath, error);
  if (code < 0)
  {
    return false;
  }
  if (code == MissingToolStatus)
  {
    error = LastLine(logPath);
    if (!error.empty())
    {
      return false;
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
