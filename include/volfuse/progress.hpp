// Progress reporting for long work (loading big files, the reference renderer).
// A Progress is a callback taking a fraction in [0, 1]; an empty one does nothing.
// terminal_progress() returns one that draws a bar on stderr when stderr is a terminal
// and does nothing otherwise.
#pragma once

#include <functional>
#include <string>

namespace volfuse {

using Progress = std::function<void(double fraction)>;

Progress terminal_progress(const std::string& label);

} // namespace volfuse
