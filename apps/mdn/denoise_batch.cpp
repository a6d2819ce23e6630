#include "denoise_batch.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "mdn/io/atomic_file.hpp"
#include "mdn/io/file_batch.hpp"
#include "mdn/io/input_error.hpp"
#include "mdn/util/progress.hpp"

namespace fs = std::filesystem;

namespace mdn::cli {
namespace {

struct Outcome {
  std::string status = "todo";  // done | skipped | failed
  std::string message;         // the failure
  DenoiseFileReport report;
};

FileBatchOptions batch_options(const BatchFlags& b) {
  FileBatchOptions o;
  o.extensions.clear();
  for (std::string e : b.extensions) {
    if (e.empty()) continue;
    if (e[0] != '.') e = "." + e;
    for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    o.extensions.push_back(e);
  }
  if (!b.shard.empty()) std::tie(o.shard, o.shards) = parse_shard(b.shard);
  return o;
}

nlohmann::json summary_json(const Cli& cli, const BatchFlags& b, const std::vector<BatchItem>& items, const std::vector<Outcome>& outcomes,
                            double seconds) {
  nlohmann::json files = nlohmann::json::array(), failures = nlohmann::json::array(), warnings = nlohmann::json::array();
  long done = 0, skipped = 0, failed = 0, frames = 0;
  for (size_t i = 0; i < items.size(); ++i) {
    const Outcome& o = outcomes[i];
    nlohmann::json f = {{"input", items[i].input}, {"output", items[i].output}, {"status", o.status}};
    if (o.status == "done") {
      ++done;
      frames += o.report.frames;
      f["method"] = o.report.method;
      f["frames"] = o.report.frames;
      f["denoise_s"] = o.report.seconds;
      if (const auto& p = o.report.pins)
        f["keep_contacts"] = {{"foot_points", p->points},
                              {"contact_share", p->point_frames ? static_cast<double>(p->contact_frames) / p->point_frames : 0.0},
                              {"skate_before_mm", p->skate_before_mm},
                              {"skate_after_mm", p->skate_after_mm},
                              {"leg_frames_pinned", p->frames_pinned},
                              {"held_short", p->held_short},
                              {"max_shortfall_mm", p->max_shortfall_mm}};
    } else if (o.status == "skipped") {
      ++skipped;
    } else {
      ++failed;
      f["message"] = o.message;
      failures.push_back({{"input", items[i].input}, {"message", o.message}});
    }
    for (const auto& w : o.report.warnings) warnings.push_back({{"input", items[i].input}, {"message", w}});
    files.push_back(std::move(f));
  }
  return {{"command", cli.command_line},
          {"shard", b.shard.empty() ? "1/1" : b.shard},
          {"jobs", b.jobs},
          {"files", items.size()},
          {"done", done},
          {"skipped", skipped},
          {"failed", failed},
          {"frames", frames},
          {"seconds", seconds},
          {"files_per_s", seconds > 0 ? done / seconds : 0.0},
          {"frames_per_s", seconds > 0 ? frames / seconds : 0.0},
          {"failures", failures},
          {"warnings", warnings},
          {"per_file", files}};
}

}  // namespace

void run_denoise_batch(const Cli& cli, const DenoiseFlags& flags, const BatchFlags& batch, const std::vector<std::string>& inputs,
                       const std::string& out_dir) {
  if (batch.jobs < 1) throw InputError("-j", "expected at least 1 job, found " + std::to_string(batch.jobs));
  MethodPicker methods(cli, flags);  // a bad method fails before any file is read
  const FileBatchOptions options = batch_options(batch);
  if (fs::exists(out_dir) && !fs::is_directory(out_dir)) throw InputError(out_dir, "is a file; a batch writes into a folder");
  const std::vector<BatchItem> items = plan_file_batch(inputs, out_dir, options);
  if (items.empty()) throw InputError(inputs.front(), "no file to denoise here (looked for " + fmt::format("{}", fmt::join(options.extensions, " ")) + ")");
  const std::string summary = !batch.summary.empty() ? batch.summary
                              : options.shards > 1   ? (fs::path(out_dir) / fmt::format("denoise-summary-{}-of-{}.json", options.shard, options.shards)).string()
                                                     : (fs::path(out_dir) / "denoise-summary.json").string();
  if (!batch.summary.empty() && !fs::path(batch.summary).parent_path().empty() && !fs::is_directory(fs::path(batch.summary).parent_path()))
    throw InputError(batch.summary, "its folder does not exist");
  fs::create_directories(out_dir);

  std::vector<Outcome> outcomes(items.size());
  std::vector<size_t> todo;
  for (size_t i = 0; i < items.size(); ++i) {
    if (!batch.redo && fs::exists(items[i].output))
      outcomes[i].status = "skipped";
    else
      todo.push_back(i);
  }
  std::vector<std::string> outputs;
  for (size_t i : todo) outputs.push_back(items[i].output);
  remove_stale_temporaries(outputs);  // what a killed run was writing
  const auto t0 = std::chrono::steady_clock::now();
  Progress progress("denoise", static_cast<long>(todo.size()), cli.quiet);
  if (!cli.quiet && todo.size() < items.size())
    progress.log(fmt::format("denoise: {} of {} files are done already (their outputs exist; --redo does them again)", items.size() - todo.size(),
                             items.size()));
  progress.update(0);
  std::mutex mu;
  std::atomic<size_t> next{0};
  long finished = 0, failed = 0;
  auto work = [&] {
    for (size_t k; (k = next++) < todo.size();) {
      const size_t i = todo[k];
      Outcome o;
      try {
        fs::create_directories(fs::path(items[i].output).parent_path());
        o.report = denoise_file(flags, methods, items[i].input, items[i].output);
        o.status = "done";
      } catch (const InputError& e) {
        o.status = "failed";
        o.message = e.what();
      } catch (const std::exception& e) {
        o.status = "failed";
        o.message = items[i].input + ": error: " + e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      if (o.status == "failed") {
        ++failed;
        progress.log("failed: " + o.message);
      }
      outcomes[i] = std::move(o);
      progress.update(++finished, failed ? fmt::format("{} failed", failed) : "");
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(batch.jobs, static_cast<int>(todo.size())); ++t) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();
  progress.finish();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json s = summary_json(cli, batch, items, outcomes, seconds);
  write_file_atomically(summary, s.dump(1) + "\n");
  if (!cli.quiet)
    fmt::print(stderr, "denoise: {} files: {} denoised, {} already done, {} failed; {} frames in {:.1f} s ({:.2f} files/s, {:.0f} frames/s, {} jobs) -> {} (summary {})\n",
               items.size(), s["done"].get<long>(), s["skipped"].get<long>(), failed, s["frames"].get<long>(), seconds, s["files_per_s"].get<double>(),
               s["frames_per_s"].get<double>(), batch.jobs, out_dir, summary);
  if (failed > 0)
    throw InputError(summary, fmt::format("{} of {} files failed; the first: {}", failed, items.size(), s["failures"][0]["message"].get<std::string>()));
}

}  // namespace mdn::cli
