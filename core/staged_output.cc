#include "core/staged_output.h"

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <sstream>

namespace canyon {
namespace fs = std::filesystem;

namespace {
std::atomic<int> g_counter{0};  // unique staging names within a process
}

Result<StagedOutput> StagedOutput::Begin(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return BadInput("cannot create output folder: " + ec.message(), dir.string());
  if (!fs::is_directory(dir)) return BadInput("output path is not a folder", dir.string());
  const fs::path staging =
      dir / (".staging-" + std::to_string(::getpid()) + "-" + std::to_string(g_counter++));
  fs::create_directories(staging, ec);
  if (ec) return BadInput("cannot create staging folder: " + ec.message(), staging.string());
  return StagedOutput(dir, staging);
}

StagedOutput::StagedOutput(StagedOutput&& o) noexcept
    : final_(std::move(o.final_)), staging_(std::move(o.staging_)), committed_(o.committed_) {
  o.committed_ = true;  // the moved-from object owns nothing
  o.staging_.clear();
}

StagedOutput::~StagedOutput() {
  if (!committed_ && !staging_.empty()) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

fs::path StagedOutput::Path(const std::string& relative) const {
  const fs::path p = staging_ / relative;
  std::error_code ec;
  fs::create_directories(p.parent_path(), ec);
  return p;
}

Status StagedOutput::Commit() {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(staging_, ec);
       !ec && it != fs::recursive_directory_iterator(); ++it) {
    // Lexically: fs::relative would resolve a staged symbolic link to its target.
    const fs::path rel = it->path().lexically_relative(staging_);
    const fs::path dst = final_ / rel;
    if (!it->is_symlink() && it->is_directory()) {
      fs::create_directories(dst, ec);
      continue;
    }
    fs::create_directories(dst.parent_path(), ec);
    fs::rename(it->path(), dst, ec);
    if (ec) return Failure("cannot move " + it->path().string() + " to " + dst.string() + ": " + ec.message());
  }
  if (ec) return Failure("cannot list staging folder " + staging_.string() + ": " + ec.message());
  fs::remove_all(staging_, ec);
  committed_ = true;
  return Status::Ok();
}

Status WriteFileAtomic(const fs::path& path, const std::string& content) {
  const fs::path tmp = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return BadInput("cannot write file", path.string());
    out << content;
    if (!out) return Failure("write failed: " + path.string());
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Failure("cannot rename into " + path.string());
  }
  return Status::Ok();
}

Result<std::string> ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return NotFound("cannot open file", path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace canyon
