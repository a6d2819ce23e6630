// The plan of a batch run: which files a list of inputs names and where each one's output goes.
//
// Contract. `plan_file_batch(inputs, out_dir, options)` expands the inputs in order:
//  - a folder: every file below it, recursively, whose extension (any case) is one of
//    `options.extensions`; names starting with '.' (hidden files and folders, the temporary files
//    of atomic writes) and anything inside `out_dir` are left out;
//  - a path with a wildcard (* ? [) that names no file: the files and folders it matches, by
//    glob(3), folders as above and files of `options.extensions` only; a pattern that matches
//    nothing is an InputError naming it;
//  - any other path: that file (InputError when it does not exist).
// Each output mirrors its input's path below the deepest folder common to every input (a folder
// counts as itself, a file as the folder holding it): one folder's tree is rebuilt under
// `out_dir`, two sibling folders land in their own subfolders, and two inputs never share an
// output. A file named twice counts once. Items are sorted by that relative path; with
// `shards` N > 1, item i (from 0) belongs to shard (i mod N) + 1, and only shard `shard`'s items
// are returned, so every machine that plans the same inputs takes a disjoint slice and together
// they take every file. `out_dir` equal to an input folder is an InputError.
// `is_batch_input` says when `mdn denoise` runs a batch: several inputs, a wildcard, or one
// folder that is not a folder of OpenPose JSON (one clip: a folder with .json files in it and no
// subfolder nor .bvh, .npz or .npy file).
// `parse_shard("K/N")` reads 1 <= K <= N; anything else is an InputError naming `--shard`.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mdn {

struct BatchItem {
  std::string input;
  std::string output;
  std::string relative;  // the output's path below out_dir, with '/' separators
};

struct FileBatchOptions {
  std::vector<std::string> extensions = {".bvh", ".npz", ".npy"};
  int shard = 1;
  int shards = 1;
};

std::vector<BatchItem> plan_file_batch(const std::vector<std::string>& inputs, const std::string& out_dir, const FileBatchOptions& options = {});
bool is_batch_input(const std::vector<std::string>& inputs);
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace mdn
