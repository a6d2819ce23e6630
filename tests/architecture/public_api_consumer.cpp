// A program that uses mdn the way an outside one would: one include (<mdn/mdn.hpp>) and one
// library (mdn_core). It reads a clip from a file, makes methods from their strings, denoises the
// clip offline and as a stream, and meets an error. Exit 0 when every check holds.
#include <mdn/mdn.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace {
int failures = 0;
void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "public API: %s\n", what);
    ++failures;
  }
}
}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ".";
  const std::string path = dir + "/consumer_take.bvh";
  {
    std::ofstream f(path);
    f << "HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         " JOINT knee\n {\n  OFFSET 0 -40 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n  }\n }\n}\n"
         "MOTION\nFrames: 40\nFrame Time: 0.0333333\n";
    for (int t = 0; t < 40; ++t) f << 0.5 * t << " 90 0 0 0 0 " << 30 * std::sin(0.2 * t) + ((t % 2) ? 2 : -2) << " 0 0\n";
  }
  mdn::MethodRegistry registry;  // no models folder: the classical methods
  mdn::register_classical_methods(registry);
  const mdn::Clip clip(mdn::read_motion(path));
  check(clip.kind() == mdn::ClipKind::Rotations && clip.num_frames() == 40, "the clip reads back as 40 frames of rotations");

  const auto gaussian = registry.make("gaussian:sigma=2");
  check(gaussian->requirements().check(clip.description()).empty(), "gaussian accepts the clip");
  const mdn::Clip smooth = mdn::denoise_clip(*gaussian, clip, {}, {}, path);
  const auto angle = [](const mdn::Clip& c, int f) { return mdn::quat_to_axis_angle(c.motion().rotation(f, 1)).norm(); };
  double rough_in = 0, rough_out = 0;
  for (int f = 1; f + 1 < 40; ++f) {
    rough_in += std::abs(angle(clip, f + 1) - 2 * angle(clip, f) + angle(clip, f - 1));
    rough_out += std::abs(angle(smooth, f + 1) - 2 * angle(smooth, f) + angle(smooth, f - 1));
  }
  check(rough_out < 0.5 * rough_in, "the knee's jitter is smoothed");

  const auto one_euro = registry.make("one-euro");
  mdn::TrackInfo info;
  info.kind = mdn::TrackKind::Coordinates;
  auto stream = one_euro->open_stream(info, 1);
  double estimate = 0;
  int ready = 0;
  for (int t = 0; t < 40; ++t) {
    const double x = std::sin(0.2 * t);
    ready += stream->push(&x, &estimate) ? 1 : 0;
  }
  check(ready == 40 && std::isfinite(estimate), "a causal stream hands out every frame at once");

  try {
    registry.make("gaussian:sigma=x");
    check(false, "a bad parameter is refused");
  } catch (const mdn::InputError& e) {
    check(std::string(e.what()).find("sigma must be a number") != std::string::npos, "the error says what is wrong");
  }
  std::remove(path.c_str());
  if (failures == 0) std::printf("public API: every check passed\n");
  return failures == 0 ? 0 : 1;
}
