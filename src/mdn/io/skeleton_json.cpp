#include "mdn/io/skeleton_json.hpp"

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"

namespace mdn {

nlohmann::json skeleton_to_json(const Skeleton& s) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : s.joints()) {
    nlohmann::json ch = nlohmann::json::array();
    for (Channel c : j.channels) ch.push_back(channel_name(c));
    joints.push_back({{"name", j.name}, {"parent", j.parent}, {"offset", {j.offset.x(), j.offset.y(), j.offset.z()}}, {"channels", ch}});
  }
  nlohmann::json ends = nlohmann::json::array();
  for (const auto& e : s.end_sites()) ends.push_back({{"parent", e.parent}, {"offset", {e.offset.x(), e.offset.y(), e.offset.z()}}});
  return {{"joints", joints}, {"end_sites", ends}, {"unit_mm", s.unit_mm()}};
}

Skeleton skeleton_from_json(const nlohmann::json& j, const std::string& where) {
  try {
    std::vector<Joint> joints;
    for (const auto& jj : j.at("joints")) {
      Joint jt;
      jt.name = jj.at("name").get<std::string>();
      jt.parent = jj.at("parent").get<int>();
      const auto& o = jj.at("offset");
      if (!o.is_array() || o.size() != 3) throw InputError(where, "joint offset must have 3 numbers");
      jt.offset = Vec3(o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
      for (const auto& c : jj.at("channels")) {
        auto ch = parse_channel(c.get<std::string>());
        if (!ch) throw InputError(where, "unknown channel '" + c.get<std::string>() + "'");
        jt.channels.push_back(*ch);
      }
      joints.push_back(jt);
    }
    std::vector<EndSite> ends;
    for (const auto& e : j.at("end_sites")) {
      const auto& o = e.at("offset");
      if (!o.is_array() || o.size() != 3) throw InputError(where, "End Site offset must have 3 numbers");
      ends.push_back({e.at("parent").get<int>(), Vec3(o[0].get<double>(), o[1].get<double>(), o[2].get<double>())});
    }
    return Skeleton(joints, ends, j.value("unit_mm", 0.0));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where, std::string("bad skeleton description: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(where, std::string("bad skeleton description: ") + e.what());
  }
}

nlohmann::json read_json_file(const std::string& path) {
  const std::string text = read_file(path, 256ull << 20);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
}

void write_json_file(const std::string& path, const nlohmann::json& j) { write_file_atomically(path, j.dump(1) + "\n"); }

}  // namespace mdn
