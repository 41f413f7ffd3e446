#pragma once
// `plot KIND [INPUT...]`, shared by titan-top (engine = true: without inputs the data come from
// titan::core flights, fits and optimisations) and titan-client (engine = false: from files
// only, no DDS). Returns the exit code (0 written, 2 bad arguments or input, thrown as
// std::invalid_argument; 1 a failed flight or gnuplot, thrown as std::runtime_error).

namespace titan::client {

//! argv[1] is "plot"; options from argv[2].
int RunPlot(int argc, const char* const* argv, bool engine);

}  // namespace titan::client
