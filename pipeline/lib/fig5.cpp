#include "pipeline/lib/fig5.hpp"

#include "pipeline/lib/plots.hpp"

namespace quadwalk {

std::vector<std::filesystem::path> plot_fig5(const std::vector<Fig5Panel>& panels,
                                             const std::filesystem::path& stem, std::string& note) {
  static const char* titles[] = {"A: symmetric (equal legs, p = 0.5)",
                                 "B: fore leg 0.47 m, hind 0.46 m", "C: mass bias p = 0.6",
                                 "D: leg-length and mass bias"};
  const model::Strategy strategies[] = {model::Strategy::immediate, model::Strategy::after_fore,
                                        model::Strategy::after_hind};
  const char* colours[] = {"#000000", "#d62728", "#1f77b4"};
  const char* names[] = {"immediate recovery", "recovery after fore contact",
                         "recovery after hind contact"};
  std::string body;
  std::string plots;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    std::string cmd = "plot ";
    for (int s = 0; s < 3; ++s) {
      std::vector<double> ph, h, f, st;
      for (const auto& pt : panels[p].points) {
        if (pt.strategy != strategies[s]) continue;
        ph.push_back(pt.phase_pct);
        h.push_back(pt.dE_hind_J);
        f.push_back(pt.dE_fore_J);
        st.push_back(pt.dE_step_J);
      }
      std::string block = "p";
      block += std::to_string(p);
      block += 's';
      block += std::to_string(s);
      body += data_block(block, {ph, h, f, st});
      const std::string c = colours[s];
      const bool key = p == 0;
      cmd += "$" + block + " using 1:4 with lines lw 2 lc rgb '" + c + "' " +
             (key ? "title '" + std::string(names[s]) + " (step)'" : "notitle") + ", ";
      cmd += "$" + block + " using 1:2 with lines lw 1.5 dt 3 lc rgb '" + c + "' " +
             (key && s == 0 ? "title 'hind contact'" : "notitle") + ", ";
      cmd += "$" + block + " using 1:3 with lines lw 1.5 dt 2 lc rgb '" + c + "' " +
             (key && s == 0 ? "title 'fore contact'" : "notitle") + ", ";
    }
    cmd.erase(cmd.size() - 2);
    const int idx = panels[p].panel - 'A';
    plots += "set title '" + std::string(idx >= 0 && idx < 4 ? titles[idx] : "") + "'\n";
    plots +=
        "set object 1 rect from 10, graph 0 to 17, graph 1 behind fc rgb '#dddddd' fs solid 0.5 "
        "noborder\n";
    plots += cmd + "\n";
  }
  body += "set multiplot layout " + std::to_string((panels.size() + 1) / 2) + "," +
          std::to_string(panels.size() > 1 ? 2 : 1) +
          " title 'Fig. 5: model collision losses per step'\n"
          "set xrange [-50:50]\nset xtics 25\nset grid\n"
          "set arrow 1 from -25, graph 0 to -25, graph 1 nohead dt 2 lc rgb '#888888'\n"
          "set arrow 2 from 25, graph 0 to 25, graph 1 nohead dt 2 lc rgb '#888888'\n"
          "set xlabel 'limb phase (%)'\nset ylabel 'collision loss (J)'\n"
          "set key top center font ',8'\n" +
          plots + "unset multiplot\n";
  return render_gnuplot(stem, body, 1100, 850, note);
}

}  // namespace quadwalk
