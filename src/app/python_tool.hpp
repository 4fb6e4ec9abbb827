#pragma once
// The plots are Python tools (tools/*.py, Debian's python3 with matplotlib): a command runs one after its
// outputs are complete, and a plot that fails is a warning, never a lost result.
#include <string>
#include <vector>

namespace sphflume::app {

// Runs tools/<script> with the arguments under SPHFLUME_PYTHON, /usr/bin/python3 or python3; false (with a
// warning naming the command and `what_is_complete` on stderr) when it fails.
bool run_python_tool(const std::string& script, const std::vector<std::string>& args, const std::string& what_is_complete);

}  // namespace sphflume::app
