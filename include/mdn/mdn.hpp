// The public C++ surface of mdn: what an outside program includes (one header) and links
// (`mdn_core`, plus `mdn_torch` for the learned methods). Everything else in src/ may change.
//
//   clips       core/clip.hpp (Clip = Motion | Keypoints), core/motion.hpp, core/keypoints.hpp,
//               core/skeleton.hpp, core/keypoint_layout.hpp, core/keypoint_layouts.hpp (named
//               layouts), core/clip_description.hpp,
//               core/rotation.hpp
//   I/O         io/clip_file.hpp (read_clip / write_clip: either kind, file or memory),
//               io/motion_file.hpp (read_motion / write_motion by extension), io/limits.hpp,
//               io/keypoint_files.hpp (pose-estimator keypoints: .npy, .npz, .csv, OpenPose)
//   errors      io/input_error.hpp (InputError: "file:line: what", the CLI's exit 2)
//   methods     denoise/registry.hpp (MethodRegistry, the method strings of `mdn methods`),
//               denoise/method.hpp (Method, Stream, TrackInfo), denoise/requirements.hpp,
//               denoise/method_spec.hpp, denoise/model_cache.hpp, filters/track.hpp (views),
//               denoise/stream_run.hpp (a method fed one frame at a time, its lookahead checked)
//   driving     denoise/clip_denoise.hpp (a method over a whole clip), denoise/default_method.hpp,
//               denoise/pose_arrays.hpp (a caller's rotation and translation arrays),
//               denoise/motion_stream.hpp and denoise/rotation_stream.hpp (a clip's frames as they arrive)
//   feet        feet/foot_rig.hpp (legs of any skeleton), feet/contacts.hpp (contact detection),
//               feet/foot_metrics.hpp (skating, penetration), feet/keep_contacts.hpp (leg IK pins)
//   install     util/install_paths.hpp (version, the shipped models' folder)
// Learned methods: learned/register_learned.hpp (`standard_registry`), in `mdn_torch`. Installed,
// these are the CMake targets mdn::mdn (mdn_core) and mdn::learned (mdn_torch, with LibTorch);
// the C API is include/mdn/mdn.h (mdn::c, libmdn.so).
// None of these headers includes LibTorch, cairo, cgif, libzip, zlib, fmt or nlohmann-json
// (tests/public_api checks it).
#pragma once

#include "mdn/core/clip.hpp"
#include "mdn/core/clip_description.hpp"
#include "mdn/core/keypoint_layout.hpp"
#include "mdn/core/keypoint_layouts.hpp"
#include "mdn/core/keypoints.hpp"
#include "mdn/core/motion.hpp"
#include "mdn/core/rotation.hpp"
#include "mdn/core/skeleton.hpp"
#include "mdn/denoise/clip_denoise.hpp"
#include "mdn/denoise/default_method.hpp"
#include "mdn/denoise/method.hpp"
#include "mdn/denoise/method_spec.hpp"
#include "mdn/denoise/keypoint_stream.hpp"
#include "mdn/denoise/model_cache.hpp"
#include "mdn/denoise/outlier_repair.hpp"
#include "mdn/denoise/pose_arrays.hpp"
#include "mdn/denoise/registry.hpp"
#include "mdn/denoise/requirements.hpp"
#include "mdn/denoise/motion_stream.hpp"
#include "mdn/denoise/rotation_stream.hpp"
#include "mdn/denoise/stream_run.hpp"
#include "mdn/feet/contacts.hpp"
#include "mdn/feet/foot_metrics.hpp"
#include "mdn/feet/foot_rig.hpp"
#include "mdn/feet/keep_contacts.hpp"
#include "mdn/filters/track.hpp"
#include "mdn/io/clip_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/keypoint_files.hpp"
#include "mdn/io/limits.hpp"
#include "mdn/io/motion_file.hpp"
#include "mdn/util/install_paths.hpp"
