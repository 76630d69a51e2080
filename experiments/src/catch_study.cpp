// A catch study over seeded throws (catch_study.hpp).
#include "catchopt/experiments/catch_study.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <random>

#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/core/enum_text.hpp"
#include "catchopt/core/error.hpp"

namespace catchopt::experiments {

bool CatchStudySettings::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& text) {
    if (error) *error = "catch study: " + text;
    return false;
  };
  if (throws < 1 || throws > 100000) return fail("throws must be in [1, 100000]");
  if (!(mismatch >= 0.0 && mismatch < 0.5)) return fail("mismatch must be in [0, 0.5)");
  std::string inner;
  if (!distribution.IsValid(&inner)) return fail(inner);
  if (!catchability.IsValid(&inner)) return fail(inner);
  return true;
}

namespace {

// The run of throw index: the base with this throw, its plant and its noise.
CatchSimulationConfig throwRun(const CatchSimulationConfig& base, const CatchStudySettings& settings,
                               CatchStudyRecord& record) {
  // One engine per throw, so that a throw's plant does not depend on how
  // many draws came before it.
  std::mt19937_64 engine(settings.seed * 1000003ULL + static_cast<std::uint64_t>(record.index));
  const auto factor = [&] {
    const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    return 1.0 + settings.mismatch * (2.0 * unit - 1.0);
  };
  CatchSimulationConfig run = base;
  run.ball.t = 0.0;
  run.ball.position = record.ball.state.position;
  run.ball.velocity = record.ball.state.velocity;
  record.plant = base.plant_scaling;
  record.plant.mass_scale *= factor();
  record.plant.inertia_scale *= factor();
  record.plant.viscous_friction_scale *= factor();
  record.plant.coulomb_friction_scale *= factor();
  run.plant_scaling = record.plant;
  run.plant.seed = engine();
  run.observations.seed = engine();
  return run;
}

}  // namespace

std::string catchMissCause(const ClosedLoopSummary& s, double catch_radius) {
  if (s.solves == 0) return s.estimates_without_ik > 0 ? "inverse_kinematics" : "estimate_too_late";
  if (2 * s.failed_solves > s.solves) return "infeasible";
  if (s.catch_position_error_m <= catch_radius) return "arrival_speed";
  if (s.terminated) return "termination";
  return "tracking";
}

namespace {

void summarize(CatchStudyResult& result, std::vector<double>& step_cpu, double sample_time) {
  result.rate = wilsonInterval(result.caught, result.catchable);
  result.steps = static_cast<long>(step_cpu.size());
  if (step_cpu.empty()) return;
  std::sort(step_cpu.begin(), step_cpu.end());
  const auto rank = [&](double q) {
    const auto r = static_cast<std::size_t>(std::ceil(q * static_cast<double>(step_cpu.size())));
    return step_cpu[std::min(step_cpu.size() - 1, std::max<std::size_t>(r, 1) - 1)];
  };
  result.median_step_cpu_ms = rank(0.5);
  result.p999_step_cpu_ms = rank(0.999);
  result.max_step_cpu_ms = step_cpu.back();
  result.steps_over_sample_time =
      std::count_if(step_cpu.begin(), step_cpu.end(), [&](double ms) { return ms > 1e3 * sample_time; });
}

}  // namespace

Throw studyThrow(const CatchStudySettings& settings, int index) {
  ThrowGenerator generator(settings.distribution, settings.seed);
  Throw ball = generator.next();
  for (int i = 0; i < index; ++i) ball = generator.next();
  return ball;
}

CatchStudyRecord runCatchStudyThrow(const CatchSimulationConfig& base, const CatchStudySettings& settings, int index,
                                    const Throw& ball, std::vector<double>* step_cpu) {
  CatchStudyRecord record;
  record.index = index;
  record.ball = ball;
  const CatchSimulationConfig run = throwRun(base, settings, record);
  record.catchability = classifyCatchability(run, settings.catchability);
  if (!record.catchability.catchable) return record;
  const ClosedLoopResult loop = simulateCatch(run, record.catchability);
  record.ran = true;
  record.summary = loop.summary;
  record.steps = static_cast<long>(loop.samples.size());
  for (const ClosedLoopSample& sample : loop.samples) {
    if (step_cpu) step_cpu->push_back(sample.step_cpu_ms);
    if (sample.status.rfind("fallback:", 0) == 0) ++record.fallbacks[sample.status.substr(9)];
  }
  if (!loop.summary.caught) record.miss_cause = catchMissCause(loop.summary, run.loop.catch_radius);
  return record;
}

namespace {
void checkStudyBase(const CatchSimulationConfig& base, const CatchStudySettings& settings) {
  if (std::string error; !settings.IsValid(&error)) throw InputError(error);
  if (base.first_path || base.dq_start.size() || base.dq_end.size())
    throw InputError("catch study: the configuration's path must be the loop's cubic along the chord "
                     "(path.kind cubic, tangent_factors [1, 1]): other first paths are made for one throw");
}
}  // namespace

CatchStudyResult runCatchStudy(const CatchSimulationConfig& base, const CatchStudySettings& settings,
                               const std::function<void(const CatchStudyRecord&)>& progress) {
  checkStudyBase(base, settings);
  ThrowGenerator generator(settings.distribution, settings.seed);
  CatchStudyResult result;
  std::vector<double> step_cpu;
  for (int i = 0; i < settings.throws; ++i) {
    CatchStudyRecord record = runCatchStudyThrow(base, settings, i, generator.next(), &step_cpu);
    ++result.stages[std::string(toString(record.catchability.stage))];
    if (record.catchability.catchable) {
      ++result.catchable;
      for (const auto& [status, count] : record.fallbacks) result.fallbacks[status] += count;
      for (const auto& [cause, count] : record.summary.failure_causes) result.failure_causes[cause] += count;
      if (!record.summary.first_failure_cause.empty()) ++result.first_failure_causes[record.summary.first_failure_cause];
      if (record.summary.caught) {
        ++result.caught;
      } else {
        ++result.miss_causes[record.miss_cause];
      }
    }
    if (progress) progress(record);
    result.records.push_back(std::move(record));
  }
  summarize(result, step_cpu, base.loop.sample_time);
  return result;
}

void writeCatchStudyCsv(const CatchStudyResult& result, std::ostream& out) {
  out << "index,x0,y0,z0,vx0,vy0,vz0,speed,mass_scale,inertia_scale,viscous_scale,coulomb_scale,catchability,"
         "t_catch,t_min,ran,caught,position_error_m,velocity_error,energy,duration_s,solves,failed_solves,"
         "regenerations,median_step_cpu_ms,p999_step_cpu_ms,max_step_cpu_ms,steps_over_sample_time,miss_cause,"
         "least_time_fallbacks,failed_time,failed_speed,failed_torque,failed_solver,failed_unposed,"
         "first_failure_t,first_failure_s,first_failure_cause,first_failure_b_init_excess\n"
      << std::setprecision(10);
  for (const CatchStudyRecord& r : result.records) {
    const Eigen::Vector3d& p = r.ball.state.position;
    const Eigen::Vector3d& v = r.ball.state.velocity;
    const ClosedLoopSummary& s = r.summary;
    out << r.index << "," << p.x() << "," << p.y() << "," << p.z() << "," << v.x() << "," << v.y() << "," << v.z()
        << "," << r.ball.speed << "," << r.plant.mass_scale << "," << r.plant.inertia_scale << ","
        << r.plant.viscous_friction_scale << "," << r.plant.coulomb_friction_scale << ","
        << toString(r.catchability.stage) << "," << r.catchability.t_catch << "," << r.catchability.t_min << ","
        << r.ran << "," << s.caught << "," << s.catch_position_error_m << "," << s.catch_velocity_error << ","
        << s.energy << "," << s.duration_s << "," << s.solves << "," << s.failed_solves << "," << s.regenerations
        << "," << s.median_step_cpu_ms << "," << s.p999_step_cpu_ms << "," << s.max_step_cpu_ms << ","
        << s.steps_over_sample_time << "," << r.miss_cause << "," << s.least_time_fallbacks;
    for (const char* cause : {"time", "speed", "torque", "solver", "unposed"}) {
      const auto found = s.failure_causes.find(cause);
      out << "," << (found == s.failure_causes.end() ? 0 : found->second);
    }
    if (s.first_failure_cause.empty()) {
      out << ",,,,\n";
    } else {
      out << "," << s.first_failure_t << "," << s.first_failure_s << "," << s.first_failure_cause << ",";
      if (!std::isnan(s.first_failure_b_init_excess)) out << s.first_failure_b_init_excess;
      out << "\n";
    }
  }
}

std::string catchStudySummaryJson(const CatchStudyResult& result, const CatchStudySettings& settings,
                                  const CatchSimulationConfig& base, int indent) {
  nlohmann::ordered_json j;
  j["throws"] = settings.throws;
  j["seed"] = settings.seed;
  j["mismatch"] = settings.mismatch;
  j["objective"] = std::string(toString(base.loop.objective));
  j["solver"] = base.solver;
  j["sample_time"] = base.loop.sample_time;
  j["num_points"] = base.loop.num_points;
  j["actuation_delay_samples"] = base.loop.actuation_delay_samples;
  j["predictor"] = std::string(toString(base.loop.predictor));
  j["catchable"] = result.catchable;
  j["caught"] = result.caught;
  j["catch_rate"] = result.rate.estimate;
  j["catch_rate_wilson95"] = {result.rate.lower, result.rate.upper};
  j["catchability"] = result.stages;
  j["miss_causes"] = result.miss_causes;
  j["fallbacks"] = result.fallbacks;
  j["discretization"] = std::string(toString(base.loop.discretization));
  j["least_time_fallback"] = base.loop.least_time_fallback;
  j["failure_causes"] = result.failure_causes;
  j["first_failure_causes"] = result.first_failure_causes;
  j["steps"] = result.steps;
  j["median_step_cpu_ms"] = result.median_step_cpu_ms;
  j["p999_step_cpu_ms"] = result.p999_step_cpu_ms;
  j["max_step_cpu_ms"] = result.max_step_cpu_ms;
  j["steps_over_sample_time"] = result.steps_over_sample_time;
  return j.dump(indent);
}

}  // namespace catchopt::experiments
