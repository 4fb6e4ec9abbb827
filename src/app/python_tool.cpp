#include "app/python_tool.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

#ifndef SPHFLUME_TOOLS_DIR
#define SPHFLUME_TOOLS_DIR "tools"
#endif

namespace sphflume::app {

bool run_python_tool(const std::string& script, const std::vector<std::string>& args, const std::string& what_is_complete) {
  const char* py = std::getenv("SPHFLUME_PYTHON");
  const std::string python = py ? py : (std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3");
  std::string cmd = python + " '" SPHFLUME_TOOLS_DIR "/" + script + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  if (std::system(cmd.c_str()) == 0) return true;
  std::cerr << "warning: the plot failed (" << cmd << "); " << what_is_complete << "\n";
  return false;
}

}  // namespace sphflume::app
