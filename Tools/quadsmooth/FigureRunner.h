// Running the pvpython script that renders compare's figures, as a child process.
//
// The runner compare_figures.sh (with compare_figures.py, render_figure.py and
// plot_tradeoff.py beside it) lives in share/quadsmooth next to bin/ of the build tree or of
// an installation; it picks pvpython and the display (xvfb-run when DISPLAY is unset, with
// retries). Its output goes to DIR/figures.log, so the terminal keeps the tool's one-line
// messages.
#ifndef quadsmooth_FigureRunner_h
#define quadsmooth_FigureRunner_h

#include <string>

namespace quadsmooth
{

/**
 * Renders the figures of a compare folder (which must hold metrics.json and the meshes).
 * On failure returns false with a one-line reason: pvpython or xvfb-run missing (the runner's
 * own message), the scripts not found, or the rendering failing (with the last line of its
 * log). Environment: QUADSMOOTH_PVPYTHON overrides the pvpython found at configure time; it
 * is passed to the runner (set to the configured one when the user gave none).
 */
bool RenderCompareFigures(const std::string& folder, std::string& error);

} // namespace quadsmooth

#endif
