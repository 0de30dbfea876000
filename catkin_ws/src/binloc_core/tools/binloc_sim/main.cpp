// binloc_sim --scenario FILE.yaml --strategy NAME --seed N --out RUN.csv [--hypotheses HYP.csv]
// Closed-loop offline simulation (design.md section 6). RUN.csv: one row per filter step with
// the ground truth, the moment-matched posterior and the command; HYP.csv (optional): every
// hypothesis of every step in the world frame, for ellipse plots. Prints a one-line JSON summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "binloc/io/cli.h"
#include "binloc/sim/scenario.h"
#include "binloc/sim/simulator.h"

using namespace binloc;

namespace {

constexpr const char* kRunColumns =
    "t,head_x,head_y,head_yaw,neck,source_x_head,source_y_head,active,hypotheses,x_head,y_head,cov_xx,cov_xy,cov_yy,"
    "entropy,x_world,y_world,azimuth_error_deg,range_error_m,front_back_correct,cmd_vx,cmd_vy,cmd_wz,cmd_neck";
constexpr const char* kHypothesisColumns = "t,index,weight,x_world,y_world,cov_xx,cov_xy,cov_yy";

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "binloc_sim: " << message << "\n";
  std::exit(cli::kBadInput);
}

std::string csvNumber(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  std::string scenario_path, strategy, out_path, hyp_path;
  std::uint64_t seed = 0;
  CLI::App app{"Closed-loop offline simulation: renderer, stages 1 to 3, the head's and the base's kinematics.",
               "binloc_sim"};
  cli::setUp(&app, BINLOC_VERSION);
  app.add_option("--scenario", scenario_path, "scenario YAML (scenarios/paper.yaml: the paper's condition)")
      ->required();
  app.add_option("--strategy", strategy, "static | rotation | circular | info_gradient | info_horizon")->required();
  app.add_option("--seed", seed, "seed of the run (source placement, noise, odometry)")->required();
  app.add_option("--out", out_path, "RUN.csv to write: one row per filter step")->required();
  app.add_option("--hypotheses", hyp_path, "HYP.csv to write: every hypothesis of every step, in the world");
  app.footer(std::string("Writes RUN.csv with the header\n  ") + kRunColumns +
             "\n(SI units, angles in rad except *_deg; empty fields before the filter is initialised), "
             "HYP.csv with\n  " +
             kHypothesisColumns +
             "\nand prints a one-line JSON summary on stdout (final errors, time to 5 deg, entropy, wall time).\n" +
             cli::exitStatuses("unreadable scenario, or an output that cannot be written"));
  if (const int status = cli::parse(&app, argc, argv); status >= 0) return status;

  try {
    const Scenario scenario = loadScenario(scenario_path);
    Simulator sim(scenario, strategy, seed);
    const std::size_t yaw = yawJoint(scenario.controller.joints);  // the CSV's neck
    std::ofstream out(out_path);
    if (!out) fail("cannot write " + out_path);
    out << kRunColumns << '\n';
    std::ofstream hyp;
    if (!hyp_path.empty()) {
      hyp.open(hyp_path);
      if (!hyp) fail("cannot write " + hyp_path);
      hyp << kHypothesisColumns << '\n';
    }
    const Summary s = sim.run([&](const StepRecord& r, const GmSrUkf& filter) {
      const bool ok = r.initialised;
      out << csvNumber(r.t) << ',' << csvNumber(r.head.x) << ',' << csvNumber(r.head.y) << ',' << csvNumber(r.head.yaw)
          << ',' << csvNumber(r.neck) << ',' << csvNumber(r.source_in_head.x()) << ','
          << csvNumber(r.source_in_head.y()) << ',' << (r.active ? 1 : 0) << ',' << r.hypotheses << ','
          << (ok ? csvNumber(r.estimate.mean.x()) : "") << ',' << (ok ? csvNumber(r.estimate.mean.y()) : "") << ','
          << (ok ? csvNumber(r.estimate.cov(0, 0)) : "") << ',' << (ok ? csvNumber(r.estimate.cov(0, 1)) : "") << ','
          << (ok ? csvNumber(r.estimate.cov(1, 1)) : "") << ',' << csvNumber(r.entropy) << ','
          << (ok ? csvNumber(r.estimate_world.x()) : "") << ',' << (ok ? csvNumber(r.estimate_world.y()) : "") << ','
          << csvNumber(rad2deg(r.azimuth_error)) << ',' << csvNumber(r.range_error) << ','
          << (r.front_back_correct ? 1 : 0) << ',' << csvNumber(r.command.base_vx) << ','
          << csvNumber(r.command.base_vy) << ',' << csvNumber(r.command.base_wz) << ','
          << csvNumber(r.command.joints.velocity[yaw]) << '\n';
      if (!hyp.is_open()) return;
      const Eigen::Matrix2d rot = r.head.rotation();
      const Mixture& m = filter.hypotheses();
      for (size_t i = 0; i < m.size(); ++i) {
        const Eigen::Vector2d p = r.head.transform(m[i].gaussian.mean);
        const Eigen::Matrix2d c = rot * m[i].gaussian.cov * rot.transpose();
        hyp << csvNumber(r.t) << ',' << i << ',' << csvNumber(m[i].weight) << ',' << csvNumber(p.x()) << ','
            << csvNumber(p.y()) << ',' << csvNumber(c(0, 0)) << ',' << csvNumber(c(0, 1)) << ',' << csvNumber(c(1, 1))
            << '\n';
      }
    });
    Summary full = s;
    full.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    full.realtime_factor = full.duration_s / full.wall_time_s;
    std::cout << summaryJson(full) << std::endl;
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
