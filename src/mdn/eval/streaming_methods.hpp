// The methods of a streaming evaluation (`mdn eval --streaming L`, rotations or keypoints): each
// run as its stream at the table's lookahead.
//
// Contract. `at_lookahead` gives a method that takes a `lookahead` parameter and does not set one
// the table's; `make_at_lookahead` makes it from `registry` and refuses, as an InputError, a
// method that does not stream or reads further ahead than `lookahead`. A lookahead below 0 is the
// offline evaluation: the spec as it is, any method.
#pragma once

#include <memory>

#include "mdn/denoise/registry.hpp"

namespace mdn {

MethodSpec at_lookahead(MethodSpec spec, const MethodInfo& info, int lookahead);
std::unique_ptr<const Method> make_at_lookahead(const MethodRegistry& registry, const MethodSpec& spec, const MethodInfo& info, int lookahead,
                                                const MethodContext& context);

}  // namespace mdn
