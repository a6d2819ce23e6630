#include "mdn/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "mdn/io/input_error.hpp"

namespace mdn {

namespace fs = std::filesystem;

AtomicOutput::AtomicOutput(std::string destination) : destination_(std::move(destination)) {
  std::random_device rd;
  const fs::path d(destination_);
  temp_ = (d.parent_path() / ("." + d.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                              std::to_string(rd() % 1000000)))
              .string();
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) std::remove(temp_.c_str());
}

void remove_stale_temporaries(const std::vector<std::string>& destinations) {
  std::map<fs::path, std::set<std::string>> by_folder;
  for (const auto& d : destinations) by_folder[fs::path(d).parent_path()].insert(fs::path(d).filename().string());
  for (const auto& [folder, names] : by_folder) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder.empty() ? fs::path(".") : folder, ec)) {
      const std::string n = e.path().filename().string();
      const auto tmp = n.rfind(".tmp");
      if (n.size() > 1 && n[0] == '.' && tmp != std::string::npos && names.count(n.substr(1, tmp - 1))) fs::remove(e.path(), ec);
    }
  }
}

void AtomicOutput::commit() {
  int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  if (std::rename(temp_.c_str(), destination_.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temp_ + " to " + destination_);
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill) {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path(), std::ios::binary);
    if (!f) throw InputError(path, "cannot create the output file (does its directory exist and is it writable?)");
    fill(f);
    f.flush();
    if (!f) throw std::runtime_error(path + ": write failed (disk full?)");
  }
  out.commit();
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, [&](std::ostream& o) { o.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); });
}

void ensure_writable_output(const std::string& output, const std::vector<std::string>& inputs, bool force) {
  std::error_code ec;
  const fs::path out(output);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(output, "the output directory does not exist");
  if (force) return;
  for (const auto& in : inputs) {
    if (fs::exists(out, ec) && fs::equivalent(out, fs::path(in), ec))
      throw InputError(output, "refusing to overwrite the input file (pass --force to allow it)");
  }
}

std::string read_file(const std::string& path, unsigned long long max_bytes) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file");
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, expected a file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read the file size");
  if (size > max_bytes)
    throw InputError(path, "file is " + std::to_string(size) + " bytes, over the limit of " + std::to_string(max_bytes));
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "cannot open the file");
  std::string data(size, '\0');
  f.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<unsigned long long>(f.gcount()) != size) throw InputError(path, "could not read the whole file");
  return data;
}

}  // namespace mdn
