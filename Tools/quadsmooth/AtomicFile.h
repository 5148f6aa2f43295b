// All-or-nothing, durable file creation: write to a temporary file in the destination's
// folder, flush it to disk (fsync), rename it over the destination, flush the folder.
//
// rename() within one file system is atomic, so a reader of OUTPUT (or of the metrics file)
// sees either the old file / no file, or the complete new one - never a half-written mesh
// from a failed or interrupted run. The temporary lives in the destination folder (not /tmp)
// so the rename never crosses file systems. The fsync of the file before the rename and of
// the folder after it make the new name point at the whole new file after a power cut too:
// without them the rename may reach the disk before the data, or not at all.
//
// Several files are committed together (CommitAll): all of them or none, also when SIGINT,
// SIGTERM or SIGHUP arrives at any moment of the commit (the signal handler rolls back what
// is not yet complete, or keeps what is).
#ifndef quadsmooth_AtomicFile_h
#define quadsmooth_AtomicFile_h

#include <string>
#include <vector>

namespace quadsmooth
{

class AtomicFile
{
public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /** Removes the temporary file unless it was committed. */
  ~AtomicFile();

  /**
   * Creates an empty, uniquely named temporary file ".NAME.quadsmooth-XXXXXX.EXT" next to
   * finalPath. Doing this before the (possibly long) smoothing makes an unwritable output
   * fail fast. On failure returns false with a one-line reason in error.
   */
  bool Create(const std::string& finalPath, std::string& error);

  /** Where the content must be written before Commit(). */
  const std::string& TempPath() const { return this->Temp; }
  const std::string& FinalPath() const { return this->Final; }

  /** CommitAll of this file alone. */
  bool Commit(std::string& error);

  /** Deletes the temporary file (no-op if already committed or discarded). */
  void Discard();

private:
  friend bool CommitAll(
    const std::vector<AtomicFile*>& files, std::string& error, std::size_t& failed);
  std::string Temp;
  std::string Final;
  int Slot = -1; // the temporary's entry in the signal-cleanup registry
};

/**
 * Puts every file's temporary in place, durably, or none: each temporary is flushed to disk,
 * then (when there are several) what each destination held is kept under a second name (a
 * hard link), each temporary renamed over its destination, the folders flushed, and only then
 * the kept files dropped. If any step fails, or a signal arrives before the folders are
 * flushed, every destination gets back what it held (or is removed if it held nothing) and
 * the temporaries are deleted; a signal after that keeps the new files. On failure returns
 * false with a one-line reason in error and the index of the file it concerns in `failed`.
 */
bool CommitAll(const std::vector<AtomicFile*>& files, std::string& error, std::size_t& failed);

/** Writes text into target's temporary file (does not commit). */
bool WriteText(const std::string& text, const AtomicFile& target, std::string& error);

/** Create + WriteText + Commit: path holds text afterwards, or is left as it was. */
bool WriteTextFile(const std::string& path, const std::string& text, std::string& error);

} // namespace quadsmooth

#endif
