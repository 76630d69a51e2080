// Beyond the report: sensitivity of the energy-optimal catch. The report
// solves online because "errors in system model (model-plant-mismatch) can
// cause deviation from expected trajectory". Measured with the closed loop
// (experiments/sensitivity.yaml): the plant's link masses, friction
// coefficients and drive torque limits one at a time at -10 % and +10 %
// against the controller's model, on the report's ball and random throws,
// and the ball estimator's noise (experiments/sensitivity_noise.yaml). E is
// the plant's normalized thermal energy, with the URDF's limits.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "catchopt/control/catch_simulation.hpp"
#include "catchopt/control/closed_loop_output.hpp"
#include "catchopt/experiments/catch_simulation_config.hpp"
#include "catchopt/experiments/config.hpp"
#include "catchopt/experiments/sweep_spec.hpp"
#include "reproduce_studies.hpp"

namespace catchopt::reproduce {

namespace {

// Runs in a worker: one closed loop, its summary and the drives' peak load.
std::string runLoopCell(const std::string& text, const experiments::SweepSpec& spec) {
  const fs::path file(spec.scenario_path);
  const CatchSimulationConfig config =
      catchSimulationFromConfig(experiments::parseConfig(text, spec.scenario_path, file.parent_path().string()));
  const ClosedLoopResult result = simulateCatch(config);
  nlohmann::json out = nlohmann::json::parse(closedLoopSummaryJson(result.summary, -1));
  const Eigen::VectorXd limit = config.robot.loadModel().effort_limit;
  const Eigen::VectorXd clip = config.plant.torque_limit_scale.size()
                                   ? Eigen::VectorXd(limit.cwiseProduct(config.plant.torque_limit_scale))
                                   : limit;
  double peak = 0.0;
  int saturated = 0;
  // E over one window for every run of a throw: from t = 0 to the first
  // sample at or after the ball's arrival (the loop's own figure ends at the
  // hold, whose sample moves by one with the run, a few per cent of E).
  double energy_to_catch = NAN, window = NAN;
  for (const ClosedLoopSample& sample : result.samples) {
    if (std::isnan(energy_to_catch) && sample.t >= result.summary.t_catch - 1e-12) {
      energy_to_catch = sample.energy;
      window = sample.t;
    }
    if (sample.tau_applied.size() != limit.size()) continue;
    peak = std::max(peak, sample.tau_applied.cwiseAbs().cwiseQuotient(limit).maxCoeff());
    saturated += (sample.tau_applied.cwiseAbs().array() >= clip.array() * (1.0 - 1e-9)).any() ? 1 : 0;
  }
  out["energy_to_catch"] = std::isfinite(energy_to_catch) ? energy_to_catch : result.summary.energy;
  out["energy_window_s"] = std::isfinite(window) ? nlohmann::json(window) : nlohmann::json();
  out["peak_tau_over_limit"] = peak;
  out["saturated_samples"] = saturated;
  out["samples"] = static_cast<int>(result.samples.size());
  out["status"] = result.summary.failed_solves == 0 ? "optimal" : "failed_solves";
  return out.dump();
}

std::vector<double> listNumbers(const std::string& list) {
  std::vector<double> values;
  std::string inner = list.size() >= 2 ? list.substr(1, list.size() - 2) : "";
  std::replace(inner.begin(), inner.end(), ',', ' ');
  std::istringstream in(inner);
  for (double v; in >> v;) values.push_back(v);
  return values;
}

// The factor a `loop.plant` sweep value perturbs and its scale: ("nominal",
// 1), ("+0 %", 1), ("m2", 1.1), ("m (every link)", 1.1), ("F_v", 0.9),
// ("tau_max,3", 1.1).
std::pair<std::string, double> plantFactor(const std::string& plant) {
  const std::string masses = flowMapField(plant, "link_mass_scales"), limits = flowMapField(plant, "torque_limit_scales");
  const std::string viscous = flowMapField(plant, "viscous_friction_scale"),
                    coulomb = flowMapField(plant, "coulomb_friction_scale");
  const std::string all = flowMapField(plant, "mass_scale");
  const int given = !masses.empty() + !limits.empty() + !viscous.empty() + !coulomb.empty() + !all.empty();
  if (given == 0) return {"nominal", 1.0};
  if (given > 1) return {"+0 %", 1.0};
  if (!all.empty()) return {"m (every link)", std::stod(all)};
  if (!viscous.empty()) return {"F_v", std::stod(viscous)};
  if (!coulomb.empty()) return {"F_c", std::stod(coulomb)};
  const std::vector<double> values = listNumbers(masses.empty() ? limits : masses);
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (values[j] != 1.0) return {(masses.empty() ? "tau_max," : "m") + std::to_string(j + 1), values[j]};
  }
  return {"+0 %", 1.0};
}

struct LoopCell {
  double energy = NAN, error = NAN, peak = NAN;
  bool caught = false;
  int saturated = 0, failed = 0;
};

LoopCell loopCell(const SweepCell& cell) {
  LoopCell out;
  out.energy = numberOr(cell.result, "energy_to_catch");
  out.error = numberOr(cell.result, "catch_position_error_m");
  out.peak = numberOr(cell.result, "peak_tau_over_limit");
  out.caught = cell.result.value("caught", false);
  out.saturated = cell.result.value("saturated_samples", 0);
  out.failed = cell.result.value("failed_solves", 0);
  return out;
}

struct FactorRow {
  std::string factor;
  double scale = 1.0;
  std::vector<double> change;  // E / E_nominal - 1 per throw
  int caught = 0, runs = 0, lost = 0, saturated_runs = 0, failed_runs = 0;
  double max_peak = 0.0;
};

struct Mismatch {
  std::vector<FactorRow> rows;  // sweep order
  int throws = 0, nominal_caught = 0;
  double zero_change = 0.0;  // largest |E(+0 %) - E(nominal)| [s]
  std::vector<double> nominal_energy, nominal_peak;
};

Mismatch readMismatch(const SweepRun& run) {
  std::map<std::string, LoopCell> nominal;  // throw -> cell
  for (const SweepCell& cell : run.cells) {
    if (plantFactor(cell.parameters.value("loop.plant", "")).first == "nominal") {
      nominal[throwLabel(cell.parameters.value("ball", ""))] = loopCell(cell);
    }
  }
  Mismatch m;
  m.throws = static_cast<int>(nominal.size());
  for (const auto& [label, cell] : nominal) {
    m.nominal_caught += cell.caught ? 1 : 0;
    m.nominal_energy.push_back(cell.energy);
    m.nominal_peak.push_back(cell.peak);
  }
  for (const SweepCell& cell : run.cells) {
    // Named copies, not a structured binding: the lambda below captures
    // them, which clang before 16 refuses for bindings.
    const auto plant = plantFactor(cell.parameters.value("loop.plant", ""));
    const std::string factor = plant.first;
    const double scale = plant.second;
    if (factor == "nominal") continue;
    const std::string throw_label = throwLabel(cell.parameters.value("ball", ""));
    auto row = std::find_if(m.rows.begin(), m.rows.end(),
                            [&](const FactorRow& r) { return r.factor == factor && r.scale == scale; });
    if (row == m.rows.end()) {
      m.rows.push_back({factor, scale, {}, 0, 0, 0, 0, 0, 0.0});
      row = m.rows.end() - 1;
    }
    const LoopCell here = loopCell(cell);
    const auto base = nominal.find(throw_label);
    ++row->runs;
    row->caught += here.caught ? 1 : 0;
    row->saturated_runs += here.saturated > 0 ? 1 : 0;
    row->failed_runs += here.failed > 0 ? 1 : 0;
    row->max_peak = std::max(row->max_peak, here.peak);
    if (base == nominal.end()) continue;
    row->lost += base->second.caught && !here.caught ? 1 : 0;
    row->change.push_back(here.energy / base->second.energy - 1.0);
    if (factor == "+0 %") m.zero_change = std::max(m.zero_change, std::abs(here.energy - base->second.energy));
  }
  return m;
}

std::string percent(double fraction) { return std::isfinite(fraction) ? fixed(100.0 * fraction, 2) + " %" : "n/a"; }

// The mismatch table, the tornado chart's data (per factor: median change at
// -10 % and +10 %, ordered by the larger magnitude) and its CSV.
std::string mismatchTable(const Mismatch& m, const fs::path& folder) {
  std::string md = "| plant factor | scale | caught | lost against nominal | median E change | range | runs saturating | "
                   "peak tau / tau_max | runs with failed solves |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  std::string csv =
      "factor,scale,runs,caught,lost,median_E_change,min_E_change,max_E_change,saturating_runs,peak_tau_over_limit,"
      "failed_solve_runs\n";
  std::map<std::string, std::pair<double, double>> tornado;  // factor -> (low, high)
  for (const FactorRow& row : m.rows) {
    const double med = median(row.change);
    md += "| " + row.factor + " | " + fixed(row.scale, 2) + " | " + std::to_string(row.caught) + " / " +
          std::to_string(row.runs) + " | " + std::to_string(row.lost) + " | " + percent(med) + " | " +
          percent(percentile(row.change, 0)) + " .. " + percent(percentile(row.change, 100)) + " | " +
          std::to_string(row.saturated_runs) + " | " + fixed(row.max_peak, 3) + " | " + std::to_string(row.failed_runs) +
          " |\n";
    csv += row.factor + "," + datum(row.scale) + "," + std::to_string(row.runs) + "," + std::to_string(row.caught) + "," +
           std::to_string(row.lost) + "," + datum(med) + "," + datum(percentile(row.change, 0)) + "," +
           datum(percentile(row.change, 100)) + "," + std::to_string(row.saturated_runs) + "," + datum(row.max_peak) + "," +
           std::to_string(row.failed_runs) + "\n";
    if (row.factor == "+0 %") continue;
    auto& entry = tornado.try_emplace(row.factor, 0.0, 0.0).first->second;
    (row.scale < 1.0 ? entry.first : entry.second) = 100.0 * med;
  }
  writeText(folder / "mismatch.csv", csv);
  std::vector<std::pair<std::string, std::pair<double, double>>> order(tornado.begin(), tornado.end());
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return std::max(std::abs(a.second.first), std::abs(a.second.second)) <
           std::max(std::abs(b.second.first), std::abs(b.second.second));
  });
  std::string data = "# index minus10_percent plus10_percent factor\n";
  for (std::size_t k = 0; k < order.size(); ++k) {
    data += std::to_string(k) + " " + datum(order[k].second.first) + " " + datum(order[k].second.second) + " \"" +
            order[k].first + "\"\n";
  }
  writeText(folder / "tornado.dat", data);
  return md;
}

struct NoiseRow {
  double noise = 0.0;
  int caught = 0, runs = 0;
  std::vector<double> energy, error, regenerations;
};

std::string noiseTable(const SweepRun& run, const fs::path& folder, std::vector<NoiseRow>& rows) {
  for (const SweepCell& cell : run.cells) {
    const double noise = numberOr(cell.parameters, "loop.moving_catch_point.noise_std");
    auto row = std::find_if(rows.begin(), rows.end(), [&](const NoiseRow& r) { return r.noise == noise; });
    if (row == rows.end()) {
      rows.push_back({noise, 0, 0, {}, {}, {}});
      row = rows.end() - 1;
    }
    const LoopCell here = loopCell(cell);
    ++row->runs;
    row->caught += here.caught ? 1 : 0;
    row->energy.push_back(here.energy);
    row->error.push_back(here.error);
    row->regenerations.push_back(numberOr(cell.result, "regenerations"));
  }
  std::sort(rows.begin(), rows.end(), [](const NoiseRow& a, const NoiseRow& b) { return a.noise < b.noise; });
  std::string md = "| camera noise per axis [mm] | caught | median E [s] | E range [s] | median catch error [mm] | "
                   "median regenerations |\n|---:|---:|---:|---:|---:|---:|\n";
  std::string data = "# noise_mm caught_share median_E min_E max_E median_error_mm\n";
  std::string csv = "noise_std_m,runs,caught,median_E_s,min_E_s,max_E_s,median_catch_error_m,median_regenerations\n";
  for (const NoiseRow& row : rows) {
    md += "| " + fixed(1e3 * row.noise, 1) + " | " + std::to_string(row.caught) + " / " + std::to_string(row.runs) +
          " | " + fixed(median(row.energy), 4) + " | " + fixed(percentile(row.energy, 0), 4) + " .. " +
          fixed(percentile(row.energy, 100), 4) + " | " + fixed(1e3 * median(row.error), 1) + " | " +
          fixed(median(row.regenerations), 1) + " |\n";
    data += datum(1e3 * row.noise) + " " + datum(static_cast<double>(row.caught) / row.runs) + " " +
            datum(median(row.energy)) + " " + datum(percentile(row.energy, 0)) + " " + datum(percentile(row.energy, 100)) +
            " " + datum(1e3 * median(row.error)) + "\n";
    csv += datum(row.noise) + "," + std::to_string(row.runs) + "," + std::to_string(row.caught) + "," +
           datum(median(row.energy)) + "," + datum(percentile(row.energy, 0)) + "," + datum(percentile(row.energy, 100)) +
           "," + datum(median(row.error)) + "," + datum(median(row.regenerations)) + "\n";
  }
  writeText(folder / "noise.dat", data);
  writeText(folder / "noise.csv", csv);
  return md;
}

std::string tornadoScript() {
  return plotHeader("tornado", 900, 600) +
         "set title 'Energy-optimal catch, plant against model: median change of E over the throws'\n"
         "set xlabel 'change of the thermal energy E [%]'\nset grid x\nset style fill solid 0.7\nset key bottom right\n"
         "set yrange [-0.7:*]\n"
         "plot 'tornado.dat' using (0.5 * $2):1:(0):($2):($1 - 0.35):($1 + 0.35):ytic(4) with boxxyerror "
         "lc rgb '#3060c0' title '-10 %', \\\n"
         "     '' using (0.5 * $3):1:(0):($3):($1 - 0.35):($1 + 0.35) with boxxyerror lc rgb '#d04030' title '+10 %'\n";
}

std::string noiseScript() {
  return plotHeader("noise", 900, 500) +
         "set title 'Energy-optimal catch with a moving catch point: the ball estimator noise'\nset logscale x\nset grid\n"
         "set xlabel 'camera noise per axis [mm]'\nset ylabel 'caught share'\nset yrange [0:1.05]\nset y2label 'E [s]'\n"
         "set ytics nomirror\nset y2tics\nset key outside below\n"
         "plot 'noise.dat' using 1:2 with linespoints pt 7 title 'caught share', \\\n"
         "     '' using 1:3:4:5 axes x1y2 with yerrorlines pt 5 title 'E: median and range'\n";
}

// The backend the study's loop names (experiments/sensitivity.yaml).
std::string loopBackend(const Context& context) {
  const experiments::ConfigDocument loop = experiments::loadConfig(context.experiment("sensitivity.yaml").string());
  return loop.root().optionalString("solver").value_or("ipopt");
}

}  // namespace

std::vector<Finding> sensitivity(const Context& context) {
  Finding f = startFinding("sensitivity", "Beyond the report: sensitivity of the energy-optimal catch",
                           "\"errors in system model (model-plant-mismatch) can cause deviation from expected trajectory\"; "
                           "the NLP is solved online to remedy it (no figures)");
  const fs::path folder = context.freshFolder(f.id);
  const fs::path spec = context.experiment(context.quick() ? "report/sensitivity_quick.yaml" : "sensitivity.yaml");
  const fs::path noise_spec =
      context.experiment(context.quick() ? "report/sensitivity_noise_quick.yaml" : "sensitivity_noise.yaml");
  fs::create_directories(folder / "mismatch");
  fs::create_directories(folder / "noise");
  const SweepRun mismatch_run = runSpecCells(context, spec, folder / "mismatch", runLoopCell);
  const SweepRun noise_run = runSpecCells(context, noise_spec, folder / "noise", runLoopCell);

  const Mismatch m = readMismatch(mismatch_run);
  if (m.throws == 0 || m.rows.empty()) throw std::runtime_error(spec.string() + ": no nominal or perturbed run");
  const std::string mismatch_md = mismatchTable(m, folder);
  std::vector<NoiseRow> noise_rows;
  const std::string noise_md = noiseTable(noise_run, folder, noise_rows);

  int runs = 0, lost = 0;
  const FactorRow* largest = nullptr;
  for (const FactorRow& row : m.rows) {
    if (row.factor == "+0 %") continue;
    runs += row.runs;
    lost += row.lost;
    if (!largest || std::abs(median(row.change)) > std::abs(median(largest->change))) largest = &row;
  }
  const double kept = runs > 0 ? 1.0 - static_cast<double>(lost) / runs : NAN;
  f.verdict = lost == 0 ? Verdict::kAgree : (kept >= 0.9 ? Verdict::kPartly : Verdict::kDiffer);
  f.rule = "the report's remedy holds if the online loop still catches, under each -10 % / +10 % plant mismatch, every "
           "throw it catches with the exact model: agree if no catch is lost, partly if at most 10 % of the perturbed "
           "runs lose one, differ otherwise";
  std::string noise_text;
  for (const NoiseRow& row : noise_rows) {
    noise_text += (noise_text.empty() ? "" : ", ") + fixed(1e3 * row.noise, 1) + " mm " + std::to_string(row.caught) +
                  "/" + std::to_string(row.runs);
  }
  f.ours = "nominal: " + std::to_string(m.nominal_caught) + " of " + std::to_string(m.throws) + " throws caught, median E " +
           fixed(median(m.nominal_energy), 4) + " s; under +-10 % one factor at a time " + std::to_string(lost) + " of " +
           std::to_string(runs) + " runs lose a catch; largest median E change " +
           (largest ? largest->factor + " x " + fixed(largest->scale, 2) + ": " + percent(median(largest->change)) : "n/a") +
           "; +0 % against nominal: |dE| <= " + number(m.zero_change) + " s; caught against the camera noise: " + noise_text;
  f.explanation =
      "Each run is the online loop of experiments/closed_loop.yaml under the defaults (the " + loopBackend(context) +
      " backend, N = 15, Ts = 4 ms, the "
      "safe discretization, speed limits, viscous friction in the optimizer), energy-optimal, whose controller keeps "
      "the URDF's model while the simulated plant is changed. E is the plant's own thermal energy, the applied "
      "torque over the URDF's limits squared and integrated from the start to the ball's arrival (one window for "
      "every run of a throw; the loop's own figure, to the hold, is in the databases as \"energy\"), so a heavier link costs energy the controller did not "
      "plan (its PD loop and the measured slope make up for it) and a drive's torque limit matters only where the "
      "motion reaches it (the peak column: the energy optimum stays well inside). The +0 % row writes every factor "
      "out at 1 and must equal the nominal run. A failed solve (last column) is not a lost catch: the loop goes on with "
      "its last good solution (docs/closed_loop.md). The noise rows move the catch point with the ball estimate from the "
      "100 Hz camera, as experiments/closed_loop_moving.yaml.";
  if (context.quick()) {
    f.quick_note = "--quick runs the report's ball only with the nominal plant, +0 %, link 3's mass and joint 2's torque "
                   "limit at -10 % and +10 %, and two noise levels with two seeds (experiments/report/sensitivity_quick.yaml, "
                   "sensitivity_noise_quick.yaml).";
  }
  f.details.push_back("Plant against the controller's model, one factor at a time (m_j: link j's mass and rotational "
                      "inertia; F_v, F_c: viscous and Coulomb friction; tau_max,j: joint j's drive limit):\n\n" + mismatch_md);
  f.details.push_back("The ball estimator's noise (moving catch point, report's ball):\n\n" + noise_md);
  f.outputs.push_back(drawPlot(context, folder, "tornado", tornadoScript(), folder / "tornado.dat"));
  f.outputs.push_back(drawPlot(context, folder, "noise", noiseScript(), folder / "noise.dat"));
  for (const char* name : {"mismatch.csv", "noise.csv", "mismatch/results.sqlite", "noise/results.sqlite"}) {
    f.outputs.push_back(context.link(name, folder / name));
  }
  f.experiments = {context.experimentLink(spec), context.experimentLink(noise_spec)};
  writeStudyReadme(context, f, folder,
                   "E and catch success of the energy-optimal online catch under a -10 % / +10 % model-plant mismatch "
                   "in one factor at a time (tornado.png) and against the ball estimator's noise (noise.png).",
                   {"experiments/sensitivity.yaml", "experiments/sensitivity_noise.yaml"},
                   {"tornado.png", "noise.png", "mismatch.csv", "noise.csv", "mismatch/results.csv",
                    "mismatch/results.sqlite", "noise/results.csv", "noise/results.sqlite"});
  return {f};
}

}  // namespace catchopt::reproduce
