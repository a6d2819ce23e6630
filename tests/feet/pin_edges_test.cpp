// --keep-contacts at the edges of contacts, on the validation windows of both datasets (the
// protocol's sigma 0.1, a Gaussian filter as the method): pinning holds the feet and adds no
// accel error to the legs within 5 frames of a contact's start or end. Before the knee angle's
// change was smoothed over time (feet/keep_contacts.hpp), the two-bone IK bent a nearly straight
// leg within a few frames at every heel strike, and the pinned edges were 20-25% worse.
#include <gtest/gtest.h>

#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/protocol.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

void expect_pins_keep_the_edges(const std::string& folder) {
  SCOPED_TRACE(folder);
  const SplitClips clips = load_split_clips(folder, true, true);
  WindowSetSpec spec;
  spec.windows = 40;
  spec.noise.space = evaluation_noise_space(clips, "auto");
  const WindowSet set = build_window_set(clips.validation, clips.joints, spec);
  const auto gaussian = test::classical_registry().make("gaussian:sigma=1.75");
  MethodRunOptions pinned;
  pinned.keep_contacts = true;
  const MethodRow as_is = evaluate_method(*gaussian, set), held = evaluate_method(*gaussian, set, pinned);
  EXPECT_LT(held.feet.skate_mm, 0.1 * as_is.feet.skate_mm);
  EXPECT_LE(held.accel_contact_edges, as_is.accel_contact_edges);
  EXPECT_LE(held.mpjpe_mm, 1.03 * as_is.mpjpe_mm);
}

}  // namespace

TEST(KeepContacts, PinsAddNoAccelAtTheContactEdgesOfValidationWindows) {
  MDN_REQUIRE_DATA(data);
  expect_pins_keep_the_edges(data + "/bandai");
  expect_pins_keep_the_edges(data + "/cmu");
}
