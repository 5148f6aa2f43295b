// The filter's error as the tool's one line: a mesh the filter rejects is the mesh's fault, but
// running out of memory or an internal failure is not, and is not said to be.
#ifndef quadsmooth_FilterErrors_h
#define quadsmooth_FilterErrors_h

#include <string>

namespace quadsmooth
{

/**
 * `filterError` is vtkElasticQuadSmoother's message without its object prefix. Its exception
 * barrier reports "out of memory while STAGE (N points, M cells); the output is empty" and
 * "failed while STAGE: ..." (ROBUSTNESS.md); every other message names what is wrong with
 * the mesh or the settings.
 */
std::string DescribeFilterError(const std::string& filterError);

} // namespace quadsmooth

#endif
