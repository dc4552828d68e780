#pragma once
/// \file
/// Other programs the tool runs: `uvms plot` runs its matplotlib script, `uvms sweep --dask`
/// hands the campaign to the Python package (python -m uvms.campaign).

#include <string>
#include <vector>

namespace uvms::app {

/// Runs args[0] (looked up on PATH) with `args` and waits for it; its output is discarded with
/// `quiet`. Returns the exit code, or -1 if it could not be started or did not exit normally.
int run_process(const std::vector<std::string>& args, bool quiet);

/// Replaces this process with args[0] (looked up on PATH) run with `args`: its signals and exit
/// code are the tool's from then on. Returns only if it could not be started, throwing
/// std::runtime_error naming it.
[[noreturn]] void exec_process(const std::vector<std::string>& args);

/// The first of $UVMS_PYTHON, then `fallbacks`, that runs `python -c check` with exit code 0;
/// empty if none does. `tried` gets the list of those tried, for the error.
std::string find_python(const std::vector<std::string>& fallbacks, const std::string& check,
                        std::string& tried);

}  // namespace uvms::app
