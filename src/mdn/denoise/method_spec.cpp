#include "mdn/denoise/method_spec.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mdn {

MethodSpec MethodSpec::parse(const std::string& text) {
  MethodSpec s;
  size_t p = text.find(':');
  s.name = text.substr(0, p);
  if (s.name.empty()) throw std::invalid_argument("empty method name in '" + text + "'");
  while (p != std::string::npos) {
    const size_t q = text.find(':', p + 1);
    const std::string kv = text.substr(p + 1, q == std::string::npos ? std::string::npos : q - p - 1);
    const size_t eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("method '" + s.name + "': expected key=value, found '" + kv + "'");
    s.params.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    p = q;
  }
  return s;
}

std::string MethodSpec::text() const {
  std::string t = name;
  for (const auto& [k, v] : params) t += ":" + k + "=" + v;
  return t;
}

bool MethodSpec::has(const std::string& key) const {
  return std::any_of(params.begin(), params.end(), [&](const auto& kv) { return kv.first == key; });
}

std::string MethodSpec::string(const std::string& key, const std::string& fallback) const {
  for (const auto& [k, v] : params)
    if (k == key) return v;
  return fallback;
}

double MethodSpec::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  const std::string v = string(key, "");
  size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || !std::isfinite(d)) throw std::invalid_argument("method '" + name + "': " + key + " must be a number, found '" + v + "'");
  return d;
}

int MethodSpec::integer(const std::string& key, int fallback) const {
  const double d = number(key, fallback);
  if (d != std::floor(d) || std::abs(d) > 1e9) throw std::invalid_argument("method '" + name + "': " + key + " must be an integer");
  return static_cast<int>(d);
}

void MethodSpec::only(const std::vector<std::string>& allowed) const {
  for (const auto& [k, v] : params)
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw std::invalid_argument("method '" + name + "' has no parameter '" + k + "'" + (list.empty() ? "" : " (it takes " + list + ")"));
    }
}

std::vector<std::string> split_methods(const std::string& list) {
  std::vector<std::string> out;
  size_t p = 0;
  while (p <= list.size()) {
    const size_t q = list.find(',', p);
    const std::string item = list.substr(p, q == std::string::npos ? std::string::npos : q - p);
    if (!item.empty()) out.push_back(item);
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}

}  // namespace mdn
