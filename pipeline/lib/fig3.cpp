#include "pipeline/lib/fig3.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "pipeline/lib/plots.hpp"
#include "stages/common/h5store.hpp"
#include "stages/events/events.hpp"
#include "stages/events/events_stage.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

std::vector<double> minus_mean(std::vector<double> v) {
  if (v.empty()) return v;
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  for (auto& x : v) x -= m;
  return v;
}

}  // namespace

std::vector<fs::path> plot_trial(const fs::path& h5_file, const fs::path& stem, std::string& note) {
  const h5::File f = h5::open_read(h5_file.string());
  const h5::Group com = f.open_group("com");
  const h5::Group en = f.open_group("energetics");
  const Gait gait = std::any_cast<Gait>(events_stage().read(f.open_group("events")));
  std::string title = h5::attr_string(f, "dog") + "/" + h5::attr_string(f, "trial");
  // Underscores would turn into subscripts in gnuplot's enhanced text.
  for (std::size_t at = title.find('_'); at != std::string::npos; at = title.find('_', at + 2)) {
    title.replace(at, 1, "\\_");
  }
  const h5::Table cs = h5::read_table(com, "series");
  const h5::Table es = h5::read_table(en, "series");
  std::string body = data_block(
      "obs", {cs.column("t_s"), minus_mean(es.column("Ep_J")), minus_mean(es.column("Ek_J")),
              cs.column("ax_mps2"), cs.column("az_mps2"), es.column("P_com_W")});
  const bool model = f.has("model");
  if (model) {
    const h5::Table ms = h5::read_table(f.open_group("model"), "series");
    body += data_block(
        "mod", {ms.column("t_s"), minus_mean(ms.column("Ep_J")), minus_mean(ms.column("Ek_J")),
                ms.column("ax_mps2"), ms.column("az_mps2"), ms.column("P_com_W")});
  }
  // Foot-contact bars: one row per foot, time relative to H1, clipped to the stride.
  std::vector<double> bar_y, bar_on, bar_off;
  int row = 4;
  for (Foot foot : kAllFeet) {
    for (const auto& c : gait.window_contacts[foot_index(foot)]) {
      const double on = std::isfinite(c.on_s) ? c.on_s - gait.H1_s : 0.0;
      const double off = std::isfinite(c.off_s) ? c.off_s - gait.H1_s : gait.T_s;
      bar_y.push_back(row);
      bar_on.push_back(std::max(on, 0.0));
      bar_off.push_back(std::min(off, gait.T_s));
    }
    --row;
  }
  body += data_block("feet", {bar_y, bar_on, bar_off});
  const std::string T = std::to_string(gait.T_s);
  auto panel = [&](int col, const std::string& ylabel, const std::string& letter) {
    std::string s =
        "set ylabel '" + ylabel + "'\nset label 1 '" + letter + "' at graph 0.01, graph 0.9\n";
    s += "plot $obs using 1:" + std::to_string(col) +
         " with lines lw 2 lc rgb '#d62728' title 'observed'";
    if (model) {
      s += ", $mod using 1:" + std::to_string(col) +
           " with lines lw 1.5 lc rgb '#1f77b4' title 'model'";
    }
    return s + "\n";
  };
  body += "set multiplot layout 6,1 title " +
          gnuplot_quoted("Fig. 3: " + title + " (stride from hind contact)") + "\n";
  body += "set xrange [0:" + T + "]\nset grid\nset key right top\nset lmargin 12\n";
  body += "set format x ''\n";
  body += panel(2, "E_p (J)", "A") + panel(3, "E_k (J)", "B");
  body +=
      "set yrange [-20:20]\n" + panel(4, "a_x (m s^{-2})", "C") + panel(5, "a_z (m s^{-2})", "D");
  // The model's power has spikes at the contacts (a step change of energy
  // over one sample): scale the panel to the observed power so both show.
  double p_max = 1.0;
  for (double v : es.column("P_com_W")) p_max = std::max(p_max, std::abs(v));
  body += "set yrange [" + std::to_string(-2.5 * p_max) + ":" + std::to_string(2.5 * p_max) +
          "]\n" + panel(6, "P_{COM} (W)", "E");
  body +=
      "set format x '%g'\nset xlabel 'time from hind contact (s)'\nset ylabel 'foot'\n"
      "set yrange [0.5:4.5]\nset ytics ('RF' 1, 'LF' 2, 'RH' 3, 'LH' 4)\nset label 1 'F'\n"
      "plot $feet using 2:1:($3-$2):(0) with vectors nohead lw 8 lc rgb '#444444' notitle\n"
      "unset multiplot\n";
  return render_gnuplot(stem, body, 800, 1100, note);
}

}  // namespace quadwalk
