#include "cli/report_table.h"

#include <iomanip>
#include <sstream>

#include "checks/check_util.h"

namespace f2s::cli {

namespace {
std::string Threshold(const CheckResult& r) {
  if (r.status == CheckStatus::kSkipped) return "";
  if (r.relation == "in") return "[" + Fmt(r.threshold, 3) + ", " + Fmt(r.threshold_hi, 3) + "]";
  if (r.relation == "min") return "(minimize)";
  return r.relation + " " + Fmt(r.threshold, 3);
}
}  // namespace

void PrintEvaluation(const Evaluation& e, std::ostream& out, bool only_failures) {
  for (int tier = 1; tier <= 6; ++tier) {
    bool header = false;
    for (const auto& r : e.results) {
      if (r.tier != tier || (only_failures && !r.fail())) continue;
      if (!header) {
        out << "Tier " << tier << "\n";
        out << "  " << std::left << std::setw(26) << "id" << std::setw(5) << "crit" << std::setw(20) << "kind"
            << std::setw(9) << "mode" << std::setw(8) << "status" << std::setw(12) << "measured" << std::setw(18)
            << "threshold" << "offenders\n";
        header = true;
      }
      std::string offenders;
      for (size_t k = 0; k < r.offenders.size(); ++k) offenders += (k ? ", " : "") + r.offenders[k];
      out << "  " << std::left << std::setw(26) << r.id.substr(0, 25) << std::setw(5) << r.criterion << std::setw(20)
          << r.kind << std::setw(9) << r.mode.substr(0, 8) << std::setw(8) << ToString(r.status) << std::setw(12)
          << (r.status == CheckStatus::kSkipped ? "" : Fmt(r.measured, 3) + " " + (r.unit == "m" ? "" : r.unit))
          << std::setw(18) << Threshold(r) << offenders << "\n";
    }
  }
}

void PrintTierSummary(const Evaluation& e, std::ostream& out) {
  out << "summary:";
  for (int t = 1; t <= 6; ++t) {
    const auto& s = e.tiers[t];
    out << "  T" << t << " " << s.passed << "/" << (s.passed + s.failed);
    if (s.skipped) out << " (" << s.skipped << " skipped)";
  }
  out << "\n  numeric constraints passed: " << e.numeric_passed() << "/" << e.numeric_total()
      << (e.t1_all_pass() ? "; every T1 constraint passes in every mode" : "; some T1 constraint fails") << "\n";
}

}  // namespace f2s::cli
