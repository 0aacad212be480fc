#include "pipeline/lib/summaries.hpp"

#include "pipeline/lib/uncertainty_summary.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "pipeline/lib/plots.hpp"
#include "pipeline/lib/tornado.hpp"
#include "pipeline/lib/trial_runner.hpp"

namespace fs = std::filesystem;

namespace quadwalk {
namespace {

// Morphology as given (shortest round-trip text: 21.7 stays 21.7).
std::string exact(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// Text and attribute values alike: nothing in a name can end an attribute or open a tag.
std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A file name as a relative URL: every byte but RFC 3986's unreserved ones percent-encoded, so
// '?', '#', ':' or '/' in a name stay part of the name.
std::string url_encoded(const std::string& name) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += ch;
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// Table 1's cells as the paper prints them: mean and s.d. to one decimal ("25.3&plusmn;2.2"),
// the mean alone for one trial, a dash for none.
std::string mean_sd_cell(double mean, double sd, int n) {
  if (n < 1 || !std::isfinite(mean)) return "&ndash;";
  char buf[64];
  if (n == 1 || !std::isfinite(sd)) {
    std::snprintf(buf, sizeof buf, "%.1f", mean);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f&plusmn;%.1f", mean, sd);
  }
  return buf;
}

// A figure's place in the report: the image when it was drawn, otherwise a placeholder saying
// so, with a link to its script when there is one.
std::string figure_html(const std::string& stem, const std::string& alt,
                        const std::set<std::string>& drawn, bool has_script) {
  if (drawn.count(stem)) {
    return "<img src=\"" + html_escape(url_encoded(stem + ".svg")) + "\" alt=\"" +
           html_escape(alt) + "\" width=900>\n";
  }
  std::string p = "<p class=missing>" + html_escape(alt) + " was not drawn";
  if (has_script) {
    p += " (gnuplot was not run or failed; its script and data: <a href=\"" +
         html_escape(url_encoded(stem + ".gp")) + "\">" + html_escape(stem + ".gp") + "</a>)";
  }
  return p + ".</p>\n";
}

// The paper's colours are per dog; any distinct set will do.
const char* dog_colour(std::size_t i) {
  static const char* c[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                            "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};
  return c[i % 8];
}

}  // namespace

nlohmann::ordered_json dog_info_json(const DogInfo& d) {
  return {{"id", d.id},
          {"breed", d.breed},
          {"sex", d.sex},
          {"mass_kg", d.mass_kg},
          {"hindlimb_m", d.hindlimb_m},
          {"back_m", d.back_m},
          {"forelimb_m", d.forelimb_m},
          {"exclude_from_fig4", d.exclude_from_fig4}};
}

DogInfo dog_info(const DogConfig& d) {
  return {d.id,         d.breed,  d.sex,        d.mass_kg,
          d.hindlimb_m, d.back_m, d.forelimb_m, d.exclude_from_fig4};
}

std::vector<Table1Row> table1(const StudySummary& s) {
  std::vector<Table1Row> rows;
  for (const DogInfo& d : s.dogs) {
    Table1Row r;
    r.dog = d;
    std::vector<double> theta, phase;
    for (const auto& t : s.trials) {
      if (t.dog != d.id || !t.ok()) continue;
      if (t.number("theta_hind_deg")) theta.push_back(*t.number("theta_hind_deg"));
      if (t.number("phase_pct")) phase.push_back(*t.number("phase_pct"));
    }
    r.n_trials = static_cast<int>(theta.size());
    r.theta_hind_mean_deg = mean(theta);
    r.theta_hind_sd_deg = sample_sd(theta);
    r.phase_mean_pct = mean(phase);
    r.phase_sd_pct = sample_sd(phase);
    rows.push_back(r);
  }
  return rows;
}

std::vector<Fig4Dog> fig4(const StudySummary& s) {
  std::vector<Fig4Dog> out;
  for (const DogInfo& d : s.dogs) {
    Fig4Dog f;
    f.dog = d.id;
    for (const auto& t : s.trials) {
      if (t.dog != d.id || !t.ok() || !t.number("froude")) continue;
      if (t.number("ER")) {
        f.froude.push_back(*t.number("froude"));
        f.er.push_back(*t.number("ER"));
      }
      if (t.number("CR")) {
        f.froude_cr.push_back(*t.number("froude"));
        f.cr.push_back(*t.number("CR"));
      }
    }
    const bool all_low =
        !f.er.empty() && std::all_of(f.er.begin(), f.er.end(), [](double e) { return e < 0.5; });
    if (d.exclude_from_fig4) {
      f.included = false;
      f.reason = "exclude_from_fig4 is set in its dog file";
    } else if (f.er.empty()) {
      f.included = false;
      f.reason = "no trial passed";
    } else if (all_low) {
      f.included = false;
      f.reason = "energy recovery below 0.5 in every trial (the paper's rule for its Dog 5)";
    }
    f.er_fit = fit_polynomial(f.froude, f.er, 2);
    f.cr_fit = fit_polynomial(f.froude_cr, f.cr, 2);
    out.push_back(std::move(f));
  }
  return out;
}

std::string trials_csv(const StudySummary& s) {
  std::string trials = summary_csv_header() + "\n";
  const auto layout = summary_layout();
  for (const auto& t : s.trials) trials += summary_csv_row(t, layout) + "\n";
  return trials;
}

std::string csv_number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const uncertainty::UncertaintyOutput* group_of(const TrialUncertainties& u, std::size_t i) {
  return i < u.size() ? u[i] : nullptr;
}

std::string table1_csv(const StudySummary& s, const TrialUncertainties& u) {
  std::string t1 =
      "dog,breed,sex,mass_kg,hindlimb_m,back_m,forelimb_m,n_trials,theta_hind_mean_deg,"
      "theta_hind_sd_deg,phase_mean_pct,phase_sd_pct,theta_hind_lo95_deg,theta_hind_hi95_deg,"
      "phase_lo95_pct,phase_hi95_pct\n";
  for (const auto& r : table1(s)) {
    const Table1Bootstrap b =
        dog_has_draws(s, u, r.dog.id) ? table1_bootstrap(s, u, r.dog.id) : Table1Bootstrap{};
    t1 += csv_text(r.dog.id) + "," + csv_text(r.dog.breed) + "," + csv_text(r.dog.sex) + "," +
          exact(r.dog.mass_kg) + "," + exact(r.dog.hindlimb_m) + "," + exact(r.dog.back_m) + "," +
          exact(r.dog.forelimb_m) + "," + std::to_string(r.n_trials) + "," +
          csv_number(r.theta_hind_mean_deg) + "," + csv_number(r.theta_hind_sd_deg) + "," +
          csv_number(r.phase_mean_pct) + "," + csv_number(r.phase_sd_pct) + "," +
          csv_number(b.theta_hind_deg.first) + "," + csv_number(b.theta_hind_deg.second) + "," +
          csv_number(b.phase_pct.first) + "," + csv_number(b.phase_pct.second) + "\n";
  }
  return t1;
}

bool fig4_draws_a_dog(const StudySummary& s) {
  // An included dog has an ER point (fig4), which fig4_texts always plots.
  const auto f4 = fig4(s);
  return std::any_of(f4.begin(), f4.end(), [](const Fig4Dog& f) { return f.included; });
}

std::vector<double> fig4_grid(double froude_min, double froude_max) {
  std::vector<double> x;
  for (int i = 0; i <= 50; ++i) x.push_back(froude_min + (froude_max - froude_min) * i / 50.0);
  return x;
}

Fig4Texts fig4_texts(const StudySummary& s, const TrialUncertainties& u) {
  Fig4Texts out;
  const auto f4 = fig4(s);
  std::string& fits = out.fits;
  std::string& data = out.data;
  std::string& caption = out.caption;
  fits =
      "dog,quantity,included,n,c0,c1,c2,r2,froude_min,froude_max,c0_lo95,c0_hi95,c1_lo95,"
      "c1_hi95,c2_lo95,c2_hi95,froude_at_max,froude_at_max_lo95,froude_at_max_hi95,slope_mid,"
      "slope_mid_lo95,slope_mid_hi95\n";
  data = "dog,froude,ER,CR\n";
  const bool any_draws =
      std::any_of(u.begin(), u.end(), [](const uncertainty::UncertaintyOutput* g) { return g; });
  if (any_draws) out.bands = "dog,quantity,froude,lo95,hi95\n";
  caption =
      "Fig. 4. Compression ratio CR (left axis, filled symbols) and energy recovery ER (right "
      "axis, open symbols) against Froude number, with quadratic least-squares fits per dog.\n";
  std::string plot_data, plot_cmds, band_cmds;
  std::size_t colour = 0;
  for (const auto& f : f4) {
    const bool draws = dog_has_draws(s, u, f.dog);  // the dog's uncertainty analysis is on
    // The fit's row, and its band's rows when the dog's trials have draws; returns the band.
    auto fit_row = [&](const char* q, const std::optional<PolyFit>& fit,
                       const std::vector<double>& x) {
      fits += csv_text(f.dog) + "," + q + "," + (f.included ? "true" : "false") + "," +
              std::to_string(x.size()) + ",";
      if (fit) {
        fits += csv_number(fit->coeffs[0]) + "," + csv_number(fit->coeffs[1]) + "," +
                csv_number(fit->coeffs[2]) + "," + csv_number(fit->r2);
      } else {
        fits += ",,,";
      }
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      fits += "," + (x.empty() ? std::string() : csv_number(*lo)) + "," +
              (x.empty() ? std::string() : csv_number(*hi));
      // The bootstrap intervals (trials resampled with their own draws; uncertainty_summary.hpp).
      const double x_min = x.empty() ? 0.0 : *lo, x_max = x.empty() ? 0.0 : *hi;
      const double mid = 0.5 * (x_min + x_max);
      FitBootstrap b = draws ? fig4_bootstrap(s, u, f.dog, q, x_min, x_max) : FitBootstrap{};
      for (const auto& [clo, chi] : b.coeffs) fits += "," + csv_number(clo) + "," + csv_number(chi);
      const bool er = std::string(q) == "ER";
      const bool has_max = er && fit && fit->coeffs[2] < 0;
      fits += "," +
              (has_max ? csv_number(-fit->coeffs[1] / (2.0 * fit->coeffs[2])) : std::string()) +
              "," + (er ? csv_number(b.froude_at_max.first) : "") + "," +
              (er ? csv_number(b.froude_at_max.second) : "");
      const bool cr = !er && fit;
      fits += "," + (cr ? csv_number(fit->coeffs[1] + 2.0 * fit->coeffs[2] * mid) : std::string()) +
              "," + (cr ? csv_number(b.slope_mid.first) : "") + "," +
              (cr ? csv_number(b.slope_mid.second) : "") + "\n";
      if (!fit) b.band_froude.clear();  // no fit line to shade under
      for (std::size_t k = 0; k < b.band_froude.size(); ++k) {
        out.bands += csv_text(f.dog) + "," + q + "," + csv_number(b.band_froude[k]) + "," +
                     csv_number(b.band_lo95[k]) + "," + csv_number(b.band_hi95[k]) + "\n";
      }
      return b;
    };
    const FitBootstrap cr_boot = fit_row("CR", f.cr_fit, f.froude_cr);
    const FitBootstrap er_boot = fit_row("ER", f.er_fit, f.froude);
    for (const auto& t : s.trials) {
      if (t.dog == f.dog && t.ok() && t.number("froude")) {
        data += csv_text(f.dog) + "," + csv_number(*t.number("froude")) + "," +
                (t.number("ER") ? csv_number(*t.number("ER")) : "") + "," +
                (t.number("CR") ? csv_number(*t.number("CR")) : "") + "\n";
      }
    }
    if (!f.included) {
      caption += "Left out: " + f.dog + " (" + f.reason + ").\n";
      continue;
    }
    const std::string c = dog_colour(colour++);
    const std::string id = "d" + std::to_string(colour);
    plot_data += data_block(id + "er", {f.froude, f.er});
    plot_cmds += "$" + id + "er using 1:2 axes x1y2 with points pt 6 ps 1.3 lc rgb '" + c +
                 "' title " + gnuplot_quoted(f.dog + " ER") + ", ";
    if (!f.cr.empty()) {
      plot_data += data_block(id + "cr", {f.froude_cr, f.cr});
      plot_cmds += "$" + id + "cr using 1:2 axes x1y1 with points pt 7 ps 1.3 lc rgb '" + c +
                   "' title " + gnuplot_quoted(f.dog + " CR") + ", ";
    }
    // The bands first, so that every point and line is drawn over them.
    auto band = [&](const FitBootstrap& b, const std::string& name, const char* axes) {
      if (b.band_froude.empty()) return;
      plot_data += data_block(name, {b.band_froude, b.band_lo95, b.band_hi95});
      band_cmds += "$" + name + " using 1:2:3 axes " + axes +
                   " with filledcurves fs transparent solid 0.2 noborder lc rgb '" + c +
                   "' notitle, ";
    };
    band(er_boot, id + "erband", "x1y2");
    band(cr_boot, id + "crband", "x1y1");
    auto curve = [&](const std::optional<PolyFit>& fit, const std::vector<double>& x,
                     const std::string& name, const char* axes, const char* dash) {
      if (!fit || x.empty()) return;
      const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
      const std::vector<double> cx = fig4_grid(*lo, *hi);
      std::vector<double> cy;
      for (const double v : cx) cy.push_back((*fit)(v));
      plot_data += data_block(name, {cx, cy});
      plot_cmds += "$" + name + " using 1:2 axes " + axes + " with lines lw 2 dt " + dash +
                   " lc rgb '" + c + "' notitle, ";
    };
    curve(f.er_fit, f.froude, id + "erfit", "x1y2", "2");
    curve(f.cr_fit, f.froude_cr, id + "crfit", "x1y1", "1");
  }
  if (!band_cmds.empty()) {
    caption +=
        "Shaded: the 95 % pointwise confidence band of each fit (bootstrap over the dog's trials, "
        "each with its own Monte Carlo draws); the numbers in fig4_bands.csv.\n";
  }
  caption += "Fits (c0 + c1 Fr + c2 Fr^2) and R^2 in fig4_fits.csv; points in fig4_data.csv.\n";
  plot_cmds = band_cmds + plot_cmds;
  if (!plot_cmds.empty()) {
    plot_cmds.erase(plot_cmds.size() - 2);
    out.gnuplot_body = plot_data +
                       "set title 'Fig. 4: compression ratio and energy recovery'\n"
                       "set xlabel 'Froude number V^2/(g L_{hind})'\n"
                       "set ylabel 'Compression ratio CR'\n"
                       "set y2label 'Energy recovery ER'\n"
                       "set yrange [0:1.2]\nset y2range [0:1]\nset ytics nomirror\n"
                       "set y2tics\nset grid\nset key outside right top\n"
                       "plot " +
                       plot_cmds + "\n";
  }
  return out;
}

std::vector<Fig3Trial> fig3_selection(const StudySummary& s) {
  std::vector<Fig3Trial> out;
  for (const auto& name : s.fig3_trials) {
    for (std::size_t i = 0; i < s.trials.size() && i < s.trial_files.size(); ++i) {
      if (s.trials[i].dog + "/" + s.trials[i].trial != name || !s.trials[i].ok()) continue;
      out.push_back({i, "fig3_" + s.trials[i].dog + "_" + s.trials[i].trial});
    }
  }
  return out;
}

std::string report_html(const StudySummary& s, const Fig4Texts& f4, const ReportFigures& shown) {
  const std::set<std::string>& drawn = shown.drawn;
  // One page, relative links, no server needed.
  std::string html =
      "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>quadwalk: " +
      html_escape(s.study) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}"
      "table{border-collapse:collapse}td,th{border:1px solid #aaa;padding:3px 8px;text-align:right}"
      "th{background:#eee}td.l{text-align:left}img{max-width:100%;height:auto}"
      "pre{white-space:pre-wrap;overflow-wrap:anywhere}p.missing{border:1px dashed #aaa;"
      "padding:2em;color:#555}</style></head><body>\n<h1>quadwalk study: " +
      html_escape(s.study) +
      "</h1>\n<h2>Table 1. Morphology and key kinematic variables</h2>\n<table>"
      "<tr><th>dog</th><th>breed</th><th>sex</th><th>mass (kg)</th><th>hindlimb (m)</th>"
      "<th>back (m)</th><th>forelimb (m)</th><th>number of trials</th><th>mean &plusmn; 1 s.d. "
      "&theta;<sub>hind</sub> (&deg;)</th><th>mean phase &plusmn; 1 s.d. (%)</th></tr>\n";
  for (const auto& r : table1(s)) {
    html += "<tr><td class=l>" + html_escape(r.dog.id) + "</td><td class=l>" +
            html_escape(r.dog.breed) + "</td><td class=l>" + html_escape(r.dog.sex) + "</td><td>" +
            exact(r.dog.mass_kg) + "</td><td>" + exact(r.dog.hindlimb_m) + "</td><td>" +
            exact(r.dog.back_m) + "</td><td>" + exact(r.dog.forelimb_m) + "</td><td>" +
            std::to_string(r.n_trials) + "</td><td>" +
            mean_sd_cell(r.theta_hind_mean_deg, r.theta_hind_sd_deg, r.n_trials) + "</td><td>" +
            mean_sd_cell(r.phase_mean_pct, r.phase_sd_pct, r.n_trials) + "</td></tr>\n";
  }
  html +=
      "</table>\n<p>Mean &plusmn; 1 s.d. over the trials that passed (one decimal, as in the "
      "paper; full precision in <a href=\"table1.csv\">table1.csv</a>), "
      "<a href=\"trials.csv\">trials.csv</a></p>\n";
  html += "<h2>Fig. 4</h2>\n" + figure_html("fig4", "Fig. 4", drawn, !f4.gnuplot_body.empty()) +
          "<pre>" + html_escape(f4.caption) + "</pre>\n";
  if (shown.figures) {
    for (const auto& f : fig3_selection(s)) {
      const std::string name = s.trials[f.trial].dog + "/" + s.trials[f.trial].trial;
      html += "<h2>Fig. 3: " + html_escape(name) + "</h2>\n" +
              figure_html(f.stem, "Fig. 3 of " + name, drawn, true);
    }
  }
  if (shown.figures && !shown.tornado_dogs.empty()) {
    html +=
        "<h2>Processing sensitivity</h2>\n<p>Per dog, how far each processing choice moves ER "
        "and CR: each setting's mean change from the default result over the dog's trials, "
        "largest first (docs/stages/uncertainty.md; the numbers: "
        "<a href=\"tornado.csv\">tornado.csv</a>).</p>\n";
    for (const auto& dog : shown.tornado_dogs) {
      html += "<h3>" + html_escape(dog) + "</h3>\n" +
              figure_html(tornado_stem(dog), "Tornado chart of " + dog, drawn, true);
    }
  }
  html += "<h2>Failed trials</h2>\n<ul>\n";
  int failed = 0;
  for (const auto& t : s.trials) {
    if (t.ok()) continue;
    ++failed;
    html += "<li>" + html_escape(t.dog + "/" + t.trial) + ": " + html_escape(t.status) + "</li>\n";
  }
  if (failed == 0) html += "<li>none</li>\n";
  html += "</ul>\n</body></html>\n";
  return html;
}

}  // namespace quadwalk
