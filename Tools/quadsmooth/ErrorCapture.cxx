#include "ErrorCapture.h"

#include "vtkLogger.h"
#include "vtkObject.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkSmartPointer.h"

#include <cctype>
#include <sstream>

namespace quadsmooth
{
namespace
{

bool StartsWith(const std::string& s, const char* prefix)
{
  return s.compare(0, std::char_traits<char>::length(prefix), prefix) == 0;
}

std::string Trim(const std::string& s)
{
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
  {
    ++b;
  }
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
  {
    --e;
  }
  return s.substr(b, e - b);
}

// "vtkFoo (0x1234abcd): rest" -> "rest". Also accepts "(nullptr): " and "(nil)" pointers.
std::string StripObjectPrefix(const std::string& line)
{
  std::size_t i = 0;
  while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_'))
  {
    ++i;
  }
  if (i < line.size() && line[i] == ' ')
  {
    ++i;
  }
  if (i >= line.size() || line[i] != '(')
  {
    return line;
  }
  const std::size_t close = line.find("): ", i);
  if (close == std::string::npos)
  {
    return line;
  }
  const std::string inside = line.substr(i + 1, close - i - 1);
  const bool pointerLike =
    inside == "nullptr" || inside == "nil" || StartsWith(inside, "0x") || inside.empty();
  return pointerLike ? line.substr(close + 3) : line;
}

/** An output window that prints nothing and hands every message to an ErrorCapture. */
class SilentOutputWindow : public vtkOutputWindow
{
public:
  static SilentOutputWindow* New();
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow);

  void DisplayText(const char*) override {} // plain text (e.g. PrintSelf) is not diagnostics
  void DisplayErrorText(const char* text) override { this->Forward(vtkCommand::ErrorEvent, text); }
  void DisplayWarningText(const char* text) override
  {
    this->Forward(vtkCommand::WarningEvent, text);
  }
  void DisplayGenericWarningText(const char* text) override
  {
    this->Forward(vtkCommand::WarningEvent, text);
  }
  void DisplayDebugText(const char*) override {}

  vtkSmartPointer<ErrorCapture> Capture = vtkSmartPointer<ErrorCapture>::New();

protected:
  SilentOutputWindow() = default;
  ~SilentOutputWindow() override = default;

private:
  void Forward(unsigned long eventId, const char* text)
  {
    this->Capture->Execute(nullptr, eventId, const_cast<char*>(text ? text : ""));
  }
};
vtkStandardNewMacro(SilentOutputWindow);

} // namespace

std::string CleanVtkMessage(const std::string& raw)
{
  std::istringstream in(raw);
  std::string line;
  std::string joined;
  while (std::getline(in, line))
  {
    line = Trim(line);
    if (line.empty())
    {
      continue;
    }
    // Header line of the standard macros: "ERROR: In file.cxx, line 12".
    if ((StartsWith(line, "ERROR: In ") || StartsWith(line, "Warning: In ") ||
          StartsWith(line, "Generic Warning: In ") || StartsWith(line, "Debug: In ")) &&
      line.find(", line ") != std::string::npos)
    {
      continue;
    }
    line = Trim(StripObjectPrefix(line));
    if (line.empty())
    {
      continue;
    }
    if (!joined.empty())
    {
      joined += ' ';
    }
    joined += line;
  }
  return joined;
}

vtkStandardNewMacro(ErrorCapture);

void ErrorCapture::Observe(vtkObject* obj)
{
  if (obj)
  {
    obj->AddObserver(vtkCommand::ErrorEvent, this);
    obj->AddObserver(vtkCommand::WarningEvent, this);
  }
}

void ErrorCapture::Execute(vtkObject*, unsigned long eventId, void* callData)
{
  const std::string text =
    CleanVtkMessage(callData ? static_cast<const char*>(callData) : std::string());
  std::lock_guard<std::mutex> lock(this->Mutex);
  if (eventId == vtkCommand::ErrorEvent)
  {
    // An error with no text is still an error; keep a placeholder so HasError() is true.
    this->Errors.push_back(text.empty() ? std::string("unspecified VTK error") : text);
  }
  else if (eventId == vtkCommand::WarningEvent && !text.empty())
  {
    this->WarningMessages.push_back(text);
  }
}

bool ErrorCapture::HasError() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return !this->Errors.empty();
}

std::string ErrorCapture::FirstError() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Errors.empty() ? std::string() : this->Errors.front();
}

std::vector<std::string> ErrorCapture::Warnings() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->WarningMessages;
}

void ErrorCapture::Clear()
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  this->Errors.clear();
  this->WarningMessages.clear();
}

ErrorCapture* InstallSilentOutputWindow()
{
  // Kept alive for the whole run; the output-window singleton also holds a reference.
  static vtkSmartPointer<SilentOutputWindow> window;
  if (!window)
  {
    window = vtkSmartPointer<SilentOutputWindow>::New();
    vtkOutputWindow::SetInstance(window);
    // VTK also echoes error/warning macros through vtkLogger (loguru) to stderr.
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  return window->Capture;
}

} // namespace quadsmooth
