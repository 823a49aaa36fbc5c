// The claims section of report.md (bench/claims): for every claim of data/claims.json and every
// corpus family, n (scenarios where the claim was decided), how many hold, the fraction with its
// 95 % Wilson interval, how many were not applicable, and the first scenarios where it fails; then
// each named failure with the rows and numbers that decided it. Claims that read timing columns go
// into their own table whose number columns are marked "(time ratio)", so that comparing two
// reports (report_compare.hpp) leaves them out; claims with "needs" are shown as not evaluated.
//
// Files: claims.csv (one line per claim and family) and claim_evaluations.csv (one line per claim
// and scenario: verdict and the deciding numbers). Both carry depends_on_timing = yes|no.
// Deterministic: the same rows and claims give the same text.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "bench/claims/claim_definition.hpp"
#include "bench/results/results.hpp"

namespace smoothbench {

struct ClaimsSection {
  /// The section's body (the report writes its heading); empty (and no files) when there are
  /// no claims.
  std::string markdown;
  std::vector<std::pair<std::string, std::string>> files;  // file name, content
};

ClaimsSection claimsSection(const std::vector<ClaimDefinition>& claims,
                            const std::vector<ResultRow>& rows);

}  // namespace smoothbench
