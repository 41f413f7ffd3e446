#pragma once
// The parts of a targeting request that titan-client builds from its command line.

#include <string>
#include <vector>

#include "titan.h"

namespace titan::client {

//! A client id unique on this machine and unlikely to repeat: "<host>-<pid>-<8 hex digits>".
std::string NewClientId();

//! The rows of a wind file (CSV or TEXT:LIST sounding, detected by content) in SI, checked by
//! the same rules as the server's; a calm profile (two rows of speed 0) when `path` is empty.
//! Throws std::invalid_argument naming the file and the rule broken.
std::vector<titan::WindRow> WindRowsFromFile(const std::string& path);

//! Control seeds from "NAME=VALUE,NAME=VALUE" (empty: none); throws std::invalid_argument
//! naming the item that is not NAME=VALUE or whose value is not a number.
std::vector<titan::ControlSeed> ParseSeeds(const std::string& text);

//! Control seeds from a JSON file {"controls": {name: value}} (values in each control's own
//! unit, the mission file's; the format titan-top optimize --seeds reads), in the file's order.
//! Throws std::invalid_argument naming the file and what is wrong (not that shape, a value that
//! is not a number). The names and bounds are checked by the server.
std::vector<titan::ControlSeed> ReadSeedsFile(const std::string& path);

//! The --seeds argument: a seeds file (a name ending in .json, or an existing file) or a
//! NAME=VALUE list.
std::vector<titan::ControlSeed> SeedsFromArgument(const std::string& argument);

}  // namespace titan::client
