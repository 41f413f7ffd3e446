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

}  // namespace titan::client
