#include "apps/staged_output.h"

#include <cstdio>
#include <filesystem>

#include "core/errors.h"

namespace cdf::app {

StagedOutput::~StagedOutput() {
  for (auto& f : files_) {
    f->stream.close();
    std::error_code ignored;
    std::filesystem::remove(f->staging, ignored);
  }
}

std::ostream& StagedOutput::open(const std::string& path) {
  auto f = std::make_unique<File>();
  f->path = path;
  f->staging = path + ".tmp~";
  f->stream.open(f->staging, std::ios::binary);
  if (!f->stream) throw InputError(path + ": cannot open for writing");
  files_.push_back(std::move(f));
  return files_.back()->stream;
}

void StagedOutput::commit() {
  for (auto& f : files_) {
    f->stream.close();
    if (!f->stream) throw InputError(f->path + ": write failed");
  }
  for (auto& f : files_) {
    std::error_code ec;
    std::filesystem::rename(f->staging, f->path, ec);
    if (ec) throw InputError(f->path + ": cannot move into place: " + ec.message());
  }
  files_.clear();
}

}  // namespace cdf::app
