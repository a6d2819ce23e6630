// The shipped contact detector (models/contact-detector.json) on noisy windows of the validation
// splits (the protocol's sigma 0.1): it agrees with the thresholds' detection on the clean windows
// far better than the thresholds do on the noisy ones. A retrained detector that does worse fails.
#include <gtest/gtest.h>

#include "mdn/eval/evaluation.hpp"
#include "mdn/eval/protocol.hpp"
#include "mdn/feet/contacts.hpp"
#include "support/test_support.hpp"

using namespace mdn;

namespace {

struct Agreements {
  double learned = 0, thresholds = 0;
};

Agreements on_validation(const std::string& folder) {
  const SplitClips clips = load_split_clips(folder, true, true);
  WindowSetSpec spec;
  spec.windows = 40;
  spec.noise.space = evaluation_noise_space(clips, "auto");
  const WindowSet set = build_window_set(clips.validation, clips.joints, spec);
  ContactAgreement learned, thresholds;
  ContactOptions rule;
  rule.learned = false;
  for (const EvalWindow& w : set.windows) {
    Motion noisy = w.clean_motion;
    set_body_pose(noisy, set.joints, w.noisy);
    learned.add(compare_contacts(detect_contacts(noisy, set.feet), w.clean_contacts));
    thresholds.add(compare_contacts(detect_contacts(noisy, set.feet, rule), w.clean_contacts));
  }
  return {learned.agreement(), thresholds.agreement()};
}

}  // namespace

TEST(ShippedContactDetector, AgreesWithTheCleanContactsOnNoisyValidationWindows) {
  MDN_REQUIRE_DATA(data);
  ASSERT_NE(shipped_contact_net(), nullptr) << "models/contact-detector.json is not there";
  const Agreements bandai = on_validation(data + "/bandai"), cmu = on_validation(data + "/cmu");
  EXPECT_GE(bandai.learned, 0.95);
  EXPECT_GE(bandai.learned, bandai.thresholds + 0.03);
  EXPECT_GE(cmu.learned, 0.94);
  EXPECT_GE(cmu.learned, cmu.thresholds + 0.03);
}
