#include "AtomicFile.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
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

// What an interrupted run (Ctrl-C, kill) must undo, in plain arrays and sig_atomic_t flags
// because a signal handler may only touch such data and call async-signal-safe functions
// (unlink, rename). An entry is written whole before its kind is set, and freed by setting
// its kind back to Free.
enum EntryKind : int
{
  Free = 0,
  /// A temporary: removed.
  Temporary,
  /// A destination whose previous content is kept under Path: put back over Target (a
  /// no-op when the rename has not happened yet: both names are then one file) unless the
  /// commit is complete, then the kept name is dropped.
  KeptPrevious,
  /// A destination that held nothing: Target is removed unless the commit is complete.
  HeldNothing,
};
constexpr int MaxPending = 8;
constexpr std::size_t MaxPathLength = 4096;
char PendingPaths[MaxPending][MaxPathLength];
char PendingTargets[MaxPending][MaxPathLength];
volatile std::sig_atomic_t PendingKinds[MaxPending] = {};
/// Set once every destination of a CommitAll is in place and flushed: from then on a signal
/// keeps the new files.
volatile std::sig_atomic_t CommitComplete = 0;

// Undoes (or, after the commit point, completes) entry i; async-signal-safe.
void Settle(int i)
{
  switch (PendingKinds[i])
  {
    case Temporary:
      ::unlink(PendingPaths[i]);
      break;
    case KeptPrevious:
      if (!CommitComplete)
      {
        ::rename(PendingPaths[i], PendingTargets[i]);
      }
      ::unlink(PendingPaths[i]); // gone if renamed; the second name if the rename did nothing
      break;
    case HeldNothing:
      if (!CommitComplete)
      {
        ::unlink(PendingTargets[i]);
      }
      break;
    default:
      break;
  }
}

extern "C" void SettlePendingAndDie(int sig)
{
  for (int i = 0; i < MaxPending; ++i)
  {
    Settle(i);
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
      std::signal(sig, SettlePendingAndDie);
    }
  }
}

// The entry's slot, or -1 when the registry is full or a path too long.
int Register(EntryKind kind, const std::string& path, const std::string& target = {})
{
  if (path.size() >= MaxPathLength || target.size() >= MaxPathLength)
  {
    return -1;
  }
  for (int i = 0; i < MaxPending; ++i)
  {
    if (PendingKinds[i] == Free)
    {
      std::memcpy(PendingPaths[i], path.c_str(), path.size() + 1);
      std::memcpy(PendingTargets[i], target.c_str(), target.size() + 1);
      PendingKinds[i] = kind; // published last
      return i;
    }
  }
  return -1;
}

void Unregister(int slot)
{
  if (slot >= 0 && slot < MaxPending)
  {
    PendingKinds[slot] = Free;
  }
}

std::string Describe(int err)
{
  return std::strerror(err);
}

std::string FolderOf(const std::string& path)
{
  const std::string dir = vtksys::SystemTools::GetFilenamePath(path); // "" for "out.vtp"
  return dir.empty() ? std::string(".") : dir;
}

// fsync of the file or folder at `path`; "" or why not. A folder on a file system that cannot
// flush folders (EINVAL) is not an error: nothing more can be done there.
std::string Flush(const std::string& path, bool folder)
{
  const int fd = ::open(path.c_str(), folder ? (O_RDONLY | O_DIRECTORY) : O_RDONLY);
  if (fd < 0)
  {
    return Describe(errno);
  }
  const int status = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  return status == 0 || (folder && err == EINVAL) ? std::string() : Describe(err);
}

// One destination of a CommitAll, from keeping its previous content to dropping it.
struct Destination
{
  AtomicFile* File = nullptr;
  int Slot = -1; // its KeptPrevious or HeldNothing entry
  std::string Previous;
};

// Puts back what every registered destination held, removes the temporaries; the folders are
// flushed again so that the rollback lasts too (best effort: there is no one left to tell).
void RollBack(std::vector<Destination>& destinations)
{
  for (Destination& destination : destinations)
  {
    Settle(destination.Slot);
    Unregister(destination.Slot);
    destination.Slot = -1;
    destination.File->Discard();
  }
  for (Destination& destination : destinations)
  {
    Flush(FolderOf(destination.File->FinalPath()), true);
  }
}

} // namespace

AtomicFile::~AtomicFile()
{
  this->Discard();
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
  this->Slot = Register(Temporary, this->Temp);
  return true;
}

bool AtomicFile::Commit(std::string& error)
{
  std::size_t failed = 0;
  return CommitAll({ this }, error, failed);
}

void AtomicFile::Discard()
{
  if (!this->Temp.empty())
  {
    ::unlink(this->Temp.c_str());
    this->Temp.clear();
  }
  Unregister(this->Slot);
  this->Slot = -1;
}

bool CommitAll(const std::vector<AtomicFile*>& files, std::string& error, std::size_t& failed)
{
  const auto fail = [&](std::size_t index, const std::string& message) {
    failed = index;
    error = message;
    for (AtomicFile* file : files)
    {
      file->Discard();
    }
    return false;
  };
  // 1. Every temporary's data on disk before any name changes.
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    if (files[i]->Temp.empty())
    {
      return fail(i, "internal error: nothing to commit for '" + files[i]->Final + "'");
    }
    if (const std::string why = Flush(files[i]->Temp, false); !why.empty())
    {
      return fail(i, "cannot write '" + files[i]->Final + "' to disk: " + why);
    }
  }
  // 2. Each destination's previous content kept, then the temporary renamed over it. One
  // file alone needs nothing kept: its rename is the whole commit.
  CommitComplete = 0;
  const bool several = files.size() > 1;
  std::vector<Destination> destinations;
  for (std::size_t i = 0; i < files.size(); ++i)
  {
    AtomicFile* file = files[i];
    Destination destination;
    destination.File = file;
    if (several)
    {
      // Registered before the link exists: undoing a link not yet made does nothing.
      destination.Previous = file->Temp + ".previous"; // unique: the temporary's name is
      destination.Slot = Register(KeptPrevious, destination.Previous, file->Final);
      if (destination.Slot < 0)
      {
        RollBack(destinations);
        return fail(i, "internal error: too many files to commit at once");
      }
      destinations.push_back(destination);
      if (::link(file->Final.c_str(), destination.Previous.c_str()) != 0)
      {
        const int err = errno;
        if (err != ENOENT)
        {
          RollBack(destinations);
          return fail(i,
            vtksys::SystemTools::FileIsDirectory(file->Final)
              ? "output path '" + file->Final + "' is a folder, not a file"
              : "cannot keep the previous '" + file->Final + "' while replacing it: " +
                Describe(err));
        }
        PendingKinds[destination.Slot] = HeldNothing; // one atomic store
      }
    }
    if (std::rename(file->Temp.c_str(), file->Final.c_str()) != 0)
    {
      const int err = errno;
      RollBack(destinations);
      return fail(i, "cannot create '" + file->Final + "': " + Describe(err));
    }
    Unregister(file->Slot); // renamed: no temporary left to remove
    file->Slot = -1;
    file->Temp.clear();
  }
  // 3. The new names on disk: each folder flushed once.
  std::vector<std::string> folders;
  for (AtomicFile* file : files)
  {
    const std::string folder = FolderOf(file->Final);
    if (std::find(folders.begin(), folders.end(), folder) == folders.end())
    {
      folders.push_back(folder);
    }
  }
  for (const std::string& folder : folders)
  {
    if (const std::string why = Flush(folder, true); !why.empty())
    {
      RollBack(destinations);
      return fail(0, "cannot flush folder '" + folder + "' to disk after writing '" +
          files[0]->Final + "': " + why);
    }
  }
  // 4. The commit point: from here a signal keeps the new files. The kept previous content
  // is dropped (a leftover name after a power cut would be a hidden file beside the output).
  CommitComplete = 1;
  for (Destination& destination : destinations)
  {
    Settle(destination.Slot);
    Unregister(destination.Slot);
  }
  CommitComplete = 0;
  for (const std::string& folder : folders)
  {
    if (several)
    {
      Flush(folder, true);
    }
  }
  return true;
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
