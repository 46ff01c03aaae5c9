#include "apps/vdb_module.h"

#include "core/errors.h"

extern "C" [[gnu::visibility("default")]] bool cdfmesh_write_vdb(const cdf::Field<3>& field,
                                                                 const cdf::VdbBand& band,
                                                                 std::ostream& out,
                                                                 cdf::VdbSummary& summary,
                                                                 std::string& error) {
  try {
    summary = cdf::write_vdb(field, band, out);
    return true;
  } catch (const cdf::InputError& e) {
    error = e.what();
    return false;
  }
}
