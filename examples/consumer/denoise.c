/* denoise_c IN OUT [METHOD]: `mdn denoise` through the C API (README "C"). */
#include <mdn/mdn.h>
#include <stdio.h>

int main(int argc, char** argv) {
  if (argc < 3) return fprintf(stderr, "usage: denoise_c IN OUT [METHOD]\n"), 2;
  mdn_library* lib = NULL; mdn_clip *in = NULL, *out = NULL; mdn_denoiser* d = NULL;
  char method[256];
  mdn_status s = mdn_library_open(NULL, &lib);
  if (!s) s = mdn_clip_read(argv[1], &in);
  if (!s && argc > 3) snprintf(method, sizeof method, "%s", argv[3]);
  else if (!s) s = mdn_default_method(lib, in, method, sizeof method, NULL);
  if (!s) s = mdn_denoiser_create(lib, method, &d);
  if (!s) s = mdn_denoise_clip(d, in, &out);
  if (!s) s = mdn_clip_write(out, argv[2]);
  if (s) fprintf(stderr, "%s\n", mdn_last_error());
  else printf("%s: denoised by %s\n", argv[2], method);
  mdn_clip_free(out), mdn_clip_free(in), mdn_denoiser_free(d), mdn_library_free(lib);
  return s;
}
