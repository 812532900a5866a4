#pragma once
// The reconstruction report, one schema for the CLI and the studio (docs/formats.md):
// {"format": "likeness-reconstruction-report/2", "units": "mm", "method", "inputs" (each file with its
// SHA-256), "setup" (the method's figures), "setup_ms", "dowels" (as placed, with each variant's depth and,
// for a fitted surface, its residual), "variants" (table, fills, the method's figures)}. The caller adds
// "outputs" and "total_ms"; the studio adds "project".

#include <vector>

#include "core/json_file.h"
#include "methods/reconstruction_method.h"
#include "reconstruction/case.h"

namespace likeness::reconstruction {

inline constexpr const char* kReportFormat = "likeness-reconstruction-report/2";

// The report of `faces` (one per variant of `c`, in order) made by `method`. Reads each input file once for
// its digest; throws Error when one cannot be read.
Json reconstructionReport(const Case& c, const methods::ReconstructionMethod& method,
                          const std::vector<methods::MethodFace>& faces);

}  // namespace likeness::reconstruction
