#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo and svg
// terminals): each figure is a generated gnuplot script with its data
// inline, kept beside the figure so it can be re-drawn or edited.

#include <filesystem>
#include <string>
#include <vector>

namespace quadwalk {

bool gnuplot_available();

// Writes `stem`.gp and, when gnuplot is available, runs it to make
// `stem`.png and `stem`.svg. `body` is the script after the terminal and
// output lines; it must contain the token @TERMINAL@ where each output
// starts (the script is run once per terminal). Returns the files made.
std::vector<std::filesystem::path> render_gnuplot(const std::filesystem::path& stem,
                                                  const std::string& body, int width_px,
                                                  int height_px, std::string& note);

// A gnuplot data block: $name << EOD ... EOD, one row per entry.
std::string data_block(const std::string& name, const std::vector<std::vector<double>>& columns);

}  // namespace quadwalk
