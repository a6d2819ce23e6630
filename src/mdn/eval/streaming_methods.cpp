#include "mdn/eval/streaming_methods.hpp"

#include <algorithm>
#include <string>

#include "mdn/io/input_error.hpp"

namespace mdn {

MethodSpec at_lookahead(MethodSpec spec, const MethodInfo& info, int lookahead) {
  const auto has = [](const auto& list) { return std::any_of(list.begin(), list.end(), [](const auto& kv) { return kv.first == "lookahead"; }); };
  if (lookahead >= 0 && !has(spec.params) && has(info.parameters)) spec.params.emplace_back("lookahead", std::to_string(lookahead));
  return spec;
}

std::unique_ptr<const Method> make_at_lookahead(const MethodRegistry& registry, const MethodSpec& spec, const MethodInfo& info, int lookahead,
                                                const MethodContext& context) {
  auto d = registry.make(at_lookahead(spec, info, lookahead), context);
  if (lookahead < 0) return d;
  if (!d->requirements().streams()) throw InputError("--streaming", d->name() + " does not stream: it needs the whole window at once");
  if (d->requirements().lookahead > lookahead)
    throw InputError("--lookahead", d->name() + " reads " + std::to_string(d->requirements().lookahead) + " frames ahead, more than " + std::to_string(lookahead));
  return d;
}

}  // namespace mdn
