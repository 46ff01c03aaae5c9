#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "apps/vdb_module.h"
#include "core/errors.h"

namespace cdf::app {
namespace {

/// The module beside the executable (the build tree), else where the install puts it. A path,
/// not a run path: the sanitizers' dlopen searches its own library's run path, not ours. Never
/// relative: that would load whatever lies at it from the working folder.
std::filesystem::path module_path() {
  std::error_code error;
  const std::filesystem::path bin =
      std::filesystem::read_symlink("/proc/self/exe", error).parent_path();
  if (error || !bin.is_absolute())
    throw std::runtime_error("--out-vdb: no folder of the executable to load the writer from: " +
                             error.message());
  std::filesystem::path beside = bin / "cdfmesh_vdb.so";
  if (std::filesystem::exists(beside, error)) return beside;
  return bin / CDFMESH_BIN_TO_MODULE / "cdfmesh_vdb.so";
}

}  // namespace

VdbSummary write_vdb_by_module(const Field<3>& field, const VdbBand& band, std::ostream& out) {
  // Never closed: OpenVDB keeps its registries until the process ends.
  void* const module = dlopen(module_path().c_str(), RTLD_NOW | RTLD_LOCAL);
  if (module == nullptr) {
    const char* const why = dlerror();
    throw std::runtime_error(std::string("--out-vdb: cannot load the OpenVDB writer: ") +
                             (why != nullptr ? why : "unknown reason"));
  }
  const auto entry =
      reinterpret_cast<decltype(&cdfmesh_write_vdb)>(dlsym(module, "cdfmesh_write_vdb"));
  if (entry == nullptr)
    throw std::runtime_error("--out-vdb: the OpenVDB writer module has no entry");
  VdbSummary summary;
  std::string error;
  if (!entry(field, band, out, summary, error)) throw InputError(error);
  return summary;
}

}  // namespace cdf::app
