#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo and svg terminals): each figure is a
// generated gnuplot script with its data inline, kept beside the figure so it can be re-drawn
// or edited. gnuplot is run without a shell (pipeline/lib/subprocess.hpp): the script goes to
// its standard input and the image comes back on its standard output, so gnuplot opens no file
// by name; quadwalk writes the image through an OutputFile (pipeline/lib/output_file.hpp).

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace quadwalk {

// A figure gnuplot could not draw (it failed, was killed, or hung and was stopped): names the
// figure and what happened.
class FigureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

bool gnuplot_available();

// How long one gnuplot run may take before it is stopped: QUADWALK_FIGURE_TIMEOUT_S (seconds,
// a positive number) or kDefaultFigureTimeoutS. ConfigError naming the variable for a value
// that is not a positive number.
inline constexpr double kDefaultFigureTimeoutS = 60.0;
std::chrono::milliseconds figure_timeout();

// Writes `stem`.gp and, when gnuplot is available, draws `stem`.png and `stem`.svg from it.
// `body` is the script after the terminal and output lines. Returns the files made. Without
// gnuplot, `note` says how to draw the figure later; a gnuplot that fails or hangs is a
// FigureError naming the figure (nothing of the failed image is left).
std::vector<std::filesystem::path> render_gnuplot(const std::filesystem::path& stem,
                                                  const std::string& body, int width_px,
                                                  int height_px, std::string& note);

// A gnuplot data block: $name << EOD ... EOD, one row per entry.
std::string data_block(const std::string& name, const std::vector<std::vector<double>>& columns);

// `text` as a gnuplot single-quoted string: ' doubled (gnuplot's only escape there), control
// characters as spaces, so a dog or trial name can never end the string and become a command.
std::string gnuplot_quoted(const std::string& text);

}  // namespace quadwalk
