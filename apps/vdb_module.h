/// @file
/// The `.vdb` writer as a module the command line loads only when `--out-vdb` asks for it:
/// OpenVDB's library, linked with immediate binding, resolves about 69,000 symbols when it is
/// loaded, which took about 35 ms of every start (more than any thesis case takes to mesh).
#pragma once

#include <ostream>
#include <string>

#include "core/field.h"
#include "dim3/vdb_io.h"

/// The module's entry: write_vdb, with an InputError's message returned (false) instead of
/// thrown, as the module holds its own copies of our types.
extern "C" bool cdfmesh_write_vdb(const cdf::Field<3>& field, const cdf::VdbBand& band,
                                  std::ostream& out, cdf::VdbSummary& summary, std::string& error);

namespace cdf::app {

/// write_vdb through the module (`cdfmesh_vdb.so`, beside the executable or where the install
/// puts it), loaded by the first call and never unloaded.
/// @throw InputError as write_vdb does; std::runtime_error if the module cannot be loaded
VdbSummary write_vdb_by_module(const Field<3>& field, const VdbBand& band, std::ostream& out);

}  // namespace cdf::app
