// quadsmooth: smooth a quad mesh (planar or on a surface) with vtkElasticQuadSmoother from the command line.
// main only dispatches; parsing, I/O, smoothing and reporting each live in their own file.
#include "Application.h"
#include "CommandLine.h"
#include "Compare.h"

#include <exception>
#include <iostream>
#include <new>
#include <string>

namespace
{
int Dispatch(int argc, char* argv[])
{
  using namespace quadsmooth;
  const ParseResult parsed = ParseCommandLine(argc, argv);
  switch (parsed.What)
  {
    case ParseResult::ShowHelp:
      std::cout << UsageText();
      return ExitSuccess;
    case ParseResult::ShowVersion:
      std::cout << VersionText() << "\n";
      return ExitSuccess;
    case ParseResult::Error:
      PrintError(parsed.ErrorMessage);
      return ExitUsageError;
    case ParseResult::Run:
    default:
      return parsed.Opts.What == Command::Compare ? RunCompare(parsed.Opts)
                                                  : RunQuadsmooth(parsed.Opts);
  }
}
} // namespace

int main(int argc, char* argv[])
{
  // The smoother turns its own failures into messages; one in reading or writing a file (a
  // VTK reader's allocation) would otherwise end the tool with std::terminate and no word.
  // Unwinding to here removes the temporaries (AtomicFile's destructor).
  try
  {
    return Dispatch(argc, argv);
  }
  catch (const std::bad_alloc&)
  {
    quadsmooth::PrintError("not enough memory to read or write the mesh: free memory or run it "
                           "on a machine with more");
  }
  catch (const std::exception& exception)
  {
    quadsmooth::PrintError(std::string("internal error: ") + exception.what() +
      " (please report it with the input)");
  }
  return quadsmooth::ExitInputError;
}
