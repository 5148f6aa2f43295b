// All-or-nothing file creation: write to a temporary file in the destination's folder, then
// rename it over the destination.
//
// rename() within one file system is atomic, so a reader of OUTPUT (or of the metrics file)
// sees either the old file / no file, or the complete new one - never a half-written mesh
// from a failed or interrupted run. The temporary lives in the destination folder (not /tmp)
// so the rename never crosses file systems.
#ifndef quadsmooth_AtomicFile_h
#define quadsmooth_AtomicFile_h

#include <string>

namespace quadsmooth
{

class AtomicFile
{
public:
  AtomicFile() = default;
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  /** Removes the temporary file unless Commit() succeeded. */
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

  /** Flushes the temporary to disk and renames it to the final path. */
  bool Commit(std::string& error);

  /**
   * Commit() that can be undone: what FinalPath() held before is kept (a hard link under a
   * temporary name next to it) until RestorePrevious() puts it back or ForgetPrevious() (or
   * the destructor) drops it. For a second file that must be committed too: if that fails,
   * this one is rolled back and neither changes.
   */
  bool CommitKeepingPrevious(std::string& error);

  /**
   * Undoes CommitKeepingPrevious(): the previous file is back under FinalPath(), or
   * FinalPath() is removed if nothing was there. False (with a reason) if it could not be.
   */
  bool RestorePrevious(std::string& error);

  /** Deletes the kept previous file (no-op if none). */
  void ForgetPrevious();

  /** Deletes the temporary file (no-op if already committed or discarded). */
  void Discard();

private:
  std::string Temp;
  std::string Final;
  int Slot = -1; // entry in the signal-cleanup registry
  ///@{
  /** After CommitKeepingPrevious(): the hard link to the previous file ("" if there was none). */
  bool Undoable = false;
  std::string Previous;
  int PreviousSlot = -1;
  ///@}
};

/** Writes text into target's temporary file (does not commit). */
bool WriteText(const std::string& text, const AtomicFile& target, std::string& error);

/** Create + WriteText + Commit: path holds text afterwards, or is left as it was. */
bool WriteTextFile(const std::string& path, const std::string& text, std::string& error);

} // namespace quadsmooth

#endif
