#pragma once
// The subcommands of titan-top. Each parses its own options from argv[2..] and returns the
// process exit code (0 success, 1 failure of the job, 2 bad usage); errors are thrown.

namespace titan::client {

inline constexpr const char* kVersion = TITAN_VERSION;

int RunFitReport(int argc, const char* const* argv);
int RunAtmosphere(int argc, const char* const* argv);
int RunSimulate(int argc, const char* const* argv);
int RunAutopilot(int argc, const char* const* argv);
int RunOptimize(int argc, const char* const* argv);
int RunTable6(int argc, const char* const* argv);
//! dossier --out DIR: the validation report and its figures (client/dossier_command.cc).
int RunDossier(int argc, const char* const* argv);
//! partials: the stage 0 NAVE partials against central differences.
int RunPartials(int argc, const char* const* argv);
//! jacobian: the constraint Jacobian and margin gradient at one point, NAVE or differences.
int RunJacobian(int argc, const char* const* argv);

}  // namespace titan::client
