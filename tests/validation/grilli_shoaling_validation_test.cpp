// Grilli et al. (1994, 1997): a solitary wave H0/h0 = 0.2 shoaling on a 1:34.7 slope, against the
// digitised gauge records (tests/data, with their source in its README): with model and data times
// aligned on the first gauge's peak (g1), the maximum elevations within 10 % at g1–g5 and within
// 15 % at g7–g9, and the peaks' arrival within ±0.5 in t·sqrt(g/h0). Then the breaking wave
// H0/h0 = 0.45 must break, and the run reports where. Validation label (dr0 = 1 cm, about an
// hour here), not CI. Tolerances from the wavemaker issue (#10), fixed before any result was seen.
#include <cmath>

#include "tests/support/run_support.h"

using namespace overtop::test;

namespace {

constexpr double kH0 = 0.44, kG = 9.81;

struct Peak {
  double t = 0.0, eta = -1e9;
};

// Highest sample with t in [t0, t1].
Peak peak(const std::vector<double>& t, const std::vector<double>& eta, double t0 = -1e9, double t1 = 1e9) {
  Peak p;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0 && t[i] <= t1 && std::isfinite(eta[i]) && eta[i] > p.eta) p = {t[i], eta[i]};
  return p;
}

// The digitised file leaves leading cells empty (see tests/data/README.md): read it by hand.
std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> read_digitised() {
  std::ifstream f(std::string(OVERTOP_SOURCE_DIR) +
                  "/tests/data/solitary_grilli1994_H0.2_gauges1-9_digitised_ptha.csv");
  std::string line;
  std::getline(f, line);
  const std::vector<std::string> names{"g1", "g3", "g5", "g7", "g9"};
  std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> out;
  while (std::getline(f, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::stringstream ls(line);
    std::string cell;
    std::getline(ls, cell, ',');
    const double t = std::stod(cell);
    for (const std::string& n : names) {
      if (!std::getline(ls, cell, ',')) break;
      if (cell.empty()) continue;
      out[n].first.push_back(t);
      out[n].second.push_back(std::stod(cell));
    }
  }
  return out;
}

}  // namespace

TEST(GrilliShoaling, GaugeMaximaAndArrivalAgainstDigitisedRecords) {
  const auto dir = run_preset("solitary_slope.json", {"dr0=0.01", "output.fps=50"}, "grilli_shoaling");
  const auto data = read_digitised();
  const double scale = std::sqrt(kG / kH0);
  // Model records in t·sqrt(g/h0) shifted by `shift`, and η/h0.
  auto model = [&](const std::string& g, double shift, double t0, double t1) {
    const Table t = read_csv(dir / "probes" / (g + ".csv"));
    std::vector<double> ts, es;
    for (std::size_t i = 0; i < t.rows(); ++i) {
      ts.push_back(t["t [s]"][i] * scale + shift);
      es.push_back(t["eta [m]"][i] / kH0);
    }
    return peak(ts, es, t0, t1);
  };
  const Peak d1 = peak(data.at("g1").first, data.at("g1").second);
  const double shift = d1.t - model("g1", 0.0, -1e9, 1e9).t;
  for (const std::string g : {"g1", "g3", "g5", "g7", "g9"}) {
    const Peak d = peak(data.at(g).first, data.at(g).second);
    // The incident crest only: the slope is cut (the experiment's went on), and a reflection from
    // the cut end must not count. So the model's maximum is looked for within ±1 of the data's
    // peak time, twice the arrival tolerance: a crest arriving outside ±0.5 is still found, and
    // fails.
    const Peak m = model(g, shift, d.t - 1.0, d.t + 1.0);
    const double tol = (g == "g7" || g == "g9") ? 0.15 : 0.10;
    std::printf("grilli %s: max eta/h0 model %.3f, data %.3f (%+.1f %%); peak at t' model %.2f, data %.2f\n",
                g.c_str(), m.eta, d.eta, 100.0 * (m.eta / d.eta - 1.0), m.t, d.t);
    EXPECT_NEAR(m.eta, d.eta, tol * d.eta) << g;
    EXPECT_NEAR(m.t, d.t, 0.5) << g;
  }
}

TEST(GrilliShoaling, BreakingWaveBreaksAndReportsWhere) {
  const auto dir = run_preset("solitary_slope.json", {"dr0=0.01", "waves.height=0.198"}, "grilli_breaking");
  const auto summary = read_json(dir / "summary.json");
  ASSERT_TRUE(summary["metrics"].contains("breaking")) << summary.dump(2);
  const auto& b = summary["metrics"]["breaking"];
  ASSERT_TRUE(b["detected"].get<bool>());
  std::printf(
      "grilli breaking H0/h0 = 0.45: breaks at x = %.3f m (x/h0 = %.2f from the toe), t = %.3f s, depth %.3f "
      "m\n",
      b["x_m"].get<double>(), b["x_m"].get<double>() / kH0, b["t_s"].get<double>(),
      b["depth_m"].get<double>());
  // On the slope, before its cut end.
  EXPECT_GT(b["x_m"].get<double>(), 0.0);
  EXPECT_LT(b["x_m"].get<double>(), 13.0);
}
