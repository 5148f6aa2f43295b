// Capturing VTK's diagnostics so quadsmooth can report them as its own one-line messages.
//
// VTK objects report problems through vtkErrorMacro / vtkWarningMacro. If the object has an
// observer for ErrorEvent / WarningEvent the message goes to the observer only; otherwise it
// goes to the global vtkOutputWindow (which prints multi-line text with file names and
// pointers). Both routes are captured here: an ErrorCapture observer on each object we drive
// (readers, the smoother, writers) and a silent output window for everything else, e.g. the
// XML parser inside a reader.
//
// Note: vtkObject::GlobalWarningDisplayOff() is NOT used: it also suppresses the events, so
// observers would never learn about the errors.
#ifndef quadsmooth_ErrorCapture_h
#define quadsmooth_ErrorCapture_h

#include "vtkCommand.h"

#include <mutex>
#include <string>
#include <vector>

class vtkObject;

namespace quadsmooth
{

/**
 * Turns a raw VTK message such as
 *   "ERROR: In vtkFoo.cxx, line 42\nvtkFoo (0x55d0c0ffee): Bad input\n\n"
 * into "Bad input": drops the "ERROR:/Warning: In FILE, line N" header and the
 * "ClassName (0x...): " object prefix, and joins what is left onto one line.
 */
std::string CleanVtkMessage(const std::string& raw);

/** Observer that records (cleaned) ErrorEvent and WarningEvent messages of the objects it watches. */
class ErrorCapture : public vtkCommand
{
public:
  static ErrorCapture* New();

  /** Watch ErrorEvent and WarningEvent of obj. */
  void Observe(vtkObject* obj);

  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

  bool HasError() const;
  /** The first error: later ones are usually consequences of it. */
  std::string FirstError() const;
  std::vector<std::string> Warnings() const;
  void Clear();

protected:
  ErrorCapture() = default;
  ~ErrorCapture() override = default;

private:
  // The smoother may warn from worker threads of its parallel sweep.
  mutable std::mutex Mutex;
  std::vector<std::string> Errors;
  std::vector<std::string> WarningMessages;
};

/**
 * Replaces VTK's global output window by a silent one that records messages instead of
 * printing them, and mutes vtkLogger's own stderr echo, so the only text on stderr is what
 * quadsmooth prints. Returns the recorder (owned by VTK's output-window singleton).
 */
ErrorCapture* InstallSilentOutputWindow();

} // namespace quadsmooth

#endif
