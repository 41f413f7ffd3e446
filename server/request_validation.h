#pragma once
// Validation of a targeting request before it is queued (docs/protocol.md, "Validation"). A
// request that breaks a rule is answered REJECTED at once with the message thrown here, which
// names the field (with its index for wind rows and seeds), the rule and the offending value.

#include <cstddef>
#include <string>

#include "server/job.h"
#include "server/mission_catalog.h"
#include "titan.h"

namespace titan::server {

//! Most wind rows a request may carry.
inline constexpr std::size_t kMaxWindRows = 2000;
//! Longest request id and client id accepted [characters].
inline constexpr std::size_t kMaxIdLength = 200;

//! Checks `request` against the rules and the server's missions and returns the job to run.
//! Throws std::invalid_argument with the message of the first rule broken. The caller has
//! already skipped requests addressed to another server (a non-empty target_server_id that is
//! not `server_id`); an empty target_server_id is rejected here.
Job ValidateRequest(const titan::TargetingRequest& request, const MissionCatalog& missions,
                    const std::string& server_id);

}  // namespace titan::server
