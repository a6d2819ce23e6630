// NPY arrays and NPZ archives (numpy's formats), without numpy.
//
// Contract. Reads NPY versions 1-3, C order only, dtypes float (f4, f8), integer (i1-i8, u1-u8),
// bool (b1) and fixed strings (U, S), either byte order; numbers are converted to double, strings
// to UTF-8. Fortran order, object arrays (pickles) and other dtypes are an InputError naming the
// member. NPZ members may be stored or deflated; a member whose declared size is over the limit is
// refused before it is inflated. Writers emit little-endian f8 (numbers) or U (strings), deflated.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "mdn/io/limits.hpp"

namespace mdn {

struct NpyArray {
  std::vector<int64_t> shape;        // empty for a 0-d array
  std::vector<double> numbers;       // numeric dtypes, C order
  std::vector<std::string> strings;  // string dtypes, C order
  std::string dtype;                 // as read, e.g. "<f8"; "<f8" or "<U" when built here
  bool is_string() const { return !strings.empty() || (!dtype.empty() && (dtype[1] == 'U' || dtype[1] == 'S')); }
  int64_t size() const;
  static NpyArray from_numbers(std::vector<int64_t> shape, std::vector<double> values);
  static NpyArray from_string(const std::string& s);
};

using Npz = std::map<std::string, NpyArray>;

/// `name` is used in messages (e.g. "clip.npz:poses").
NpyArray parse_npy(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});
std::string format_npy(const NpyArray& a);

Npz read_npz(const std::string& path, const ReadLimits& limits = {});
/// Parses an archive held in memory (for tests and fuzzing).
Npz parse_npz(std::string_view bytes, const std::string& name, const ReadLimits& limits = {});
/// Atomic write; `compress` deflates members (numpy's savez_compressed), otherwise stores them.
void write_npz(const std::string& path, const Npz& arrays, bool compress = true);

}  // namespace mdn
