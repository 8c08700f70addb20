// abstract_example: the paper's Table 1 on the abstract example, and the data of its Fig. 3.
//   abstract_example [--samples N] [--seed S] [--csv FILE] [--figure-json FILE]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "da_bsp_planner/paper/abstract_example.h"

namespace {

void usage() {
  std::cerr << "usage: abstract_example [--samples N] [--seed S] [--csv FILE] [--figure-json FILE]\n";
}

std::string num(double v, const char* fmt = "%.4f") {
  char buf[64];
  std::snprintf(buf, sizeof(buf), fmt, v);
  return buf;
}

void writeCsv(const std::vector<da_bsp::TableRow>& rows, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << "config,primitive,worst,max_weight,kl_u,modes,eps_bsp,eps_da,J,chosen\n";
  for (const auto& r : rows)
    f << '"' << da_bsp::toString(r.aliasing) << "\"," << r.primitive << ',' << r.worst << ',' << r.max_weight << ','
      << (r.kl_applicable ? num(r.kl_u, "%.6f") : "") << ',' << r.modes << ',' << r.eps_bsp << ',' << r.eps_da << ',' << r.J
      << ',' << (r.chosen ? 1 : 0) << '\n';
}

void writeFigureJson(const std::vector<da_bsp::FigurePanel>& panels, const da_bsp::AbstractWorld& w, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  auto vec = [](const Eigen::VectorXd& v) { return "[" + std::to_string(v[0]) + ", " + std::to_string(v[1]) + "]"; };
  auto mat = [&](const Eigen::MatrixXd& m) { return "[" + vec(m.row(0).transpose()) + ", " + vec(m.row(1).transpose()) + "]"; };
  f << "{\n  \"stripes\": [" << -0.5 * (w.objects[2].x() - w.objects[1].x()) << ", "
    << 0.5 * (w.objects[2].x() - w.objects[1].x()) << "],\n  \"panels\": [\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& panel = panels[p];
    f << "    {\"config\": \"" << da_bsp::toString(panel.aliasing) << "\", \"true_scene\": " << panel.true_scene
      << ", \"true_pose\": " << vec(panel.true_pose) << ", \"prior_mean\": " << vec(panel.propagated.mean)
      << ", \"prior_cov\": " << mat(panel.propagated.cov) << ", \"components\": [";
    for (std::size_t c = 0; c < panel.posterior.size(); ++c) {
      const auto& comp = panel.posterior.components[c];
      f << (c ? ", " : "") << "{\"weight\": " << comp.weight << ", \"scene\": " << comp.scene << ", \"mean\": " << vec(comp.mean)
        << ", \"cov\": " << mat(comp.cov) << "}";
    }
    f << "]}" << (p + 1 < panels.size() ? "," : "") << "\n";
  }
  f << "  ]\n}\n";
}

}  // namespace

int main(int argc, char** argv) {
  da_bsp::AbstractExampleOptions options;
  std::string csv, figure;
  try {
    for (int a = 1; a < argc; ++a) {
      const std::string arg = argv[a];
      auto value = [&]() -> std::string {
        if (a + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        return argv[++a];
      };
      if (arg == "--samples")
        options.samples = std::stoi(value());
      else if (arg == "--seed")
        options.seed = std::stoull(value());
      else if (arg == "--csv")
        csv = value();
      else if (arg == "--figure-json")
        figure = value();
      else if (arg == "-h" || arg == "--help") {
        usage();
        return 0;
      } else
        throw std::invalid_argument("unknown argument " + arg);
    }
    options.validate();
    const auto rows = da_bsp::runAbstractExample(options);
    std::printf("DA-BSP abstract example (Table 1): %d observations per primitive, seed %llu\n", options.samples,
                static_cast<unsigned long long>(options.seed));
    std::printf("prior N(0, %.2f^2 I), motion noise %.2f, measurement noise %.2f, step d = %.1f, objects %.1f apart\n",
                options.prior_sigma, options.process_sigma, options.measurement_sigma, options.step, options.object_spacing);
    std::printf("%-12s %-6s %8s %8s %8s %7s %8s %8s %8s  %s\n", "config", "primitive", "worst", "max-wt", "KL_u", "modes",
                "eps_BSP", "eps_DA", "J", "chosen");
    for (const auto& r : rows)
      std::printf("%-12s %-6s %8.4f %8.4f %8s %7.3f %8.4f %8.4f %8.4f  %s\n", da_bsp::toString(r.aliasing).c_str(),
                  r.primitive.c_str(), r.worst, r.max_weight, r.kl_applicable ? num(r.kl_u).c_str() : "-na-", r.modes, r.eps_bsp,
                  r.eps_da, r.J, r.chosen ? "*" : "");
    if (!csv.empty()) writeCsv(rows, csv);
    if (!figure.empty()) {
      // As the paper's Fig. 3: the true pose near the centre (observing A2), then on the left (A1).
      auto panels = da_bsp::abstractFigure(options, Eigen::Vector2d(0.3, 0.1));
      const auto left = da_bsp::abstractFigure(options, Eigen::Vector2d(-0.7, 0.1));
      panels.insert(panels.end(), left.begin(), left.end());
      writeFigureJson(panels, da_bsp::makeAbstractWorld(da_bsp::Aliasing::kNone, options), figure);
    }
  } catch (const std::exception& e) {
    std::cerr << "abstract_example: " << e.what() << "\n";
    usage();
    return 2;
  }
  return 0;
}
