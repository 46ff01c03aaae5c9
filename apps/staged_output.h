/// @file
/// Output files written beside their targets and renamed into place only when every one of
/// them is complete, so a failed run leaves no partial output.
#pragma once

#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace cdf::app {

class StagedOutput {
 public:
  StagedOutput() = default;
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;
  /// Removes whatever was staged and not committed.
  ~StagedOutput();

  /// A stream to write `path`'s content to.
  /// @throw InputError if the staging file cannot be created
  std::ostream& open(const std::string& path);
  /// Flushes and renames every staged file into place.
  /// @throw InputError if a write or a rename failed
  void commit();

 private:
  struct File {
    std::string path, staging;
    std::ofstream stream;
  };
  std::vector<std::unique_ptr<File>> files_;
};

}  // namespace cdf::app
