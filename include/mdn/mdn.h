/* mdn's C API: motion denoising from C, and through FFI from C#, Rust, Swift, Python's ctypes or a
 * game engine. Link libmdn.so (CMake: mdn::c; pkg-config: mdn).
 *
 * Contract.
 * - Handles are opaque and owned by the caller: every *_open / *_read / *_create / *_denoise that
 *   returns one is paired with its *_free (NULL is accepted by every *_free).
 * - Every other function returns an mdn_status. MDN_OK is 0; on any other status the outputs are
 *   left unchanged and mdn_last_error() holds a one-line message (the mdn command's own message
 *   for bad input, "file:line: what"). The message belongs to the calling thread and stays valid
 *   until its next call into mdn.
 * - Buffers are the caller's: arrays are row-major, doubles, their sizes in elements passed next to
 *   them and checked. Strings are copied into (buf, size) NUL-terminated; *needed (when not NULL)
 *   receives the length the string needs including its NUL, so that a call with size 0 asks for it;
 *   a buffer too small is MDN_ERROR_ARGUMENT.
 * - Quaternions are (w, x, y, z). A missing keypoint is NaN in any coordinate.
 * - A library and a denoiser may be used from several threads at once; a clip or a stream from one
 *   thread at a time.
 */
#ifndef MDN_H
#define MDN_H

#include <stddef.h>

#if defined(_WIN32) && defined(MDN_BUILDING_C_API)
#define MDN_API __declspec(dllexport)
#elif defined(_WIN32)
#define MDN_API __declspec(dllimport)
#elif defined(__GNUC__)
#define MDN_API __attribute__((visibility("default")))
#else
#define MDN_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum mdn_status {
  MDN_OK = 0,
  MDN_ERROR_INTERNAL = 1, /* an unexpected failure (the command's exit code 1) */
  MDN_ERROR_INPUT = 2,    /* bad input: a file, a method string, values (the command's exit 2) */
  MDN_ERROR_ARGUMENT = 3  /* a bad call: a NULL handle or pointer, a wrong size */
} mdn_status;

typedef enum mdn_clip_kind { MDN_ROTATIONS = 0, MDN_KEYPOINTS = 1 } mdn_clip_kind;

typedef struct mdn_library mdn_library;   /* the methods and the models they load */
typedef struct mdn_clip mdn_clip;         /* a motion on a skeleton, or keypoints in a layout */
typedef struct mdn_denoiser mdn_denoiser; /* a configured method */
typedef struct mdn_stream mdn_stream;     /* a streaming run of a method */

typedef struct mdn_clip_info {
  mdn_clip_kind kind;
  int frames;
  double fps;
  int items; /* joints (rotations) or points (keypoints) */
  int dims;  /* keypoints: 2 or 3; rotations: 4 (a quaternion per joint) */
} mdn_clip_info;

MDN_API const char* mdn_version(void);
MDN_API const char* mdn_last_error(void);

/* models_dir NULL or "": the shipped models ($MDN_MODELS, else the installation's). */
MDN_API mdn_status mdn_library_open(const char* models_dir, mdn_library** out);
MDN_API void mdn_library_free(mdn_library* lib);
MDN_API mdn_status mdn_method_count(const mdn_library* lib, int* count);
/* The name of method `index` (0 <= index < count), as `mdn methods` lists it. */
MDN_API mdn_status mdn_method_name(const mdn_library* lib, int index, char* buf, size_t size, size_t* needed);
/* The method `mdn denoise` would use on the clip when none is named. */
MDN_API mdn_status mdn_default_method(const mdn_library* lib, const mdn_clip* clip, char* buf, size_t size, size_t* needed);

MDN_API mdn_status mdn_clip_read(const char* path, mdn_clip** out);
/* format: "bvh" (text) or "npy" (keypoints); name stands for the file in messages (NULL: "memory"). */
MDN_API mdn_status mdn_clip_read_memory(const void* bytes, size_t size, const char* format, const char* name, mdn_clip** out);
MDN_API mdn_status mdn_clip_write(const mdn_clip* clip, const char* path);
MDN_API void mdn_clip_free(mdn_clip* clip);
MDN_API mdn_status mdn_clip_get_info(const mdn_clip* clip, mdn_clip_info* info);
/* The clip's values: keypoints frames x points x dims; rotations frames x joints x 4. */
MDN_API mdn_status mdn_clip_get_values(const mdn_clip* clip, double* out, size_t count);
/* Rotations: each joint's local translation, frames x joints x 3 in the file's units (the root's
 * position in the world, the other joints' offsets). */
MDN_API mdn_status mdn_clip_get_translations(const mdn_clip* clip, double* out, size_t count);
/* Joint or point `index`'s name. */
MDN_API mdn_status mdn_clip_item_name(const mdn_clip* clip, int index, char* buf, size_t size, size_t* needed);

/* method: a method string as the command takes it ("gaussian:sigma=2", "mdn-denoiser"). */
MDN_API mdn_status mdn_denoiser_create(const mdn_library* lib, const char* method, mdn_denoiser** out);
MDN_API void mdn_denoiser_free(mdn_denoiser* denoiser);
/* The method's name with its parameters. */
MDN_API mdn_status mdn_denoiser_name(const mdn_denoiser* denoiser, char* buf, size_t size, size_t* needed);
/* How many frames a stream of the method holds back; -1 for a method that does not stream. */
MDN_API mdn_status mdn_denoiser_lookahead(const mdn_denoiser* denoiser, int* lookahead);

/* The clip denoised as `mdn denoise` does it (default options). */
MDN_API mdn_status mdn_denoise_clip(const mdn_denoiser* denoiser, const mdn_clip* in, mdn_clip** out);
/* The same with the command's options, or-ed: --keep-root, --keep-contacts (pin the feet while they
 * touch the ground), --fill (keypoints: estimate missing points too). MDN_TRANSLATIONS: a pose
 * stream's frames carry translations (mdn_stream_open_rotations_with). */
enum { MDN_KEEP_ROOT = 1, MDN_KEEP_CONTACTS = 2, MDN_FILL_MISSING = 4, MDN_TRANSLATIONS = 8 };
MDN_API mdn_status mdn_denoise_clip_with(const mdn_denoiser* denoiser, const mdn_clip* in, int options, mdn_clip** out);
/* Keypoints frames x points x dims (dims 2 or 3) of a layout: its name ("coco-17", ...), or NULL
 * for the named layout with that many points, else one of its own. `in` and `out` hold
 * frames * points * dims doubles and do not overlap. */
MDN_API mdn_status mdn_denoise_keypoints(const mdn_denoiser* denoiser, const double* in, double* out, int frames, int points,
                                         int dims, double fps, const char* layout);
/* The same on float32 input (as engines and pose estimators hold it), converted once; the result
 * is in doubles, as mdn computes. */
MDN_API mdn_status mdn_denoise_keypoints_float(const mdn_denoiser* denoiser, const float* in, double* out, int frames, int points,
                                               int dims, double fps, const char* layout);
/* Local rotations, frames x joints x 4, of every joint of `skeleton`'s skeleton (a clip of
 * rotations; its joint order), at `fps`. */
MDN_API mdn_status mdn_denoise_rotations(const mdn_denoiser* denoiser, const mdn_clip* skeleton, const double* in, double* out,
                                         int frames, int joints, double fps);
/* The same with each joint's local translation per frame, frames x joints x 3 in the skeleton's
 * units (the root's position in the world, the other joints' offsets; in_translations NULL: the
 * rest offsets; out_translations NULL: not returned), and the options MDN_KEEP_ROOT and
 * MDN_KEEP_CONTACTS: what mdn_denoise_clip_with gives for a clip of the same poses. Pinning the
 * feet needs the root's motion, hence the translations. */
MDN_API mdn_status mdn_denoise_rotations_with(const mdn_denoiser* denoiser, const mdn_clip* skeleton, const double* in,
                                              const double* in_translations, double* out, double* out_translations, int frames,
                                              int joints, double fps, int options);

/* A stream of `channels` values per frame (keypoint coordinates, any signal) at `fps`. */
MDN_API mdn_status mdn_stream_open(const mdn_denoiser* denoiser, int channels, double fps, mdn_stream** out);
/* A stream of keypoints of a named layout ("h36m-17", "coco-17", "body_25", "body_25b", "smpl-24",
 * "mediapipe-33") with `dims` (2 or 3) coordinates a point: channels = points x dims, point-major,
 * NaN for a missing point. Options: MDN_KEEP_CONTACTS (3D: the ankles and toes pinned on the
 * contacts decided on the frames pushed so far, as `mdn stream --keep-contacts` on keypoint lines;
 * 2D points are refused). The stream uses the denoiser: free it before the denoiser. */
MDN_API mdn_status mdn_stream_open_keypoints(const mdn_denoiser* denoiser, const char* layout, int dims, double fps, int options,
                                             mdn_stream** out);
/* A stream of poses of `skeleton`'s skeleton (a clip of rotations) at `fps`: each frame holds every
 * joint's local rotation, joints x 4 values (w, x, y, z, the clip's joint order: channels =
 * 4 * joints), as mdn_denoise_rotations takes them, and the stream hands out what that call gives
 * for the same frames. Its lookahead is the method's plus one (the first two frames tell it
 * whether the take starts with a reference T-pose). Learned methods stream this way too. The
 * stream uses the denoiser: free it before the denoiser. */
MDN_API mdn_status mdn_stream_open_rotations(const mdn_denoiser* denoiser, const mdn_clip* skeleton, double fps, mdn_stream** out);
/* The same with options, or-ed: MDN_TRANSLATIONS (each frame's joints x 4 rotation values are
 * followed by joints x 3 translation values, as mdn_denoise_rotations_with takes them: channels =
 * 7 * joints), MDN_KEEP_ROOT, MDN_KEEP_CONTACTS (the feet pinned on the contacts decided on the
 * frames pushed so far, as `mdn stream --keep-contacts`; a skeleton without legs is refused). */
MDN_API mdn_status mdn_stream_open_rotations_with(const mdn_denoiser* denoiser, const mdn_clip* skeleton, double fps, int options,
                                                  mdn_stream** out);
MDN_API void mdn_stream_free(mdn_stream* stream);
/* Pushes one frame (`channels` values, NaN: missing). When the estimate of the frame pushed
 * `lookahead` calls ago is ready, writes it to `out` and sets *ready to 1, else to 0. */
MDN_API mdn_status mdn_stream_push(mdn_stream* stream, const double* frame, double* out, int channels, int* ready);
/* After the last push: writes the next frame still held back (*ready 1), or sets *ready to 0. */
MDN_API mdn_status mdn_stream_flush(mdn_stream* stream, double* out, int channels, int* ready);
MDN_API mdn_status mdn_stream_reset(mdn_stream* stream);

#ifdef __cplusplus
}
#endif

#endif /* MDN_H */
