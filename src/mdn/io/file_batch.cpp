#include "mdn/io/file_batch.hpp"

#include <glob.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <set>

#include "mdn/io/input_error.hpp"

namespace fs = std::filesystem;

namespace mdn {
namespace {

bool has_wildcard(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

fs::path normal_absolute(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

std::string lower_extension(const fs::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

fs::path common_folder(const std::vector<fs::path>& anchors) {
  fs::path base = anchors.front();
  for (const auto& a : anchors) {
    fs::path c;
    for (auto x = base.begin(), y = a.begin(); x != base.end() && y != a.end() && *x == *y; ++x, ++y) c /= *x;
    base = c;
  }
  return base;
}

std::vector<std::string> expand(const std::string& input) {
  if (!has_wildcard(input) || fs::exists(input)) return {input};
  glob_t g{};
  const int rc = glob(input.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  globfree(&g);
  if (out.empty()) throw InputError(input, "no file matches this pattern");
  return out;
}

}  // namespace

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      size_t used_k = 0, used_n = 0;
      const int k = std::stoi(text.substr(0, slash), &used_k), n = std::stoi(text.substr(slash + 1), &used_n);
      if (used_k == slash && used_n == text.size() - slash - 1 && n >= 1 && k >= 1 && k <= n) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw InputError("--shard", "expected K/N with 1 <= K <= N (the K-th of N slices), found '" + text + "'");
}

bool is_batch_input(const std::vector<std::string>& inputs) {
  if (inputs.size() != 1) return inputs.size() > 1;
  const std::string& in = inputs.front();
  if (has_wildcard(in) && !fs::exists(in)) return true;
  if (!fs::is_directory(in)) return false;
  bool json = false;
  for (const auto& e : fs::directory_iterator(in)) {
    const std::string ext = lower_extension(e.path());
    if (e.is_directory() || ext == ".bvh" || ext == ".npz" || ext == ".npy") return true;
    json = json || ext == ".json";
  }
  return !json;
}

std::vector<BatchItem> plan_file_batch(const std::vector<std::string>& inputs, const std::string& out_dir, const FileBatchOptions& options) {
  const fs::path out_abs = normal_absolute(out_dir);
  struct Found {
    std::string input;
    fs::path absolute;
  };
  std::vector<Found> files;
  std::vector<fs::path> anchors;
  std::set<fs::path> seen;
  auto take = [&](const std::string& input, const fs::path& abs) {
    if (seen.insert(abs).second) files.push_back({input, abs});
  };
  auto wanted = [&](const fs::path& p) {
    const std::string e = lower_extension(p);
    return std::find(options.extensions.begin(), options.extensions.end(), e) != options.extensions.end();
  };
  for (const auto& given : inputs)
    for (const auto& input : expand(given)) {
      const fs::path abs = normal_absolute(input);
      if (fs::is_directory(input)) {
        if (abs == out_abs) throw InputError(out_dir, "the output folder is one of the inputs; give another folder");
        anchors.push_back(abs);
        std::error_code ec;
        fs::recursive_directory_iterator it(input, ec), end;
        if (ec) throw InputError(input, "cannot read this folder: " + ec.message());
        for (; it != end; it.increment(ec)) {
          if (ec) throw InputError(input, "cannot read this folder: " + ec.message());
          const fs::path& p = it->path();
          const bool hidden = p.filename().string().rfind('.', 0) == 0;
          const fs::path pa = normal_absolute(p);
          if (it->is_directory()) {
            if (hidden || pa == out_abs) it.disable_recursion_pending();
            continue;
          }
          if (!hidden && it->is_regular_file() && wanted(p)) take(p.string(), pa);
        }
      } else {
        if (!fs::exists(input)) throw InputError(input, "no such file or folder");
        if (input != given && !wanted(input)) continue;  // a glob's match of another kind
        anchors.push_back(abs.parent_path());
        take(input, abs);
      }
    }
  std::vector<BatchItem> items;
  if (files.empty()) return items;
  const fs::path base = common_folder(anchors);
  for (const auto& f : files) {
    BatchItem b;
    b.input = f.input;
    b.relative = f.absolute.lexically_relative(base).generic_string();
    b.output = (fs::path(out_dir) / b.relative).string();
    if (normal_absolute(b.output) == f.absolute) throw InputError(out_dir, "writing here would overwrite the input " + f.input + "; give another output folder");
    items.push_back(std::move(b));
  }
  std::sort(items.begin(), items.end(), [](const BatchItem& a, const BatchItem& b) { return a.relative < b.relative; });
  if (options.shards > 1) {
    std::vector<BatchItem> mine;
    for (size_t i = 0; i < items.size(); ++i)
      if (static_cast<int>(i % options.shards) + 1 == options.shard) mine.push_back(items[i]);
    items.swap(mine);
  }
  return items;
}

}  // namespace mdn
