/* The C API in plain C: every function of include/mdn/mdn.h, with good arguments and bad ones
 * (NULL handles and pointers, wrong sizes, a corrupt file, a bad method string). Each bad call
 * must return its status with a message and change nothing; no call may crash (the suite also
 * runs this under the sanitizers). Usage: c_api_test WORK_DIR. Exit 0 when every check holds. */
#include <mdn/mdn.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;

static void check(int ok, const char* what) {
  if (!ok) {
    fprintf(stderr, "c_api_test: FAILED: %s (last error: %s)\n", what, mdn_last_error());
    ++failures;
  }
}

/* A bad call: the status, and a message that contains `needle`. */
static void refused(mdn_status got, mdn_status want, const char* needle, const char* what) {
  char line[512];
  snprintf(line, sizeof line, "%s: status %d, expected %d", what, (int)got, (int)want);
  check(got == want, line);
  snprintf(line, sizeof line, "%s: message '%s' names '%s'", what, mdn_last_error(), needle);
  check(strstr(mdn_last_error(), needle) != NULL, line);
}

/* A two-joint BVH, 60 frames at 30 fps, the knee swinging, knee and root with alternating jitter. */
static char* make_bvh(void) {
  static char text[16384];
  int n = snprintf(text, sizeof text,
                   "HIERARCHY\nROOT hip\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
                   " JOINT knee\n {\n  OFFSET 0 -40 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n  End Site\n  {\n   OFFSET 0 -40 0\n"
                   "  }\n }\n}\nMOTION\nFrames: 60\nFrame Time: 0.0333333\n");
  for (int t = 0; t < 60; ++t)
    n += snprintf(text + n, sizeof text - n, "%g 90 0 %g 0 0 %g 0 0\n", 0.5 * t, (t % 2) ? 1.0 : -1.0, 30 * sin(0.2 * t) + ((t % 2) ? 2.0 : -2.0));
  return text;
}

/* A .npy of `frames` x `points` x 3 float64 values. */
static size_t make_npy(unsigned char* out, const double* values, int frames, int points) {
  char header[128];
  int h = snprintf(header, sizeof header, "{'descr': '<f8', 'fortran_order': False, 'shape': (%d, %d, 3), }", frames, points);
  while ((10 + h + 1) % 64) header[h++] = ' ';
  header[h++] = '\n';
  memcpy(out, "\x93NUMPY\x01\x00", 8);
  out[8] = (unsigned char)(h & 0xff);
  out[9] = (unsigned char)(h >> 8);
  memcpy(out + 10, header, (size_t)h);
  memcpy(out + 10 + h, values, sizeof(double) * (size_t)frames * points * 3);
  return 10 + (size_t)h + sizeof(double) * (size_t)frames * points * 3;
}

static double roughness(const double* x, int frames, int stride, int channel) {
  double r = 0;
  for (int f = 1; f + 1 < frames; ++f) r += fabs(x[(f + 1) * stride + channel] - 2 * x[f * stride + channel] + x[(f - 1) * stride + channel]);
  return r;
}

enum { F = 60, P = 15 }; /* 15 points: no named layout has 15, so the layout is "custom" (p0, p1, ...) */

int main(int argc, char** argv) {
  const char* work = argc > 1 ? argv[1] : ".";
  char path[1024], name[256];
  size_t needed = 0;

  check(mdn_version() != NULL && strlen(mdn_version()) > 0, "mdn_version names a version");
  check(mdn_last_error() != NULL, "mdn_last_error is never NULL");

  /* the library */
  mdn_library* lib = NULL;
  refused(mdn_library_open(NULL, NULL), MDN_ERROR_ARGUMENT, "out", "library_open without out");
  check(mdn_library_open(NULL, &lib) == MDN_OK && lib, "library_open with the shipped models");
  int count = 0;
  refused(mdn_method_count(NULL, &count), MDN_ERROR_ARGUMENT, "lib", "method_count on NULL");
  refused(mdn_method_count(lib, NULL), MDN_ERROR_ARGUMENT, "count", "method_count without count");
  check(mdn_method_count(lib, &count) == MDN_OK && count >= 10, "at least the ten classical methods");
  int gaussian_found = 0;
  for (int i = 0; i < count; ++i) {
    check(mdn_method_name(lib, i, NULL, 0, &needed) == MDN_OK && needed > 1, "method_name with size 0 says the length");
    check(mdn_method_name(lib, i, name, sizeof name, NULL) == MDN_OK && strlen(name) + 1 == needed, "method_name copies the name");
    if (strcmp(name, "gaussian") == 0) gaussian_found = 1;
  }
  check(gaussian_found, "the methods include gaussian");
  refused(mdn_method_name(lib, count, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "index", "method_name past the end");
  refused(mdn_method_name(lib, -1, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "index", "method_name at -1");
  strcpy(name, "unchanged");
  refused(mdn_method_name(lib, 0, name, 2, &needed), MDN_ERROR_ARGUMENT, "buffer", "method_name into a buffer too small");
  check(strcmp(name, "unchanged") == 0, "a refused call leaves the buffer as it was");
  refused(mdn_method_name(lib, 0, NULL, 64, NULL), MDN_ERROR_ARGUMENT, "buf", "method_name into NULL");

  /* clips: memory, files, errors */
  const char* bvh = make_bvh();
  mdn_clip* clip = NULL;
  refused(mdn_clip_read_memory(NULL, 10, "bvh", "x", &clip), MDN_ERROR_ARGUMENT, "bytes", "read_memory of NULL");
  refused(mdn_clip_read_memory(bvh, strlen(bvh), NULL, "x", &clip), MDN_ERROR_ARGUMENT, "format", "read_memory without a format");
  refused(mdn_clip_read_memory(bvh, strlen(bvh), "bvh", "x", NULL), MDN_ERROR_ARGUMENT, "out", "read_memory without out");
  refused(mdn_clip_read_memory(bvh, strlen(bvh), "fbx", "take.fbx", &clip), MDN_ERROR_INPUT, "take.fbx", "read_memory of an unknown format");
  refused(mdn_clip_read_memory(bvh, strlen(bvh) / 2, "bvh", "half.bvh", &clip), MDN_ERROR_INPUT, "half.bvh:", "a truncated BVH names its line");
  check(clip == NULL, "a refused read returns no clip");
  check(mdn_clip_read_memory(bvh, strlen(bvh), "bvh", "take.bvh", &clip) == MDN_OK && clip, "read_memory of a BVH");

  snprintf(path, sizeof path, "%s/no_such_take.bvh", work);
  mdn_clip* missing = NULL;
  refused(mdn_clip_read(path, &missing), MDN_ERROR_INPUT, "no_such_take.bvh", "read of a missing file names it");
  refused(mdn_clip_read(NULL, &missing), MDN_ERROR_ARGUMENT, "path", "read of NULL");
  snprintf(path, sizeof path, "%s/corrupt.bvh", work);
  FILE* f = fopen(path, "w");
  fputs("HIERARCHY\nROOT hip\n{\n OFFSET 0 0 zero\n", f);
  fclose(f);
  refused(mdn_clip_read(path, &missing), MDN_ERROR_INPUT, "corrupt.bvh:4", "a corrupt file is refused naming its line");
  check(missing == NULL, "no clip from a corrupt file");

  mdn_clip_info info;
  refused(mdn_clip_get_info(NULL, &info), MDN_ERROR_ARGUMENT, "clip", "get_info on NULL");
  refused(mdn_clip_get_info(clip, NULL), MDN_ERROR_ARGUMENT, "info", "get_info without info");
  check(mdn_clip_get_info(clip, &info) == MDN_OK && info.kind == MDN_ROTATIONS && info.frames == F && info.items == 2 && info.dims == 4 &&
            fabs(info.fps - 30) < 1e-3,
        "the BVH is 60 frames of rotations on 2 joints at 30 fps");
  double* rotations = malloc(sizeof(double) * F * 2 * 4);
  double* denoised_rotations = malloc(sizeof(double) * F * 2 * 4);
  refused(mdn_clip_get_values(clip, rotations, F * 2 * 4 - 1), MDN_ERROR_ARGUMENT, "holds", "get_values with a wrong count");
  refused(mdn_clip_get_values(clip, NULL, F * 2 * 4), MDN_ERROR_ARGUMENT, "out", "get_values into NULL");
  check(mdn_clip_get_values(clip, rotations, F * 2 * 4) == MDN_OK, "get_values of the rotations");
  check(fabs(rotations[0] * rotations[0] + rotations[1] * rotations[1] + rotations[2] * rotations[2] + rotations[3] * rotations[3] - 1) < 1e-9,
        "rotations are unit quaternions");
  check(mdn_clip_item_name(clip, 1, name, sizeof name, NULL) == MDN_OK && strcmp(name, "knee") == 0, "joint 1 is the knee");
  refused(mdn_clip_item_name(clip, 2, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "index", "item_name past the joints");
  refused(mdn_clip_item_name(NULL, 0, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "clip", "item_name on NULL");

  check(mdn_default_method(lib, clip, name, sizeof name, NULL) == MDN_OK && strlen(name) > 0, "a default method for the clip");
  refused(mdn_default_method(lib, NULL, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "clip", "default_method without a clip");
  refused(mdn_default_method(NULL, clip, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "lib", "default_method on NULL");

  /* denoisers */
  mdn_denoiser* gaussian = NULL;
  mdn_denoiser* none = NULL;
  refused(mdn_denoiser_create(lib, "gaussian:sigma=x", &none), MDN_ERROR_INPUT, "--method", "a bad parameter value");
  refused(mdn_denoiser_create(lib, "no-such-method", &none), MDN_ERROR_INPUT, "no-such-method", "an unknown method");
  refused(mdn_denoiser_create(lib, NULL, &none), MDN_ERROR_ARGUMENT, "method", "a NULL method string");
  refused(mdn_denoiser_create(NULL, "gaussian", &none), MDN_ERROR_ARGUMENT, "lib", "create on NULL");
  check(none == NULL, "no denoiser from a refused call");
  check(mdn_denoiser_create(lib, "gaussian:sigma=2", &gaussian) == MDN_OK && gaussian, "a Gaussian");
  check(mdn_denoiser_name(gaussian, name, sizeof name, NULL) == MDN_OK && strcmp(name, "gaussian:sigma=2") == 0, "its name has its parameter");
  refused(mdn_denoiser_name(NULL, name, sizeof name, NULL), MDN_ERROR_ARGUMENT, "denoiser", "name of NULL");
  int lookahead = 7;
  check(mdn_denoiser_lookahead(gaussian, &lookahead) == MDN_OK && lookahead == -1, "the Gaussian does not stream");
  refused(mdn_denoiser_lookahead(gaussian, NULL), MDN_ERROR_ARGUMENT, "lookahead", "lookahead without an output");

  /* a clip */
  mdn_clip* smooth = NULL;
  refused(mdn_denoise_clip(gaussian, NULL, &smooth), MDN_ERROR_ARGUMENT, "in", "denoise_clip of NULL");
  refused(mdn_denoise_clip(NULL, clip, &smooth), MDN_ERROR_ARGUMENT, "denoiser", "denoise_clip with no denoiser");
  check(mdn_denoise_clip(gaussian, clip, &smooth) == MDN_OK && smooth, "denoise_clip");
  double* smooth_rotations = malloc(sizeof(double) * F * 2 * 4);
  check(mdn_clip_get_values(smooth, smooth_rotations, F * 2 * 4) == MDN_OK, "the denoised clip's values");
  check(roughness(smooth_rotations, F, 8, 4 + 3) < 0.3 * roughness(rotations, F, 8, 4 + 3), "the knee's jitter is smoothed");
  mdn_clip* kept = NULL;
  refused(mdn_denoise_clip_with(gaussian, clip, 8, &kept), MDN_ERROR_ARGUMENT, "option", "an unknown option bit");
  refused(mdn_denoise_clip_with(gaussian, clip, MDN_KEEP_CONTACTS, &kept), MDN_ERROR_INPUT, "legs", "keep-contacts on a figure without legs");
  check(kept == NULL, "no clip from a refused call");
  check(mdn_denoise_clip_with(gaussian, clip, MDN_KEEP_ROOT, &kept) == MDN_OK && kept, "denoise_clip_with --keep-root");
  double* kept_rotations = malloc(sizeof(double) * F * 2 * 4);
  check(mdn_clip_get_values(kept, kept_rotations, F * 2 * 4) == MDN_OK, "its values");
  check(kept_rotations[8] == rotations[8] && kept_rotations[11] == rotations[11], "the root's rotation is kept as read");
  check(smooth_rotations[11] != rotations[11], "without --keep-root the root's rotation is denoised");
  check(kept_rotations[7] == smooth_rotations[7], "the knee is denoised as without --keep-root");
  free(kept_rotations);
  mdn_clip_free(kept);
  snprintf(path, sizeof path, "%s/c_api_smooth.bvh", work);
  check(mdn_clip_write(smooth, path) == MDN_OK, "write the denoised clip");
  mdn_clip* back = NULL;
  check(mdn_clip_read(path, &back) == MDN_OK && mdn_clip_get_info(back, &info) == MDN_OK && info.frames == F, "it reads back");
  snprintf(path, sizeof path, "%s/c_api_smooth.fbx", work);
  refused(mdn_clip_write(smooth, path), MDN_ERROR_INPUT, "c_api_smooth.fbx", "write to an unknown format");
  refused(mdn_clip_write(NULL, path), MDN_ERROR_ARGUMENT, "clip", "write of NULL");

  /* raw rotations on the clip's skeleton: the same numbers as the clip, but for the root's
     position, which the raw array does not carry */
  refused(mdn_denoise_rotations(gaussian, clip, rotations, denoised_rotations, F, 3, 30), MDN_ERROR_ARGUMENT, "joints", "wrong joint count");
  refused(mdn_denoise_rotations(gaussian, NULL, rotations, denoised_rotations, F, 2, 30), MDN_ERROR_ARGUMENT, "skeleton", "no skeleton");
  refused(mdn_denoise_rotations(gaussian, clip, rotations, rotations + 4, F, 2, 30), MDN_ERROR_ARGUMENT, "overlap", "overlapping buffers");
  check(mdn_denoise_rotations(gaussian, clip, rotations, denoised_rotations, F, 2, 30) == MDN_OK, "denoise_rotations");
  double worst = 0;
  for (int i = 0; i < F * 2 * 4; ++i) worst = fmax(worst, fabs(denoised_rotations[i] - smooth_rotations[i]));
  check(worst < 1e-9, "raw rotations denoise as the clip does");

  /* with each joint's translation: the clip's numbers, the root's position included */
  double* translations = malloc(sizeof(double) * F * 2 * 3);
  double* smooth_translations = malloc(sizeof(double) * F * 2 * 3);
  double* denoised_translations = malloc(sizeof(double) * F * 2 * 3);
  refused(mdn_clip_get_translations(clip, translations, F * 2 * 3 - 1), MDN_ERROR_ARGUMENT, "holds", "get_translations with a wrong count");
  refused(mdn_clip_get_translations(clip, NULL, F * 2 * 3), MDN_ERROR_ARGUMENT, "out", "get_translations into NULL");
  check(mdn_clip_get_translations(clip, translations, F * 2 * 3) == MDN_OK && translations[10 * 6] == 5 && translations[10 * 6 + 1] == 90 &&
            translations[10 * 6 + 4] == -40,
        "get_translations: the root's position as written (frame 10), the knee's offset");
  check(mdn_clip_get_translations(smooth, smooth_translations, F * 2 * 3) == MDN_OK, "the denoised clip's translations");
  refused(mdn_denoise_rotations_with(gaussian, clip, rotations, translations, denoised_rotations, denoised_translations, F, 2, 30, 16),
          MDN_ERROR_ARGUMENT, "option", "an unknown option bit");
  refused(mdn_denoise_rotations_with(gaussian, clip, rotations, translations, denoised_rotations, denoised_translations, F, 2, 30,
                                     MDN_KEEP_CONTACTS),
          MDN_ERROR_INPUT, "legs", "keep-contacts on a figure without legs");
  refused(mdn_denoise_rotations_with(gaussian, clip, rotations, translations, denoised_rotations, denoised_rotations, F, 2, 30, 0),
          MDN_ERROR_ARGUMENT, "overlap", "out_translations over out");
  check(mdn_denoise_rotations_with(gaussian, clip, rotations, translations, denoised_rotations, denoised_translations, F, 2, 30, 0) == MDN_OK,
        "denoise_rotations_with translations");
  worst = 0;
  for (int i = 0; i < F * 2 * 4; ++i) worst = fmax(worst, fabs(denoised_rotations[i] - smooth_rotations[i]));
  for (int i = 0; i < F * 2 * 3; ++i) worst = fmax(worst, fabs(denoised_translations[i] - smooth_translations[i]));
  check(worst < 1e-9, "rotations with translations denoise as the clip does, the root's position included");
  check(mdn_denoise_rotations_with(gaussian, clip, rotations, translations, denoised_rotations, denoised_translations, F, 2, 30,
                                   MDN_KEEP_ROOT) == MDN_OK &&
            denoised_rotations[8 * 7 + 3] == rotations[8 * 7 + 3] && denoised_translations[6 * 7] == translations[6 * 7],
        "with MDN_KEEP_ROOT the root's rotation and position come back as given");
  rotations[4] = rotations[5] = rotations[6] = rotations[7] = 0;
  refused(mdn_denoise_rotations(gaussian, clip, rotations, denoised_rotations, F, 2, 30), MDN_ERROR_INPUT, "frame 0", "a zero quaternion");
  translations[6 * 3] = NAN;
  refused(mdn_denoise_rotations_with(gaussian, clip, smooth_rotations, translations, denoised_rotations, NULL, F, 2, 30, 0), MDN_ERROR_INPUT,
          "frame 3, joint 'hip': a translation that is not finite", "a NaN translation names its frame and joint");

  /* raw keypoints, and the same keypoints read as a .npy from memory */
  double* points = malloc(sizeof(double) * F * 17 * 3); /* room for the 17-point call below */
  double* out = malloc(sizeof(double) * F * 17 * 3);
  double* via_clip = malloc(sizeof(double) * F * P * 3);
  for (int t = 0; t < F; ++t)
    for (int k = 0; k < P; ++k)
      for (int c = 0; c < 3; ++c) points[(t * P + k) * 3 + c] = 100 * k + 50 * sin(0.1 * t + c) + (((t + k + c) % 2) ? 3.0 : -3.0);
  refused(mdn_denoise_keypoints(gaussian, points, out, F, P, 4, 30, NULL), MDN_ERROR_ARGUMENT, "dims", "4 dims");
  refused(mdn_denoise_keypoints(gaussian, points, out, 0, P, 3, 30, NULL), MDN_ERROR_ARGUMENT, "frames", "0 frames");
  refused(mdn_denoise_keypoints(gaussian, points, points, F, P, 3, 30, NULL), MDN_ERROR_ARGUMENT, "overlap", "in place");
  refused(mdn_denoise_keypoints(gaussian, points, out, F, P, 3, NAN, NULL), MDN_ERROR_INPUT, "frame rate", "a NaN frame rate");
  refused(mdn_denoise_keypoints(gaussian, points, out, F, P, 3, 30, "coco-25"), MDN_ERROR_INPUT, "coco-25", "an unknown layout");
  refused(mdn_denoise_keypoints(gaussian, points, out, F, P, 3, 30, "body_25"), MDN_ERROR_INPUT, "25", "a layout of another size");
  refused(mdn_denoise_keypoints(gaussian, points, out, F, 17, 3, 30, NULL), MDN_ERROR_INPUT, "coco-17", "17 points fit two layouts");
  check(mdn_denoise_keypoints(gaussian, points, out, F, P, 3, 30, NULL) == MDN_OK, "denoise_keypoints (a custom layout)");
  check(roughness(out, F, P * 3, 5) < 0.2 * roughness(points, F, P * 3, 5), "the keypoints' jitter is smoothed");
  float* points32 = malloc(sizeof(float) * F * P * 3);
  double* out32 = malloc(sizeof(double) * F * P * 3);
  for (int i = 0; i < F * P * 3; ++i) points32[i] = (float)points[i];
  check(mdn_denoise_keypoints_float(gaussian, points32, out32, F, P, 3, 30, NULL) == MDN_OK, "denoise_keypoints_float");
  worst = 0;
  for (int i = 0; i < F * P * 3; ++i) worst = fmax(worst, fabs(out32[i] - out[i]));
  check(worst < 1e-3 && worst > 0, "float32 input gives the double input's result to float precision");
  refused(mdn_denoise_keypoints_float(gaussian, points32, (double*)points32, F, P, 3, 30, NULL), MDN_ERROR_ARGUMENT, "overlap", "float in place");
  refused(mdn_denoise_keypoints_float(gaussian, NULL, out32, F, P, 3, 30, NULL), MDN_ERROR_ARGUMENT, "in", "float input NULL");
  refused(mdn_denoise_keypoints_float(NULL, points32, out32, F, P, 3, 30, NULL), MDN_ERROR_ARGUMENT, "denoiser", "float without a denoiser");
  unsigned char* npy = malloc(256 + sizeof(double) * F * P * 3);
  const size_t npy_size = make_npy(npy, points, F, P);
  mdn_clip* kp = NULL;
  mdn_clip* kp_smooth = NULL;
  check(mdn_clip_read_memory(npy, npy_size, "npy", "points.npy", &kp) == MDN_OK, "read_memory of a .npy");
  check(mdn_clip_get_info(kp, &info) == MDN_OK && info.kind == MDN_KEYPOINTS && info.items == P && info.dims == 3, "15 3D keypoints");
  check(mdn_clip_item_name(kp, 0, name, sizeof name, NULL) == MDN_OK && strcmp(name, "p0") == 0, "a custom layout's point 0 is p0");
  check(mdn_denoise_clip(gaussian, kp, &kp_smooth) == MDN_OK && mdn_clip_get_values(kp_smooth, via_clip, F * P * 3) == MDN_OK, "the .npy clip denoised");
  worst = 0;
  for (int i = 0; i < F * P * 3; ++i) worst = fmax(worst, fabs(via_clip[i] - out[i]));
  check(worst == 0, "raw keypoints denoise exactly as the keypoint clip");
  refused(mdn_denoise_rotations(gaussian, kp, rotations, denoised_rotations, F, 2, 30), MDN_ERROR_ARGUMENT, "keypoint", "a keypoint clip as skeleton");
  snprintf(path, sizeof path, "%s/c_api_points.npy", work);
  check(mdn_clip_write(kp_smooth, path) == MDN_OK, "write keypoints");
  npy[0] = 'X';
  mdn_clip* bad_npy = NULL;
  refused(mdn_clip_read_memory(npy, npy_size, "npy", "bad.npy", &bad_npy), MDN_ERROR_INPUT, "bad.npy", "a corrupt .npy");

  /* streams */
  mdn_denoiser* euro = NULL;
  mdn_stream* stream = NULL;
  mdn_stream* no_stream = NULL;
  refused(mdn_stream_open(gaussian, 3, 30, &no_stream), MDN_ERROR_INPUT, "stream", "a method that does not stream");
  check(mdn_denoiser_create(lib, "one-euro", &euro) == MDN_OK, "One-Euro");
  check(mdn_denoiser_lookahead(euro, &lookahead) == MDN_OK && lookahead == 0, "One-Euro is causal");
  refused(mdn_stream_open(euro, 0, 30, &no_stream), MDN_ERROR_ARGUMENT, "channels", "a stream of 0 channels");
  refused(mdn_stream_open(euro, 3, -1, &no_stream), MDN_ERROR_INPUT, "frame rate", "a negative frame rate");
  check(no_stream == NULL, "no stream from refused calls");
  check(mdn_stream_open(euro, 3, 30, &stream) == MDN_OK && stream, "a stream of 3 channels");
  double frame[3] = {1, 2, 3}, estimate[3] = {0, 0, 0};
  int ready = 0, handed = 0;
  for (int t = 0; t < 20; ++t) {
    check(mdn_stream_push(stream, frame, estimate, 3, &ready) == MDN_OK, "push");
    handed += ready;
  }
  check(handed == 20 && fabs(estimate[0] - 1) < 1e-9 && fabs(estimate[2] - 3) < 1e-9, "a causal stream of a constant hands it back at once");
  check(mdn_stream_flush(stream, estimate, 3, &ready) == MDN_OK && ready == 0, "nothing left to flush");
  refused(mdn_stream_push(stream, frame, estimate, 2, &ready), MDN_ERROR_ARGUMENT, "channels", "push of a wrong size");
  refused(mdn_stream_push(stream, NULL, estimate, 3, &ready), MDN_ERROR_ARGUMENT, "frame", "push of NULL");
  refused(mdn_stream_flush(NULL, estimate, 3, &ready), MDN_ERROR_ARGUMENT, "stream", "flush of NULL");
  check(mdn_stream_reset(stream) == MDN_OK, "reset");
  refused(mdn_stream_reset(NULL), MDN_ERROR_ARGUMENT, "stream", "reset of NULL");
  check(strlen(mdn_last_error()) > 0, "the message stays until the next call");
  check(mdn_stream_reset(stream) == MDN_OK && strlen(mdn_last_error()) == 0, "a good call clears the message");

  /* a stream of poses: what mdn_denoise_rotations gives for the same frames, frame by frame */
  mdn_stream* poses = NULL;
  refused(mdn_stream_open_rotations(gaussian, clip, 30, &poses), MDN_ERROR_INPUT, "does not stream", "poses through a method that does not stream");
  refused(mdn_stream_open_rotations(euro, kp, 30, &poses), MDN_ERROR_ARGUMENT, "keypoint", "a keypoint clip as skeleton");
  check(mdn_stream_open_rotations(euro, clip, 30, &poses) == MDN_OK && poses, "a stream of poses");
  double* expected = malloc(sizeof(double) * F * 2 * 4);
  double* streamed = malloc(sizeof(double) * F * 2 * 4);
  check(mdn_denoise_rotations(euro, clip, smooth_rotations, expected, F, 2, 30) == MDN_OK, "One-Euro on raw rotations");
  handed = 0;
  for (int t = 0; t < F; ++t) {
    check(mdn_stream_push(poses, smooth_rotations + t * 8, streamed + handed * 8, 8, &ready) == MDN_OK, "push a pose");
    handed += ready;
    check(handed == t, "a pose stream holds back its lookahead (One-Euro's 0, plus one)");
  }
  while (mdn_stream_flush(poses, streamed + handed * 8, 8, &ready) == MDN_OK && ready) ++handed;
  worst = 0;
  for (int i = 0; i < F * 2 * 4; ++i) worst = fmax(worst, fabs(streamed[i] - expected[i]));
  check(handed == F && worst < 1e-12, "the streamed poses are the offline run's");
  double zero_pose[8] = {0};
  check(mdn_stream_reset(poses) == MDN_OK, "reset the pose stream");
  refused(mdn_stream_push(poses, zero_pose, streamed, 8, &ready), MDN_ERROR_INPUT, "frame 0, joint", "a zero quaternion pushed");
  mdn_stream_free(poses);
  poses = NULL;

  /* ... and with translations: frames of 2 x 4 rotation values, then 2 x 3 translation values */
  refused(mdn_stream_open_rotations_with(euro, clip, 30, 32, &poses), MDN_ERROR_ARGUMENT, "option", "an unknown option bit");
  refused(mdn_stream_open_rotations_with(euro, clip, 30, MDN_TRANSLATIONS | MDN_KEEP_CONTACTS, &poses), MDN_ERROR_INPUT, "legs",
          "a pose stream with keep-contacts on a figure without legs");
  check(poses == NULL, "no stream from refused calls");
  check(mdn_stream_open_rotations_with(euro, clip, 30, MDN_TRANSLATIONS, &poses) == MDN_OK && poses, "a stream of poses with translations");
  double* expected_translations = malloc(sizeof(double) * F * 2 * 3);
  check(mdn_denoise_rotations_with(euro, clip, smooth_rotations, smooth_translations, expected, expected_translations, F, 2, 30, 0) == MDN_OK,
        "One-Euro on rotations with translations");
  double frame14[14], out14[14];
  handed = 0;
  worst = 0;
  for (int t = 0; t <= F; ++t) {
    if (t < F) {
      memcpy(frame14, smooth_rotations + t * 8, sizeof(double) * 8);
      memcpy(frame14 + 8, smooth_translations + t * 6, sizeof(double) * 6);
      refused(mdn_stream_push(poses, frame14, out14, 8, &ready), MDN_ERROR_ARGUMENT, "channels", "a pose without its translations");
      check(mdn_stream_push(poses, frame14, out14, 14, &ready) == MDN_OK, "push a pose with translations");
    } else {
      check(mdn_stream_flush(poses, out14, 14, &ready) == MDN_OK, "flush");
    }
    if (!ready) continue;
    for (int i = 0; i < 8; ++i) worst = fmax(worst, fabs(out14[i] - expected[handed * 8 + i]));
    for (int i = 0; i < 6; ++i) worst = fmax(worst, fabs(out14[8 + i] - expected_translations[handed * 6 + i]));
    ++handed;
  }
  check(handed == F && worst < 1e-12, "the streamed poses and translations are the offline run's");
  mdn_stream_free(poses);
  free(expected), free(streamed), free(expected_translations), free(translations), free(smooth_translations), free(denoised_translations);

  /* a stream of 3D keypoints with the feet pinned: h36m-17 standing still (mm, Y up), the points
   * jittering by up to 8 mm; with MDN_KEEP_CONTACTS the ankles hold still once the contact is decided */
  mdn_stream* point_stream = NULL;
  refused(mdn_stream_open_keypoints(euro, "h36m-17", 2, 30, MDN_KEEP_CONTACTS, &point_stream), MDN_ERROR_INPUT, "3D keypoints", "pinned 2D points");
  refused(mdn_stream_open_keypoints(euro, "no-such-layout", 3, 30, 0, &point_stream), MDN_ERROR_INPUT, "no-such-layout", "an unknown layout");
  refused(mdn_stream_open_keypoints(euro, "h36m-17", 3, 30, MDN_TRANSLATIONS, &point_stream), MDN_ERROR_ARGUMENT, "option", "a keypoint stream with translations");
  refused(mdn_stream_open_keypoints(euro, "h36m-17", 4, 30, 0, &point_stream), MDN_ERROR_ARGUMENT, "dims", "4 coordinates a point");
  check(point_stream == NULL, "no stream from refused calls");
  double stand[51] = {0};
  for (int p = 0; p < 17; ++p) stand[3 * p + 1] = 1000;
  for (int side = 1; side <= 4; side += 3)
    for (int k = 0; k < 3; ++k) {
      stand[3 * (side + k)] = side == 1 ? -100 : 100;
      stand[3 * (side + k) + 1] = k == 0 ? 900 : k == 1 ? 480 : 80;
    }
  stand[3 * 2 + 2] = stand[3 * 5 + 2] = 80; /* the knees a little bent */
  stand[1] = 900;
  double spread[2];
  for (int pinned = 0; pinned < 2; ++pinned) {
    check(mdn_stream_open_keypoints(euro, "h36m-17", 3, 30, pinned ? MDN_KEEP_CONTACTS : 0, &point_stream) == MDN_OK && point_stream, "a keypoint stream");
    double in51[51], out51[51], lo = 1e300, hi = -1e300;
    int out_frames = 0;
    for (int t = 0; t < 90; ++t) {
      for (int i = 0; i < 51; ++i) in51[i] = stand[i] + 8 * sin(12.9898 * (t * 51 + i) + 78.233 * i);
      check(mdn_stream_push(point_stream, in51, out51, 51, &ready) == MDN_OK, "push keypoints");
      if (ready && ++out_frames > 30) lo = fmin(lo, out51[3 * 3]), hi = fmax(hi, out51[3 * 3]); /* the right ankle's x */
    }
    spread[pinned] = hi - lo;
    mdn_stream_free(point_stream);
    point_stream = NULL;
  }
  check(spread[0] > 5 && spread[1] < 1, "the pinned stream holds the standing ankle within a millimetre");

  mdn_stream_free(stream);
  mdn_denoiser_free(euro);
  mdn_denoiser_free(gaussian);
  mdn_clip_free(kp_smooth);
  mdn_clip_free(kp);
  mdn_clip_free(back);
  mdn_clip_free(smooth);
  mdn_clip_free(clip);
  mdn_library_free(lib);
  mdn_stream_free(NULL);
  mdn_denoiser_free(NULL);
  mdn_clip_free(NULL);
  mdn_library_free(NULL);
  free(npy), free(points32), free(out32), free(points), free(out), free(via_clip), free(rotations), free(denoised_rotations), free(smooth_rotations);
  if (failures) fprintf(stderr, "c_api_test: %d check(s) failed\n", failures);
  else printf("c_api_test: every check held (mdn %s)\n", mdn_version());
  return failures ? 1 : 0;
}
