#include "mdn/train/checkpoint.hpp"

#include <ATen/CPUGeneratorImpl.h>
#include <zlib.h>

#include <algorithm>
#include <mutex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/skeleton_json.hpp"

namespace mdn {

namespace fs = std::filesystem;

namespace {

std::string name_of(int epoch) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "epoch_%06d", epoch);
  return buf;
}

torch::Tensor string_tensor(const std::string& s) {
  auto t = torch::empty({static_cast<int64_t>(s.size())}, torch::kUInt8);
  std::memcpy(t.data_ptr(), s.data(), s.size());
  return t;
}

std::string tensor_string(const torch::Tensor& t) {
  auto c = t.contiguous();
  return std::string(static_cast<const char*>(c.data_ptr()), static_cast<size_t>(c.numel()));
}

std::vector<int> epochs_in(const std::string& folder) {
  std::vector<int> out;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return out;
  for (auto& e : fs::directory_iterator(folder, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() == 15 && n.rfind("epoch_", 0) == 0 && n.substr(12) == ".pt") out.push_back(std::stoi(n.substr(6, 6)));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

long long file_crc32(const std::string& path, long long* size) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return -1;
  uLong crc = crc32(0L, Z_NULL, 0);
  long long n = 0;
  std::vector<char> buf(1 << 16);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    const auto got = f.gcount();
    if (got <= 0) break;
    crc = crc32(crc, reinterpret_cast<const Bytef*>(buf.data()), static_cast<uInt>(got));
    n += got;
  }
  if (size) *size = n;
  return static_cast<long long>(crc);
}

void save_checkpoint(const std::string& folder, const CheckpointRecord& record, torch::nn::Module& model,
                     torch::optim::Optimizer& optimizer, int keep) {
  fs::create_directories(folder);
  const std::string base = (fs::path(folder) / name_of(record.epoch)).string();
  torch::serialize::OutputArchive archive, m, o;
  model.save(m);
  optimizer.save(o);
  archive.write("model", m);
  archive.write("optimizer", o);
  archive.write("rng", at::detail::getDefaultCPUGenerator().get_state());
  nlohmann::json meta = {{"epoch", record.epoch}, {"state", record.state}};
  archive.write("record", string_tensor(meta.dump()));
  {
    AtomicOutput out(base + ".pt");
    archive.save_to(out.temp_path());
    out.commit();
  }
  long long size = 0;
  const long long crc = file_crc32(base + ".pt", &size);
  write_json_file(base + ".seal", {{"size", size}, {"crc32", crc}});
  auto all = epochs_in(folder);
  for (size_t i = 0; i + keep < all.size(); ++i) {
    const std::string old = (fs::path(folder) / name_of(all[i])).string();
    std::remove((old + ".pt").c_str());
    std::remove((old + ".seal").c_str());
  }
}

std::optional<CheckpointRecord> load_latest_checkpoint(const std::string& folder, torch::nn::Module& model,
                                                       torch::optim::Optimizer& optimizer, std::vector<std::string>* warnings) {
  auto all = epochs_in(folder);
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    const std::string base = (fs::path(folder) / name_of(*it)).string();
    try {
      const auto seal = read_json_file(base + ".seal");
      long long size = 0;
      const long long crc = file_crc32(base + ".pt", &size);
      if (seal.at("size").get<long long>() != size || seal.at("crc32").get<long long>() != crc)
        throw std::runtime_error("size or CRC does not match its seal");
      torch::serialize::InputArchive archive, m, o;
      archive.load_from(base + ".pt");
      archive.read("model", m);
      archive.read("optimizer", o);
      model.load(m);
      optimizer.load(o);
      torch::Tensor rng, rec;
      archive.read("rng", rng);
      archive.read("record", rec);
      at::Generator gen = at::detail::getDefaultCPUGenerator();
      std::lock_guard<std::mutex> lock(gen.mutex());
      gen.set_state(rng);
      const auto meta = nlohmann::json::parse(tensor_string(rec));
      CheckpointRecord r;
      r.epoch = meta.at("epoch").get<int>();
      r.state = meta.at("state");
      return r;
    } catch (const std::exception& e) {
      if (warnings) warnings->push_back(base + ".pt: unusable checkpoint (" + std::string(e.what()).substr(0, 200) + "), trying the previous one");
    }
  }
  return std::nullopt;
}

void TrainingRun::resume(const std::string& folder, torch::nn::Module& model, torch::optim::Optimizer& optimizer, std::mt19937_64& rng,
                         bool quiet) {
  std::vector<std::string> warnings;
  auto rec = load_latest_checkpoint(folder, model, optimizer, &warnings);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  if (!rec) {
    if (!quiet) std::fprintf(stderr, "no checkpoint in %s; starting afresh\n", folder.c_str());
    return;
  }
  start_epoch = rec->epoch;
  best = rec->state.at("best").get<double>();
  best_epoch = rec->state.at("best_epoch").get<int>();
  since_best = rec->state.at("since_best").get<int>();
  history = rec->state.at("history");
  seconds_before = rec->state.value("seconds", 0.0);
  std::istringstream rs(rec->state.at("rng").get<std::string>());
  rs >> rng;
  if (!quiet) std::fprintf(stderr, "resuming after epoch %d from %s\n", start_epoch, folder.c_str());
}

bool TrainingRun::record(int epoch, double objective) {
  if (objective < best) {
    best = objective;
    best_epoch = epoch + 1;
    since_best = 0;
    return true;
  }
  ++since_best;
  return false;
}

bool TrainingRun::end_epoch(const std::string& folder, int epoch, double seconds, const std::mt19937_64& rng, torch::nn::Module& model,
                            torch::optim::Optimizer& optimizer, int patience, int stop_after, std::string* why) {
  CheckpointRecord rec;
  rec.epoch = epoch + 1;
  std::ostringstream rs;
  rs << rng;
  rec.state = {{"best", best}, {"best_epoch", best_epoch}, {"since_best", since_best}, {"history", history}, {"seconds", seconds}, {"rng", rs.str()}};
  if (writes) {
    std::filesystem::create_directories(folder);
    write_json_file((std::filesystem::path(folder) / "history.json").string(), history);
    save_checkpoint(folder, rec, model, optimizer);
  }
  ++run_epochs;
  if (patience > 0 && since_best >= patience) {
    if (why) *why = "no improvement for " + std::to_string(patience) + " epochs: stopping (best epoch " + std::to_string(best_epoch) + ")";
    return true;
  }
  return stop_after > 0 && run_epochs >= stop_after;
}

}  // namespace mdn
