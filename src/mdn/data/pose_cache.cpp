#include "mdn/data/pose_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mdn/core/motion_analysis.hpp"
#include "mdn/io/atomic_file.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/io/motion_file.hpp"
#include "mdn/io/skeleton_json.hpp"
#include "mdn/util/progress.hpp"

namespace fs = std::filesystem;

namespace mdn {
namespace {

constexpr char kMagic[8] = {'M', 'D', 'N', 'P', 'O', 'S', 'E', '1'};
constexpr size_t kDataStart = 64;  // magic, header offset, header length, padding

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + ",";
  return s;
}

std::string cache_key(const std::string& folder, const DatasetOptions& o, const std::vector<std::string>* names) {
  std::string k = "mdn pose cache 1|" + fs::absolute(folder).lexically_normal().string() + "|fps=" + std::to_string(o.fps) +
                  "|tpose=" + std::to_string(o.drop_tpose) + "|smpl=" + o.smpl_model;
  if (o.split) k += "|split=" + join(o.split->train) + ";" + join(o.split->validation) + ";" + join(o.split->test);
  k += names ? "|joints=" + join(*names) : "|joints=moving";
  return k;
}

nlohmann::json file_stamps(const std::vector<ClipRef>& refs) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : refs) {
    struct stat st {};
    if (::stat(r.path.c_str(), &st) != 0) throw InputError(r.path, "cannot read this clip");
    a.push_back({r.path, static_cast<int64_t>(st.st_size), static_cast<int64_t>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec});
  }
  return a;
}

Motion load_prepared(const ClipRef& ref, const DatasetOptions& options) {
  MotionReadOptions ro;
  ro.keep_text = false;
  ro.smpl_model = options.smpl_model;
  Motion m = prepare_motion(read_motion(ref.path, ro), options);
  m.drop_source();
  return m;
}

// Reads the header of an existing cache file; null when it is absent or not a cache.
nlohmann::json read_header(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return nullptr;
  char magic[8];
  uint64_t at = 0, len = 0;
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return nullptr;
  if (!in.read(reinterpret_cast<char*>(&at), 8) || !in.read(reinterpret_cast<char*>(&len), 8)) return nullptr;
  std::string text(len, '\0');
  in.seekg(static_cast<std::streamoff>(at));
  if (!in.read(text.data(), static_cast<std::streamsize>(len))) return nullptr;
  try {
    return nlohmann::json::parse(text);
  } catch (const std::exception&) {
    return nullptr;
  }
}

void build(const std::string& folder, const DatasetOptions& options, const std::vector<std::string>* names, const std::vector<ClipRef>& refs,
           const nlohmann::json& key_and_stamps, const std::string& file, bool quiet) {
  std::vector<size_t> train;
  for (size_t i = 0; i < refs.size(); ++i)
    if (refs[i].split == Split::Train) train.push_back(i);
  if (train.empty()) throw InputError(folder, "no clip falls in the training split");
  Progress bar("pose cache", static_cast<long>(refs.size() + (names ? 0 : train.size())), quiet);
  bar.log("building the pose cache of " + folder + " (" + std::to_string(refs.size()) + " clips) in " + file);
  long done = 0;
  const Motion first = load_prepared(refs.front(), options);
  const Skeleton sk = first.skeleton();
  auto check = [&](const Motion& m, const ClipRef& r) {
    const std::string diff = sk.topology_difference(m.skeleton());
    if (!diff.empty()) throw InputError(r.path, "skeleton differs from the folder's first clip (" + refs.front().path + "): " + diff);
  };
  std::vector<int> body;
  std::vector<Quat> fixed;
  if (names) {
    body = joints_by_name(sk, *names, folder);
    const Motion t = load_prepared(refs[train.front()], options);
    fixed.assign(t.rotations_of(0), t.rotations_of(0) + sk.num_joints());
  } else {  // the joints that move anywhere in the training split (data/dataset.hpp's select_moving_joints)
    std::vector<bool> moves(sk.num_joints(), false);
    int root = 0;
    for (size_t k = 0; k < train.size(); ++k) {
      const Motion m = load_prepared(refs[train[k]], options);
      check(m, refs[train[k]]);
      if (k == 0) {
        root = motion_root(m);
        fixed.assign(m.rotations_of(0), m.rotations_of(0) + sk.num_joints());
      }
      for (int j : animated_joints(m, 0, -1, 1e-3)) moves[j] = true;
      bar.update(++done);
    }
    for (int j = root + 1; j < sk.num_joints(); ++j)
      if (moves[j] && sk.has_full_rotation(j)) body.push_back(j);
    if (body.empty()) throw InputError(folder, "no joint moves in the training split");
  }
  const Eigen::Index C = 3 * static_cast<Eigen::Index>(body.size());
  std::vector<long double> sum(C, 0.0L), sum2(C, 0.0L);
  long double train_rows = 0;
  nlohmann::json clips = nlohmann::json::array();
  AtomicOutput out(file);
  {
    std::ofstream f(out.temp_path(), std::ios::binary);
    if (!f) throw InputError(file, "cannot write the pose cache here (set MDN_CACHE to a writable folder)");
    f.write(std::string(kDataStart, '\0').data(), kDataStart);
    int64_t offset = 0;
    std::vector<double> row(C);
    for (const auto& r : refs) {
      const Motion m = load_prepared(r, options);
      check(m, r);
      const PoseMatrix p = body_pose(m, body);
      for (Eigen::Index t = 0; t < p.rows(); ++t) {
        for (Eigen::Index c = 0; c < C; ++c) {
          row[c] = p(t, c);
          if (r.split == Split::Train) {
            sum[c] += p(t, c);
            sum2[c] += static_cast<long double>(p(t, c)) * p(t, c);
          }
        }
        f.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(C * sizeof(double)));
      }
      if (r.split == Split::Train) train_rows += p.rows();
      clips.push_back({{"path", r.path}, {"split", split_name(r.split)}, {"rows", p.rows()}, {"offset", offset}});
      offset += p.rows() * C;
      bar.update(++done);
    }
    std::vector<double> mean(C), sd(C);
    for (Eigen::Index c = 0; c < C; ++c) {
      mean[c] = static_cast<double>(sum[c] / train_rows);
      sd[c] = static_cast<double>(std::sqrt(std::max(0.0L, sum2[c] / train_rows - (sum[c] / train_rows) * (sum[c] / train_rows))));
    }
    nlohmann::json rot = nlohmann::json::array();
    for (const auto& q : fixed) rot.push_back({q.w(), q.x(), q.y(), q.z()});
    nlohmann::json h = key_and_stamps;
    h["skeleton"] = skeleton_to_json(sk);
    h["body_joints"] = body;
    h["fixed_rotations"] = rot;
    h["fps"] = options.fps;
    h["clips"] = clips;
    h["train_mean"] = mean;
    h["train_sd"] = sd;
    const std::string text = h.dump();
    const uint64_t at = kDataStart + static_cast<uint64_t>(offset) * sizeof(double), len = text.size();
    f.write(text.data(), static_cast<std::streamsize>(len));
    f.seekp(0);
    f.write(kMagic, 8);
    f.write(reinterpret_cast<const char*>(&at), 8);
    f.write(reinterpret_cast<const char*>(&len), 8);
    if (!f.flush()) throw InputError(file, "cannot write the pose cache (disk full?)");
  }
  out.commit();
  bar.finish();
}

Split split_from_name(const std::string& s) {
  if (s == split_name(Split::Train)) return Split::Train;
  if (s == split_name(Split::Validation)) return Split::Validation;
  return Split::Test;
}

}  // namespace

std::string default_pose_cache_dir() {
  if (const char* c = std::getenv("MDN_CACHE"); c && *c) return c;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::string(x) + "/mdn";
  if (const char* h = std::getenv("HOME"); h && *h) return std::string(h) + "/.cache/mdn";
  return (fs::temp_directory_path() / "mdn-cache").string();
}

PoseCache PoseCache::open(const std::string& folder, const DatasetOptions& options, const std::vector<std::string>* names,
                          const std::string& cache_dir, bool quiet) {
  const auto refs = scan_clips(folder, options.split ? &*options.split : nullptr);
  const std::string key = cache_key(folder, options, names);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(key)));
  std::error_code ec;
  fs::create_directories(cache_dir, ec);
  const std::string file = (fs::path(cache_dir) / (fs::path(fs::absolute(folder).lexically_normal()).filename().string() + "-" + hex + ".poses")).string();
  const nlohmann::json stamps = {{"key", key}, {"files", file_stamps(refs)}};
  const int lock = ::open((file + ".lock").c_str(), O_RDWR | O_CREAT, 0644);
  if (lock < 0) throw InputError(cache_dir, "cannot write the pose cache here (set MDN_CACHE to a writable folder)");
  ::flock(lock, LOCK_EX);
  PoseCache c;
  try {
    nlohmann::json h = read_header(file);
    if (h.is_null() || h.value("key", "") != key || h.value("files", nlohmann::json()) != stamps["files"]) {
      build(folder, options, names, refs, stamps, file, quiet);
      h = read_header(file);
    } else if (!quiet) {
      std::fprintf(stderr, "using the pose cache %s\n", file.c_str());
    }
    if (h.is_null()) throw InputError(file, "the pose cache just written cannot be read back");
    c.folder_ = folder;
    c.skeleton_ = skeleton_from_json(h.at("skeleton"), file);
    c.body_joints_ = h.at("body_joints").get<std::vector<int>>();
    for (const auto& q : h.at("fixed_rotations")) c.fixed_rotations_.emplace_back(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(), q[3].get<double>());
    c.fps_ = h.at("fps").get<double>();
    for (const auto& e : h.at("clips"))
      c.clips_.push_back({e.at("path").get<std::string>(), split_from_name(e.at("split").get<std::string>()), e.at("rows").get<int64_t>(),
                          e.at("offset").get<int64_t>()});
    const auto mean = h.at("train_mean").get<std::vector<double>>(), sd = h.at("train_sd").get<std::vector<double>>();
    c.mean_ = Eigen::Map<const Eigen::RowVectorXd>(mean.data(), static_cast<Eigen::Index>(mean.size()));
    c.sd_ = Eigen::Map<const Eigen::RowVectorXd>(sd.data(), static_cast<Eigen::Index>(sd.size()));
    c.attach(file);
  } catch (...) {
    ::flock(lock, LOCK_UN);
    ::close(lock);
    throw;
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return c;
}

void PoseCache::attach(const std::string& file) {
  file_ = file;
  fd_ = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw InputError(file, "cannot open the pose cache");
  struct stat st {};
  ::fstat(fd_, &st);
  for (const auto& c : clips_)
    if (kDataStart + static_cast<size_t>(c.offset + c.rows * cols()) * sizeof(double) > static_cast<size_t>(st.st_size))
      throw InputError(file, "the pose cache is truncated; delete it");
}

PoseCache::PoseCache(PoseCache&& o) noexcept { *this = std::move(o); }

PoseCache& PoseCache::operator=(PoseCache&& o) noexcept {
  if (this == &o) return *this;
  if (fd_ >= 0) ::close(fd_);
  folder_ = std::move(o.folder_);
  file_ = std::move(o.file_);
  skeleton_ = std::move(o.skeleton_);
  body_joints_ = std::move(o.body_joints_);
  fixed_rotations_ = std::move(o.fixed_rotations_);
  fps_ = o.fps_;
  clips_ = std::move(o.clips_);
  mean_ = std::move(o.mean_);
  sd_ = std::move(o.sd_);
  fd_ = o.fd_;
  o.fd_ = -1;
  return *this;
}

PoseCache::~PoseCache() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<int> PoseCache::of_split(Split s) const {
  std::vector<int> out;
  for (size_t i = 0; i < clips_.size(); ++i)
    if (clips_[i].split == s) out.push_back(static_cast<int>(i));
  return out;
}

std::vector<std::string> PoseCache::paths_of_split(Split s) const {
  std::vector<std::string> out;
  for (int i : of_split(s)) out.push_back(clips_[i].path);
  return out;
}

PoseMatrix PoseCache::read(int clip, int64_t start, int64_t n) const {
  const PoseCacheClip& c = clips_.at(static_cast<size_t>(clip));
  if (start < 0 || n < 0 || start + n > c.rows)
    throw std::out_of_range("pose cache: rows [" + std::to_string(start) + ", " + std::to_string(start + n) + ") of " + c.path + " (" +
                            std::to_string(c.rows) + " rows)");
  const Eigen::Index C = cols();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows(n, C);
  const size_t bytes = static_cast<size_t>(n * C) * sizeof(double);
  const off_t at = static_cast<off_t>(kDataStart + static_cast<size_t>(c.offset + start * C) * sizeof(double));
  for (size_t done = 0; done < bytes;) {
    const ssize_t got = ::pread(fd_, reinterpret_cast<char*>(rows.data()) + done, bytes - done, at + static_cast<off_t>(done));
    if (got <= 0) throw InputError(file_, "cannot read the pose cache (changed while training?)");
    done += static_cast<size_t>(got);
  }
  PoseMatrix out = rows;
  return out;
}

}  // namespace mdn
