// binloc_sim --scenario FILE.yaml --strategy NAME --seed N --out RUN.csv [--hypotheses HYP.csv]
// Closed-loop offline simulation (design.md section 6). RUN.csv: one row per filter step with
// the ground truth, the moment-matched posterior and the command; HYP.csv (optional): every
// hypothesis of every step in the world frame, for ellipse plots. Prints a one-line JSON summary.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "binloc/sim/scenario.h"
#include "binloc/sim/simulator.h"

using namespace binloc;

namespace {

const char* kUsage =
    "usage: binloc_sim --scenario FILE.yaml --strategy NAME --seed N --out RUN.csv [--hypotheses HYP.csv]\n"
    "  NAME: static | rotation | circular | info_gradient | info_horizon";

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "binloc_sim: " << message << "\n";
  std::exit(1);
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
  long long seed = -1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << kUsage << "\n";
      return 0;
    }
    if (i + 1 >= argc) fail("option " + a + " needs a value\n" + kUsage);
    const std::string v = argv[++i];
    if (a == "--scenario")
      scenario_path = v;
    else if (a == "--strategy")
      strategy = v;
    else if (a == "--out")
      out_path = v;
    else if (a == "--hypotheses")
      hyp_path = v;
    else if (a == "--seed") {
      char* end = nullptr;
      seed = std::strtoll(v.c_str(), &end, 10);
      if (*end != '\0' || seed < 0) fail("--seed: '" + v + "' is not a non-negative integer");
    } else
      fail("unknown option " + a + "\n" + kUsage);
  }
  if (scenario_path.empty() || strategy.empty() || out_path.empty() || seed < 0)
    fail(std::string("--scenario, --strategy, --seed and --out are required\n") + kUsage);

  try {
    const Scenario scenario = loadScenario(scenario_path);
    Simulator sim(scenario, strategy, static_cast<uint64_t>(seed));
    const std::size_t yaw = yawJoint(scenario.controller.joints);  // the CSV's neck
    std::ofstream out(out_path);
    if (!out) fail("cannot write " + out_path);
    out << "t,head_x,head_y,head_yaw,neck,source_x_head,source_y_head,active,hypotheses,x_head,y_head,cov_xx,"
           "cov_xy,cov_yy,entropy,x_world,y_world,azimuth_error_deg,range_error_m,front_back_correct,cmd_vx,cmd_vy,"
           "cmd_wz,cmd_neck\n";
    std::ofstream hyp;
    if (!hyp_path.empty()) {
      hyp.open(hyp_path);
      if (!hyp) fail("cannot write " + hyp_path);
      hyp << "t,index,weight,x_world,y_world,cov_xx,cov_xy,cov_yy\n";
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
