// denoise_cpp IN OUT [METHOD]: `mdn denoise` in a dozen lines of the C++ API (README "C++").
// MDN_MODELS_DIR: the installed models' folder, defined by find_package(mdn).
#include <mdn/mdn.hpp>
#ifdef WITH_LEARNED
#include <mdn/learned/register_learned.hpp>
#endif
#include <cstdio>

int main(int argc, char** argv) try {
  if (argc < 3) return std::fprintf(stderr, "usage: denoise_cpp IN OUT [METHOD]\n"), 2;
#ifdef WITH_LEARNED
  const mdn::MethodRegistry registry = mdn::standard_registry(MDN_MODELS_DIR);
#else
  mdn::MethodRegistry registry(MDN_MODELS_DIR);
  mdn::register_classical_methods(registry);
#endif
  const mdn::ClipFile in = mdn::read_clip(argv[1]);
  const std::string method = argc > 3 ? argv[3] : mdn::choose_default_method(registry, in.clip).method;
  const mdn::Clip out = mdn::denoise_clip(*registry.make(method), in.clip, {}, {}, argv[1]);
  mdn::write_clip(out, argv[2], in.source.get());
  std::printf("%s: %d frames denoised by %s\n", argv[2], out.num_frames(), method.c_str());
} catch (const mdn::InputError& e) {
  return std::fprintf(stderr, "%s\n", e.what()), 2;
}
