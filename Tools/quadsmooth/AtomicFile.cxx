#include "AtomicFile.h"

#include <vtksys/SystemTools.hxx>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace quadsmooth
{
namespace
{

// Temporary files still pending, so an interrupted run (Ctrl-C, kill) removes them too.
// Plain arrays and sig_atomic_t flags because a signal handler may only touch such data.
constexpr int MaxPending = 4;
constexpr std::size_t MaxPathLength = 4096;
char PendingPaths[MaxPending][MaxPathLength];
volatile std::sig_atomic_t PendingUsed[MaxPending] = {};

extern "C" void RemovePendingAndDie(int sig)
{
  for (int i = 0; i < MaxPending; ++i)
  {
    if (PendingUsed[i])
    {
      ::unlink(PendingPaths[i]); // async-signal-safe
    }
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void InstallSignalCleanupOnce()
{
  static bool installed = false;
  if (!installed)
  {
    installed = true;
    for (int sig : { SIGINT, SIGTERM, SIGHUP })
    {
      std::signal(sig, RemovePendingAndDie);
    }
  }
}

int RegisterPending(const std::string& path)
{
  if (path.size() >= MaxPathLength)
  {
    return -1;
  }
  for (int i = 0; i < MaxPending; ++i)
  {
    if (!PendingUsed[i])
    {
      std::memcpy(PendingPaths[i], path.c_str(), path.size() + 1);
      PendingUsed[i] = 1;
      return i;
    }
  }
  return -1;
}

void UnregisterPending(int slot)
{
  if (slot >= 0 && slot < MaxPending)
  {
    PendingUsed[slot] = 0;
  }
}

std::string Describe(int err)
{
  return std::strerror(err);
}

} // namespace

AtomicFile::~AtomicFile()
{
  this->Discard();
  this->ForgetPrevious();
}

bool AtomicFile::Create(const std::string& finalPath, std::string& error)
{
  this->Discard();
  const std::string dir = vtksys::SystemTools::GetFilenamePath(finalPath); // "" for "out.vtp"
  const std::string name = vtksys::SystemTools::GetFilenameName(finalPath);
  if (name.empty())
  {
    error = "output path '" + finalPath + "' names a folder, not a file";
    return false;
  }
  if (vtksys::SystemTools::FileIsDirectory(finalPath))
  {
    error = "output path '" + finalPath + "' is a folder, not a file";
    return false;
  }

  // Keep the extension at the end so the temporary is recognisably the same kind of file.
  const std::size_t dot = name.find_last_of('.');
  const std::string ext = (dot == std::string::npos || dot == 0) ? std::string() : name.substr(dot);
  std::string pattern = (dir.empty() ? std::string() : dir + "/") + "." + name +
    ".quadsmooth-XXXXXX" + ext;
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  InstallSignalCleanupOnce();
  const int fd = ::mkstemps(buffer.data(), static_cast<int>(ext.size()));
  if (fd < 0)
  {
    const int err = errno;
    error = "cannot create '" + finalPath + "': " + Describe(err) +
      (err == ENOENT || err == ENOTDIR
        ? " (folder '" + (dir.empty() ? std::string(".") : dir) + "' " +
          (vtksys::SystemTools::FileExists(dir, true) ? "is a file" : "does not exist") + ")"
        : "");
    return false;
  }
  // mkstemps creates mode 0600; give the final file the usual permissions (0666 minus umask)
  // so smoothing a mesh does not make it private by surprise.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  this->Temp = buffer.data();
  this->Final = finalPath;
  this->Slot = RegisterPending(this->Temp);
  return true;
}

bool AtomicFile::Commit(std::string& error)
{
  if (this->Temp.empty())
  {
    error = "internal error: nothing to commit for '" + this->Final + "'";
    return false;
  }
  // Flush the data before the rename so a crash cannot leave a renamed but empty file.
  const int fd = ::open(this->Temp.c_str(), O_RDONLY);
  if (fd >= 0)
  {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(this->Temp.c_str(), this->Final.c_str()) != 0)
  {
    error = "cannot create '" + this->Final + "': " + Describe(errno);
    this->Discard();
    return false;
  }
  UnregisterPending(this->Slot);
  this->Slot = -1;
  this->Temp.clear();
  return true;
}

bool AtomicFile::CommitKeepingPrevious(std::string& error)
{
  this->ForgetPrevious();
  if (this->Temp.empty())
  {
    error = "internal error: nothing to commit for '" + this->Final + "'";
    return false;
  }
  // The temporary's name is unique in the folder (mkstemps), so is this one.
  const std::string previous = this->Temp + ".previous";
  if (::link(this->Final.c_str(), previous.c_str()) == 0)
  {
    this->Previous = previous;
    this->PreviousSlot = RegisterPending(previous);
  }
  else if (const int err = errno; err != ENOENT)
  {
    if (vtksys::SystemTools::FileIsDirectory(this->Final))
    {
      error = "output path '" + this->Final + "' is a folder, not a file";
      return false;
    }
    error = "cannot keep the previous '" + this->Final + "' while replacing it: " + Describe(err);
    return false;
  }
  if (!this->Commit(error))
  {
    this->ForgetPrevious();
    return false;
  }
  this->Undoable = true;
  return true;
}

bool AtomicFile::RestorePrevious(std::string& error)
{
  if (!this->Undoable)
  {
    error = "internal error: nothing to restore for '" + this->Final + "'";
    return false;
  }
  const bool restored = this->Previous.empty()
    ? ::unlink(this->Final.c_str()) == 0 || errno == ENOENT
    : std::rename(this->Previous.c_str(), this->Final.c_str()) == 0;
  if (const int err = errno; !restored)
  {
    error = "cannot restore the previous '" + this->Final + "': " + Describe(err);
    return false;
  }
  UnregisterPending(this->PreviousSlot);
  this->PreviousSlot = -1;
  this->Previous.clear();
  this->Undoable = false;
  return true;
}

void AtomicFile::ForgetPrevious()
{
  if (!this->Previous.empty())
  {
    ::unlink(this->Previous.c_str());
    this->Previous.clear();
  }
  UnregisterPending(this->PreviousSlot);
  this->PreviousSlot = -1;
  this->Undoable = false;
}

void AtomicFile::Discard()
{
  if (!this->Temp.empty())
  {
    ::unlink(this->Temp.c_str());
    this->Temp.clear();
  }
  UnregisterPending(this->Slot);
  this->Slot = -1;
}

bool WriteText(const std::string& text, const AtomicFile& target, std::string& error)
{
  std::ofstream out(target.TempPath(), std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out)
  {
    error = "cannot write '" + target.FinalPath() + "'";
    return false;
  }
  return true;
}

bool WriteTextFile(const std::string& path, const std::string& text, std::string& error)
{
  AtomicFile file;
  return file.Create(path, error) && WriteText(text, file, error) && file.Commit(error);
}

} // namespace quadsmooth
