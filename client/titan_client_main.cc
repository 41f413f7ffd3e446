// titan-client: the thin client of the targeting service (docs/protocol.md).
// Exit codes: 0 converged or simulated (status: servers found; cancel: cancelled), 1 not
// converged, infeasible or failed, 2 bad input or rejected, 3 no server or a timeout,
// 4 cancelled.

#include <iostream>
#include <string>

#include "client/client_commands.h"
#include "client/plot_command.h"
#include "common/util/command_line.h"

namespace {

constexpr const char* kUsage =
    "Usage: titan-client COMMAND [OPTIONS]\n"
    "\n"
    "Thin client of titan-server over DDS (settings from FASTRTPS_DEFAULT_PROFILES_FILE).\n"
    "\n"
    "Commands:\n"
    "  status       list the servers announcing themselves, with their missions and load\n"
    "  simulate     fly a mission on the least loaded server (or --server) with a wind file:\n"
    "               progress while it runs, then the events, injection conditions, margin and\n"
    "               loads (--json: the result as JSON; --out FILE: the full result JSON)\n"
    "  optimize     maximise the stage II propellant margin of a mission over its targeting\n"
    "               controls on a server (SQP, finite differences): progress per iteration\n"
    "               (iteration, margin, violation, time), then the controls, the constraints\n"
    "               met or violated, events, injection conditions and margin; --seeds FILE.json\n"
    "               ({\"controls\": {name: value}}, titan-top's format) or NAME=VALUE,...\n"
    "  cancel ID    cancel a request: a queued one is removed and answered CANCELLED, a\n"
    "               running optimisation stops (CANCELLED); a running simulation finishes\n"
    "  latency      time --count simulate round trips from one participant and print the\n"
    "               service's overhead (round trip minus the server's computation) and the\n"
    "               time to the first progress message (--optimize: optimisation requests,\n"
    "               with the time to the first iteration's progress)\n"
    "  plot KIND    draw a figure (PNG and SVG, gnuplot) from files this client wrote: time\n"
    "               histories (--history-csv, --out), optimisation progress; no server needed\n"
    "               ('titan-client plot --help')\n"
    "\n"
    "Wind files (--wind): the project's CSV (data/winds/*.csv) or a University of Wyoming\n"
    "TEXT:LIST upper-air sounding, detected by content (docs/protocol.md). No --wind: calm.\n"
    "Progress goes to stderr: a line redrawn in place on a terminal, else one JSON object per\n"
    "line. Interrupting a waiting simulate or optimize sends a cancel (an optimisation stops;\n"
    "an optimisation is also cancelled when its client goes away).\n"
    "\n"
    "Exit codes: 0 converged or simulated (status: a server answered; cancel: cancelled),\n"
    "1 not converged, infeasible or failed, 2 bad input or rejected, 3 no server or a\n"
    "timeout, 4 cancelled.\n"
    "\n"
    "Options:\n";

}  // namespace

int main(int argc, char** argv) {
  try {
    // plot has its own options and needs no DDS.
    if (argc > 1 && std::string(argv[1]) == "plot")
      return titan::client::RunPlot(argc, argv, false);
    const titan::util::CommandLine cl(
        argc, argv, 1,
        {{"domain", true, "DDS domain id, 0..232 (default: $TITAN_DDS_DOMAIN or 0)", "ID"},
         {"timeout", true, "seconds to wait for a server (default: 5 status/cancel, 10 others)",
          "S"},
         {"mission", true, "mission name on the server (default: titan4)", "NAME"},
         {"wind", true, "wind file, CSV or TEXT:LIST sounding (default: calm)", "FILE"},
         {"model", true, "6dof or 3dof (default: 6dof)", "MODEL"},
         {"history-interval", true, "time history every S seconds of flight (default: none)", "S"},
         {"out", true, "write the full result JSON to this file", "FILE"},
         {"history-csv", true, "write the time history (with --history-interval) to this CSV file",
          "FILE"},
         {"server", true, "server id to send to (default: the least loaded)", "ID"},
         {"json", false, "print the result as one JSON object instead of the report", ""},
         {"wait", true, "give up after S seconds without a result (default: wait)", "S"},
         {"count", true, "latency: requests to time (default: 20; 3 with --optimize)", "N"},
         {"seeds", true,
          "control seeds: FILE.json {\"controls\": {name: value}} or NAME=VALUE,... (each "
          "control's unit)",
          "FILE|LIST"},
         {"max-iterations", true, "optimize: iteration limit (default: the server's, 50)", "N"},
         {"max-time", true, "optimize: time limit in seconds (default: none)", "S"},
         {"tolerance", true,
          "optimize: relative change of the margin that ends the solve (default: the "
          "server's, 1e-8)",
          "X"},
         {"gradients", true,
          "optimize: nave (the variational pass), or central or forward differences (default: "
          "the server's: nave, central for a 3-DOF problem of the classical form; latency: "
          "central)",
          "NAME"},
         {"optimize", false, "latency: time optimisation requests (with --max-iterations)", ""},
         {"request-id", true,
          "request id (default: <client id>-1); re-sending an id with the "
          "same --client-id is answered from the existing job",
          "ID"},
         {"client-id", true, "client id (default: host-pid-random)", "ID"},
         {"help", false, "show this help", ""},
         {"version", false, "print the version", ""}});
    if (cl.Has("help")) {
      std::cout << kUsage << cl.OptionsHelp();
      return 0;
    }
    if (cl.Has("version")) {
      std::cout << "titan-client " << TITAN_VERSION << "\n";
      return 0;
    }
    if (cl.positional().empty()) {
      std::cerr << kUsage << cl.OptionsHelp();
      return 2;
    }
    const std::string& command = cl.positional().front();
    if (command == "status" && cl.positional().size() == 1) return titan::client::RunStatus(cl);
    if (command == "simulate") return titan::client::RunSubmit(cl, false);
    if (command == "optimize") return titan::client::RunSubmit(cl, true);
    if (command == "cancel") return titan::client::RunCancel(cl);
    if (command == "latency") return titan::client::RunLatency(cl);
    std::cerr << "titan-client: unknown command '" << command << "' (see --help)\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "titan-client: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "titan-client: error: " << e.what() << "\n";
    return 1;
  }
}
