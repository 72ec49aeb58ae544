#pragma once
// table2 and table3 differ only in their default scenarios: the program itself (common/tables.cpp)
// is compiled once, in an object library that both link (examples/CMakeLists.txt), instead of
// instantiating the experiment in each of them.

#include <string>
#include <vector>

namespace proxemics::examples {

/// Runs the scenarios of the command line (or `default_scenarios`) and prints the paper's numbers
/// beside ours under `title`; `name` is the program's name in its usage and messages.
int main_for(int argc, char** argv, const char* name,
             const std::vector<std::string>& default_scenarios, const char* title);

}  // namespace proxemics::examples
