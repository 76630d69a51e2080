// The comparison of catch-study variants from their stored records, and its
// tables (catch_study_variants.hpp).
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <set>
#include <sstream>

#include "catchopt/core/checked_output.hpp"
#include "catchopt/experiments/catch_study_variants.hpp"

namespace catchopt::experiments {

namespace {

const std::vector<std::string>& failureCauses() {
  static const std::vector<std::string> causes = {"time", "speed", "torque", "solver", "unposed"};
  return causes;
}
const std::vector<std::string>& missCauses() {
  static const std::vector<std::string> causes = {"inverse_kinematics", "estimate_too_late", "infeasible",
                                                  "arrival_speed",      "termination",       "tracking"};
  return causes;
}

// Nearest rank, as catch_study.cpp ranks the CPU times; NaN when empty.
double rankOf(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, std::max<std::size_t>(r, 1) - 1)];
}

std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

// The p99.9 (nearest rank) over every step of the runs from their largest
// steps: the k = S - ceil(0.999 S) + 1 largest of all S steps are each among
// their own run's k largest, so the union of the kept lists holds them
// while k <= kLargestStepsKept. NaN otherwise, or if a run kept none.
double tailRank(const std::vector<const CatchRunRecord*>& runs, long steps, double q) {
  if (steps <= 0) return std::nan("");
  std::vector<double> largest;
  for (const CatchRunRecord* r : runs) {
    if (!r->largest_steps_stored) return std::nan("");
    largest.insert(largest.end(), r->largest_step_cpu_ms.begin(), r->largest_step_cpu_ms.end());
  }
  const long rank = std::max(1L, static_cast<long>(std::ceil(q * static_cast<double>(steps))));
  const auto k = static_cast<std::size_t>(steps - rank + 1);
  if (k > kLargestStepsKept || k > largest.size()) return std::nan("");
  std::nth_element(largest.begin(), largest.begin() + static_cast<long>(k - 1), largest.end(), std::greater<>());
  return largest[k - 1];
}

CatchVariantSummary summarizeVariant(const CatchStudyVariant& variant, const std::vector<CatchRunRecord>& records) {
  CatchVariantSummary v;
  v.name = variant.name;
  v.settings = joined(variant.settings, " ");
  std::vector<double> position, velocity, energy;
  std::vector<const CatchRunRecord*> runs;
  for (const CatchRunRecord& r : records) {
    if (r.variant != variant.name) continue;
    if (r.status == "solver_error") {
      ++v.errors;
      continue;
    }
    v.objective = r.objective;
    v.gamma = r.gamma;
    if (!r.ran) continue;
    ++v.catchable;
    v.caught += r.caught;
    position.push_back(r.position_error_m);
    velocity.push_back(r.velocity_error);
    energy.push_back(r.energy);
    v.solves += r.solves;
    v.failed_solves += r.failed_solves;
    v.least_time_fallbacks += r.least_time_fallbacks;
    for (const auto& [cause, count] : r.failure_causes) v.failure_causes[cause] += count;
    if (!r.first_failure_cause.empty()) {
      ++v.runs_with_loss;
      ++v.first_failure_causes[r.first_failure_cause];
    }
    if (!r.caught) ++v.miss_causes[r.miss_cause];
    v.steps += r.steps;
    v.steps_over_sample_time += r.steps_over_sample_time;
    v.max_step_cpu_ms = std::max(v.max_step_cpu_ms, r.max_step_cpu_ms);
    runs.push_back(&r);
  }
  v.p999_step_cpu_ms = tailRank(runs, v.steps, 0.999);
  v.rate = wilsonInterval(v.caught, v.catchable);
  v.loss_rate = wilsonInterval(v.runs_with_loss, v.catchable);
  v.position_median = rankOf(position, 0.5);
  v.position_p90 = rankOf(position, 0.9);
  v.velocity_median = rankOf(velocity, 0.5);
  v.velocity_p90 = rankOf(velocity, 0.9);
  v.energy_median = rankOf(energy, 0.5);
  return v;
}

}  // namespace

CatchComparison compareCatchVariants(const CatchComparisonSpec& spec, const std::vector<CatchRunRecord>& records) {
  CatchComparison c;
  c.first = spec.compare_first;
  c.second = spec.compare_second;
  for (const CatchStudyVariant& variant : spec.variants) c.variants.push_back(summarizeVariant(variant, records));
  // The stages are the throws' own: counted once per throw, from any variant.
  std::set<int> staged;
  for (const CatchRunRecord& r : records) {
    if (r.status == "solver_error" || !staged.insert(r.index).second) continue;
    ++c.stages[r.stage];
  }
  c.throws = static_cast<int>(staged.size());
  // Pairs: throws both variants ran (catchable, no failed worker).
  std::map<int, const CatchRunRecord*> first;
  for (const CatchRunRecord& r : records)
    if (r.variant == c.first && r.ran && r.status != "solver_error") first[r.index] = &r;
  int only_first = 0, only_second = 0, kept_first = 0, kept_second = 0;
  for (const CatchRunRecord& r : records) {
    if (r.variant != c.second || !r.ran || r.status == "solver_error") continue;
    const auto found = first.find(r.index);
    if (found == first.end()) continue;
    ++c.pairs;
    only_first += found->second->caught && !r.caught;
    only_second += !found->second->caught && r.caught;
    const bool first_kept = found->second->first_failure_cause.empty(), second_kept = r.first_failure_cause.empty();
    kept_first += first_kept && !second_kept;
    kept_second += !first_kept && second_kept;
  }
  c.catches = mcNemarTest(only_first, only_second);
  c.feasibility = mcNemarTest(kept_first, kept_second);
  return c;
}

namespace {

std::string num(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}
std::string percent(double fraction) { return num(100.0 * fraction, 1); }
std::string counts(const std::map<std::string, int>& map, const std::vector<std::string>& order) {
  std::vector<std::string> parts;
  for (const std::string& key : order) {
    const auto found = map.find(key);
    if (found != map.end() && found->second > 0) parts.push_back(key + " " + std::to_string(found->second));
  }
  for (const auto& [key, count] : map)
    if (std::find(order.begin(), order.end(), key) == order.end() && count > 0)
      parts.push_back(key + " " + std::to_string(count));
  return parts.empty() ? "-" : joined(parts, ", ");
}
int countOf(const std::map<std::string, int>& map, const std::string& key) {
  const auto found = map.find(key);
  return found == map.end() ? 0 : found->second;
}
std::string pValue(double p) {
  std::ostringstream out;
  out << std::setprecision(3) << p;
  return out.str();
}

std::string rateTable(const CatchComparison& c) {
  std::string t = "| variant | settings | catchable | caught | rate [%] | Wilson 95 % [%] | position error median / p90 "
                  "[mm] | arrival speed median / p90 [m/s] | energy median [s] |\n|---|---|---:|---:|---:|---|---|---|---:|\n";
  for (const CatchVariantSummary& v : c.variants) {
    t += "| " + v.name + " | `" + v.settings + "` | " + std::to_string(v.catchable) + " | " + std::to_string(v.caught) +
         " | " + percent(v.rate.estimate) + " | " + percent(v.rate.lower) + " - " + percent(v.rate.upper) + " | " +
         num(1e3 * v.position_median, 1) + " / " + num(1e3 * v.position_p90, 1) + " | " + num(v.velocity_median, 3) +
         " / " + num(v.velocity_p90, 3) + " | " + num(v.energy_median, 4) + " |\n";
  }
  return t;
}

std::string feasibilityTable(const CatchComparison& c) {
  std::string t = "| variant | runs with a failed solve (Wilson 95 %) | first failure: time / speed / torque / solver | "
                  "failed / solves | failed by cause | least-time fallbacks | steps over Ts / steps | step CPU p99.9 / "
                  "largest [ms] |\n|---|---|---|---|---|---:|---|---:|\n";
  for (const CatchVariantSummary& v : c.variants) {
    t += "| " + v.name + " | " + std::to_string(v.runs_with_loss) + " of " + std::to_string(v.catchable) + " (" +
         percent(v.loss_rate.lower) + " - " + percent(v.loss_rate.upper) + " %) | " +
         std::to_string(countOf(v.first_failure_causes, "time")) + " / " +
         std::to_string(countOf(v.first_failure_causes, "speed")) + " / " +
         std::to_string(countOf(v.first_failure_causes, "torque")) + " / " +
         std::to_string(countOf(v.first_failure_causes, "solver")) + " | " + std::to_string(v.failed_solves) + " / " +
         std::to_string(v.solves) + " | " + counts(v.failure_causes, failureCauses()) + " | " +
         std::to_string(v.least_time_fallbacks) + " | " + std::to_string(v.steps_over_sample_time) + " / " +
         std::to_string(v.steps) + " | " + num(v.p999_step_cpu_ms, 2) + " / " + num(v.max_step_cpu_ms, 2) + " |\n";
  }
  return t;
}

std::string missTable(const CatchComparison& c) {
  std::string t = "| variant | misses | inverse_kinematics | estimate_too_late | infeasible | arrival_speed | "
                  "termination | tracking | worker errors |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const CatchVariantSummary& v : c.variants) {
    t += "| " + v.name + " | " + std::to_string(v.catchable - v.caught);
    for (const std::string& cause : missCauses()) t += " | " + std::to_string(countOf(v.miss_causes, cause));
    t += " | " + std::to_string(v.errors) + " |\n";
  }
  return t;
}

}  // namespace

std::string catchComparisonMarkdown(const CatchComparisonSpec& spec, const CatchComparison& c) {
  std::string text = "Throws drawn: " + std::to_string(c.throws) + " (seed " + std::to_string(spec.settings.seed) +
                     ", plant mismatch +-" + num(100.0 * spec.settings.mismatch, 0) +
                     " %); by catchability: " + counts(c.stages, {"catchable"}) + ".\n\n" + rateTable(c) + "\n" +
                     feasibilityTable(c) + "\nMisses by cause:\n\n" + missTable(c) + "\n";
  text += "Paired McNemar test, " + c.first + " against " + c.second + " on the " + std::to_string(c.pairs) +
          " throws both ran: caught by " + c.first + " alone " + std::to_string(c.catches.only_first) + ", by " +
          c.second + " alone " + std::to_string(c.catches.only_second) + ", chi-square " + num(c.catches.chi_square, 3) +
          ", exact p = " + pValue(c.catches.p_exact) + ". Kept feasibility (no failed solve): " + c.first + " alone " +
          std::to_string(c.feasibility.only_first) + ", " + c.second + " alone " +
          std::to_string(c.feasibility.only_second) + ", exact p = " + pValue(c.feasibility.p_exact) + ".\n";
  return text;
}

std::string catchComparisonJson(const CatchComparisonSpec& spec, const CatchComparison& c, int indent) {
  nlohmann::ordered_json j;
  j["study"] = spec.source;
  j["closed_loop"] = spec.closed_loop;
  j["throws"] = c.throws;
  j["seed"] = spec.settings.seed;
  j["mismatch"] = spec.settings.mismatch;
  j["catchability"] = c.stages;
  for (const CatchVariantSummary& v : c.variants) {
    nlohmann::ordered_json o;
    o["name"] = v.name;
    o["settings"] = v.settings;
    o["objective"] = v.objective;
    o["gamma"] = v.gamma;
    o["catchable"] = v.catchable;
    o["caught"] = v.caught;
    o["catch_rate"] = v.rate.estimate;
    o["catch_rate_wilson95"] = {v.rate.lower, v.rate.upper};
    o["position_error_m"] = {{"median", v.position_median}, {"p90", v.position_p90}};
    o["arrival_speed"] = {{"median", v.velocity_median}, {"p90", v.velocity_p90}};
    o["energy_median"] = v.energy_median;
    o["solves"] = v.solves;
    o["failed_solves"] = v.failed_solves;
    o["least_time_fallbacks"] = v.least_time_fallbacks;
    o["runs_with_failed_solve"] = v.runs_with_loss;
    o["runs_with_failed_solve_wilson95"] = {v.loss_rate.lower, v.loss_rate.upper};
    o["failure_causes"] = v.failure_causes;
    o["first_failure_causes"] = v.first_failure_causes;
    o["miss_causes"] = v.miss_causes;
    o["worker_errors"] = v.errors;
    o["steps"] = v.steps;
    o["steps_over_sample_time"] = v.steps_over_sample_time;
    o["max_step_cpu_ms"] = v.max_step_cpu_ms;
    if (std::isfinite(v.p999_step_cpu_ms)) o["p999_step_cpu_ms"] = v.p999_step_cpu_ms;
    j["variants"].push_back(o);
  }
  const auto test = [](const McNemarResult& m) {
    return nlohmann::ordered_json{{"only_first", m.only_first}, {"only_second", m.only_second},
                                  {"chi_square", m.chi_square}, {"p_exact", m.p_exact}};
  };
  j["mcnemar"] = {{"first", c.first}, {"second", c.second}, {"pairs", c.pairs}, {"caught", test(c.catches)},
                  {"kept_feasibility", test(c.feasibility)}};
  return j.dump(indent);
}

namespace {

void writeVariantsCsv(const CatchComparison& c, std::ostream& out) {
  out << "variant,settings,objective,gamma,catchable,caught,rate,wilson_lower,wilson_upper,position_median_m,"
         "position_p90_m,arrival_speed_median,arrival_speed_p90,energy_median,solves,failed_solves,least_time_fallbacks,"
         "runs_with_failed_solve,loss_wilson_lower,loss_wilson_upper";
  for (const std::string& cause : failureCauses()) out << ",first_failure_" << cause;
  for (const std::string& cause : failureCauses()) out << ",failed_" << cause;
  for (const std::string& cause : missCauses()) out << ",miss_" << cause;
  out << ",worker_errors,steps,steps_over_sample_time,p999_step_cpu_ms,max_step_cpu_ms\n" << std::setprecision(10);
  for (const CatchVariantSummary& v : c.variants) {
    out << v.name << ",\"" << v.settings << "\"," << v.objective << "," << v.gamma << "," << v.catchable << ","
        << v.caught << "," << v.rate.estimate << "," << v.rate.lower << "," << v.rate.upper << "," << v.position_median
        << "," << v.position_p90 << "," << v.velocity_median << "," << v.velocity_p90 << "," << v.energy_median << ","
        << v.solves << "," << v.failed_solves << "," << v.least_time_fallbacks << "," << v.runs_with_loss << ","
        << v.loss_rate.lower << "," << v.loss_rate.upper;
    for (const std::string& cause : failureCauses()) out << "," << countOf(v.first_failure_causes, cause);
    for (const std::string& cause : failureCauses()) out << "," << countOf(v.failure_causes, cause);
    for (const std::string& cause : missCauses()) out << "," << countOf(v.miss_causes, cause);
    out << "," << v.errors << "," << v.steps << "," << v.steps_over_sample_time << "," << v.p999_step_cpu_ms << ","
        << v.max_step_cpu_ms << "\n";
  }
}

void writeRecordsCsv(const std::vector<CatchRunRecord>& records, std::ostream& out) {
  out << "throw,variant,status,stage,objective,gamma,ran,caught,position_error_m,arrival_speed,energy,solves,"
         "failed_solves,least_time_fallbacks,regenerations";
  for (const std::string& cause : failureCauses()) out << ",failed_" << cause;
  out << ",first_failure_cause,first_failure_t,miss_cause,steps,steps_over_sample_time,max_step_cpu_ms\n"
      << std::setprecision(10);
  for (const CatchRunRecord& r : records) {
    out << r.index << "," << r.variant << "," << r.status << "," << r.stage << "," << r.objective << "," << r.gamma
        << "," << r.ran << "," << r.caught << "," << r.position_error_m << "," << r.velocity_error << "," << r.energy
        << "," << r.solves << "," << r.failed_solves << "," << r.least_time_fallbacks << "," << r.regenerations;
    for (const std::string& cause : failureCauses()) out << "," << countOf(r.failure_causes, cause);
    out << "," << r.first_failure_cause << ",";
    if (!r.first_failure_cause.empty()) out << r.first_failure_t;
    out << "," << r.miss_cause << "," << r.steps << "," << r.steps_over_sample_time << "," << r.max_step_cpu_ms << "\n";
  }
}

}  // namespace

void writeCatchComparison(const CatchComparisonSpec& spec, const CatchComparisonRun& run, const std::string& folder) {
  CheckedOutputFile variants(folder + "/variants.csv");
  writeVariantsCsv(run.comparison, variants.stream());
  variants.commit();
  CheckedOutputFile records(folder + "/records.csv");
  writeRecordsCsv(run.records, records.stream());
  records.commit();
  CheckedOutputFile markdown(folder + "/variants.md");
  markdown.stream() << catchComparisonMarkdown(spec, run.comparison);
  markdown.commit();
  CheckedOutputFile json(folder + "/summary.json");
  json.stream() << catchComparisonJson(spec, run.comparison) << "\n";
  json.commit();
}

}  // namespace catchopt::experiments
