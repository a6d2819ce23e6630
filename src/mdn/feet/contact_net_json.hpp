// The contact detector from JSON already parsed (feet/contact_net.hpp's file format), for code
// that keeps the JSON too: `mdn train-contacts --ensemble` keeps its members' records without
// reading their files twice. Kept out of contact_net.hpp, which public headers reach, so that
// they do not include nlohmann.
//
// Contract. `read_contact_net_json` opens and parses the file (InputError naming it where it
// cannot be opened or is not JSON); `contact_net_from_json` reads `j` as read_contact_net reads a
// file and throws InputError naming `path` on the same faults. read_contact_net is the two.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "mdn/feet/contact_net.hpp"

namespace mdn {

nlohmann::json read_contact_net_json(const std::string& path);
ContactNet contact_net_from_json(const nlohmann::json& j, const std::string& path);

}  // namespace mdn
